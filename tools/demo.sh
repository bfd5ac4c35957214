#!/usr/bin/env bash
# README command 1 (after setup): builds dsmcl and runs the main demo, global
# localization in the office (scenarios/office_global.yaml).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
build_dir="${DSMCL_BUILD_DIR:-build}"
out=runs/demo_office_global
"$build_dir/tools/dsmcl" --version
"$build_dir/tools/dsmcl" run scenarios/office_global.yaml --out "$out" --overwrite
"$build_dir/tools/dsmcl" world --generator office --out "$out/office_world.png"
echo
echo "demo: run folder $out/ (summary.json, metrics.csv, trajectory_*.tum, events.csv)"
echo "demo: belief snapshots in $out/snapshots/ (for example $out/snapshots/likelihood_field_00005.00.png)"
