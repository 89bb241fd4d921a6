#!/usr/bin/env bash
# The runner's overhead over SUMO itself: the same scenario stepped through libsumo with nothing
# read or commanded ("plain", with the signals switched off as the runner does for go: the
# junction logic of "off" costs SUMO more per vehicle-step than the signal programs, and the
# comparison is meant to show what the runner adds, not what the signals save), and the runner
# with the go policy and the truth observation
# ("runner"), one process per case (libsumo holds one simulation per process), alternated
# ROUNDS times; the best of each is compared. The issue asks for runner >= 80% of plain in
# vehicle-steps per second on the demo corridor at 100% RVs. Under go the traffic itself differs
# from plain stepping (RVs stop and queue), so the script also prints the runner's own share of
# its loop: the time outside SUMO's step (reading the zones, the policy, the commands).
# Usage: BIN=build/bin bash bench/eval.sh   (EVAL_BENCH_PACK, EVAL_BENCH_STEPS, EVAL_BENCH_ROUNDS)
PREFIX=EVAL_BENCH
source "$(dirname "$0")/runner-pack.bash"
RATE=${EVAL_BENCH_RATE:-1}

best() {  # best vehicle-steps per second of one mode over the rounds so far
  sort -n | tail -1
}
plain=() runner=() own=()
for r in $(seq "$ROUNDS"); do
  for mode in plain runner; do
    line=$("$BIN/eval" --scenario "$PACK" --policy go --obs truth --rv-rate "$RATE" --steps "$STEPS" --bench "$mode")
    vps=$(sed -n 's/.*vehicle_steps_per_second=\([0-9.]*\).*/\1/p' <<<"$line")
    vs=$(sed -n 's/.*vehicle_steps=\([0-9.]*\) .*/\1/p' <<<"$line")
    if [ "$mode" = plain ]; then plain+=("$vps"); else
      runner+=("$vps")
      own+=("$(sed -n 's/.*loop_seconds=\([0-9.]*\) sumo_seconds=\([0-9.]*\).*/\1 \2/p' <<<"$line" | awk '{ printf "%.4f", ($1 - $2) / $1 }')")
    fi
    echo "  round $r $mode: $vs vehicle-steps, $vps vehicle-steps/s"
  done
done
p=$(printf '%s\n' "${plain[@]}" | best)
q=$(printf '%s\n' "${runner[@]}" | best)
ratio=$(awk -v a="$q" -v b="$p" 'BEGIN { printf "%.3f", a / b }')
echo "eval on $PACK at $RATE RVs, $STEPS steps: plain libsumo $p vehicle-steps/s, runner (go, truth) $q vehicle-steps/s"
low=$(printf '%s\n' "${own[@]}" | sort -n | head -1)
echo "ratio runner/plain: $ratio (target >= 0.80); the runner's own share of its loop: $low (best round)"
