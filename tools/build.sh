#!/usr/bin/env bash
# Configures (once) and builds dsmcl into build/ (RelWithDebInfo, asserts on).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${DSMCL_BUILD_DIR:-build}"
# ccache shares objects between clones: paths below here are hashed relative.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
# With debug info ccache also hashes the build folder, so no clone would hit
# another's objects; not hashing it costs only the comp_dir in their debug info.
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
cmake --build "$build_dir" -j "$(nproc)"
