#!/usr/bin/env bash
# Usage: sweep_cli_test.sh DSMCL SOURCE_DIR WORK_DIR
# dsmcl sweep, plot and render --at through the binary, as a user runs them,
# on short laser-only runs (office_tracking, 3 s: about 0.6 s a run).
# Each check prints "ok: ..." or "FAIL: ..."; the last line counts them.
set -u
dsmcl=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
passed=0 failed=0
ok() { echo "ok: $1"; passed=$((passed + 1)); }
bad() { echo "FAIL: $1"; failed=$((failed + 1)); }

# expect_code CODE NAME CMD...: exit code, and for code 2 exactly one line on stderr.
expect_code() {
  local want=$1 name=$2; shift 2
  "$@" > out.txt 2> err.txt
  local got=$?
  if [ "$got" -ne "$want" ]; then bad "$name: exit $got, expected $want: $(head -3 err.txt)"; return; fi
  if [ "$want" -eq 2 ] && [ "$(wc -l < err.txt)" -ne 1 ]; then bad "$name: expected one line on stderr, got: $(cat err.txt)"; return; fi
  ok "$name"
}
expect_err_has() { if grep -qF -- "$2" err.txt; then ok "$1"; else bad "$1: stderr lacks '$2': $(cat err.txt)"; fi; }
expect_out_has() { if grep -qF -- "$2" out.txt; then ok "$1"; else bad "$1: stdout lacks '$2': $(cat out.txt)"; fi; }

# Two run folders hold the same run (issue 16, "results that survive"): the
# same files, each byte for byte (metrics.csv and summary.json included) but
# timing.json, which holds the wall-clock figures.
same_run() {
  local a=$1 b=$2 f
  [ -f "$a/summary.json" ] && [ -f "$b/summary.json" ] && [ -f "$a/metrics.csv" ] || return 1
  grep -q '"complete": true' "$a/summary.json" || return 1
  [ "$(cd "$a" && find . -type f | sort)" = "$(cd "$b" && find . -type f | sort)" ] || return 1
  for f in $(cd "$a" && find . -type f ! -name timing.json); do cmp -s "$a/$f" "$b/$f" || return 1; done
}
same_sweep() {  # every planned run folder of $1 equals $2's
  local r
  for r in $(sed -n 's/.*"folder": "\([^"]*\/seed[0-9]*\)".*/\1/p' "$1/sweep.json"); do same_run "$1/$r" "$2/$r" || return 1; done
}
count_complete() { grep -l '"complete": true' $(find "$1" -name summary.json) 2> /dev/null | wc -l; }

scen="$src/scenarios/office_tracking.yaml"
vary=(--vary localizers.0.max_particles=3000,6000 --set duration=3)
c3=localizers.0.max_particles=3000 c6=localizers.0.max_particles=6000

# Bad input: one line naming the option, exit 2, nothing written.
expect_code 2 "bad --seeds range" "$dsmcl" sweep "$scen" --seeds 3-1 --out bad1
expect_err_has "bad --seeds names it" "--seeds"
expect_code 2 "bad --seeds item" "$dsmcl" sweep "$scen" --seeds 1,x --out bad1
expect_code 2 "bad --vary without =" "$dsmcl" sweep "$scen" --seeds 1 --vary duration --out bad1
expect_err_has "bad --vary names it" "--vary"
expect_code 2 "bad --vary empty value" "$dsmcl" sweep "$scen" --seeds 1 --vary duration=3, --out bad1
expect_code 2 "bad --vary brackets" "$dsmcl" sweep "$scen" --seeds 1 --vary "robot.start=[1,2" --out bad1
expect_code 2 "bad --vary key" "$dsmcl" sweep "$scen" --seeds 1 --vary robot.strat=1,2 --out bad1
expect_err_has "bad --vary key is named" "robot.strat"
expect_code 2 "bad --vary value" "$dsmcl" sweep "$scen" --seeds 1 --vary duration=3,long --out bad1
expect_err_has "bad --vary value is named" "duration=long"
expect_code 2 "bad --shard" "$dsmcl" sweep "$scen" --seeds 1 --shard 2/2 --out bad1
expect_err_has "bad --shard names it" "--shard"
expect_code 2 "bad --shard text" "$dsmcl" sweep "$scen" --seeds 1 --shard half --out bad1
expect_code 2 "--submit without --slurm" "$dsmcl" sweep "$scen" --seeds 1 --submit --out bad1
[ ! -e bad1 ] && ok "nothing written on bad sweeps" || bad "bad1 written despite errors"

# A sweep on 2 workers: 2 conditions x 2 seeds, progress as plain lines (stderr is a file here).
expect_code 0 "sweep --jobs 2" "$dsmcl" sweep "$scen" --seeds 1-2 "${vary[@]}" --jobs 2 --out A
expect_out_has "sweep says what it runs" "2 conditions x 2 seeds = 4 runs, 0 already complete, 4 to run on 2 workers"
[ "$(grep -c '^sweep: [1-4]/4 runs, elapsed [0-9:]*, ETA [0-9:-]*' err.txt)" -eq 4 ] && ok "a plain progress line per run" \
  || bad "progress lines: $(cat err.txt)"
[ "$(count_complete A)" -eq 4 ] && ok "4 complete run folders" || bad "$(count_complete A) complete run folders"
grep -q '"seeds": \[1, 2\]' A/sweep.json && grep -q "\"folder\": \"$c6/seed2\"" A/sweep.json \
  && grep -q '"key": "localizers.0.max_particles", "values": \["3000", "6000"\]' A/sweep.json \
  && ok "sweep.json lists seeds, conditions and run folders" || bad "sweep.json: $(cat A/sweep.json)"
[ -s "A/logs/$c3/seed1.log" ] && ok "each run's output is kept" || bad "no run log"

# Each run, made on 2 workers, is the `dsmcl run` a user would type alone,
# and the run made by a sweep on 1 worker: metrics.csv and summary.json bit
# for bit (issue 16).
alone_ok=0
for n in 3000 6000; do
  for seed in 1 2; do
    "$dsmcl" run "$scen" --seed $seed --set duration=3 --set localizers.0.max_particles=$n --out "alone$n-$seed" --quiet \
      > /dev/null 2>&1
    same_run "alone$n-$seed" "A/localizers.0.max_particles=$n/seed$seed" && alone_ok=$((alone_ok + 1))
  done
done
[ $alone_ok -eq 4 ] && ok "a sweep's run folders (--jobs 2) are the same as dsmcl run alone" \
  || bad "$((4 - alone_ok)) of 4 run folders differ from dsmcl run alone"
same_run alone6000-2 "A/$c6/seed1" && bad "same_run cannot tell two seeds apart" || ok "same_run tells two seeds apart"
expect_code 0 "sweep --jobs 1" "$dsmcl" sweep "$scen" --seeds 1-2 "${vary[@]}" --jobs 1 --out B
same_sweep A B && same_sweep B A && ok "--jobs 2 and --jobs 1 make the same run folders" || bad "--jobs 2 and --jobs 1 differ"

# A rerun has nothing to do and changes nothing; another plan is refused.
cp "A/$c3/seed1/summary.json" summary.before
expect_code 0 "rerun of a complete sweep" "$dsmcl" sweep "$scen" --seeds 1-2 "${vary[@]}" --jobs 2 --out A
expect_out_has "rerun skips every run" "4 already complete, 0 to run"
cmp -s summary.before "A/$c3/seed1/summary.json" && ok "rerun left the run folders alone" || bad "rerun rewrote a run folder"
cp A/sweep.json sweep.before
expect_code 2 "another plan into the same folder" "$dsmcl" sweep "$scen" --seeds 1-3 "${vary[@]}" --out A
expect_err_has "another plan: says why" "a different sweep"
cmp -s sweep.before A/sweep.json && ok "sweep.json kept" || bad "sweep.json changed"
expect_code 2 "a folder that is not a sweep" "$dsmcl" sweep "$scen" --seeds 1 --out "A/$c3"

# Interrupted (SIGTERM after the first run completes, as a batch system's
# time limit does), then resumed: the same run folders as uninterrupted.
"$dsmcl" sweep "$scen" --seeds 1-3 --set duration=3 --set localizers.0.max_particles=3000 --jobs 1 --out C > C.out 2> C.err &
sweep_pid=$!
for _ in $(seq 300); do [ "$(count_complete C 2> /dev/null)" -ge 1 ] && break; sleep 0.05; done
kill -TERM $sweep_pid
wait $sweep_pid
code=$?
before=$(count_complete C)
[ $code -eq 143 ] && grep -q "interrupted by SIGTERM" C.err && ! grep -q FAILED C.err && [ "$before" -ge 1 ] && [ "$before" -lt 3 ] \
  && ok "SIGTERM stops the sweep ($before of 3 complete)" || bad "interrupt: exit $code, $before complete: $(cat C.err)"
expect_code 0 "the same command resumes it" "$dsmcl" sweep "$scen" --seeds 1-3 --set duration=3 \
  --set localizers.0.max_particles=3000 --jobs 2 --out C
expect_out_has "resume skips the complete runs" "$before already complete, $((3 - before)) to run"
[ "$(count_complete C)" -eq 3 ] && ok "resumed sweep complete" || bad "$(count_complete C) of 3 after resuming"
same_run "A/$c3/seed1" C/base/seed1 && same_run "A/$c3/seed2" C/base/seed2 \
  && ok "resumed runs are the same as uninterrupted ones" || bad "resumed runs differ"

# Shards: disjoint slices that together are the sweep.
expect_code 0 "shard 0/2" "$dsmcl" sweep "$scen" --seeds 1-2 "${vary[@]}" --shard 0/2 --out E
expect_out_has "shard 0/2 runs half" "(shard 0/2: 2), 0 already complete, 2 to run"
[ "$(count_complete E)" -eq 2 ] && ok "shard 0/2 made 2 run folders" || bad "shard 0/2: $(count_complete E)"
expect_code 0 "shard 1/2" "$dsmcl" sweep "$scen" --seeds 1-2 "${vary[@]}" --shard 1/2 --out E
same_sweep A E && ok "two shards make the whole sweep" || bad "shards differ from the whole sweep"

# A failed run is reported with its log, the others go on, exit 1.
"$dsmcl" sweep "$scen" --seeds 1-3 --set duration=3 --shard 0/3 --out D > /dev/null 2>&1
echo "not a run folder" > D/base/seed2
expect_code 1 "a failed run fails the sweep" "$dsmcl" sweep "$scen" --seeds 1-3 --set duration=3 --out D
expect_err_has "the failure names the run and its log" "FAILED base/seed2 (exit 2)"
grep -q "expected a run folder, found a file" D/logs/base/seed2.log && ok "the failed run's stderr is kept" || bad "log: $(cat D/logs/base/seed2.log)"
[ "$(count_complete D)" -eq 2 ] && ok "the other runs completed" || bad "$(count_complete D) complete besides the failure"

# On a terminal: a progress bar redrawn in place.
script -qec "'$dsmcl' sweep '$scen' --seeds 1 --set duration=1 --out T" /dev/null > tty.txt 2>&1
grep -q '\[............................\]  0/1 runs  elapsed [0-9:]*  ETA --' tty.txt \
  && grep -q '\[############################\]  1/1 runs  elapsed [0-9:]*  ETA 0:00' tty.txt && grep -q $'\r' tty.txt \
  && ok "a progress bar on a terminal" || bad "terminal output: $(cat -v tty.txt | head -5)"

# --slurm writes the job array script without running anything.
expect_code 0 "sweep --slurm" "$dsmcl" sweep "$scen" --seeds 1-4 "${vary[@]}" --slurm --tasks 3 --jobs 2 --out S
grep -q '^#SBATCH --array=0-2$' S/sweep.slurm && grep -q '^#SBATCH --cpus-per-task=2$' S/sweep.slurm \
  && grep -qF -- '--shard "${SLURM_ARRAY_TASK_ID}/3"' S/sweep.slurm && grep -qF -- "--seeds 1-4" S/sweep.slurm \
  && bash -n S/sweep.slurm && ok "the script: 3 tasks, task k runs shard k" || bad "script: $(cat S/sweep.slurm)"
expect_out_has "--slurm says how to submit" "sbatch"
[ "$(find S -name summary.json | wc -l)" -eq 0 ] && [ -d S/logs ] && ok "--slurm ran nothing" || bad "--slurm ran runs"

# dsmcl plot: the figure and its table beside it.
expect_code 0 "plot a sweep" "$dsmcl" plot A --out fig.png
[ "$(head -c 8 fig.png | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] && ok "plot wrote a PNG" || bad "fig.png is no PNG"
[ "$(wc -l < fig.csv)" -eq 5 ] && head -1 fig.csv | grep -q "convergence_time_low_s" \
  && grep -q "^office_tracking,kld,$c6,6000,2,2," fig.csv && ok "fig.csv: a row per localizer and condition" || bad "fig.csv: $(cat fig.csv)"
grep -q "Wilson" fig.md && grep -q "Student's t" fig.md && grep -q "| kld | $c3 | 2 | 2/2 = 100%" fig.md \
  && ok "fig.md: the table and which intervals" || bad "fig.md: $(cat fig.md)"
expect_out_has "plot prints the table" "| fixed_2000 | $c6 |"
expect_code 0 "plot particles to PDF" "$dsmcl" plot A --metric particles --out fig.pdf
[ "$(head -c 5 fig.pdf)" = "%PDF-" ] && ok "plot wrote a PDF" || bad "fig.pdf is no PDF"
expect_code 0 "plot plain run folders" "$dsmcl" plot "A/$c3/seed1" "A/$c3/seed2" --metric sample_error --out runs.png
[ "$(wc -l < runs.csv)" -eq 3 ] && grep -q "^office_tracking,kld,,2,2," runs.csv && ok "plain run folders: a row per localizer" \
  || bad "runs.csv: $(cat runs.csv)"
sed -i 's/"complete": true/"complete": false/' "E/$c6/seed2/summary.json"
expect_code 0 "plot a sweep with an unfinished run" "$dsmcl" plot E --out part.png
expect_out_has "plot says what it left out" "left out 1 run folders"
expect_code 0 "plot --by the varied key" "$dsmcl" plot A --by localizers.0.max_particles --out by.png
grep -q "| kld | $c3 | 2 | 2/2 = 100%" by.md && grep -q "Grouped by localizers.0.max_particles" by.md \
  && ok "plot --by: the same rows, and says how they are grouped" || bad "by.md: $(cat by.md)"
expect_code 0 "plot --localizers" "$dsmcl" plot A --localizers kld --out one.png
[ "$(wc -l < one.csv)" -eq 3 ] && ! grep -q fixed_2000 one.csv && ok "plot --localizers: only its rows" \
  || bad "one.csv: $(cat one.csv)"
expect_code 2 "plot --localizers an unknown one" "$dsmcl" plot A --localizers kdl --out x.png
expect_err_has "--localizers names the known ones" "expected a localizer of the runs"
expect_code 2 "plot --by a key no run varies" "$dsmcl" plot A --by duration --out x.png
expect_err_has "--by names the key and the varied ones" "(localizers.0.max_particles)"
expect_code 2 "plot bad --metric" "$dsmcl" plot A --metric speed --out x.png
expect_err_has "bad --metric names it" "--metric"
expect_code 2 "plot to a .jpg" "$dsmcl" plot A --out x.jpg
expect_code 2 "plot a folder that is neither" "$dsmcl" plot "$work/nothing" --out x.png
expect_err_has "neither: names the folder" "nothing"
[ ! -e x.png ] && [ ! -e x.csv ] && ok "nothing written on bad plots" || bad "x.* written despite errors"

# dsmcl render --at: camera frames at those times only (west is off from 1.5 s).
expect_code 0 "render --at with cameras" "$dsmcl" render "$src/scenarios/office_cameras.yaml" --at 1,2 \
  --set localizers.0.max_particles=2000 --set localizers.1.max_particles=2000 --set localizers.1.laser_model=likelihood_field \
  --set "events=[{time: 1.5, kind: camera_off, camera: west}]" --out R
[ "$(ls R/frames | tr '\n' ' ')" = "east_00001.00.png east_00002.00.png west_00001.00.png " ] \
  && ok "render --at 1,2 wrote the frames at 1 and 2 s (none from a camera that is off)" || bad "frames: $(ls R/frames | head)"

echo "dsmcl_sweep: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
