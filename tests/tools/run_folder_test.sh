#!/usr/bin/env bash
# Usage: run_folder_test.sh DSMCL SOURCE_DIR WORK_DIR
# Issue 16, "results that survive", through the dsmcl binary:
#  1. the same scenario, seed and binary give the same metrics.csv and
#     summary.json, bit for bit (a camera scenario: renderer, detector and
#     camera updates included);
#  2. SIGTERM, and SIGINT, stop a run after the measurement it is on: exit
#     128 + the signal, summary.json "complete": false, every metrics row it
#     had written (at least those seen before the signal, as many per
#     localizer as trajectory lines), no .partial file left;
#  3. a second SIGINT ends it at once: .partial files left, summary.json
#     still "complete": false.
# Each check prints "ok: ..." or "FAIL: ..."; the last line counts them.
set -u
dsmcl=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
passed=0 failed=0
ok() { echo "ok: $1"; passed=$((passed + 1)); }
bad() { echo "FAIL: $1"; failed=$((failed + 1)); }
rows() { [ -f "$1" ] && echo $(( $(wc -l < "$1") - 1 )) || echo 0; }

# 1. Determinism.
cams="$src/scenarios/office_cameras.yaml"
for i in 1 2; do
  "$dsmcl" run "$cams" --seed 3 --set duration=4 --out "$work/same$i" --quiet > /dev/null 2>&1 || bad "determinism run $i failed"
done
cmp -s "$work/same1/metrics.csv" "$work/same2/metrics.csv" && [ "$(rows "$work/same1/metrics.csv")" -gt 50 ] \
  && ok "same scenario and seed: metrics.csv identical" || bad "metrics.csv differs between identical runs"
cmp -s "$work/same1/summary.json" "$work/same2/summary.json" && grep -q '"complete": true' "$work/same1/summary.json" \
  && ok "same scenario and seed: summary.json identical" || bad "summary.json differs: $(diff "$work/same1/summary.json" "$work/same2/summary.json" | head -5)"
grep -q '"wall_seconds"' "$work/same1/timing.json" && ok "wall-clock figures in timing.json" || bad "timing.json missing"
grep -q '"profile"' "$work/same1/timing.json" && grep -q '"setup_seconds"' "$work/same1/timing.json" \
  && ! grep -q '"profile"' "$work/same1/summary.json" && ok "profile and setup time in timing.json, not in summary.json" \
  || bad "timing.json lacks the profile, or summary.json has it unasked"
# --profile (issue 17): where the time went, printed and also in summary.json.
"$dsmcl" run "$cams" --seed 3 --set duration=4 --out "$work/profiled" --quiet --profile > "$work/profiled.stdout" 2>&1
grep -q "profile (wall seconds)" "$work/profiled.stdout" && grep -q "update likelihood_field" "$work/profiled.stdout" \
  && grep -q '"profile": {"setup_s"' "$work/profiled/summary.json" && ok "--profile: printed and in summary.json" \
  || bad "--profile: $(head -c 600 "$work/profiled.stdout")"
"$dsmcl" run "$cams" --seed 4 --set duration=4 --out "$work/other" --quiet > /dev/null 2>&1
cmp -s "$work/same1/metrics.csv" "$work/other/metrics.csv" && bad "another seed gave the same metrics.csv" \
  || ok "another seed: another metrics.csv"

# A long run in the background (global localization, 600 s simulated);
# waits until it has written at least $2 metrics rows (20 s at most).
scen="$src/scenarios/office_global.yaml"
start_run() {
  local out=$1 want=$2; shift 2
  "$dsmcl" run "$scen" --set duration=600 --out "$out" --quiet "$@" > "$out.stdout" 2> "$out.stderr" &
  pid=$!
  for _ in $(seq 200); do
    [ "$(rows "$out/metrics.csv.partial")" -ge "$want" ] && return 0
    sleep 0.1
  done
  return 1
}

# 2. One signal: a clean stop, marked incomplete.
for sig in TERM INT; do
  out="$work/killed_$sig"
  # Two likelihood-field localizers (the beam model is slow to start).
  if ! start_run "$out" 10 --set localizers.1.laser_model=likelihood_field; then bad "SIG$sig: the run wrote no rows in 20 s"; kill -KILL $pid; continue; fi
  seen=$(rows "$out/metrics.csv.partial")
  kill -$sig $pid
  wait $pid
  code=$?
  want=$([ $sig = TERM ] && echo 143 || echo 130)
  [ "$code" -eq "$want" ] && ok "SIG$sig: exit $want" || bad "SIG$sig: exit $code, expected $want"
  grep -q '"complete": false' "$out/summary.json" && ok "SIG$sig: summary.json says incomplete" \
    || bad "SIG$sig: summary.json: $(head -c 300 "$out/summary.json")"
  n=$(rows "$out/metrics.csv")
  [ "$n" -ge "$seen" ] && [ "$n" -lt 1200 ] && ok "SIG$sig: metrics.csv holds every row ($n >= $seen seen before the signal)" \
    || bad "SIG$sig: metrics.csv has $n rows, $seen were written before the signal"
  lf=$(grep -c ',likelihood_field,' "$out/metrics.csv"); tl=$(wc -l < "$out/trajectory_likelihood_field.tum")
  [ "$lf" -eq "$tl" ] && ok "SIG$sig: trajectory as long as the metrics ($tl)" || bad "SIG$sig: $lf metrics rows, $tl trajectory lines"
  [ -z "$(find "$out" -name '*.partial')" ] && ok "SIG$sig: no .partial file left" || bad "SIG$sig: $(find "$out" -name '*.partial')"
  grep -q "stopped by SIG$sig" "$out.stderr" && ok "SIG$sig: says so on stderr" || bad "SIG$sig: stderr: $(cat "$out.stderr")"
done

# 3. A second SIGINT while the first waits for a long measurement: 300 000
# particles make one update of the beam model take seconds.
out="$work/twice"
if start_run "$out" 1 --set localizers.1.min_particles=300000 --set localizers.1.max_particles=300000; then
  kill -INT $pid; sleep 0.2; kill -INT $pid
  t0=$(date +%s%N)
  wait $pid
  code=$?
  ms=$(( ($(date +%s%N) - t0) / 1000000 ))
  [ "$code" -eq 130 ] && ok "second SIGINT: exit 130" || bad "second SIGINT: exit $code"
  [ "$ms" -lt 1000 ] && ok "second SIGINT: ended at once (${ms} ms)" || bad "second SIGINT: took ${ms} ms"
  grep -q '"complete": false' "$out/summary.json" && [ -f "$out/metrics.csv.partial" ] && [ ! -f "$out/metrics.csv" ] \
    && ok "second SIGINT: folder incomplete, streams under their .partial names" || bad "second SIGINT: $(ls "$out")"
else
  bad "second SIGINT: the run wrote no rows in 20 s"; kill -KILL $pid
fi

echo "dsmcl_run_folder: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
