#!/usr/bin/env bash
# geh-report on the Chattanooga PM peak (16:00-18:00) scenario, built as `make packs` builds it
# (Synchro timing, lanes and drivers, re-timed splits), side by side with SUMO alone:
#   1. geh-report (libsumo in-process, movements counted every step)
#   2. the same scenario with plain `sumo -c DIR/scenario.sumocfg` (what SUMO itself costs)
#   3. sumo -c with --vehroute-output --vehroute-output.exit-times (the other way to count
#      movements: from each vehicle's edges and exit times, parsed afterwards)
# Prints seconds and ratios; fails only when a command fails (never on speed).
set -euo pipefail
BIN=${BIN:-build/bin}
SHARED=${SHARED:-../shared}
CHATT="$SHARED/data/chattanooga_shallowford"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
export CROSSROADS_QUIET=1
if [ ! -d "$CHATT" ]; then echo "geh-report bench: $CHATT not found, skipped"; exit 0; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 scripts/chattanooga_sites.py "$CHATT/intersections.csv" "$work/sites.csv"
"$BIN/reconstruct" --map "$CHATT/osm/shallowford.osm.xml" --counts "$CHATT/tmc_15min_long.csv" \
  --sites "$work/sites.csv" --signals "$CHATT/signal/Synchro_signal.csv" --resplit -b 16:00 -e 18:00 \
  --out "$work/scenario" -- --tls.set 1717049926 > "$work/reconstruct.log" 2>&1
if [ ! -f "$work/scenario/routes.rou.xml" ]; then
  echo "geh-report bench: reconstruct wrote no routes.rou.xml (demand stage missing), skipped"; exit 0
fi
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null 2>&1 || { rc=$?; [ $rc -eq 5 ] || return $rc; }; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
t_report=$(seconds "$BIN/geh-report" --scenario "$work/scenario" --out "$work/report")
t_sumo=$(seconds sumo -c "$work/scenario/scenario.sumocfg")
t_vehroute=$(seconds sumo -c "$work/scenario/scenario.sumocfg" --vehroute-output "$work/vehroutes.xml" \
  --vehroute-output.exit-times true)
vehicles=$(python3 -c "import json,sys; print(int(json.load(open(sys.argv[1]))['vehicles']['inserted']))" "$work/report/summary.json")
printf 'geh-report (libsumo, counting in-process)   %6.2f s  (%s vehicles inserted)\n' "$t_report" "$vehicles"
printf 'sumo -c alone                               %6.2f s\n' "$t_sumo"
printf 'sumo -c with vehroute exit times            %6.2f s  (%s MB to parse afterwards)\n' "$t_vehroute" \
  "$(du -m "$work/vehroutes.xml" | cut -f1)"
printf 'SUMO share of geh-report                    %6.1f %%\n' "$(echo "100 * $t_sumo / $t_report" | bc -l)"
printf 'in-process counting overhead over sumo -c   %6.1f %%\n' "$(echo "100 * ($t_report - $t_sumo) / $t_sumo" | bc -l)"
