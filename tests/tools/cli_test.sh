#!/usr/bin/env bash
# Usage: cli_test.sh DSMCL SOURCE_DIR WORK_DIR
# Each check prints "ok: ..." or "FAIL: ..."; the last line counts them.
set -u
dsmcl=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
passed=0 failed=0
ok() { echo "ok: $1"; passed=$((passed + 1)); }
bad() { echo "FAIL: $1"; failed=$((failed + 1)); }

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
fi
expect_code 2 "map missing log" "$dsmcl" map --log "$work/none.log" --out "$work/none.yaml"

echo "dsmcl_cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
