#!/usr/bin/env bash
# Usage: mcap_writer_test.sh WRITE_TEST_BAG WORK_DIR
# Issue 29, "the reference reader opens every file we write": our MCAP
# writer's files (write_test_bag written-zstd | written-lz4 | written-none)
# read by @mcap/core (read_ours.mjs): every record with its CRCs, every
# message through the summary and indexes, each scan decoded by
# @foxglove/rosmsg2-serialization to what was written; a flipped byte must
# fail it. Exit 77 (ctest's skip) without node; in CI a failure.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
write_bag="$(realpath "$1")" work=$2
skip() {
  if [ "${CI:-}" = "true" ]; then echo "mcap_writer_test.sh: $1" >&2; exit 1; fi
  echo "mcap_writer_test.sh: $1: skipped" >&2; exit 77
}
command -v node > /dev/null && command -v npm > /dev/null || skip "node and npm missing (tools/setup.sh installs them)"
o="$work/../oracles_writer"
mkdir -p "$o"
cp "$here"/package.json "$here"/package-lock.json "$here"/*.mjs "$o/"
if ! cmp -s "$o/package-lock.json" "$o/node_modules/.installed-lock.json" 2>/dev/null; then
  (cd "$o" && npm ci --no-audit --no-fund --loglevel=error > /dev/null)
  cp "$o/package-lock.json" "$o/node_modules/.installed-lock.json"
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"
failed=0
for kind in zstd lz4 none; do
  "$write_bag" written-$kind $kind.mcap
  got=$(node "$o/read_ours.mjs" $kind.mcap) || { echo "FAIL: @mcap/core refuses our $kind file"; failed=1; continue; }
  want="chunks 6, chunk indexes 6, message indexes 12, messages 800, scans 400"
  [ "$got" = "$want" ] && echo "ok: $kind: $got" || { echo "FAIL: $kind: '$got', expected '$want'"; failed=1; }
done
# The check can fail: one flipped byte in a chunk.
python3 -c "import sys; b = bytearray(open('none.mcap', 'rb').read()); b[5000] ^= 0x40; open('bad.mcap', 'wb').write(b)"
if node "$o/read_ours.mjs" bad.mcap > /dev/null 2>&1; then echo "FAIL: a flipped byte passed"; failed=1
else echo "ok: a flipped byte fails the reference reader"; fi
exit $failed
