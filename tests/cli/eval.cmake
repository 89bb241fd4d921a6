# Command-line cases of `eval` on the tiny committed packs (tests/eval/packs): exit codes,
# messages, and which files exist afterwards (nothing half-written on failure).
set(EVAL_PACK @SRC@/tests/eval/packs/cross)

crossroads_cli_test(NAME eval.single-run
  COMMAND eval --scenario ${EVAL_PACK} --policy go --rv-rate 1 --steps 60 --out @TMP@/out
  STDERR "run 1/1 done: go at 100% RVs, seed 42: avg waiting"
  FILES @TMP@/out/results.csv @TMP@/out/series.csv @TMP@/out/summary.json @TMP@/out/report.html)

crossroads_cli_test(NAME eval.mlp-policy
  COMMAND eval --scenario ${EVAL_PACK} --policy mlp:@SRC@/data/fixtures/policy/tiny-mlp.json --rv-rate 0.5
          --steps 40 --out @TMP@/out
  STDERR "run 1/1 done: mlp:.*tiny-mlp.json at 50% RVs"
  FILES @TMP@/out/results.csv)

crossroads_cli_test(NAME eval.sweep-parallel
  COMMAND eval --scenario ${EVAL_PACK} --policy tl,notl,go --rv-rate 0,1 --steps 40 --jobs 2 --out @TMP@/out
  STDERR "run 6/6 done"
  FILES @TMP@/out/results.csv @TMP@/out/report.html
  NO_FILES @TMP@/out.cases-*)

crossroads_cli_test(NAME eval.emit-jobs-and-merge
  COMMAND sh -c "@BIN@/eval --scenario ${EVAL_PACK} --policy tl,go --rv-rate 1 --steps 30 --emit-jobs @TMP@/jobs.txt --out @TMP@/sweep && test $(wc -l < @TMP@/jobs.txt) -eq 2 && sh @TMP@/jobs.txt && @BIN@/eval --merge @TMP@/sweep/cases/tl-rv100-s42 @TMP@/sweep/cases/go-rv100-s42 --out @TMP@/merged"
  FILES @TMP@/jobs.txt @TMP@/sweep/cases/tl-rv100-s42/results.csv @TMP@/merged/report.html @TMP@/merged/summary.json)

crossroads_cli_test(NAME eval.blackout
  COMMAND eval --scenario ${EVAL_PACK} --policy go --rv-rate 0,0.5 --blackout-at 20 --steps 60 --out @TMP@/out
  STDERR "blackout at step 20"
  FILES @TMP@/out/report.html)

crossroads_cli_test(NAME eval.unknown-policy EXIT 2
  COMMAND eval --scenario ${EVAL_PACK} --policy fastest --rv-rate 1 --out @TMP@/out
  STDERR "unknown policy 'fastest'"
  NO_FILES @TMP@/out)

crossroads_cli_test(NAME eval.missing-rate-folder EXIT 3
  COMMAND eval --scenario ${EVAL_PACK} --policy go --rv-rate 0.33 --out @TMP@/out
  STDERR "rv-033.*the pack has the rates 0, 0.5, 1"
  NO_FILES @TMP@/out @TMP@/out.*)

crossroads_cli_test(NAME eval.mismatched-weights EXIT 3
  COMMAND eval --scenario ${EVAL_PACK} --policy mlp:@SRC@/tests/eval/data/mlp-96-inputs.json --rv-rate 1 --out @TMP@/out
  STDERR "mlp-96-inputs.json.*layers\\[0\\]\\.in"
  NO_FILES @TMP@/out)

crossroads_cli_test(NAME eval.no-controllable-junction EXIT 3
  COMMAND eval --scenario @SRC@/tests/eval/packs/straight --policy go --rv-rate 1 --out @TMP@/out
  STDERR "net.net.xml.*no controllable junction"
  NO_FILES @TMP@/out)

crossroads_cli_test(NAME eval.bad-option-value EXIT 2
  COMMAND eval --scenario ${EVAL_PACK} --policy go --rv-rate 1 --steps many --out @TMP@/out
  NO_FILES @TMP@/out)

crossroads_cli_test(NAME eval.missing-out EXIT 2
  COMMAND eval --scenario ${EVAL_PACK} --policy go --rv-rate 1
  STDERR "--out DIR is required")

# Under tl no two vehicles on conflicting links may collide (#15). The demo's first hour as a
# pack at 50% RVs, 3 seeds of 1000 steps after 300: with SUMO's IDM default stepping (0.25 s)
# left turners waiting inside the junction rolled into the oncoming stream 3 times; mix writes
# stepping 0.05 (lib/mix/vtypes.cpp). The awk prints the foe-link collisions of the three runs.
set(tl_foe_links "awk -F, -f @SRC@/tests/cli/foe_link_collisions.awk @TMP@/tl/results.csv")
crossroads_cli_test(NAME eval.demo-tl-no-foe-link-collisions
  COMMAND sh -c "@BIN@/reconstruct --map @SRC@/data/demo/demo.osm.xml --counts @SRC@/data/demo/counts.csv --sites @SRC@/data/demo/sites.csv -b 16:00 -e 17:00 --out @TMP@/pack > /dev/null && @BIN@/mix --scenario @TMP@/pack --rv-rates 0.5 > /dev/null && @BIN@/eval --scenario @TMP@/pack --policy tl --rv-rate 0.5 --seeds 3 --steps 1000 --warmup 300 --jobs 2 --out @TMP@/tl && ${tl_foe_links}"
  STDOUT "foe-link collisions: 0 in 3 runs\n"
  FILES @TMP@/tl/collisions.csv)

# The same on the Chattanooga pack as make packs builds it (timing file, 3 calibration rounds):
# with stepping 0.1 it had 2 such collisions in 3 seeds, with 0.25 more (real data: fails, never
# skips, when it is missing).
crossroads_cli_test(NAME eval.chattanooga-tl-no-foe-link-collisions
  COMMAND sh -c "python3 @SRC@/scripts/chattanooga_sites.py @SHARED@/data/chattanooga_shallowford/intersections.csv @TMP@/sites.csv && @BIN@/reconstruct --map @SHARED@/data/chattanooga_shallowford/osm/shallowford.osm.xml --counts @SHARED@/data/chattanooga_shallowford/tmc_15min_long.csv --sites @TMP@/sites.csv --signals @SHARED@/data/chattanooga_shallowford/signal/Synchro_signal.csv --resplit --warmup 1800 --calibrate 3 -b 16:00 -e 18:00 --out @TMP@/pack > /dev/null 2>&1 && @BIN@/mix --scenario @TMP@/pack --rv-rates 0.5 > /dev/null && @BIN@/eval --scenario @TMP@/pack --policy tl --rv-rate 0.5 --seeds 3 --steps 1000 --warmup 300 --jobs 2 --out @TMP@/tl && ${tl_foe_links}"
  STDOUT "foe-link collisions: 0 in 3 runs\n"
  FILES @TMP@/tl/collisions.csv
  LABELS real
  TIMEOUT 900)

# Issue 15: with --notl allway, at the demand where notl congests the demo (1x: 1,038 veh/h at
# I, docs/paper.md), go at 100% RVs waits less than tl and notl at each of I-IV in each of 3
# seeds when the RVs decide on right turns too (12 streams; with the paper's 8 an uncommanded
# right turn stops at the dark signal's line, and go waits more than tl at I and II).
crossroads_cli_test(NAME eval.demo-go-12-streams-below-tl-and-notl
  COMMAND sh -c "@BIN@/reconstruct --map @SRC@/data/demo/demo.osm.xml --counts @SRC@/data/demo/counts.csv --sites @SRC@/data/demo/sites.csv -b 16:00 -e 17:00 --out @TMP@/pack > /dev/null && @BIN@/mix --scenario @TMP@/pack --rv-rates 1 > /dev/null && @BIN@/eval --scenario @TMP@/pack --policy tl,notl,go --control-right --rv-rate 1 --seeds 3 --steps 1000 --warmup 300 --jobs 2 --out @TMP@/out && awk -F, -v policy=go -v baselines=tl,notl -f @SRC@/tests/cli/policy_below_baselines.awk @TMP@/out/results.csv"
  STDOUT "go below tl,notl: 12 of 12 junction runs\n"
  FILES @TMP@/out/results.csv)
