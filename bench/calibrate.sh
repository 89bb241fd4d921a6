#!/usr/bin/env bash
# reconstruct --calibrate 3 on the Chattanooga pack configuration (mk/packs.mk: --signals
# --resplit --warmup 1800 --calibrate 3, 16:00-18:00): its wall time, the part of it spent in
# SUMO (the libsumo simulations, from their "Duration" lines, and SUMO's programs netconvert,
# duarouter, sumo, jtrrouter, timed by wrappers put first on PATH) and the rest, the time outside
# SUMO; and how often the process opened its network and counts for reading (strace: the net
# files net.net.xml / the OSM map's, and the counts, the input file and the scenario's
# counts.csv; libsumo opens net.net.xml once per simulation, so those opens are shown apart).
# With BASE_BIN (e.g. the binaries of an earlier commit) the same is measured for them, side by
# side. No pass/fail.
# Usage: BIN=build/bin SHARED=../shared [BASE_BIN=DIR] bash bench/calibrate.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
SHARED=${SHARED:-../shared}
DATA=$SHARED/data/chattanooga_shallowford
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} CROSSROADS_QUIET=1
if [ ! -f "$DATA/tmc_15min_long.csv" ]; then
  echo "bench/calibrate.sh: $DATA not found; nothing to measure"
  exit 0
fi
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
python3 scripts/chattanooga_sites.py "$DATA/intersections.csv" "$WORK/sites.csv"
# SUMO's programs, timed: each wrapper appends "program seconds" to $WORK/tools.txt.
mkdir -p "$WORK/shim"
for tool in netconvert duarouter jtrrouter sumo; do
  real=$(command -v "$tool") || continue
  cat >"$WORK/shim/$tool" <<EOF
#!/bin/bash
t0=\$(date +%s.%N)
"$real" "\$@"
rc=\$?
echo "$tool \$(awk -v a="\$t0" -v b="\$(date +%s.%N)" 'BEGIN { print b - a }')" >>"$WORK/tools.txt"
exit \$rc
EOF
  chmod +x "$WORK/shim/$tool"
done
STRACE=()
command -v strace >/dev/null && STRACE=(strace -f --seccomp-bpf -e trace=openat -o "$WORK/opens.txt")

measure() {  # measure LABEL BIN
  local label=$1 bin=$2 out=$WORK/out-$1
  rm -rf "$out" "$WORK/tools.txt" "$WORK/opens.txt"; : >"$WORK/tools.txt"
  PATH=$WORK/shim:$PATH /usr/bin/time -f "%e %U %S" -o "$WORK/time.txt" "${STRACE[@]}" "$bin/reconstruct" \
    --map "$DATA/osm/shallowford.osm.xml" --counts "$DATA/tmc_15min_long.csv" --sites "$WORK/sites.csv" \
    --signals "$DATA/signal/Synchro_signal.csv" --resplit --warmup 1800 --calibrate 3 -b 16:00 -e 18:00 \
    --out "$out" >"$WORK/stdout.txt" 2>"$WORK/stderr.txt"
  python3 - "$label" "$WORK" "$out" <<'PY'
import re, sys
label, work, out = sys.argv[1:4]
wall, user, sys_ = (float(x) for x in open(f"{work}/time.txt").read().split()[-3:])
sims = [float(m) for m in re.findall(r"^ Duration: ([0-9.]+)s$", open(f"{work}/stdout.txt").read(), re.M)]
tools = [float(l.split()[1]) for l in open(f"{work}/tools.txt") if l.strip()]
outside = wall - sum(sims) - sum(tools)
line = (f"  {label:<5} wall {wall:7.2f} s (cpu {user + sys_:7.2f} s): SUMO simulations {sum(sims):6.2f} s ({len(sims)} runs), "
        f"SUMO programs {sum(tools):6.2f} s ({len(tools)} runs), outside SUMO {outside:6.2f} s")
try:
    opens = open(f"{work}/opens.txt").read().splitlines()
    reads = [l for l in opens if "O_RDONLY" in l and "= -1" not in l]
    main = reads[0].split()[0] if reads else ""
    mine = [l for l in reads if l.split()[0] == main]  # this process (libsumo included), not its children
    def n(pattern): return sum(1 for l in mine if re.search(pattern, l))
    net, counts, scenario_counts = n(r'/net\.net\.xml"'), n(r'tmc_15min_long\.csv"'), n(r'/counts\.csv"')
    line += (f"; opened for reading: net.net.xml {net} times ({len(sims)} of them libsumo's), "
             f"the counts {counts} times, the scenario's counts.csv {scenario_counts} times")
except FileNotFoundError:
    pass
print(line)
PY
}

echo "reconstruct --calibrate 3 on the Chattanooga pack configuration (nproc $(nproc)):"
measure new "$BIN"
if [ -n "${BASE_BIN:-}" ]; then measure base "$BASE_BIN"; fi
