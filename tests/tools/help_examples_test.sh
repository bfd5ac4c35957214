#!/usr/bin/env bash
# Usage: help_examples_test.sh DSMCL SOURCE_DIR WORK_DIR
# Issue 31: `dsmcl <command> --help` shows one example that works as
# written. Each command's example is read from its --help (the line after
# "Example (from the project's folder):") and run as written, with `dsmcl`
# the binary under test, in a folder laid out as the project's (scenarios/
# inside, ../shared beside it); it must exit 0 and write its --out. In the
# order one example needs another's output: plot merges sweep's folder,
# replay uses map's map. In CI (CI=true) missing shared logs fail.
set -u
dsmcl=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work/project"
ln -s "$src/scenarios" "$work/project/scenarios"
ln -s "$(cd "$src/.." && pwd)/shared" "$work/shared"
cd "$work/project" || exit 1
if [ ! -d ../shared/data/real ]; then
  if [ "${CI:-}" = true ]; then echo "FAIL: CI=true and ../shared/data is missing"; exit 1; fi
  echo "help_examples: the shared logs are absent: skipped"; exit 77
fi
passed=0 failed=0
for command in world run render sweep plot map replay calibrate; do
  example=$("$dsmcl" "$command" --help | sed -n '/^Example (from the project.s folder):$/{n;p;q}' | sed 's/^ *//')
  if [ -z "$example" ]; then echo "FAIL: $command: no example in --help"; failed=$((failed + 1)); continue; fi
  case "$example" in "dsmcl $command "*) ;; *) echo "FAIL: $command: the example is not a $command command: $example"; failed=$((failed + 1)); continue ;; esac
  out=$(printf '%s\n' "$example" | sed -n 's/.*--out \([^ ]*\).*/\1/p')
  # As written, but with the binary under test for `dsmcl`.
  read -r -a words <<< "$example"
  words[0]=$dsmcl
  if "${words[@]}" > "$command.log" 2>&1 && [ -n "$out" ] && [ -e "$out" ]; then
    echo "ok: $command: $example"; passed=$((passed + 1))
  else
    echo "FAIL: $command: $example (exit or missing $out): $(tail -n 3 "$command.log")"; failed=$((failed + 1))
  fi
done
echo "help_examples: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
