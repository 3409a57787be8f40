#!/usr/bin/env bash
# What a study's finished chains say before the study is done: every chain of the
# shard directories that has its chain.json is copied (without its checkpoints) into
# OUT/<shard name>, analysed there with `arches analyze`, and the tapping table of all
# of them is printed (tools/tapping_table.py). The shards are only read, so they may
# be running; a point with one finished chain has M = 1 and lower-bound errors.
#   tools/interim_analysis.sh OUT SHARD_DIR [SHARD_DIR ...]      (ARCHES=path/to/arches)
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 OUT SHARD_DIR [SHARD_DIR ...]" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
arches="${ARCHES:-$here/../build/bin/arches}"
out="$1"; shift
[ ! -e "$out" ] || [ -z "$(ls -A "$out")" ] || { echo "$0: $out already holds files; give a new directory" >&2; exit 1; }
dirs=()
for shard in "$@"; do
  [ -f "$shard/scenario.resolved.json" ] || { echo "$0: $shard: not a run directory (no scenario.resolved.json)" >&2; exit 1; }
  dest="$out/$(basename "$shard")"
  mkdir -p "$dest"
  cp "$shard/scenario.resolved.json" "$shard/summary.json" "$dest/"
  n=0
  for chain in "$shard"/point_*/replica_*; do
    [ -f "$chain/chain.json" ] || continue
    rel="${chain#"$shard"/}"
    mkdir -p "$dest/$rel"
    find "$chain" -maxdepth 1 -type f ! -name 'checkpoint*.bin' -exec cp {} "$dest/$rel/" \;
    n=$((n + 1))
  done
  if [ "$n" -eq 0 ]; then echo "$0: $shard: no finished chain yet" >&2; rm -rf "$dest"; continue; fi
  "$arches" analyze "$dest" --quiet
  dirs+=("$dest")
done
[ ${#dirs[@]} -gt 0 ] || { echo "$0: no shard has a finished chain" >&2; exit 1; }
python3 "$here/tapping_table.py" "${dirs[@]}"
