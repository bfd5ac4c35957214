#!/usr/bin/env bash
# Usage: tests/fuzz/run.sh [SECONDS] [TARGET...]
# Builds the libFuzzer targets with Debian's clang in build-fuzz/ (coverage,
# ASan, UBSan; clang and libclang-rt-dev are the opt-in packages, see
# tests/README.md "Fuzzing") and runs each TARGET (default: all nine:
# scenario map carmen bag mcap cdr image run_folder pairs) for SECONDS (default 60) on a copy of its
# committed seed corpus. A crash, sanitizer report, leak, timeout (10 s per
# input) or allocation over 2 GB stops that target; the input is written to
# build-fuzz/artifacts/<target>/ and the script exits non-zero. Turn such an
# input into a regression: copy it to tests/fuzz/regressions/<target>/, fix,
# and fuzz_corpus_tests runs it in the normal suite from then on.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario map carmen bag mcap cdr image run_folder pairs)
command -v clang++ > /dev/null || { echo "fuzz: clang++ not found (apt-get install clang libclang-rt-dev)"; exit 2; }
build=build-fuzz
export CCACHE_BASEDIR="$PWD"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDSMCL_FUZZ=ON
fi
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}"
status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t" artifacts="$build/artifacts/$t/"
  mkdir -p "$corpus" "$artifacts"
  echo "fuzz: $t for $seconds s"
  # OSMesa's few hundred bytes at exit (DEPENDENCIES.md) are not a finding.
  LSAN_OPTIONS="suppressions=$PWD/tests/cameras/lsan.supp" \
  UBSAN_OPTIONS="print_stacktrace=1" \
  "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts" "$corpus" "tests/fuzz/corpus/$t" \
    > "$build/fuzz_$t.log" 2>&1 || { status=1; echo "fuzz: $t FOUND A CRASH: $(ls "$artifacts")"; }
  grep -E "^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|stat::peak_rss_mb|cov:" "$build/fuzz_$t.log" | tail -3
done
exit $status
