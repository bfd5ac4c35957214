#!/usr/bin/env bash
# README command 2 (after setup): builds and runs every test; non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
build_dir="${DSMCL_BUILD_DIR:-build}"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)"
