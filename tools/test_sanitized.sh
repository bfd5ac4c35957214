#!/usr/bin/env bash
# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer
# (cmake -DDSMCL_SANITIZE=ON, in build-asan/): every test but the labels
# slow and scenario (whole runs, 3-10x slower under ASan; they run in the
# normal build). Any sanitizer report fails its test: UBSan halts on the
# first error, LSan reports leaks except OSMesa's few hundred bytes at exit
# (tests/cameras/lsan.supp, DEPENDENCIES.md). Run by .ci/run after tools/test.sh.
# With --all, the slow and scenario tests too (31 whole runs and real logs:
# about 70 min on 2 cores, PaperOffice.* alone 28 min; tests/README.md).
set -euo pipefail
labels=(-LE "slow|scenario")
if [ "${1:-}" = "--all" ]; then
  labels=()
elif [ $# -gt 0 ]; then
  echo "usage: tools/test_sanitized.sh [--all]" >&2
  exit 2
fi
cd "$(dirname "$0")/.."
build_dir="${DSMCL_ASAN_BUILD_DIR:-build-asan}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"  # as tools/build.sh: clones share objects
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDSMCL_SANITIZE=ON
fi
cmake --build "$build_dir" -j "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# print_suppressions=0: the list of suppressions used would be a second
# stderr line, and the script tests check for one.
export LSAN_OPTIONS="suppressions=$PWD/tests/cameras/lsan.supp:print_suppressions=0"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" "${labels[@]}"
