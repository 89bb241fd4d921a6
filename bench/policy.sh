#!/usr/bin/env bash
# A learned policy's cost against the mechanism alone (#16: at least 0.8 of go's vehicle-steps
# per second): `eval --bench runner` on the same pack and rate with go and with torch: networks
# of 3 x 128 and 3 x 512 ReLU units (the paper's size), alternated ROUNDS times in one run; the
# best of each is compared. The networks are train's own form, written by a one-round train on
# the test pack (their weights do not matter for the cost of a forward pass; the traffic they
# make may differ from go's, so vehicle-steps per second, not seconds, are compared). Every policy
# that `make train` shipped (data/policies/NAME/policy.pt) is timed beside them.
# Usage: BIN=build/bin bash bench/policy.sh   (POLICY_BENCH_PACK, POLICY_BENCH_STEPS, POLICY_BENCH_ROUNDS)
PREFIX=POLICY_BENCH
source "$(dirname "$0")/runner-pack.bash"
if [ ! -x "$BIN/train" ]; then echo "bench/policy.sh: $BIN/train not built (no libtorch), skipped"; exit 0; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sizes=(3x128 3x512)  # folder names without commas: --policy splits on them
for h in "${sizes[@]}"; do
  units=${h#3x}
  "$BIN/train" --scenario tests/eval/packs/cross --rv-rates 1 --rounds 1 --jobs 1 --episode-steps 20 \
    --episode-warmup 5 --updates-per-round 1 --learn-start 1 --hidden "$units,$units,$units" --out "$work/$h" \
    > "$work/train.log" 2>&1
done

policies=(go)
for h in "${sizes[@]}"; do policies+=("torch:$work/$h/policy.pt"); done
shipped=()
for f in data/policies/*/policy.pt; do
  [ -f "$f" ] || continue
  policies+=("torch:$f")
  shipped+=("$(basename "$(dirname "$f")")")
done
declare -A best
for r in $(seq "$ROUNDS"); do
  for p in "${policies[@]}"; do
    line=$("$BIN/eval" --scenario "$PACK" --policy "$p" --rv-rate 1 --steps "$STEPS" --bench runner)
    vps=$(sed -n 's/.*vehicle_steps_per_second=\([0-9.]*\).*/\1/p' <<<"$line")
    name=go
    [ "$p" = go ] || name=$(basename "$(dirname "${p#torch:}")")
    echo "  round $r $name: $vps vehicle-steps/s"
    if [ -z "${best[$name]:-}" ] || awk -v a="$vps" -v b="${best[$name]}" 'BEGIN { exit !(a > b) }'; then best[$name]=$vps; fi
  done
done
go=${best[go]}
for h in "${sizes[@]}" "${shipped[@]}"; do
  awk -v a="${best[$h]}" -v b="$go" -v h="$h" -v pack="$PACK" \
    'BEGIN { printf "eval on %s at 100%% RVs: torch %s %s vehicle-steps/s, go %s: ratio %.3f (target >= 0.80)\n", pack, h, a, b, a / b }'
done
