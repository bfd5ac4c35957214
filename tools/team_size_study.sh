#!/usr/bin/env bash
# The team-size study (issue 28): 1, 2, 4, 8 and 16 robots in a generated
# 60 m office, one tracking localizer each, 60 s, without cameras and with
# a forward camera on every robot (320 x 240 at 5 Hz, each looking for every
# other robot's marker). Prints a markdown table of the wall time per
# simulated second and the real-time factor from each run's timing.json.
#   tools/team_size_study.sh [BINARY] [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
dsmcl=${1:-build/tools/dsmcl}
work=${2:-runs/team_size}
mkdir -p "$work"
# scenario N CAMERAS: the team of N in line along the corridor (y = 5.2),
# 3 m apart, each driving 8 m east.
scenario() {
  local n=$1 cams=$2 k x
  cat <<YAML
name: team_size_${n}_$cams
seed: 1
duration: 60
world:
  generator: office
  params: {width: 60, depth: 12, rooms_above: 12, rooms_below: 12}
robots:
YAML
  for ((k = 0; k < n; k++)); do
    x=$(awk -v k="$k" 'BEGIN { printf "%.1f", 2.0 + 3.0 * k }')
    echo "  - id: r$k"
    echo "    start: [$x, 5.2, 0.0]"
    echo "    init: {mode: pose, pose: [$x, 5.2, 0.0], sigma: [0.1, 0.1, 0.05]}"
    echo "    controller: {type: waypoints, speed: 0.3, waypoints: [[$(awk -v x="$x" 'BEGIN { print x + 8 }'), 5.2]]}"
    if [ "$cams" = cameras ]; then
      echo "    cameras: [{id: r${k}_front, position: [0.1, 0, 1.2], yaw_deg: 0, pitch_deg: 20, width: 320, height: 240, hfov_deg: 70, rate: 5}]"
    fi
  done
  cat <<YAML
localizers:
  - name: laser
    max_particles: 2000
    robot_detections: {use: positive}
outputs: {snapshot_times: []}
YAML
}
echo "| robots | cameras | simulated s per wall s | wall s per simulated s | rendering + detection share |"
echo "|---:|---|---:|---:|---:|"
for cams in none cameras; do
  for n in 1 2 4 8 16; do
    [ "$cams" = cameras ] && [ "$n" -eq 1 ] && continue  # a lone robot's camera sees nobody
    file="$work/team_${n}_$cams.yaml"
    scenario "$n" "$cams" > "$file"
    "$dsmcl" run "$file" --out "$work/run_${n}_$cams" --overwrite --quiet --profile > /dev/null
    python3 - "$work/run_${n}_$cams/timing.json" "$n" "$cams" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))
p = t.get("profile", {})
total = p.get("total_s", 0) or 1
share = (p.get("rendering_s", 0) + p.get("detection_s", 0)) / total
rtf = t["realtime_factor"]
print(f"| {sys.argv[2]} | {sys.argv[3]} | {rtf:.1f} | {1 / rtf:.4f} | {100 * share:.0f}% |")
PY
  done
done
