#!/usr/bin/env bash
# Usage: image_bag_test.sh DSMCL WORK_DIR
# Issue 29, camera images through the whole camera path. A simulated run
# with cameras (office_cameras.yaml, a 20 s zigzag under the west camera)
# writes its CARMEN log (CAMDET / CAMNODET lines: the live detector's
# answers), its frames and its marker detector; run_to_ros2.mjs (@mcap/core,
# @foxglove/rosmsg2-serialization) makes ROS 2 MCAPs of it: the frames as
# sensor_msgs/Image rgb8 (raw) and as CompressedImage PNG (png). Then:
#  1. dsmcl calibrate on the bag (images -> our detector -> pairs with the
#     bag's reference poses) writes the calibration file that the run's log
#     gives, byte for byte but its source line; from the robot's estimate
#     (--pose-source estimate --map) it calibrates too;
#  2. a live run with that calibration and a localizer weighing detections,
#     and replays of both bags with it: every detection line of the
#     replays' events.csv is the live run's, and their events.csv equal the
#     CARMEN log's replay;
#  3. their metrics.csv has the log replay's rows, the estimates within
#     1e-4 m and 1e-4 rad (0040: the headings' quaternions, nanosecond
#     stamps and float32 scan angles of the ROS messages move the last bits,
#     which a sharp camera update can lift to the 5th decimal);
#  4. --list names the image topics;
#  5. without --marker, a detector trained on the map finds the marker in
#     the same frames, its centres within 1 px.
# Exit 77 (ctest's skip) without node; in CI (CI=true) a failure.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
src="$(cd "$here/../.." && pwd)"
dsmcl="$(realpath "$1")" work=$2
skip() {
  if [ "${CI:-}" = "true" ]; then echo "image_bag_test.sh: $1" >&2; exit 1; fi
  echo "image_bag_test.sh: $1: skipped" >&2; exit 77
}
command -v node > /dev/null && command -v npm > /dev/null || skip "node and npm missing (tools/setup.sh installs them)"
o="$work/../oracles_images"
mkdir -p "$o"
cp "$here"/package.json "$here"/package-lock.json "$here"/*.mjs "$o/"
if ! cmp -s "$o/package-lock.json" "$o/node_modules/.installed-lock.json" 2>/dev/null; then
  (cd "$o" && npm ci --no-audit --no-fund --loglevel=error > /dev/null)
  cp "$o/package-lock.json" "$o/node_modules/.installed-lock.json"
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"
failed=0
fail() { echo "FAIL: $*"; failed=1; }
q=(--quiet --overwrite)

# The run: no camera_off event, no visitor, a zigzag through the west camera's view.
drive=(scenarios_office_cameras --seed 2 --set duration=20 --set 'events=[]' --set 'obstacles=[]'
       --set 'controller.waypoints=[[2.6,5.8],[3.3,4.9],[4.0,5.8],[4.7,4.9],[5.4,5.8],[6.0,5.2]]')
drive[0]="$src/scenarios/office_cameras.yaml"
"$dsmcl" run "${drive[@]}" --frames --record-log run.log --write-marker marker.yml --out live "${q[@]}" > run.stdout
"$dsmcl" world --generator office --out office.png --save-map office_map.yaml > /dev/null
node "$o/run_to_ros2.mjs" raw run.log live/frames raw.mcap
node "$o/run_to_ros2.mjs" png run.log live/frames png.mcap

"$dsmcl" replay --list png.mcap > list.txt
frames=$(grep -c '^CAM' run.log)
west=$(grep -c '^CAM[A-Z]* west ' run.log)
for want in "Topic: /west/image_raw/compressed | Type: sensor_msgs/msg/CompressedImage | Count: $west |" \
            "Topic: /west/camera_info | Type: sensor_msgs/msg/CameraInfo | Count: 1 |" \
            "Topic: /scan | Type: sensor_msgs/msg/LaserScan |"; do
  grep -qF -- "$want" list.txt || { fail "--list lacks '$want':"; cat list.txt; }
done

# 1. Calibration from the bag's images = from the log's CAMDET lines.
cal=(--camera-size west=480x360 --spacing 0.05 "${q[@]}")
"$dsmcl" calibrate --log run.log "${cal[@]}" --out cal_log.yaml > cal_log.stdout
"$dsmcl" calibrate --log png.mcap --marker marker.yml "${cal[@]}" --out cal_bag.yaml > cal_bag.stdout
grep -q "($frames camera images)" cal_bag.stdout || fail "calibrate did not read the bag's $frames images: $(head -1 cal_bag.stdout)"
if diff <(grep -v '^source:' cal_log.yaml) <(grep -v '^source:' cal_bag.yaml) > /dev/null; then
  echo "ok: the bag's calibration file is the log's"
else
  fail "cal_bag.yaml differs from cal_log.yaml:"; diff cal_log.yaml cal_bag.yaml | head -20
fi

# ... and from the robot's own estimate against the map (its figures are not
# the log's: 0040, the tracking filter's inputs differ in their last bits).
"$dsmcl" calibrate --log png.mcap --marker marker.yml --pose-source estimate --map office_map.yaml "${cal[@]}" \
  --out cal_estimate.yaml > cal_estimate.stdout
pairs=$(awk '/^    pairs:/ {print $2}' cal_estimate.yaml)
[ "${pairs:-0}" -ge 20 ] && echo "ok: calibrated from the robot's estimate on the bag ($pairs pairs)" ||
  fail "calibrating from the estimate on the bag gave ${pairs:-no} pairs"

# 2. Detections: the live run with the bag's calibration, the replays.
printf 'name: cams\ncamera_detections: {use: positive+negative}\n' > cams.yaml
"$dsmcl" run "${drive[@]}" --set "cameras.0.calibration=$work/cal_bag.yaml" \
  --set 'localizers=[{name: cams, camera_detections: {use: positive+negative}}]' --out live_cal "${q[@]}" > live_cal.stdout
grep -v "^CAM[A-Z]* east " run.log > run_west.log  # the calibration file has the west camera only
rp=(--map office_map.yaml --localizer cams.yaml --init first --calibration cal_bag.yaml "${q[@]}")
"$dsmcl" replay run_west.log "${rp[@]}" --out replay_log > replay_log.stdout
for kind in raw png; do
  topic=/west/image_raw; [ $kind = png ] && topic=/west/image_raw/compressed
  "$dsmcl" replay $kind.mcap "${rp[@]}" --marker marker.yml --topic camera=$topic --out replay_$kind > replay_$kind.stdout
  n=$(grep -c ',detection,west,' replay_$kind/events.csv || true)
  [ "$n" -gt 20 ] || fail "replay_$kind: only $n detections"
  if diff <(grep ',detection,' live_cal/events.csv) <(grep ',detection,' replay_$kind/events.csv) > /dev/null; then
    echo "ok: replay_$kind's $n detection lines are the live run's"
  else
    fail "replay_$kind's detections differ from the live run's:"
    diff <(grep ',detection,' live_cal/events.csv) <(grep ',detection,' replay_$kind/events.csv) | head
  fi
  cmp -s replay_log/events.csv replay_$kind/events.csv && echo "ok: replay_$kind/events.csv is the log replay's" ||
    fail "replay_$kind/events.csv differs from the CARMEN log replay's"
  # 3. The filter's rows: the same times and truth, estimates within 1e-4.
  if awk -F, 'NR == FNR { a[FNR] = $0; n = FNR; next }
      { split(a[FNR], b, ","); if ($1 != b[1] || $3 != b[3] || $4 != b[4] || $12 != b[12]) bad = 1;
        for (i = 6; i <= 8; ++i) if ($i - b[i] > 1e-4 || b[i] - $i > 1e-4) bad = 1;
        if ($0 != a[FNR]) changed++ }
      END { if (FNR != n) bad = 1; printf "%d of %d rows differ in a figure\n", changed, n - 1 > "/dev/stderr"; exit bad }' \
      replay_log/metrics.csv replay_$kind/metrics.csv 2> rows_$kind.txt; then
    echo "ok: replay_$kind/metrics.csv is the log replay's within 1e-4 ($(cat rows_$kind.txt))"
  else
    fail "replay_$kind/metrics.csv is not the log replay's within 1e-4"
  fi
  grep -h "scans in" replay_$kind.stdout
done
# 5. Without --marker: a detector trained on the calibrated camera's view of
# the map (cameras::train_detector_for_log), not the run's: the same frames
# with a detection, the centres within 1 px.
"$dsmcl" replay png.mcap "${rp[@]}" --topic camera=/west/image_raw/compressed --out replay_trained > replay_trained.stdout
if diff <(grep ',detection,' live_cal/events.csv | cut -d, -f1,3) <(grep ',detection,' replay_trained/events.csv | cut -d, -f1,3) > /dev/null &&
   paste -d, <(grep ',detection,' live_cal/events.csv) <(grep ',detection,' replay_trained/events.csv) |
     awk -F, '{ split($6, a, /[ =]/); split($12, b, /[ =]/); du = a[2] - b[2]; dv = a[4] - b[4];
                if (du * du + dv * dv > 1) bad = 1; if (du * du + dv * dv > m) m = du * du + dv * dv }
              END { printf "largest centre difference %.2f px\n", sqrt(m) > "/dev/stderr"; exit bad }' 2> trained.txt; then
  echo "ok: a detector trained on the map finds the marker in the same frames ($(cat trained.txt))"
else
  fail "replay_trained's detections are not the live run's frames within 1 px: $(cat trained.txt 2>/dev/null)"
fi
exit $failed
