#!/usr/bin/env bash
# Golden-output check for refactorings that must not change behaviour (issue 14): builds the
# outputs of the demo pack (reconstruct with the pack options of mk/packs.mk, mix, geh-report, a
# short eval) and of the Chattanooga pack configuration (reconstruct --signals --resplit --warmup
# --calibrate, mix, geh-report) with two sets of binaries, and compares every file, ignoring only
# the lines that carry versions and timestamps (netconvert's "generated on" header, the manifest's
# "created") and the runner's wall-clock figures.
#
# Usage:
#   scripts/golden.sh REF            outputs of commit REF (built in a temporary worktree) against
#                                    those of build/bin (the working tree's build)
#   scripts/golden.sh --record DIR   only write the outputs of build/bin into DIR
#   scripts/golden.sh --against DIR  outputs of build/bin compared with those recorded in DIR
# Environment: BIN (default build/bin), SHARED (../shared), GOLDEN_WORK (a work directory kept
# after the run; default: a temporary one removed at exit), GOLDEN_PACKS ("demo chattanooga
# chattanooga-loop"), GOLDEN_OUT (the output path both sets write to; build/golden-out).
# Both sets run from the repository root with the same input paths and the same output path (the
# outputs are moved away after each set), so absolute paths inside the outputs agree.
# Exit 0: every file identical after filtering; 1: differences (printed as a diff); 2: usage.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
BIN=${BIN:-$ROOT/build/bin}
SHARED=${SHARED:-$ROOT/../shared}
PACKS=${GOLDEN_PACKS:-demo chattanooga chattanooga-loop}
CHATT=$SHARED/data/chattanooga_shallowford
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} CROSSROADS_QUIET=1
# The pack options (mk/packs.mk): one place would be better, but the make file holds them as
# make variables; these are the same values.
PERIOD=(-b 16:00 -e 18:00)
RATES=0,0.05,0.1,0.15,0.2,0.25,0.3,0.35,0.4,0.45,0.5,0.55,0.6,0.65,0.7,0.75,0.8,0.85,0.9,0.95,1

usage() { sed -n '2,20p' "$0" >&2; exit 2; }
[ $# -ge 1 ] || usage

if [ -n "${GOLDEN_WORK:-}" ]; then WORK=$GOLDEN_WORK; mkdir -p "$WORK"; else
  WORK=$(mktemp -d); trap 'rm -rf "$WORK"' EXIT
fi
# The one output path both sets write to (the outputs name it: eval's summary.json).
OUT=${GOLDEN_OUT:-$ROOT/build/golden-out}

# The Chattanooga site list, as mk/packs.mk derives it from intersections.csv (at a fixed path:
# the manifest names it).
SITES=$ROOT/build/golden-in/chattanooga-sites.csv
chattanooga_sites() {
  mkdir -p "$(dirname "$SITES")"
  python3 scripts/chattanooga_sites.py "$CHATT/intersections.csv" "$SITES"
}

# outputs BIN DEST: every output of the packs, made by the commands in BIN, moved to DEST.
outputs() {
  local bin=$1 dest=$2
  local logs=$dest.logs  # the commands' messages (timings inside): kept for reading, not compared
  rm -rf "$OUT" "$dest" "$logs"; mkdir -p "$OUT" "$logs" "$(dirname "$dest")"
  for pack in $PACKS; do
    case $pack in
      demo)
        "$bin/reconstruct" --map data/demo/demo.osm.xml --counts data/demo/counts.csv --sites data/demo/sites.csv \
          "${PERIOD[@]}" --out "$OUT/demo" >"$logs/demo.reconstruct.log" 2>&1
        "$bin/mix" --scenario "$OUT/demo" --rv-rates "$RATES" --seed 42 >"$logs/demo.mix.log" 2>&1
        "$bin/geh-report" --scenario "$OUT/demo" --out "$OUT/demo-report" >"$logs/demo.geh.log" 2>&1 || [ $? -eq 5 ]
        "$bin/eval" --scenario "$OUT/demo" --policy tl,go --rv-rate 0,0.5 --steps 300 --seeds 1 --jobs 1 \
          --out "$OUT/demo-eval" >"$logs/demo.eval.log" 2>&1
        ;;
      chattanooga)
        if [ ! -f "$CHATT/tmc_15min_long.csv" ]; then echo "golden: $CHATT not found; chattanooga skipped" >&2; continue; fi
        chattanooga_sites
        "$bin/reconstruct" --map "$CHATT/osm/shallowford.osm.xml" --counts "$CHATT/tmc_15min_long.csv" \
          --sites "$SITES" --signals "$CHATT/signal/Synchro_signal.csv" \
          --resplit --warmup 1800 --calibrate 3 "${PERIOD[@]}" --out "$OUT/chattanooga" >"$logs/chattanooga.reconstruct.log" 2>&1
        "$bin/mix" --scenario "$OUT/chattanooga" --rv-rates 0,0.5,1 --seed 42 >"$logs/chattanooga.mix.log" 2>&1
        "$bin/geh-report" --scenario "$OUT/chattanooga" --out "$OUT/chattanooga-report" >"$logs/chattanooga.geh.log" 2>&1 || [ $? -eq 5 ]
        ;;
      chattanooga-loop)
        # The calibration loop itself: the pack passes in round 0, so this runs the corridor with
        # the net's own programs (no timing file), which misses the acceptance and takes all 3
        # corrections (about 3.5 min).
        if [ ! -f "$CHATT/tmc_15min_long.csv" ]; then echo "golden: $CHATT not found; chattanooga-loop skipped" >&2; continue; fi
        chattanooga_sites
        "$bin/reconstruct" --map "$CHATT/osm/shallowford.osm.xml" --counts "$CHATT/tmc_15min_long.csv" \
          --sites "$SITES" --keep-net-programs --calibrate 3 "${PERIOD[@]}" --out "$OUT/chattanooga-loop" \
          >"$logs/chattanooga-loop.reconstruct.log" 2>&1
        ;;
      *) echo "golden: unknown pack $pack" >&2; exit 2 ;;
    esac
  done
  mv "$OUT" "$dest"
}

# The lines that may differ between two builds of the same behaviour: netconvert's date, the
# manifest's (and so eval's SHA-256 of the manifest), the runner's wall times, and the process ids
# in the names of the staging directory and of its hidden work files (netconvert's options header
# names them).
normalise() {
  sed -E -e '/generated on [0-9]{4}-[0-9]{2}-[0-9]{2}/d' -e '/"created": /d' -e '/manifest\.json": "[0-9a-f]{64}"/d' \
    -e '/(wall_seconds|steps_per_second|seconds_per_run|_seconds"?[:,])/d' \
    -e 's/\.partial-[0-9]+/.partial-PID/g' -e 's|/\.([a-z-]+)-[0-9]+\.|/.\1-PID.|g' "$1"
}

# compare A B: every file of either tree, after normalise.
compare() {
  local a=$1 b=$2 bad=0
  while IFS= read -r f; do
    if [ ! -f "$a/$f" ] || [ ! -f "$b/$f" ]; then echo "only in one set: $f"; bad=1; continue; fi
    if ! cmp -s <(normalise "$a/$f") <(normalise "$b/$f"); then
      # (head may close the pipe before diff is done: no SIGPIPE exit under pipefail)
      echo "differs: $f"; { diff <(normalise "$a/$f") <(normalise "$b/$f") || true; } | head -20 || true; bad=1
    fi
  done < <( (cd "$a" && find . -type f; cd "$b" && find . -type f) | sort -u)
  local n; n=$(cd "$a" && find . -type f | wc -l)
  if [ $bad -eq 0 ]; then echo "golden: $n files identical (versions and timestamps aside)"; fi
  return $bad
}

case $1 in
  --record) [ $# -eq 2 ] || usage; outputs "$BIN" "$(realpath -m "$2")"; echo "golden: outputs of $BIN in $2" ;;
  --against) [ $# -eq 2 ] || usage; ref=$(realpath "$2"); outputs "$BIN" "$WORK/new"; compare "$ref" "$WORK/new" ;;
  -*) usage ;;
  *)
    ref=$1
    tree=$WORK/ref-tree
    git worktree add --detach "$tree" "$ref" >/dev/null
    trap 'git -C "$ROOT" worktree remove --force "$tree" 2>/dev/null || true; [ -n "${GOLDEN_WORK:-}" ] || rm -rf "$WORK"' EXIT
    cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release -DCROSSROADS_TESTS=OFF \
      ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} >/dev/null
    nice cmake --build "$tree/build" -j "${JOBS:-2}" --target reconstruct mix geh-report eval >/dev/null
    outputs "$tree/build/bin" "$WORK/ref"
    outputs "$BIN" "$WORK/new"
    compare "$WORK/ref" "$WORK/new"
    ;;
esac
