#!/usr/bin/env bash
# Usage: oracle_replay_test.sh DSMCL mcap|mcap-lz4|mcap-plain|db3 WORK_DIR
# Issue 29, "Prove it against someone else's code", 1 and 2: the shared UoB
# ROS 1 bag converted by the reference libraries (ros1_to_ros2.mjs:
# @foxglove/rosbag, @foxglove/rosmsg2-serialization, @foxglove/cdr,
# @mcap/core) into a ROS 2 MCAP file with zstd chunks (mcap), lz4 chunks
# (mcap-lz4, lz4js) or none (mcap-plain), or into a
# bag folder whose .db3 Python's sqlite3 module wrote (db3, write_db3.py,
# its /tf big-endian CDR); our replay of it must give the ROS 1 replay's
# metrics.csv, trajectory and events.csv byte for byte, and --list its
# topics and counts (an MCAP: from its summary and message indexes, which
# @mcap/core wrote); the MCAP also as a scenario's `source: {log: ...}`.
# The oracles come from the committed lock file (npm ci).
# Exit 77 (ctest's skip) without the shared log or node; in CI (CI=true)
# both are failures.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
src="$(cd "$here/../.." && pwd)"
dsmcl="$(realpath "$1")" kind=$2 work=$3
skip() {
  if [ "${CI:-}" = "true" ]; then echo "oracle_replay_test.sh: $1" >&2; exit 1; fi
  echo "oracle_replay_test.sh: $1: skipped" >&2; exit 77
}
shared="${DSMCL_SHARED_DIR:-$src/../shared}"
uob="$shared/data/real/uob_lgfloor"
[ -f "$uob/lgfloor2.bag" ] || skip "shared log missing: $uob/lgfloor2.bag"
command -v node > /dev/null && command -v npm > /dev/null || skip "node and npm missing (tools/setup.sh installs them)"
command -v python3 > /dev/null || skip "python3 missing"

# The oracles beside the scripts, in the build tree: npm ci again only when
# the lock file changed.
o="$work/../oracles_$kind"
mkdir -p "$o"
cp "$here"/package.json "$here"/package-lock.json "$here"/*.mjs "$here"/*.py "$o/"
if ! cmp -s "$o/package-lock.json" "$o/node_modules/.installed-lock.json" 2>/dev/null; then
  (cd "$o" && npm ci --no-audit --no-fund --loglevel=error > /dev/null)
  cp "$o/package-lock.json" "$o/node_modules/.installed-lock.json"
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"

if [ "$kind" != db3 ]; then
  node "$o/ros1_to_ros2.mjs" "$kind" "$uob/lgfloor2.bag" uob.mcap
  bag=uob.mcap
else
  node "$o/ros1_to_ros2.mjs" cdr "$uob/lgfloor2.bag" uob.jsonl
  python3 "$o/write_db3.py" uob.jsonl uob_db3
  bag=uob_db3
fi
failed=0
"$dsmcl" replay --list "$bag" > list.txt
for want in "Topic: /base_scan | Type: sensor_msgs/msg/LaserScan | Count: 1640 |" \
            "Topic: /tf | Type: tf2_msgs/msg/TFMessage | Count: 1631 |" \
            "Topic: /tf_static | Type: tf2_msgs/msg/TFMessage | Count: 1 |" "Messages:          3272"; do
  grep -qF -- "$want" list.txt || { echo "FAIL: --list lacks '$want':"; cat list.txt; failed=1; }
done
# The golden run's replay (tests/golden/golden_runs.sh: uob_global), shorter.
args=(--map "$uob/lgfloor.yaml" --init global --seed 2 --quiet)
"$dsmcl" replay --log "$uob/lgfloor2.bag" "${args[@]}" --out ros1 > ros1.stdout
"$dsmcl" replay "$bag" "${args[@]}" --out ros2 > ros2.stdout
for f in metrics.csv trajectory_mcl.tum events.csv; do
  if cmp -s "ros1/$f" "ros2/$f"; then echo "ok: $f identical"; else echo "FAIL: ros2/$f differs from the ROS 1 replay's"; failed=1; fi
done
# The same bag as a scenario's source, its topic named through source.options.
if [ "$kind" = mcap ]; then
  printf 'name: uob_mcap\nseed: 2\nsource:\n  log: %s\n  map: %s\n  options: {scan_topic: /base_scan}\ninit: {mode: global}\nlocalizers:\n  - name: mcl\n' \
    "$bag" "$uob/lgfloor.yaml" > uob_mcap.yaml
  "$dsmcl" run uob_mcap.yaml --out scenario --quiet > scenario.stdout
  for f in metrics.csv trajectory_mcl.tum events.csv; do
    if cmp -s "ros1/$f" "scenario/$f"; then echo "ok: scenario source $f identical"
    else echo "FAIL: scenario/$f (source: {log: $bag}) differs from the ROS 1 replay's"; failed=1; fi
  done
fi
[ "$(tail -n +2 ros2/metrics.csv | wc -l)" -eq 1640 ] || { echo "FAIL: expected 1640 metrics rows"; failed=1; }
grep -h "scans in" ros1.stdout ros2.stdout
exit $failed
