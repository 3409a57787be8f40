#!/usr/bin/env bash
# tools/interim_analysis.sh on a run with one finished and one unfinished chain: only
# the finished chain is copied (without its checkpoints) and analysed, its point has
# M = 1 in the table, the run itself is left as it was, and an OUT that already holds
# files is refused. Usage: interim_analysis_test.sh ARCHES_CLI SOURCE_DIR WORK_DIR.
set -euo pipefail
arches="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
cat > tiny.json <<'JSON'
{"name": "tiny", "system": {"grains": 40, "box_width": 5.0},
 "protocol": {"gamma": [4.0], "taps_discard": 1, "taps_record": 3, "replicas": 2}}
JSON
"$arches" run tiny.json --out run --quiet --no-analysis
rm run/point_000/replica_001/chain.json          # as if it were still running
before=$(find run -type f -exec md5sum {} + | sort)
table=$(ARCHES="$arches" bash "$src/tools/interim_analysis.sh" interim run)
echo "$table" | grep -q '^| 4.00 | 1 | ' || fail "no row with M = 1 for Gamma = 4: $table"
[ -f interim/run/analysis.json ] || fail "no analysis.json in interim/run"
[ -f interim/run/point_000/replica_000/configurations.bin ] || fail "the finished chain was not copied"
[ ! -e interim/run/point_000/replica_001 ] || fail "the unfinished chain was copied"
! ls interim/run/point_000/replica_000/checkpoint* 2> /dev/null || fail "checkpoints were copied"
[ "$before" = "$(find run -type f -exec md5sum {} + | sort)" ] || fail "the run directory changed"
if ARCHES="$arches" bash "$src/tools/interim_analysis.sh" interim run 2> err.txt; then fail "a non-empty OUT was accepted"; fi
grep -q "interim already holds files" err.txt || fail "unexpected refusal: $(cat err.txt)"
echo "interim_analysis_test: ok"
