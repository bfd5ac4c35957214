#!/usr/bin/env bash
# README command 1 (after setup): builds dsmcl and runs the main demo, the
# paper's experiment (scenarios/paper_office.yaml): global localization in a
# corridor of look-alike offices, with and without the wall cameras.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
build_dir="${DSMCL_BUILD_DIR:-build}"
out=runs/demo_paper_office
"$build_dir/tools/dsmcl" --version
"$build_dir/tools/dsmcl" run scenarios/paper_office.yaml --out "$out" --overwrite
"$build_dir/tools/dsmcl" world --world scenarios/worlds/paper_office.yaml --out "$out/paper_office_world.png"
echo
echo "demo: run folder $out/ (summary.json, metrics.csv, trajectory_*.tum, events.csv)"
echo "demo: belief snapshots in $out/snapshots/ (for example $out/snapshots/laser+cameras_00064.00.png"
echo "      against $out/snapshots/laser_00064.00.png: the first camera detection came at about 62 s)"
