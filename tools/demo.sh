#!/usr/bin/env bash
# README command 1 (after setup): builds and runs the demo.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
build_dir="${DSMCL_BUILD_DIR:-build}"
out=out/demo
mkdir -p "$out"
"$build_dir/tools/dsmcl" --version
"$build_dir/tools/dsmcl" world --generator office --out "$out/office.png" --save-map "$out/office_map.yaml"
"$build_dir/tools/dsmcl" world --generator symmetric_corridor --out "$out/symmetric_corridor.png"
echo "demo: pictures in $out/ (office.png, symmetric_corridor.png), map in $out/office_map.yaml"
