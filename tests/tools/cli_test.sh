#!/usr/bin/env bash
# Usage: cli_test.sh DSMCL SOURCE_DIR WORK_DIR
# Each check prints "ok: ..." or "FAIL: ..."; the last line counts them.
# Checks on the real logs (../shared/data) print "SKIP: ..." when the data is
# missing; with CI set in the environment (CI has the data) a skip fails.
set -u
dsmcl=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
passed=0 failed=0 skipped=0
ok() { echo "ok: $1"; passed=$((passed + 1)); }
bad() { echo "FAIL: $1"; failed=$((failed + 1)); }
skip() {
  skipped=$((skipped + 1))
  if [ -n "${CI:-}" ]; then bad "$1 (CI is set: the data must be there)"; else echo "SKIP: $1"; fi
}

# expect_code CODE NAME CMD...: exit code, and for code 2 exactly one line on stderr.
expect_code() {
  local want=$1 name=$2; shift 2
  "$@" > "$work/out.txt" 2> "$work/err.txt"
  local got=$?
  if [ "$got" -ne "$want" ]; then bad "$name: exit $got, expected $want: $(head -3 "$work/err.txt")"; return; fi
  if [ "$want" -eq 2 ] && [ "$(wc -l < "$work/err.txt")" -ne 1 ]; then
    bad "$name: expected one line on stderr, got: $(cat "$work/err.txt")"; return
  fi
  ok "$name"
}
# expect_err_has NAME TEXT: the last stderr contains TEXT.
expect_err_has() { if grep -qF -- "$2" "$work/err.txt"; then ok "$1"; else bad "$1: stderr lacks '$2': $(cat "$work/err.txt")"; fi; }

expect_code 0 "version" "$dsmcl" --version
grep -q "dsmcl " "$work/out.txt" && ok "version text" || bad "version text"
expect_code 0 "help" "$dsmcl" --help
expect_code 2 "unknown subcommand" "$dsmcl" bogus

# dsmcl world
expect_code 0 "world from generator" "$dsmcl" world --generator office --out "$work/office.png" --save-map "$work/office.yaml"
[ -s "$work/office.png" ] && [ -s "$work/office.pgm" ] && ok "world wrote png and map" || bad "world outputs missing"
expect_code 0 "world from saved map" "$dsmcl" world --world "$work/office.yaml" --out "$work/office_map.png"
expect_code 2 "world unknown generator" "$dsmcl" world --generator castle --out "$work/x.png"
expect_err_has "world unknown generator names it" "castle"
expect_code 2 "world bad param key" "$dsmcl" world --generator office --param widht=30 --out "$work/x.png"
expect_err_has "world bad param names key" "widht"
printf 'walls:\n  - {from: [0, 0], to: [1, 0], thickness: -1}\n' > "$work/bad_world.yaml"
expect_code 2 "world negative thickness" "$dsmcl" world --world "$work/bad_world.yaml" --out "$work/x.png"
expect_err_has "world error has file and line" "bad_world.yaml:2"
expect_code 2 "world missing file" "$dsmcl" world --world "$work/nope.yaml" --out "$work/x.png"
[ ! -e "$work/x.png" ] && ok "nothing written on bad input" || bad "x.png written despite errors"

# dsmcl run / render
scen="$src/scenarios/office_global.yaml"
expect_code 0 "run short scenario" "$dsmcl" run "$scen" --out "$work/run" --set duration=3 --quiet
for f in summary.json metrics.csv events.csv trajectory_likelihood_field.tum trajectory_beam.tum; do
  [ -s "$work/run/$f" ] && ok "run wrote $f" || bad "run did not write $f"
done
grep -q '"complete": true' "$work/run/summary.json" && ok "summary complete" || bad "summary not complete"
grep -q "simulated seconds per wall second" "$work/out.txt" && ok "run prints speed" || bad "run prints no speed"
cp "$work/run/summary.json" "$work/summary.before"
expect_code 2 "run refuses to overwrite" "$dsmcl" run "$scen" --out "$work/run" --set duration=3 --quiet
cmp -s "$work/run/summary.json" "$work/summary.before" && ok "existing run kept" || bad "existing run changed"
expect_code 0 "run --overwrite" "$dsmcl" run "$scen" --out "$work/run" --set duration=2 --overwrite --quiet
expect_code 2 "run missing scenario" "$dsmcl" run "$work/none.yaml" --out "$work/r2"
expect_code 2 "run bad --set key" "$dsmcl" run "$scen" --out "$work/r2" --set robot.strat=1
expect_err_has "bad --set names key" "robot.strat"
expect_err_has "bad --set is blamed on --set, not the file" "dsmcl: --set: 'robot.strat=1': unknown key"
expect_code 2 "run bad --set value" "$dsmcl" run "$scen" --out "$work/r2" --set duration=long
printf 'name: broken\nworld: {generator: office\n' > "$work/broken.yaml"
expect_code 2 "run broken yaml" "$dsmcl" run "$work/broken.yaml" --out "$work/r2"
expect_err_has "broken yaml names file" "broken.yaml"
sed 's/^duration: 60/duration: 60\nlocalisers: []/' "$scen" > "$work/unknown_key.yaml"
expect_code 2 "run unknown key" "$dsmcl" run "$work/unknown_key.yaml" --out "$work/r2"
expect_err_has "unknown key has line" "unknown_key.yaml:"
[ ! -e "$work/r2" ] && ok "nothing written on bad scenarios" || bad "r2 written despite errors"
expect_code 0 "render" "$dsmcl" render "$scen" --at 1,2.5 --out "$work/render"
ls "$work/render/snapshots/" | grep -q "likelihood_field_00002.50.png" && ok "render wrote snapshot" || bad "render snapshot missing"
expect_code 2 "render bad --at" "$dsmcl" render "$scen" --at 1,x --out "$work/render2"
# dsmcl map (real data beside the repo, as CI has it)
intel="$src/../shared/data/real/intel_lab/intel-corrected.log"
if [ -f "$intel" ]; then
  expect_code 0 "map from the Intel log" "$dsmcl" map --log "$intel" --out "$work/intel.yaml"
  [ -s "$work/intel.pgm" ] && ok "map wrote pgm" || bad "map pgm missing"
  expect_code 2 "map from a bag (no reference poses)" "$dsmcl" map --log "$src/../shared/data/real/uob_lgfloor/lgfloor2.bag" --out "$work/uob.yaml"
else
  skip "dsmcl map on the Intel log: no $intel"
fi
expect_code 2 "map missing log" "$dsmcl" map --log "$work/none.log" --out "$work/none.yaml"

# dsmcl replay
if [ -f "$intel" ]; then
  rp="$work/replay"
  expect_code 0 "replay Intel from the first pose" "$dsmcl" replay --log "$intel" --map "$work/intel.yaml" --init first --out "$rp" --quiet
  [ -s "$rp/summary.json" ] && [ -s "$rp/trajectory_mcl.tum" ] && ok "replay wrote the run folder" || bad "replay run folder incomplete"
  [ "$(tail -n +2 "$rp/metrics.csv" | wc -l)" -eq 910 ] && ok "replay: one metrics row per scan" || bad "replay metrics rows"
  # Trajectory stamps are the log's scan stamps (FLASER field 189), but for
  # the scans whose stamp went backwards, clamped and counted in summary.json.
  awk '$1 == "FLASER" {print $189}' "$intel" > "$work/scan_stamps.txt"
  awk '{print $1}' "$rp/trajectory_mcl.tum" > "$work/tum_stamps.txt"
  differing=$(paste "$work/scan_stamps.txt" "$work/tum_stamps.txt" | awk '{d = $1 - $2; if (d < -1e-5 || d > 1e-5) n++} END {print n + 0}')
  if [ "$(wc -l < "$work/tum_stamps.txt")" -eq 910 ] && grep -q "\"log_scan_stamps_adjusted\": $differing\." "$rp/summary.json" && [ "$differing" -eq 4 ]
  then ok "replay: trajectory stamps are the scan stamps (4 clamped, counted)"
  else bad "replay: $differing trajectory stamps differ from the scan stamps"; fi
  # --init first starts at the first reference pose, not 0.6 m past it (the
  # odometry before the first scan is backed out).
  awk -F, 'NR == 2 {exit !($9 < 0.2)}' "$rp/metrics.csv" && ok "replay --init first starts at the first pose" \
    || bad "replay first error: $(awk -F, 'NR == 2 {print $9}' "$rp/metrics.csv")"
  expect_code 2 "replay refuses to overwrite" "$dsmcl" replay --log "$intel" --map "$work/intel.yaml" --out "$rp" --quiet
  grep -q "dsmcl replay:" "$work/out.txt" && bad "replay read the log before refusing the folder" \
    || ok "replay refuses the folder before reading the log"
  expect_code 2 "replay bad --init" "$dsmcl" replay --log "$intel" --map "$work/intel.yaml" --init 1,2 --out "$work/rp2"
  expect_err_has "replay bad --init names it" "1,2"
  expect_code 2 "replay bad --set key" "$dsmcl" replay --log "$intel" --map "$work/intel.yaml" --set kld.eror=1 --out "$work/rp2"
  expect_err_has "replay bad --set names the key" "kld.eror"
  expect_err_has "replay bad --set is blamed on --set" "dsmcl: --set: 'kld.eror=1': unknown key"
  expect_code 2 "replay bad --log-option" "$dsmcl" replay --log "$intel" --map "$work/intel.yaml" --log-option beam_angle=x --out "$work/rp2"
  expect_err_has "replay bad --log-option names the key" "beam_angle"
  expect_code 2 "replay missing map" "$dsmcl" replay --log "$intel" --map "$work/none.yaml" --out "$work/rp2"
  expect_err_has "replay missing map names the file" "none.yaml"
  bag="$src/../shared/data/real/uob_lgfloor/lgfloor2.bag"
  if [ -f "$bag" ]; then
    expect_code 2 "replay --init first without reference poses" "$dsmcl" replay --log "$bag" \
      --map "$src/../shared/data/real/uob_lgfloor/lgfloor.yaml" --init first --out "$work/rp2"
    expect_err_has "replay --init first says why" "no reference poses"
  else
    skip "dsmcl replay --init first on a bag: no $bag"
  fi
  # The localizer file is one scenario localizers entry, checked by the same
  # parser: its name, and its own init block (used when --init is not given).
  printf 'name: "two words"\n' > "$work/badname.yaml"
  expect_code 2 "replay bad localizer name" "$dsmcl" replay --log "$intel" --map "$work/intel.yaml" --localizer "$work/badname.yaml" --out "$work/rp2"
  expect_err_has "replay bad localizer name names the key" "'name'"
  printf 'name: walled\ninit: {mode: pose, pose: [-100, -100, 0]}\n' > "$work/offmap.yaml"
  expect_code 2 "replay localizer init off the map" "$dsmcl" replay --log "$intel" --map "$work/intel.yaml" --localizer "$work/offmap.yaml" --out "$work/rp2"
  expect_err_has "replay localizer init names the key" "init.pose"
  # A corrupt line: skipped by default (and counted), fatal on request with its line number.
  { head -n 40 "$intel"; echo "FLASER 180 1 2 3"; tail -n +41 "$intel"; } > "$work/corrupt.log"
  expect_code 0 "replay skips a corrupt line" "$dsmcl" replay --log "$work/corrupt.log" --map "$work/intel.yaml" --init first --out "$work/rp3" --quiet
  grep -q '"log_corrupt_lines_skipped": 1' "$work/rp3/summary.json" && ok "replay counts the corrupt line" || bad "corrupt line not counted"
  expect_code 2 "replay corrupt line fatal" "$dsmcl" replay --log "$work/corrupt.log" --map "$work/intel.yaml" --log-option corrupt_lines=fatal --out "$work/rp4"
  expect_err_has "replay corrupt line names its line" "corrupt.log:41"
  [ ! -e "$work/rp2" ] && [ ! -e "$work/rp4" ] && ok "nothing written on bad replays" || bad "replay wrote despite errors"
else
  skip "dsmcl replay on the Intel log, every replay check: no $intel"
fi

# camera detections in the filter: the localizer key, checked
sym="$src/scenarios/symmetric_unseen.yaml"
expect_code 0 "run a camera-fusion scenario" "$dsmcl" run "$sym" --set duration=3 --out "$work/sym" --quiet
grep -q '"negative_frames_applied": [1-9]' "$work/sym/summary.json" && ok "summary counts negative frames" \
  || bad "no negative frames in summary.json"
expect_code 2 "run bad camera_detections.use" "$dsmcl" run "$sym" --set localizers.1.camera_detections.use=sometimes --out "$work/sym2"
expect_err_has "bad camera_detections.use names the key" "camera_detections.use"

# dsmcl run --record-log: the run as a CARMEN log that replay reads back
expect_code 0 "run --record-log" "$dsmcl" run "$src/scenarios/office_cameras.yaml" --set duration=12 --out "$work/rec" \
  --record-log "$work/rec.log" --quiet
grep -q "^CAMDET west" "$work/rec.log" && grep -q "^CAMNODET" "$work/rec.log" && grep -q "^ROBOTLASER1" "$work/rec.log" \
  && grep -q "^TRUEPOS" "$work/rec.log" && ok "recorded log has camera lines, scans and reference poses" || bad "recorded log incomplete"
expect_code 2 "run --record-log refuses an existing log" "$dsmcl" run "$src/scenarios/office_cameras.yaml" --set duration=1 \
  --out "$work/rec2" --record-log "$work/rec.log" --quiet
"$dsmcl" world --generator office --out "$work/office_rec.png" --save-map "$work/office_rec.yaml" > /dev/null
expect_code 0 "replay the recorded log" "$dsmcl" replay --log "$work/rec.log" --map "$work/office_rec.yaml" --init first \
  --out "$work/rec_replay" --quiet
grep -q '"converged_at_s": [0-9]' "$work/rec_replay/summary.json" && ok "replay of the recorded run converges" \
  || bad "replay of the recorded run: $(head -c 300 "$work/rec_replay/summary.json")"

# dsmcl calibrate: a short drive (20 pairs per camera), the file, a run with it
cams="$src/scenarios/office_cameras.yaml"
expect_code 0 "calibrate a short drive" "$dsmcl" calibrate "$cams" --pairs 20 --out "$work/calib.yaml" \
  --record-log "$work/drive.log" --quiet
grep -q "tsai \*" "$work/out.txt" && grep -q "opencv" "$work/out.txt" && grep -q "homography" "$work/out.txt" \
  && ok "calibrate prints the three methods" || bad "calibrate table: $(cat "$work/out.txt")"
grep -q "^cameras:" "$work/calib.yaml" && grep -q "name: west" "$work/calib.yaml" && grep -q "reprojection_rms_px" "$work/calib.yaml" \
  && ok "calibrate wrote the file" || bad "calibration file incomplete"
grep -q "^CAMDET west" "$work/drive.log" && grep -q "^CAMNODET" "$work/drive.log" && grep -q "^TRUEPOS" "$work/drive.log" \
  && ok "calibrate --record-log wrote camera lines and reference poses" || bad "drive log incomplete"
cp "$work/calib.yaml" "$work/calib.before"
expect_code 2 "calibrate refuses to overwrite" "$dsmcl" calibrate "$cams" --pairs 20 --out "$work/calib.yaml" --quiet
cmp -s "$work/calib.yaml" "$work/calib.before" && ok "existing calibration kept" || bad "calibration file changed"
expect_code 0 "run with the calibration" "$dsmcl" run "$cams" --calibration "$work/calib.yaml" --set duration=3 \
  --out "$work/run_cal" --quiet
expect_code 0 "calibrate from the drive's log" "$dsmcl" calibrate --log "$work/drive.log" \
  --camera-size west=480x360 --camera-size east=480x360 --pairs 20 --out "$work/calib_log.yaml"
grep -q "name: east" "$work/calib_log.yaml" && ok "calibrate from a log wrote both cameras" || bad "log calibration file"
sed '/name: east/,$d' "$work/calib.yaml" > "$work/west_only.yaml"
expect_code 2 "run with a file lacking a camera" "$dsmcl" run "$cams" --calibration "$work/west_only.yaml" --out "$work/rc2"
expect_err_has "lacking camera named" "lacks camera 'east'"
# dsmcl replay --calibration: a recorded camera run's CAMDET / CAMNODET lines weigh the replayed camera localizer
expect_code 0 "record a calibrated camera run" "$dsmcl" run "$cams" --calibration "$work/calib.yaml" --set duration=20 \
  --out "$work/run_cal_rec" --record-log "$work/cal_rec.log" --quiet
printf 'name: laser+cameras\ncamera_detections: {use: positive+negative}\n' > "$work/cam_localizer.yaml"
expect_code 0 "replay with the cameras" "$dsmcl" replay --log "$work/cal_rec.log" --map "$work/office_rec.yaml" \
  --localizer "$work/cam_localizer.yaml" --calibration "$work/calib.yaml" --log-option range_min=0.02 \
  --out "$work/replay_cams" --quiet
grep -q '"detections_applied": [1-9]' "$work/replay_cams/summary.json" && grep -q '"negative_frames_applied": [1-9]' "$work/replay_cams/summary.json" \
  && ok "replay weighed the log's detections and empty frames" || bad "replay camera figures: $(grep -o '"detections_applied": [0-9]*' "$work/replay_cams/summary.json")"
expect_code 2 "replay camera localizer without --calibration" "$dsmcl" replay --log "$work/cal_rec.log" \
  --map "$work/office_rec.yaml" --localizer "$work/cam_localizer.yaml" --out "$work/replay_cams2"
expect_err_has "names the missing option" "needs --calibration"
expect_code 2 "replay with a calibration lacking a logged camera" "$dsmcl" replay --log "$work/cal_rec.log" \
  --map "$work/office_rec.yaml" --localizer "$work/cam_localizer.yaml" --calibration "$work/west_only.yaml" \
  --out "$work/replay_cams3"
expect_err_has "names the camera" "east"
# dsmcl calibrate --from-pairs (issue 32): a 640x480 camera (f 800, principal point (330, 250), k1 -0.12, k2 0.03)
# 40 deg down from (0, -3, 2.5), 150 exact pairs on z = 0.405 from a grid of pixels.
awk 'BEGIN { f = 800; cx = 330; cy = 250; k1 = -0.12; k2 = 0.03; t = 40 * atan2(0, -1) / 180; s = sin(t); c = cos(t);
  print "camera,x,y,z,u,v"; n = 0;
  for (j = 0; j < 15; j++) for (i = 0; i < 10; i++) {
    X = -2 + 4 * i / 9; Y = -0.5 + 3.5 * j / 14; dx = X; dy = Y + 3; dz = 0.405 - 2.5;
    x = dx; y = -s * dy - c * dz; z = c * dy - s * dz; xn = x / z; yn = y / z; r2 = xn * xn + yn * yn;
    d = 1 + k1 * r2 + k2 * r2 * r2; u = f * d * xn + cx; v = f * d * yn + cy;
    if (u >= 0 && u < 640 && v >= 0 && v < 480) printf "cam,%.6f,%.6f,0.405,%.6f,%.6f\n", X, Y, u, v } }' > "$work/pairs.csv"
expect_code 0 "calibrate from pairs" "$dsmcl" calibrate --from-pairs "$work/pairs.csv" --image-size 640x480 \
  --method both --out "$work/calib_pairs.yaml"
grep -q "lens model: k1 k2, principal point" "$work/out.txt" && grep -q "standard deviations" "$work/out.txt" \
  && grep -q "held-out error" "$work/out.txt" && ok "calibrate from pairs prints the model, sigmas and the winner" \
  || bad "from-pairs printout: $(cat "$work/out.txt")"
fx=$(grep -o 'fx: [0-9.e+-]*' "$work/calib_pairs.yaml" | head -1 | cut -d' ' -f2)
cx=$(grep -o 'cx: [0-9.e+-]*' "$work/calib_pairs.yaml" | head -1 | cut -d' ' -f2)
awk -v f="$fx" -v c="$cx" 'BEGIN { exit !(f > 799.9 && f < 800.1 && c > 329.9 && c < 330.1) }' \
  && ok "from pairs: f and the principal point recovered" || bad "from pairs: fx $fx, cx $cx"
grep -q "^    lens_model: {k2: true, principal_point: free}" "$work/calib_pairs.yaml" && grep -q "^    standard_deviations:" "$work/calib_pairs.yaml" \
  && grep -q "^    model_selection:" "$work/calib_pairs.yaml" && ok "from pairs: the file has the model and sigmas" \
  || bad "from-pairs file lacks the new keys"
grep -q "lens_model" "$work/calib.yaml" && ok "a drive's file has the lens model too" || bad "drive's file lacks lens_model"
expect_code 2 "calibrate unknown camera" "$dsmcl" calibrate "$cams" --camera north --out "$work/c2.yaml"
expect_err_has "unknown camera named" "north"
expect_code 2 "calibrate bad pose source" "$dsmcl" calibrate "$cams" --pose-source guess --out "$work/c2.yaml"
expect_code 2 "calibrate neither scenario nor log" "$dsmcl" calibrate --out "$work/c2.yaml"
# Degenerate logs: a camera that never saw the robot, too few pairs, pairs on a line.
awk 'BEGIN { for (i = 0; i < 100; i++) { t = i * 0.1; x = 1 + 0.3 * i;
  printf "TRUEPOS %.3f 5 0 %.3f 5 0 %.3f h %.3f\n", x, x, t, t;
  printf "CAMDET cam %.1f 200 20 1 %.3f h %.3f\n", 10 + 4 * i, t, t } }' > "$work/line.log"
expect_code 2 "calibrate: camera never saw the robot" "$dsmcl" calibrate --log "$work/line.log" --camera-size north=480x360 --out "$work/c2.yaml"
expect_err_has "never saw: says so" "'cameras.north': never saw the robot"
expect_code 2 "calibrate: pairs on a line" "$dsmcl" calibrate --log "$work/line.log" --camera-size cam=480x360 --out "$work/c2.yaml"
expect_err_has "on a line: says so" "line"
head -n 10 "$work/line.log" > "$work/few.log"
expect_code 2 "calibrate: too few pairs" "$dsmcl" calibrate --log "$work/few.log" --camera-size cam=480x360 --out "$work/c2.yaml"
expect_err_has "too few: says how many" "at least 20 needed"
expect_code 2 "calibrate: bad --camera-size" "$dsmcl" calibrate --log "$work/few.log" --camera-size cam=480 --out "$work/c2.yaml"
[ ! -e "$work/c2.yaml" ] && [ ! -e "$work/rc2" ] && ok "nothing written on bad calibrations" || bad "written despite errors"

echo "dsmcl_cli: $passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ]
