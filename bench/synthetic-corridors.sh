#!/usr/bin/env bash
# Synthetic corridors with a known answer (bench/synthetic_corridor.py): netgenerate rows of
# 3-8 signals, two-way and one-way, 4-leg and 3-leg, counts simulated from random route flows;
# prints per case the simulated GEH of the reconstructed scenario and the reconstruction's wall
# seconds (calibration excluded), then the time and peak memory of reconstructing a day of counts
# on 6-, 12-, 24- and 48-signal corridors and a 10 x 10 grid (the candidate routes grow linearly
# with the corridor: CandidateOptions::max_turn_span). No pass/fail: the 3-signal case is a test
# (cli.reconstruct.synthetic_corridor_known_answer).
# Usage: BIN=build/bin bash bench/synthetic-corridors.sh   (SYNTHETIC_SEEDS="1 2")
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
for seed in ${SYNTHETIC_SEEDS:-1}; do
  for c in "3" "3 --one-way" "4 --three-leg" "5 --three-leg" "6 --one-way --three-leg" "8"; do
    set -- $c
    python3 bench/synthetic_corridor.py --bin "$BIN" --out "$WORK/case" --signals "$@" --seed "$seed" --seeds 3 \
      --reconstruct-option=--travel-time-shift
  done
done
# Scale: a day of random counts on 6-, 12-, 24- and 48-signal corridors and a 10 x 10 grid;
# reconstruct's wall seconds and peak memory (its own or its tools', the larger), and both per
# signal, which stay about flat when they grow linearly.
for shape in "6" "12" "24" "48" "10 --grid"; do
  set -- $shape
  python3 bench/synthetic_corridor.py --bin "$BIN" --out "$WORK/scale" --signals "$@" --scale --hours 24
  python3 -c "import json,sys; r=json.load(open(sys.argv[1])); n=r['signals']; \
print('  per signal: %.2f s, %.1f MiB' % (r['reconstruct_seconds'] / n, r['peak_mib'] / n))" "$WORK/scale/result.json"
done
