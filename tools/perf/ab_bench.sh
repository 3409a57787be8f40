#!/bin/bash
# A/B of two engine builds on one and the same cached pile, runs alternating so that both see the same
# machine load (docs/performance.md). Prints each run's static and tap rates and the means.
#
#   tools/perf/ab_bench.sh OLD/arches_bench NEW/arches_bench N [pairs] [steps] [work_dir]
#
# N: grain count (the bench's --sizes); pairs: alternating A/B pairs (default 4); steps: timed static
# steps per run (default 5000); work_dir: the bench's --work-dir, shared so both builds time the same
# cached settled pile (default build/bench-work). LAMMPS is not run.
set -euo pipefail
if [ $# -lt 3 ]; then
    sed -n '2,10p' "$0" >&2
    exit 2
fi
old=$1 new=$2 n=$3 pairs=${4:-4} steps=${5:-5000} work=${6:-build/bench-work}
for bin in "$old" "$new"; do
    [ -x "$bin" ] || { echo "ab_bench.sh: $bin: not an executable" >&2; exit 2; }
done
rate() {  # bench output -> "static tap" in particle-steps/s
    awk '/repeat 0: ours/ { s = $4 } /tap 0: ours/ { t = $4 } END { print s, t }'
}
for p in $(seq "$pairs"); do
    for side in A B; do
        bin=$old; [ "$side" = B ] && bin=$new
        echo "$side $("$bin" --sizes "$n" --steps "$steps" --repeats 1 --lammps off --work-dir "$work" | rate)"
    done
done | awk '{ s[$1] += $2; t[$1] += $3; c[$1]++; print }
            END { for (k in s) printf "%s mean: static %.3e, tap %.3e particle-steps/s over %d runs\n", k, s[k] / c[k], t[k] / c[k], c[k] }'
