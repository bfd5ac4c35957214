#!/usr/bin/env bash
# Usage: tools/memory_profile.sh INTERVAL_S COMMAND...
# Runs COMMAND and samples its resident memory (VmRSS) every INTERVAL_S
# seconds: prints "wall_s rss_MB" lines, then the peak (VmHWM) and the
# growth after the first minute of wall time (max - min of the samples
# from 60 s on). Issue 16: a 1-hour camera run holds its memory flat:
#   tools/memory_profile.sh 30 build/tools/dsmcl run scenarios/office_cameras.yaml \
#       --set duration=3600 --out runs/hour --quiet
set -u
interval=$1; shift
"$@" &
pid=$!
start=$(date +%s)
peak=0 lo="" hi=0
while kill -0 "$pid" 2> /dev/null; do
  rss=$(awk '/^VmRSS/ {print $2}' "/proc/$pid/status" 2> /dev/null || true)
  hwm=$(awk '/^VmHWM/ {print $2}' "/proc/$pid/status" 2> /dev/null || true)
  [ -n "$rss" ] || break
  t=$(( $(date +%s) - start ))
  echo "memory: ${t} s ${rss} KB" >&2
  [ "$hwm" -gt "$peak" ] && peak=$hwm
  if [ "$t" -ge 60 ]; then
    [ -z "$lo" ] || [ "$rss" -lt "$lo" ] && lo=$rss
    [ "$rss" -gt "$hi" ] && hi=$rss
  fi
  sleep "$interval"
done
wait "$pid"
code=$?
echo "memory: peak RSS $((peak / 1024)) MB; after the first minute RSS between $(( ${lo:-0} / 1024 )) and $((hi / 1024)) MB" >&2
exit $code
