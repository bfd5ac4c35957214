#!/usr/bin/env bash
# Usage: bad_input_test.sh DSMCL SOURCE_DIR WORK_DIR WRITE_TEST_BAG
# Issue 16, "bad input gets a clear error, never a crash": every class of bad
# input in tests/README.md's table that the dsmcl command reads, each checked
# for exit code 2, exactly one line on stderr naming the file, line or key
# (the TEXT given), an answer within 20 s (a hang or a 10^12-cell allocation
# would not give one), and nothing written where the output was to go.
# Each check prints "ok: ..." or "FAIL: ..."; the last line counts them.
set -u
dsmcl=$1 src=$2 work=$3 write_bag=$4
rm -rf "$work" && mkdir -p "$work"
passed=0 failed=0
ok() { echo "ok: $1"; passed=$((passed + 1)); }
bad() { echo "FAIL: $1"; failed=$((failed + 1)); }

# refused NAME TEXT CMD...: exit 2, one stderr line containing TEXT, within
# 20 s, and no $work/out* written.
refused() {
  local name=$1 text=$2; shift 2
  rm -rf "$work"/out*
  # Through bash -c: the commands below may be this script's functions (exported).
  timeout -s KILL 20 bash -c '"$@"' bash "$@" > "$work/stdout.txt" 2> "$work/stderr.txt" < /dev/null
  local got=$?
  if [ "$got" -eq 137 ]; then bad "$name: no answer within 20 s"; return; fi
  if [ "$got" -ne 2 ]; then bad "$name: exit $got, expected 2: $(head -c 400 "$work/stderr.txt")"; return; fi
  if [ "$(wc -l < "$work/stderr.txt")" -ne 1 ]; then
    bad "$name: expected one line on stderr, got: $(head -c 600 "$work/stderr.txt")"; return
  fi
  if ! grep -qF -- "$text" "$work/stderr.txt"; then bad "$name: stderr lacks '$text': $(cat "$work/stderr.txt")"; return; fi
  if compgen -G "$work/out*" > /dev/null; then bad "$name: wrote $(ls -d "$work"/out*) despite the error"; return; fi
  ok "$name"
}

# random_bytes N SEED: N bytes from bash's generator seeded with SEED, the
# same bytes on every run (a test that draws new garbage each run fails on
# one draw in many and cannot be repeated).
random_bytes() {
  local n=$1 i h; RANDOM=$2
  for ((i = 0; i < n; i++)); do printf -v h '%02x' $((RANDOM % 256)); printf "\\x$h"; done
}

scen="$src/scenarios/office_global.yaml"
cams="$src/scenarios/office_cameras.yaml"
run() { "$dsmcl" run "$@" --out "$work/out_run" --quiet; }
export dsmcl work
export -f run

# --- Scenario YAML -----------------------------------------------------------
w="$work/s"; mkdir -p "$w"
printf '' > "$w/empty.yaml"
refused "scenario: empty file" "empty.yaml: expected a scenario mapping" run "$w/empty.yaml"
head -c 300 "$scen" > "$w/truncated.yaml"
refused "scenario: truncated file" "truncated.yaml" run "$w/truncated.yaml"
# Seeds 149, 226 and 275 (bash 5.2's generator) hold a backslash before a line
# feed that yaml-cpp calls an unknown escape and quotes: a two-line message
# before one_line.
for seed in 1 2 149 226 275; do
  random_bytes 2000 "$seed" > "$w/binary$seed.yaml"; printf '\x00\xff' >> "$w/binary$seed.yaml"
  refused "scenario: binary garbage (seed $seed)" "binary$seed.yaml" run "$w/binary$seed.yaml"
done
# The byte quoted is written as \xNN.
printf 'duration: "\\\r"\n' > "$w/escape.yaml"
refused "scenario: an escaped carriage return" "escape.yaml:1: YAML syntax error: unknown escape character: \\x0d" run "$w/escape.yaml"
sed 's/^duration: 60/duration: [60]/' "$scen" > "$w/wrong_type.yaml"
refused "scenario: wrong type" "wrong_type.yaml:7: 'duration'" run "$w/wrong_type.yaml"
sed 's/^duration: 60/duration: -5/' "$scen" > "$w/negative.yaml"
refused "scenario: out of range" "negative.yaml:7: 'duration'" run "$w/negative.yaml"
sed 's/^duration: 60/duration: .nan/' "$scen" > "$w/nan.yaml"
refused "scenario: NaN" "nan.yaml:7: 'duration': expected a number, got '.nan'" run "$w/nan.yaml"
sed 's/^  start: \[1.5, 5.4, 0.0\]/  start: [.inf, 5.4, 0.0]/' "$scen" > "$w/inf.yaml"
refused "scenario: inf" "inf.yaml:11: 'robot.start[0]': expected a number, got '.inf'" run "$w/inf.yaml"
sed 's/^duration: 60/duration: 60\nduration: 30/' "$scen" > "$w/duplicate.yaml"
refused "scenario: duplicate key" "duplicate.yaml:8: 'duration': duplicate key" run "$w/duplicate.yaml"
sed 's/^  start: \[1.5, 5.4, 0.0\]/  start: [6.0, 4.2, 0.0]/' "$scen" > "$w/in_wall.yaml"
refused "scenario: start pose inside a wall" "in_wall.yaml:11: 'robot.start': expected a pose where the robot (radius 0.25 m) fits, but (6, 4.2) is inside a wall" run "$w/in_wall.yaml"
refused "--set: start pose inside a wall" "--set: 'robot.start=[6.0, 4.2, 0]': expected a pose where the robot" run "$scen" --set 'robot.start=[6.0, 4.2, 0]'
refused "scenario: start pose off the map" "is outside the map" run "$scen" --set 'robot.start=[-50, -50, 0]'
refused "scenario: init pose inside a wall" "'init.pose=[6.0, 4.2, 0]': expected a pose on free space of the map" run "$scen" --set init.mode=pose --set 'init.pose=[6.0, 4.2, 0]'
refused "scenario: zero particles" "office_global.yaml:22: 'localizers[0]': 'min_particles' (default): expected an integer >= 1, got 0" run "$scen" --set localizers.0.max_particles=0
refused "scenario: negative particles" "'localizers.0.max_particles=-100': expected a whole number" run "$scen" --set localizers.0.max_particles=-100
refused "scenario: 10^9 particles" "at most 10000000 particles" run "$scen" --set localizers.0.max_particles=1000000000 --set localizers.0.min_particles=10
refused "scenario: min above max particles" "max_particles" run "$scen" --set localizers.0.min_particles=5000 --set localizers.0.max_particles=100
refused "scenario: no localizers" "'localizers=[]': expected a list of at least one localizer" run "$scen" --set 'localizers=[]'
refused "scenario: contradictory world keys" "'world': expected exactly one of generator, file or map" run "$scen" --set world.file=x.yaml
refused "scenario: camera that sees no floor" "sees no floor" run "$cams" --set 'cameras.0.look_at=[3.0, 5.0, 5.0]'
refused "scenario: camera event for no camera" "camera" run "$cams" --set events.0.camera=north
refused "scenario: world of 10^6 x 10^6 m" "at most 5e+07 cells" run "$scen" --set world.params.width=1000000 --set world.params.depth=1000000
refused "scenario: snapshots of 10^10 pixels" "pixels_per_metre" run "$scen" --set world.params.width=2000 --set outputs.pixels_per_metre=400
# Anchors and aliases: plain ones are YAML (read as copies); one that refers
# to itself is a cycle, and aliases of aliases expand exponentially.
{ echo "x: &self [1, *self]"; cat "$scen"; } > "$w/self_alias.yaml"
refused "scenario: alias that refers to itself" "self_alias.yaml" run "$w/self_alias.yaml"
{ echo 'a: &a [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]'
  for i in b c d e f g h i j k; do prev=$(printf "\\$(printf %o $(( $(printf %d "'$i") - 1 )))"); echo "$i: &$i [*$prev, *$prev, *$prev, *$prev, *$prev, *$prev, *$prev, *$prev, *$prev, *$prev]"; done
  cat "$scen"; } > "$w/alias_bomb.yaml"
refused "scenario: aliases of aliases (10^10 values)" "alias_bomb.yaml" run "$w/alias_bomb.yaml"
sed 's/^localizers:/base: \&base {laser_model: beam}\nlocalizers:/' "$scen" > "$w/anchor.yaml"
refused "scenario: an anchor under an unknown key is still an unknown key" "anchor.yaml:21: 'base': unknown key" run "$w/anchor.yaml"
{ printf 'name: deep\nworld: '; for i in $(seq 5000); do printf '['; done; for i in $(seq 5000); do printf ']'; done; echo; } > "$w/deep.yaml"
refused "scenario: 5000 levels of nesting" "deep.yaml" run "$w/deep.yaml"
refused "scenario: missing file" "nope.yaml: no such file" run "$w/nope.yaml"
refused "scenario: a folder where the file should be" "is a folder" run "$w"
printf 'name: x\n' > "$w/unreadable.yaml"; chmod 000 "$w/unreadable.yaml"
if [ "$(id -u)" -eq 0 ]; then
  # root reads any file: drop to nobody for this one (the binary is world-readable).
  refused "scenario: unreadable file" "unreadable.yaml: cannot open: Permission denied" \
    setpriv --reuid=65534 --regid=65534 --clear-groups "$dsmcl" run "$w/unreadable.yaml" --out "$work/out_run"
else
  refused "scenario: unreadable file" "unreadable.yaml: cannot open: Permission denied" run "$w/unreadable.yaml"
fi

# A team (robots:): what only a team can get wrong.
team="$src/scenarios/team_symmetric.yaml"
refused "team: two robots of one id" "expected a unique robot id, 'lead' is taken" \
  run "$team" --set robots.1.id=lead
refused "team: robots that start overlapping" "expected a start clear of robot 'lead'" \
  run "$team" --set 'robots.1.start=[-8.3, 0, 0]'
refused "team: a mounted camera that sees no floor" "camera 'lead_front' sees no floor within 20 m of its robot" \
  run "$team" --set robots.0.cameras.0.pitch_deg=-30
refused "team: a camera id taken twice" "duplicate camera id 'lead_front'" \
  run "$team" --set robots.1.cameras.0.id=lead_front
refused "team: robot_detections' use" "expected none or positive" \
  run "$team" --set localizers.1.robot_detections.use=always

# --- World YAML --------------------------------------------------------------
printf 'walls:\n  - {from: [0, 0], to: [1000000, 0]}\n  - {from: [0, 0], to: [0, 1000000]}\n' > "$w/huge_world.yaml"
refused "world: 10^6 m x 10^6 m" "huge_world.yaml: expected a world of at most 5e+07 cells" \
  "$dsmcl" world --world "$w/huge_world.yaml" --out "$work/out.png"
printf 'walls: 5\n' > "$w/walls_scalar.yaml"
refused "world: wrong type" "walls_scalar.yaml:1: 'walls': expected a list" "$dsmcl" world --world "$w/walls_scalar.yaml" --out "$work/out.png"
printf 'polygons:\n  - {vertices: [[0, 0], [1, 1], [1, 0], [0, 1]]}\n' > "$w/bowtie.yaml"
refused "world: self-crossing polygon" "bowtie.yaml:2" "$dsmcl" world --world "$w/bowtie.yaml" --out "$work/out.png"
printf 'walls:\n  - {from: [0, 0], to: [1, .nan]}\n' > "$w/nan_world.yaml"
refused "world: NaN coordinate" "nan_world.yaml:2: 'walls[0].to[1]': expected a number, got '.nan'" "$dsmcl" world --world "$w/nan_world.yaml" --out "$work/out.png"
printf 'walls:\n  - {from: [0, 0], to: [4, 0]}\n' > "$w/ok_world.yaml"
refused "world: --resolution 0" "--resolution" "$dsmcl" world --world "$w/ok_world.yaml" --resolution 0 --out "$work/out.png"
refused "world: --ppm 10^6 (a 10^13-pixel picture)" "--ppm" "$dsmcl" world --world "$w/ok_world.yaml" --ppm 1000000 --out "$work/out.png"
printf 'world: {file: huge_world.yaml}\n' > "$w/scen_huge.yaml"; sed -n '/^name/,$p' "$scen" | grep -v "^world:\|generator:" >> "$w/scen_huge.yaml"
refused "scenario: world file of 10^6 m" "scen_huge.yaml:1: 'world': expected a world of at most" run "$w/scen_huge.yaml"
refused "world: generator of 10^6 m" "at most 5e+07 cells" "$dsmcl" world --generator office --param width=1000000 --param depth=1000000 --out "$work/out.png"
# An output that cannot be written is the user's to fix (exit 2, its cause
# named), checked before the first output is written.
refused "world: --save-map into a missing folder" "no_such_dir/m.yaml: cannot write: its folder does not exist" \
  "$dsmcl" world --generator office --out "$work/out.png" --save-map "$work/no_such_dir/m.yaml"
refused "world: --out into a missing folder" "no_such_dir/a.png: cannot write: its folder does not exist" \
  "$dsmcl" world --generator office --out "$work/no_such_dir/a.png"
refused "world: --out a folder" "expected a file to write, found a folder" "$dsmcl" world --generator office --out "$w"
refused "map: --out into a missing folder" "no_such_dir/m.yaml: cannot write: its folder does not exist" \
  "$dsmcl" map --log "$w/none.log" --out "$work/no_such_dir/m.yaml"
refused "plot: --out into a missing folder" "no_such_dir/p.png: cannot write: its folder does not exist" \
  "$dsmcl" plot "$w" --out "$work/no_such_dir/p.png"

# --- map_server YAML + image --------------------------------------------------
m="$work/m"; mkdir -p "$m"
map_yaml() { printf 'image: %s\nresolution: %s\norigin: [0.0, 0.0, 0.0]\n' "$2" "${3:-0.05}" > "$m/$1"; }
pgm() { printf 'P5\n%s\n255\n' "$2" > "$m/$1"; head -c "${3:-0}" /dev/zero >> "$m/$1"; }
world_map() { "$dsmcl" world --world "$m/$1" --out "$work/out.png"; }
export m
export -f world_map
pgm ok.pgm "4 3" 12
map_yaml zero_res.yaml ok.pgm 0; refused "map: resolution 0" "zero_res.yaml:2: 'resolution'" world_map zero_res.yaml
map_yaml neg_res.yaml ok.pgm -0.05; refused "map: negative resolution" "neg_res.yaml:2: 'resolution'" world_map neg_res.yaml
printf 'image: ok.pgm\nresolution: 0.05\norigin: [0.0, 0.0]\n' > "$m/origin2.yaml"
refused "map: origin of two numbers" "origin2.yaml:3: 'origin'" world_map origin2.yaml
printf 'image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: 0.9\noccupied_thresh: 0.2\n' > "$m/thresh.yaml"
refused "map: free_thresh above occupied_thresh (contradictory)" "thresh.yaml:4: 'free_thresh'" world_map thresh.yaml
map_yaml missing.yaml none.pgm; refused "map: image missing" "missing.yaml:1: 'image': image file not found" world_map missing.yaml
mkdir -p "$m/dir.pgm"; map_yaml dir.yaml dir.pgm; refused "map: image is a folder" "found a folder" world_map dir.yaml
pgm zero.pgm "0 0"; map_yaml zero.yaml zero.pgm; refused "map: 0 x 0 image" "at least 1 x 1 cells" world_map zero.yaml
pgm huge.pgm "1000000 1000000" 100; map_yaml huge.yaml huge.pgm
refused "map: header claims 10^6 x 10^6 pixels" "huge.yaml:1: 'image': expected a map of at most 5e+07 cells" world_map huge.yaml
pgm big.pgm "30000 30000" 100; map_yaml big.yaml big.pgm
refused "map: header claims more pixels than OpenCV decodes (9 * 10^8)" "at most 5e+07 cells" world_map big.yaml
pgm trunc.pgm "400 300" 1000; map_yaml trunc.yaml trunc.pgm
refused "map: truncated image data" "image truncated" world_map trunc.yaml
printf 'P5\n4 x\n255\n' > "$m/badhdr.pgm"; map_yaml badhdr.yaml badhdr.pgm
refused "map: malformed PGM header" "expected a PNM header" world_map badhdr.yaml
printf '\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x0f\x42\x40\x00\x0f\x42\x40\x08\x00\x00\x00\x00' > "$m/huge.png"; map_yaml hugepng.yaml huge.png
refused "map: PNG header claims 10^6 x 10^6" "at most 5e+07 cells" world_map hugepng.yaml
printf '\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x00\x04\x00\x00\x00\x04\x08\x00\x00\x00\x00garbage' > "$m/broken.png"; map_yaml brokenpng.yaml broken.png
refused "map: PNG with a header and no data (libpng's complaint in the one line)" "(decoder: libpng error" world_map brokenpng.yaml
printf 'GIF89a....' > "$m/x.gif"; map_yaml gif.yaml x.gif
refused "map: an image format we do not read" "expected a PGM (or other PNM), PNG or BMP image" world_map gif.yaml
printf 'image: [ok.pgm]\nresolution: 0.05\norigin: [0, 0, 0]\n' > "$m/image_list.yaml"
refused "map: wrong type" "image_list.yaml:1: 'image'" world_map image_list.yaml

# --- Calibration YAML ---------------------------------------------------------
c="$work/c"; mkdir -p "$c"
printf 'cameras: 5\n' > "$c/scalar.yaml"
refused "calibration: wrong type" "scalar.yaml:1: 'cameras'" run "$cams" --calibration "$c/scalar.yaml"
printf 'cameras:\n  - name: west\n    width: .nan\n' > "$c/nan.yaml"
refused "calibration: NaN / missing keys" "nan.yaml:" run "$cams" --calibration "$c/nan.yaml"
refused "calibration: a folder" "is a folder" run "$cams" --calibration "$c"
refused "calibration: for a scenario without cameras" "has no cameras" run "$scen" --calibration "$c/scalar.yaml"

# --- --set overrides and command-line arguments ------------------------------
refused "--set without '='" "--set" run "$scen" --set duration
refused "--set with an empty key" "--set" run "$scen" --set =5
refused "--set index out of range" "localizers.9" run "$scen" --set localizers.9.max_particles=10
refused "--set NaN" "--set: 'duration=.nan': expected a number" run "$scen" --set duration=.nan
refused "--set YAML syntax error" "--set" run "$scen" --set 'duration=[1'
refused "unknown option" "--bogus" "$dsmcl" run "$scen" --bogus
refused "missing required argument" "scenario" "$dsmcl" run
refused "--seed not a number" "--seed" "$dsmcl" run "$scen" --seed abc --out "$work/out_run"
refused "--seed negative" "--seed" "$dsmcl" run "$scen" --seed -1 --out "$work/out_run"
refused "--seed over 64 bits" "--seed" "$dsmcl" run "$scen" --seed 99999999999999999999999 --out "$work/out_run"
refused "render --at negative" "--at" "$dsmcl" render "$scen" --at -1 --out "$work/out_render"
refused "render --at NaN" "--at" "$dsmcl" render "$scen" --at nan --out "$work/out_render"
touch "$work/a_file"
refused "--out is a file" "a_file: expected a run folder, found a file" "$dsmcl" run "$scen" --out "$work/a_file" --quiet

# --- CARMEN logs and CAMDET lines --------------------------------------------
l="$work/l"; mkdir -p "$l"
"$dsmcl" world --generator office --out "$l/office.png" --save-map "$l/office.yaml" > /dev/null
replay() { "$dsmcl" replay --map "$l/office.yaml" --out "$work/out_replay" --quiet --log "$@"; }
export l
export -f replay
: > "$l/empty.log"
refused "CARMEN: empty log" "empty.log: expected a CARMEN log, found no measurement records" replay "$l/empty.log"
random_bytes 3000 11 | tr -d '\n' > "$l/garbage.log"
refused "CARMEN: garbage" "garbage.log" replay "$l/garbage.log"
refused "CARMEN: missing" "none.log: no such file" replay "$l/none.log"
refused "CARMEN: a folder" "is a folder" replay "$l"
awk 'BEGIN { for (i = 0; i < 3000; i++) { t = (i < 1000) ? 1000 + i * 0.1 : 700 + i * 0.1; x = 2 + 0.001 * i;
  printf "ODOM %.3f 5.4 0 0 0 0 %.3f h %.3f\n", x, t, t;
  printf "FLASER 3 1.0 1.0 1.0 %.3f 5.4 0 %.3f 5.4 0 %.3f h %.3f\n", x, x, t, t } }' > "$l/backwards.log"
refused "CARMEN: clock runs backwards for 5 minutes" "backwards.log:2002: expected scan stamps in time order, the clock goes back" \
  replay "$l/backwards.log" --init global
awk 'BEGIN { for (i = 0; i < 3000; i++) { t = (i < 1000) ? 1000 + i * 0.1 : 1100; x = 2 + 0.001 * i;
  printf "ODOM %.3f 5.4 0 0 0 0 %.3f h %.3f\n", x, t, t;
  printf "FLASER 3 1.0 1.0 1.0 %.3f 5.4 0 %.3f 5.4 0 %.3f h %.3f\n", x, x, t, t } }' > "$l/stalled.log"
refused "CARMEN: clock stalls while the robot drives" \
  "stalled.log:2022: expected scan stamps that advance, the clock stops at 1100.000 s from line 2002" \
  replay "$l/stalled.log" --init global
printf 'FLASER 3 1 1 1 2 5 0 2 5 0 nan h 0\nODOM 2 5 0 0 0 0 1 h 1\n' > "$l/nan.log"
refused "CARMEN: NaN stamp, fatal policy" "nan.log:1" replay "$l/nan.log" --log-option corrupt_lines=fatal
printf 'CAMDET cam 10 200 -3 1 0.1 h 0.1\n' > "$l/camdet.log"
refused "CAMDET: size_px <= 0" "camdet.log:1" "$dsmcl" calibrate --log "$l/camdet.log" --camera-size cam=480x360 --out "$work/out_calib.yaml"
printf 'CAMDET cam 10 200 20 7 0.1 h 0.1\n' > "$l/camdet_conf.log"
refused "CAMDET: confidence out of [0, 1]" "camdet_conf.log:1" "$dsmcl" calibrate --log "$l/camdet_conf.log" --camera-size cam=480x360 --out "$work/out_calib.yaml"
printf 'CAMDET cam 10 200\n' > "$l/camdet_short.log"
refused "CAMDET: truncated line" "camdet_short.log:1" "$dsmcl" calibrate --log "$l/camdet_short.log" --camera-size cam=480x360 --out "$work/out_calib.yaml"
awk 'BEGIN { for (i = 0; i < 200; i++) { t = 1000 + i * 0.1; x = 2 + 0.01 * i;
  printf "ODOM %.3f 5.4 0 0 0 0 %.3f h %.3f\n", x, t, t;
  printf "FLASER 3 1.0 1.0 1.0 %.3f 5.4 0 %.3f 5.4 0 %.3f h %.3f\n", x, x, t, t;
  if (i == 50) printf "CAMDET cam 10 200 -3 1 %.3f h %.3f\n", t, t } }' > "$l/good.log"
refused "CAMDET: bad line in a log, fatal policy" "good.log:103: 'CAMDET': field 5: expected size_px > 0" replay "$l/good.log" --log-option corrupt_lines=fatal
refused "replay --init with NaN" "--init" replay "$l/good.log" --init 1,2,nan
refused "replay --init with a bad field" "--init" replay "$l/good.log" --init 1x,5.4,0,0
refused "replay --init off the map" "--init" replay "$l/good.log" --init -40,-40,0
refused "replay --log-option unknown key" "'bogus'" replay "$l/good.log" --log-option bogus=1
refused "replay --seed -1" "--seed" replay "$l/good.log" --seed -1

# --- Calibration pairs CSV (dsmcl calibrate --from-pairs) -------------------
p="$work/p"; mkdir -p "$p"
pairs() { "$dsmcl" calibrate --from-pairs "$1" --image-size 640x480 --out "$work/out_calib.yaml" --quiet; }
export -f pairs
printf 'cam,x,y,z,u,v\n' > "$p/no_header.csv"
refused "pairs: no header" "no_header.csv:1: expected the header camera,x,y,z,u,v" pairs "$p/no_header.csv"
printf 'camera,x,y,z,u,v\n' > "$p/header_only.csv"
refused "pairs: header only" "header_only.csv:1: no pairs under the header" pairs "$p/header_only.csv"
printf 'camera,x,y,z,u,v\ncam,1,2,0.4,100,200\ncam,1,2,0.4,1OO,200\n' > "$p/letter.csv"
refused "pairs: a letter in a number" "letter.csv:3: 'u': expected a finite number (column 5), found '1OO'" pairs "$p/letter.csv"
printf 'camera,x,y,z,u,v\ncam,1,2,0.4,100\n' > "$p/short.csv"
refused "pairs: a short row" "short.csv:2: expected 6 columns (camera,x,y,z,u,v), found 5" pairs "$p/short.csv"
printf 'camera,x,y,z,u,v\ncam,nan,2,0.4,100,200\n' > "$p/nan.csv"
refused "pairs: NaN" "nan.csv:2: 'x': expected a finite number (column 2)" pairs "$p/nan.csv"
printf 'camera,x,y,z,u,v\n,1,2,0.4,100,200\n' > "$p/no_id.csv"
refused "pairs: no camera id" "no_id.csv:2: 'camera': expected a camera id (column 1)" pairs "$p/no_id.csv"
printf 'camera,x,y,z,u,v\ncam,1,2,0.4,100,200\ncam,1,3,0.9,100,250\n' > "$p/two_planes.csv"
refused "pairs: two planes" "two_planes.csv:3: 'z': expected z = 0.4 as on line 2 (column 4)" pairs "$p/two_planes.csv"
awk 'BEGIN { print "camera,x,y,z,u,v"; for (i = 0; i < 40; i++) printf "cam,%.3f,%.4f,0.4,%.1f,240\n", 0.1 * i, 0.001 * (i % 2), 100 + 10 * i }' > "$p/line.csv"
refused "pairs: on a line, the spread in both directions" "'cameras.cam': the pairs lie on a line: 3.9 m along it, 0.00107 m across it; at least 0.078 m across" pairs "$p/line.csv"
awk 'BEGIN { print "camera,x,y,z,u,v"; for (i = 0; i < 10; i++) printf "cam,%d,%d,0.4,%d,%d\n", i % 3, i / 3, 100 + i, 200 + i }' > "$p/few.csv"
refused "pairs: too few" "'cameras.cam': 10 pairs; at least 20 needed" pairs "$p/few.csv"
refused "pairs: missing file" "missing.csv" pairs "$p/missing.csv"
refused "pairs: bad --image-size" "--image-size" "$dsmcl" calibrate --from-pairs "$p/few.csv" --image-size 640x --out "$work/out_calib.yaml"
refused "pairs: with a scenario" "one of them" "$dsmcl" calibrate "$scen" --from-pairs "$p/few.csv" --image-size 640x480 --out "$work/out_calib.yaml"

# --- ROS bags -----------------------------------------------------------------
printf '#ROSBAG V2.0\n' > "$l/header_only.bag"
refused "bag: header only (truncated)" "header_only.bag" replay "$l/header_only.bag"
printf '#ROSBAG V1.2\n' > "$l/v12.bag"
refused "bag: other format version" "expected ROS bag format 2.0" replay "$l/v12.bag"
{ printf '#ROSBAG V2.0\n'; printf '\xff\xff\xff\x7f'; head -c 64 /dev/zero; } > "$l/huge_header.bag"
refused "bag: record header claims 2 GB" "huge_header.bag" replay "$l/huge_header.bag"
random_bytes 5000 12 > "$l/random.bag"
refused "bag: random bytes" "random.bag" replay "$l/random.bag"
mkdir -p "$l/dir.bag"
refused "bag: a folder" "is a folder" replay "$l/dir.bag"
"$write_bag" backwards "$l/backwards.bag"
refused "bag: clock runs backwards for 5 minutes" \
  "backwards.bag: expected header stamps in time order: odometry reading 1001 (in file order) is stamped 299.9 s before" \
  replay "$l/backwards.bag" --init global
"$write_bag" stalled "$l/stalled.bag"
refused "bag: clock stalls while the robot drives" \
  "stalled.bag: expected header stamps that advance: scans 1001 to 1011 (in file order) are all stamped 1100.000 s" \
  replay "$l/stalled.bag" --init global
# --- ROS 2 bags (MCAP, SQLite3, bag folders) -----------------------------------
for kind in truncated crc chunk-length long-string compression; do "$write_bag" "mcap-$kind" "$l/$kind.mcap"; done
refused "mcap: truncated in a chunk" "truncated.mcap: 'opcode 0x06 at offset 17984': expected 2712 bytes of record content" \
  replay "$l/truncated.mcap" --init global
refused "mcap: a chunk's CRC" "crc.mcap: 'opcode 0x06 at offset 291': expected the chunk's records to match its uncompressed CRC32" \
  replay "$l/crc.mcap" --init global
refused "mcap: a chunk length past its record" "chunk-length.mcap: 'opcode 0x06 at offset 291': expected the chunk's records within its record" \
  replay "$l/chunk-length.mcap" --init global
refused "mcap: a CDR string longer than its message" \
  "long-string.mcap: 'message 247 on /scan': expected an array or string length within the message, got 112 (at byte 16" \
  replay "$l/long-string.mcap" --init global
refused "mcap: unknown compression" "compression.mcap: 'opcode 0x06 at offset 291': expected chunk compression '' (none), 'zstd' or 'lz4', got 'brotli'" \
  replay "$l/compression.mcap" --init global
for kind in corrupt encoding size; do "$write_bag" "mcap-image-$kind" "$l/image-$kind.mcap"; done
refused "mcap: a corrupt compressed image" \
  "image-corrupt.mcap: 'message 87 on /cam/image_raw/compressed': expected compressed image bytes that decode (format 'png'" \
  replay "$l/image-corrupt.mcap" --init global
refused "mcap: an image encoding we do not read" \
  "image-encoding.mcap: 'message 3 on /cam/image_raw': expected an image encoding of bgr8, 8UC3, rgb8" \
  replay "$l/image-encoding.mcap" --init global
refused "mcap: an image size its CameraInfo does not give" \
  "image-size.mcap: 'message 3 on /cam/image_raw': expected the image size its CameraInfo gives, 640x480, got 4x2" \
  replay "$l/image-size.mcap" --init global
head -c 100 "$l/crc.mcap" > "$l/head.mcap"
refused "mcap: only its first 100 bytes" "head.mcap: 'opcode 0x03 at offset 40': expected 55 bytes of record content, only 51 left" replay "$l/head.mcap"
random_bytes 3000 13 > "$l/random.mcap"
refused "mcap: random bytes" "random.mcap: expected an MCAP file" replay "$l/random.mcap"
refused "mcap: --list of a file cut short (no summary: read whole)" "truncated.mcap: 'opcode 0x06 at offset 17984'" \
  "$dsmcl" replay --list "$l/truncated.mcap"
random_bytes 3000 14 > "$l/random.db3"
refused "db3: not a database" "random.db3: expected an SQLite3 database" replay "$l/random.db3"
mkdir -p "$l/bag_folder"; printf 'rosbag2_bagfile_information:\n  storage_identifier: rosbag_v2\n  relative_file_paths: [a.db3]\n' > "$l/bag_folder/metadata.yaml"
refused "bag folder: unknown storage" "metadata.yaml:2: 'rosbag2_bagfile_information.storage_identifier': expected mcap or sqlite3" \
  replay "$l/bag_folder"
printf 'rosbag2_bagfile_information:\n  storage_identifier: mcap\n  relative_file_paths: [gone.mcap]\n' > "$l/bag_folder/metadata.yaml"
refused "bag folder: a file it names is missing" "gone.mcap" replay "$l/bag_folder"
refused "replay --topic: unknown role" "--topic: 'laser=/scan': expected scan=NAME, odom=NAME, reference=NAME or camera=NAME" \
  replay "$l/crc.mcap" --topic laser=/scan

echo "dsmcl_bad_input: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
