#!/usr/bin/env bash
# Golden runs (issue 27): every shipped scenario at a short duration, the
# replays of every shipped real log, a recorded camera log replayed and
# calibrated, and `dsmcl calibrate` from the truth and from the robot's own
# estimate. Each output file's sha256 must equal the one in
# tests/golden/hashes.txt: a redesign keeps the bytes (as Box2D keeps its
# determinism hashes). timing.json and the progress output hold wall-clock
# figures and are not compared.
#
#   golden_runs.sh DSMCL [--update] [--only NAME_REGEX] [--work DIR]
# --update rewrites hashes.txt from this binary (a commit of its own says
# which outputs changed and why). Exit 0: all equal; 1: mismatches (listed);
# 77 (ctest's skip code, never in CI): the shared logs are absent.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
src="$(cd "$here/../.." && pwd)"
dsmcl="$(realpath "$1")"; shift
update=0; only='.'; work=""
while [ $# -gt 0 ]; do
  case "$1" in
    --update) update=1 ;;
    --only) only="$2"; shift ;;
    --work) work="$2"; shift ;;
    *) echo "golden_runs.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
shared="${DSMCL_SHARED_DIR:-$src/../shared}"
intel="$shared/data/real/intel_lab/intel-corrected.log"
uob="$shared/data/real/uob_lgfloor"
if [ ! -f "$intel" ] || [ ! -f "$uob/lgfloor2.bag" ]; then
  if [ "${CI:-}" = "true" ]; then echo "golden_runs.sh: shared logs missing under $shared" >&2; exit 1; fi
  echo "golden_runs.sh: shared logs missing under $shared: skipped" >&2; exit 77
fi
[ -n "$work" ] || work="$(mktemp -d)"
mkdir -p "$work"
work="$(realpath "$work")"
trap '[ -z "${keep:-}" ] && rm -rf "$work"' EXIT
# Every command runs in the work folder with relative paths, so the paths
# the outputs record (summary.json's scenario_file, a calibration file's
# source) are the same in every clone.
cd "$work"
ln -sfn "$src/scenarios" scenarios
ln -sfn "$(realpath "$shared")/data/real" data
intel=data/intel_lab/intel-corrected.log
uob=data/uob_lgfloor

q=(--quiet --overwrite)
# name | command (in the work folder; the outputs are named after the run)
run() {
  local name="$1"; shift
  [[ "$name" =~ $only ]] || return 0
  if ! "$@" >"$name.stdout" 2>"$name.stderr"; then
    echo "golden: $name failed: $*" >&2; sed 's/^/  /' "$name.stderr" >&2; failed=1
  fi
}
failed=0
D="$dsmcl"
run office_tracking   "$D" run scenarios/office_tracking.yaml --seed 3 --set duration=32 --set 'outputs.snapshot_times=[0,30]' --out "office_tracking" "${q[@]}"
run office_kidnap     "$D" run scenarios/office_kidnap.yaml --seed 3 --set duration=42 --set 'outputs.snapshot_times=[26,40]' --out "office_kidnap" "${q[@]}"
run office_global     "$D" run scenarios/office_global.yaml --seed 4 --set duration=12 --set 'outputs.snapshot_times=[10]' --out "office_global" "${q[@]}"
run symmetric_unseen  "$D" run scenarios/symmetric_unseen.yaml --seed 2 --set duration=22 --set 'outputs.snapshot_times=[20]' --out "symmetric_unseen" "${q[@]}"
run symmetric_corridor "$D" run scenarios/symmetric_corridor.yaml --seed 1 --set duration=12 --set 'outputs.snapshot_times=[10]' --out "symmetric_corridor" "${q[@]}"
run paper_office      "$D" run scenarios/paper_office.yaml --seed 1 --set duration=66 --set 'outputs.snapshot_times=[62,64]' --out "paper_office" "${q[@]}"
run office_cameras    "$D" run scenarios/office_cameras.yaml --seed 2 --set duration=50 --set 'outputs.snapshot_times=[20,42]' --frames --out "office_cameras" "${q[@]}" --record-log "office_cameras.log"
run office_online     "$D" run scenarios/office_online.yaml --seed 1 --set duration=240 --set 'outputs.snapshot_times=[200]' --out "office_online" "${q[@]}"
run study_cameras     "$D" run scenarios/study_cameras.yaml --seed 1 --set duration=20 --set 'outputs.snapshot_times=[15]' --out "study_cameras" "${q[@]}"
run calibrate_truth   "$D" calibrate scenarios/office_cameras.yaml --out "calibrate_truth.yaml" --quiet --overwrite --record-log "calibrate_truth.log"
run calibrate_estimate "$D" calibrate scenarios/office_cameras.yaml --pose-source estimate --out "calibrate_estimate.yaml" --quiet --overwrite
# A run recorded as a CARMEN log with its cameras' lines, calibrated and replayed from the log alone.
sel() { local n; for n in "$@"; do [[ "$n" =~ $only ]] && return 0; done; return 1; }
if sel camera_log_calibrate camera_log_replay; then
  [ -f "office_cameras.log" ] || "$D" run scenarios/office_cameras.yaml --seed 2 --set duration=50 --set 'outputs.snapshot_times=[20,42]' --frames --out "office_cameras_for_log" "${q[@]}" --record-log "office_cameras.log" >/dev/null 2>&1
  "$D" world --generator office --out "office.png" --save-map "office_map.yaml" >/dev/null
  [ -f "calibrate_truth.log" ] || "$D" calibrate scenarios/office_cameras.yaml --out "drive_for_log.yaml" --quiet --overwrite --record-log "calibrate_truth.log" >/dev/null 2>&1
  run camera_log_calibrate "$D" calibrate --log "calibrate_truth.log" --camera-size west=480x360 --camera-size east=480x360 --out "camera_log_calibrate.yaml" --quiet --overwrite
  printf 'name: cams\ncamera_detections: {use: positive+negative}\n' >"cams_localizer.yaml"
  run camera_log_replay "$D" replay --log "office_cameras.log" --map "office_map.yaml" --localizer "cams_localizer.yaml" --init first --calibration "camera_log_calibrate.yaml" --snapshot-interval 20 --out "camera_log_replay" "${q[@]}"
fi
if sel intel_first intel_global; then
  "$D" map --log "$intel" --out "intel_map.yaml" >/dev/null
  run intel_first  "$D" replay --log "$intel" --map "intel_map.yaml" --init first --seed 2 --out "intel_first" "${q[@]}"
  run intel_global "$D" replay --log "$intel" --map "intel_map.yaml" --init global --seed 5 --out "intel_global" "${q[@]}"
fi
run uob_global "$D" replay --log "$uob/lgfloor2.bag" --map "$uob/lgfloor.yaml" --init global --seed 2 --snapshot-interval 30 --out "uob_global" "${q[@]}"
# The same run as a scenario with a log source (scenarios/uob_replay.yaml):
# the same loop, so the same rows, path and events. From the real folder
# (its paths lead to ../shared beside the project's folder), so its
# summary.json names the clone's path and is not hashed.
run uob_replay "$D" run "$src/scenarios/uob_replay.yaml" --out uob_replay "${q[@]}"
if sel uob_global && sel uob_replay; then
  for f in metrics.csv trajectory_mcl.tum events.csv; do
    cmp -s "uob_global/$f" "uob_replay/$f" || { echo "golden: uob_replay/$f differs from dsmcl replay's"; failed=1; }
  done
fi

# The hashes: every file the runs wrote, but timing.json (wall clock) and the
# commands' own stdout / stderr (they print wall-clock figures).
actual="hashes.actual"
( cd "$work" && find . -type f ! -name timing.json ! -name '*.stdout' ! -name '*.stderr' ! -name hashes.actual \
    ! -name '*_localizer.yaml' ! -name 'office.png' ! -name 'office_map.*' ! -name 'intel_map.*' ! -name 'drive_for_log.yaml' ! -path './office_cameras_for_log/*' ! -path './uob_replay/summary.json' \
    -print0 | LC_ALL=C sort -z | xargs -0 sha256sum | sed 's# \./# #' ) >"$actual"
expected="$here/hashes.txt"
if [ "$update" = 1 ]; then
  if [ "$only" != "." ]; then echo "golden_runs.sh: --update takes every run (no --only)" >&2; exit 2; fi
  [ "$failed" = 0 ] || { echo "golden_runs.sh: a run failed; hashes not written" >&2; exit 1; }
  cp "$actual" "$expected"; echo "golden: wrote $(wc -l <"$expected") hashes to $expected"; exit 0
fi
# Compare only the runs asked for (--only): lines whose path starts with a chosen run's name.
mismatch=0
while read -r hash path; do
  name="${path%%/*}"; name="${name%.yaml}"; name="${name%.log}"
  [[ "$name" =~ $only ]] || continue
  have=$(awk -v p="$path" '$2 == p {print $1}' "$actual")
  if [ -z "$have" ]; then echo "golden: MISSING $path"; mismatch=1
  elif [ "$have" != "$hash" ]; then echo "golden: DIFFERS $path"; mismatch=1; fi
done <"$expected"
while read -r hash path; do
  grep -q " $path\$" "$expected" || { echo "golden: NEW (not in hashes.txt) $path"; mismatch=1; }
done <"$actual"
[ "$failed" = 0 ] || mismatch=1
n=$(wc -l <"$actual")
if [ "$mismatch" = 0 ]; then echo "golden: $n files identical"; else echo "golden: mismatches (work folder: $work)"; keep=1; exit 1; fi
