# Sourced by the benches that time `eval` on a pack (bench/eval.sh, bench/policy.sh); not a bench
# itself (mk/bench.mk runs bench/*.sh). Sets PACK, STEPS and ROUNDS from the bench's own
# variables (PREFIX_PACK, PREFIX_STEPS, PREFIX_ROUNDS), BIN and the environment every eval run
# gets, and falls back to the committed test pack when the demo pack has not been built.
# Usage: PREFIX=EVAL_BENCH; source bench/runner-pack.bash
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BIN=${BIN:-build/bin}
pack_var=${PREFIX}_PACK steps_var=${PREFIX}_STEPS rounds_var=${PREFIX}_ROUNDS
PACK=${!pack_var:-networks/demo}
STEPS=${!steps_var:-1000}
ROUNDS=${!rounds_var:-3}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} CROSSROADS_QUIET=1
if [ ! -d "$PACK/rv-100" ]; then
  echo "$(basename "$0"): $PACK has no rv-100 (run 'make demo' first); using the test pack tests/eval/packs/cross"
  PACK=tests/eval/packs/cross
fi
