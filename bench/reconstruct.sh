#!/usr/bin/env bash
# Speed and figures of `reconstruct` on the real Chattanooga corridor, network build included:
# the PM peak (16:00-18:00) with the fit and with the jtrrouter baseline, the AM peak
# (07:00-09:00), and the whole 24-hour day; then the evening peak in every configuration of
# docs/corridor.md (the OSM map, Real-Twin's chatt.net.xml and chatt_netconvert_from_osm.net.xml,
# each with and without the Synchro file; calibration excluded). Prints wall seconds (best of ROUNDS), netconvert
# alone for comparison, and the demand figures of each run (fit.json). No pass/fail. CPU
# seconds are printed beside wall seconds because the machine is shared: on a busy machine the
# wall time says more about the neighbours than about reconstruct.
# Usage: BIN=build/bin SHARED=../shared bash bench/reconstruct.sh   (RECONSTRUCT_BENCH_ROUNDS)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
SHARED=${SHARED:-../shared}
ROUNDS=${RECONSTRUCT_BENCH_ROUNDS:-3}
DATA=$SHARED/data/chattanooga_shallowford
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} CROSSROADS_QUIET=1
if [ ! -f "$DATA/tmc_15min_long.csv" ]; then
  echo "bench/reconstruct.sh: $DATA not found; nothing to measure"
  exit 0
fi
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
# Sites by OSM node, from intersections.csv (gridsmart_id, osm_node_id).
python3 scripts/chattanooga_sites.py "$DATA/intersections.csv" "$WORK/sites.csv" --no-signal-id
# The sites of the two given nets, by their junction ids.
python3 scripts/chattanooga_sites.py "$DATA/intersections.csv" "$WORK/sites-rt.csv" --junction sumo_junction_id_chatt_net
python3 scripts/chattanooga_sites.py "$DATA/intersections.csv" "$WORK/sites-nc.csv" --junction osm_node_id
# The network and sites of a run: the OSM map unless a case sets them.
NETWORK=(--map "$DATA/osm/shallowford.osm.xml")
SITES=$WORK/sites.csv

seconds() { python3 -c 'import time; print(f"{time.monotonic():.3f}")'; }
best_of() {  # best_of NAME ARGS...: runs reconstruct ROUNDS times, prints the best wall time
  local name=$1; shift
  local best=""
  for r in $(seq "$ROUNDS"); do
    rm -rf "$WORK/$name"
    /usr/bin/time -f "%e %U %S" -o "$WORK/$name.time" "$BIN/reconstruct" "${NETWORK[@]}" \
      --counts "$DATA/tmc_15min_long.csv" --sites "$SITES" --out "$WORK/$name" "$@" 2>"$WORK/$name.log"
    # wall seconds, and CPU seconds (user + system, children included: netconvert, duarouter)
    local t; t=$(awk '{ printf "%.2f %.2f", $1, $2 + $3 }' "$WORK/$name.time")
    best=$(python3 -c "a='$best'; b='$t'; print(b if not a or float(b.split()[0]) < float(a.split()[0]) else a)")
  done
  python3 - "$WORK/$name/fit.json" "$name" "$best" <<'PY'
import json, sys
f = json.load(open(sys.argv[1]))
g = f["geh"]
wall, cpu = sys.argv[3].split()
print(f"  {sys.argv[2]:<8} wall {wall:>6} s, cpu {cpu:>6} s  router={f['options']['router']:<3} "
      f"GEH<5 {100*g['share_below_5']:.1f}% of {g['movement_intervals']}  vehicles {f['vehicles']} "
      f"(counts {f['sum_counts']:.0f}, entering {f['sum_entry_counts']:.0f}, minimum {f['minimum_vehicles']:.0f}, "
      f"ratio to minimum {f['vehicles_per_minimum']:.3f})  routes used {f['routes']['used']}/{f['routes']['candidates']}")
PY
}

best_nc=""
for r in $(seq "$ROUNDS"); do
  t0=$(seconds)
  netconvert --osm-files "$DATA/osm/shallowford.osm.xml" -o "$WORK/nc.net.xml" --no-warnings true >/dev/null 2>&1
  t1=$(seconds)
  best_nc=$(python3 -c "a='$best_nc'; b=$t1-$t0; print(f'{b:.2f}' if not a or b < float(a) else a)")
done
echo "reconstruct on the Chattanooga corridor (best of $ROUNDS, network build included; nproc $(nproc)):"
echo "  netconvert alone (plain OSM import): $best_nc s"
best_of pm -b 16:00 -e 18:00
best_of pm-jtr -b 16:00 -e 18:00 --router jtr
best_of am -b 07:00 -e 09:00
best_of am-jtr -b 07:00 -e 09:00 --router jtr
best_of day
echo "the evening peak per configuration (docs/corridor.md, without --calibrate):"
SYNCHRO=(--signals "$DATA/signal/Synchro_signal.csv")
PEAK=(-b 16:00 -e 18:00 --resplit --warmup 1800)
best_of osm "${PEAK[@]}"
best_of osm+syn "${PEAK[@]}" "${SYNCHRO[@]}"
NETWORK=(-n "$DATA/sumo/chatt.net.xml") SITES=$WORK/sites-rt.csv
best_of rt "${PEAK[@]}"
best_of rt+syn "${PEAK[@]}" "${SYNCHRO[@]}"
NETWORK=(-n "$DATA/sumo/chatt_netconvert_from_osm.net.xml") SITES=$WORK/sites-nc.csv
best_of nc "${PEAK[@]}"
best_of nc+syn "${PEAK[@]}" "${SYNCHRO[@]}"
