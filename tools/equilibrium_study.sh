#!/usr/bin/env bash
# The equilibrium study of docs/equilibrium.md: paired runs of every candidate criterion
# on the same settles (arches_equilibrium_paired), replica ensembles of the old and the
# new default (arches run), then the tables.
# Usage: tools/equilibrium_study.sh [BUILD_DIR] [OUT_DIR]   (~2 CPU hours on 2 cores; run niced)
set -euo pipefail
B=${1:-build}/bin
OUT=${2:-results/equilibrium_study}
mkdir -p "$OUT"
P="$B/arches_equilibrium_paired"
OLD="require_at_rest=true"
# 1. Paired runs, first set of candidates (the driver is the old default).
"$P" --grains 512 --gamma 2.19 --taps 20 --seed 2 --out "$OUT/p512_g2.19" 2> "$OUT/p512_g2.19.log"
"$P" --grains 512 --gamma 4.93 --taps 40 --seed 1 --out "$OUT/p512_g4.93" 2> "$OUT/p512_g4.93.log"
"$P" --grains 512 --gamma 15.39 --taps 20 --seed 3 --out "$OUT/p512_g15.39" 2> "$OUT/p512_g15.39.log"
"$P" --grains 2048 --gamma 6.59 --taps 12 --seed 4 --out "$OUT/p2048_g6.59" 2> "$OUT/p2048_g6.59.log"
# 2. Second set, on the first taps of the same chains.
O=default,speed10,speed10_w05,speed10_w02,bear01_speed10,bear01_speed10_w05,bear01_speed10_w02,nospeed,nospeed_w05,bear01_nospeed_w05,bear01_nospeed_w02,bear01_nospeed_ke6_w05,noslide,noslide_w05,bear01_noslide_w05,bear01_speed10_noslide_w05,bear01_t10_w05_cap30,speed10_w05_cap30,bear01_speed10_w05_cap30
X=(--candidate bear01_t10_w05_cap30:min_bearing_force=0.01,max_net_force=1e-2,max_speed=1e-3,window=0.5,max_settle_time=30
   --candidate speed10_w05_cap30:max_speed=1e-3,window=0.5,max_settle_time=30
   --candidate bear01_speed10_w05_cap30:min_bearing_force=0.01,max_speed=1e-3,window=0.5,max_settle_time=30)
"$P" --grains 512 --gamma 4.93 --taps 30 --seed 1 --only "$O" "${X[@]}" --out "$OUT/q512_g4.93" 2> "$OUT/q512_g4.93.log"
"$P" --grains 512 --gamma 2.19 --taps 16 --seed 2 --only "$O" "${X[@]}" --out "$OUT/q512_g2.19" 2> "$OUT/q512_g2.19.log"
"$P" --grains 512 --gamma 15.39 --taps 12 --seed 3 --only default,nospeed,nospeed_w05,speed10_w05,window05 \
  --out "$OUT/q512_g15.39" 2> "$OUT/q512_g15.39.log"
"$P" --grains 2048 --gamma 6.59 --taps 6 --seed 4 --only default,rolling,rolling_w05,nospeed_w02,window05,window02,speed10_w05 \
  --out "$OUT/q2048_g6.59" 2> "$OUT/q2048_g6.59.log"
# 3. Ensembles: the old default and the new one, same seeds.
S=scenarios/quick.json
E512=(--set 'protocol.gamma=[4.93]' --set protocol.taps_discard=5 --set protocol.taps_record=35
      --set protocol.replicas=4 --set deposition.seed=11 --set output.dump=none --jobs 1 --quiet)
E2048=(--set system.grains=2048 --set system.box_width=24.78 --set 'protocol.gamma=[6.59]'
       --set protocol.taps_discard=1 --set protocol.taps_record=4 --set protocol.replicas=3
       --set deposition.seed=21 --set output.dump=none --jobs 1 --quiet)
"$B/arches" run $S --out "$OUT/ens512_old" "${E512[@]}" --set equilibrium.$OLD
"$B/arches" run $S --out "$OUT/ens512_new" "${E512[@]}"
"$B/arches" run $S --out "$OUT/ens2048_old" "${E2048[@]}" --set equilibrium.$OLD
"$B/arches" run $S --out "$OUT/ens2048_new" "${E2048[@]}"
# 4. Tables.
T=tools/equilibrium_tables.py
python3 tools/equilibrium_ensemble.py --errors="$OUT/errors512.json" old="$OUT/ens512_old" new="$OUT/ens512_new"
python3 tools/equilibrium_ensemble.py --errors="$OUT/errors2048.json" old="$OUT/ens2048_old" new="$OUT/ens2048_new"
python3 $T "$OUT"/p512_g2.19 "$OUT"/p512_g4.93 "$OUT"/p512_g15.39 "$OUT"/p2048_g6.59
python3 $T --compact --errors=512:"$OUT/errors512.json" --errors=2048:"$OUT/errors2048.json" \
  "$OUT"/p512_g2.19 "$OUT"/q512_g2.19 "$OUT"/p512_g4.93 "$OUT"/q512_g4.93 "$OUT"/p512_g15.39 "$OUT"/q512_g15.39 \
  "$OUT"/p2048_g6.59 "$OUT"/q2048_g6.59
