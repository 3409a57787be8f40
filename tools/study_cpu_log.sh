#!/bin/sh
# Logs the CPU time of a study's running shards, so the study's CPU-hours can be
# added up across sittings (a resumed shard is a new process, which starts its
# count at 0: sum each process's last line).
#   tools/study_cpu_log.sh PATTERN LOG [INTERVAL_S]
# PATTERN matches the shards' command lines (pgrep -f), e.g. "arches-5863780 run";
# every INTERVAL_S seconds (300) one line per process is appended to LOG:
#   2026-12-17T14:42:32Z pid=20359 --out paper_n512.shard_0 cpu_s=1256
pattern=${1:?usage: study_cpu_log.sh PATTERN LOG [INTERVAL_S]}
log=${2:?usage: study_cpu_log.sh PATTERN LOG [INTERVAL_S]}
interval=${3:-300}
tck=$(getconf CLK_TCK)
while true; do
  for p in $(pgrep -f "$pattern"); do
    [ "$p" = "$$" ] && continue
    out=$(tr '\0' ' ' < /proc/$p/cmdline | grep -o "\-\-out [^ ]*")
    [ -n "$out" ] || continue
    set -- $(cut -d' ' -f14,15 /proc/$p/stat)
    echo "$(date -u +%FT%TZ) pid=$p $out cpu_s=$(( ($1 + $2) / tck ))"
  done >> "$log"
  sleep "$interval"
done
