# Numeric options out of their documented range (docs/option-ranges.md) and repeated sweep
# values: exit 2 with one message naming the option and its range, before anything is read or
# written (issue 12, findings 3, 5 and 8).
set(opt_pack @SRC@/tests/eval/packs/cross)
set(opt_fx @SRC@/data/fixtures)

function(option_case name pattern)
  crossroads_cli_test(NAME options.${name} COMMAND ${ARGN} EXIT 2 STDERR "${pattern}" NO_FILES @TMP@/out)
endfunction()

option_case(geh-report-seeds-zero "--seeds: expected a whole number from 1 to 100, got 0"
  geh-report --seeds 0 --scenario x --out @TMP@/out)
option_case(geh-report-drain-negative "--drain: expected a number from 0 to 86400, got -1"
  geh-report --drain -1 --scenario x --out @TMP@/out)
option_case(eval-demand-scale "--demand-scale: expected a number from 0.01 to 10, got 1000000"
  eval --scenario ${opt_pack} --policy go --rv-rate 1 --demand-scale 1e6 --out @TMP@/out)
option_case(eval-seeds-zero "--seeds: expected a whole number from 1 to 1000, got 0"
  eval --scenario ${opt_pack} --policy go --rv-rate 1 --seeds 0 --out @TMP@/out)
option_case(eval-repeated-rate "--rv-rate: 0.5 is given twice"
  eval --scenario ${opt_pack} --policy go --rv-rate 0.5,0.5 --out @TMP@/out)
option_case(eval-repeated-policy "--policy: 'go' is given twice"
  eval --scenario ${opt_pack} --policy go,go --rv-rate 1 --out @TMP@/out)
option_case(mix-seed-negative "--seed: expected a whole number from 0 to 2147483647, got -1"
  mix --scenario ${opt_pack} --rv-rates 0.1 --seed -1)
option_case(reconstruct-fit-penalty "--fit-penalty: expected a number from 0 to 100, got -1"
  reconstruct --map ${opt_fx}/crossing.osm.xml --counts ${opt_fx}/crossing_counts.csv --fit-penalty -1 --out @TMP@/out)
option_case(reconstruct-saturation-flow "--saturation-flow: expected 0 .* or a number from 300 to 3600 veh/h per lane, got -100"
  reconstruct --map ${opt_fx}/crossing.osm.xml --counts ${opt_fx}/crossing_counts.csv --saturation-flow -100 --out @TMP@/out)

# A rate that is no whole percent is no rate of the pack: refused with the pack's rates (it ran rv-020).
crossroads_cli_test(NAME options.eval-rate-not-in-pack
  COMMAND eval --scenario ${opt_pack} --policy go --rv-rate 0.501 --steps 10 --out @TMP@/out
  EXIT 3
  STDERR "--rv-rate 0.501 is not a whole percent, so not a rate of the pack .*; the pack has the rates 0, 0.5, 1"
  NO_FILES @TMP@/out)

# A flows.rou.xml cut mid-file fails with exit 3 naming it, instead of running part of the demand.
crossroads_cli_test(NAME options.eval-truncated-route-file
  COMMAND sh -c "cp -r ${opt_pack} @TMP@/pack && head -c 1500 ${opt_pack}/rv-100/flows.rou.xml > @TMP@/pack/rv-100/flows.rou.xml && @BIN@/eval --scenario @TMP@/pack --policy go --rv-rate 1 --steps 10 --out @TMP@/out"
  EXIT 3
  STDERR "pack/rv-100/flows\\.rou\\.xml:[0-9]+: not well-formed XML"
  NO_FILES @TMP@/out)

# An mlp weight no number holds: exit 3 naming the file, not an internal error (exit 1).
# (No '[' in the command: an unbalanced bracket stops CMake splitting the argument list.)
crossroads_cli_test(NAME options.eval-mlp-weight-overflow
  COMMAND sh -c "sed 's/1\\.0, 0\\.0/1e400, 0.0/' @SRC@/data/fixtures/policy/tiny-mlp.json > @TMP@/w.json && @BIN@/eval --scenario ${opt_pack} --policy mlp:@TMP@/w.json --rv-rate 1 --steps 10 --out @TMP@/out"
  EXIT 3
  STDERR "w\\.json:[0-9]+: not valid JSON: a number beyond the range of a double \\(1e400\\)"
  NO_FILES @TMP@/out)
