# geh-report: exit 0 when the acceptance criteria pass, 5 when they fail, 3 for a bad scenario
# directory (nothing written), 2 for a bad command line. The scenario is copied into the case's
# scratch directory first, because geh-report writes DIR/scenario.sumocfg.
# Paths are expanded here at configure time: run_case.cmake's @SRC@/@BIN@ substitution does not
# happen under CMake's old CMP0053 policy (only @TMP@ does).
set(calib_fixture "${PROJECT_SOURCE_DIR}/data/fixtures/calib")
set(calib_bin "${CMAKE_BINARY_DIR}/bin")

crossroads_cli_test(NAME geh-report.pass
  COMMAND sh -c "cp -r ${calib_fixture}/cross @TMP@/s && ${calib_bin}/geh-report --scenario @TMP@/s --out @TMP@/report"
  EXIT 0
  STDERR "GEH < 5 for 100.0% of 8 movement-intervals"
  FILES @TMP@/report/geh.csv @TMP@/report/summary.json @TMP@/report/report.md @TMP@/report/report.html @TMP@/report/diagnosis.json
        @TMP@/s/scenario.sumocfg)

crossroads_cli_test(NAME geh-report.fail
  COMMAND sh -c "cp -r ${calib_fixture}/cross @TMP@/s && cp ${calib_fixture}/counts-far.csv @TMP@/s/counts.csv && ${calib_bin}/geh-report --scenario @TMP@/s --out @TMP@/report --seeds 2"
  EXIT 5
  STDERR "acceptance failed: GEH < 5 for 75.0% of movement-intervals; at least 85.0% required"
  FILES @TMP@/report/summary.json @TMP@/report/report.md)

# A counted movement the scenario has no movement for (reconstruct found none in the net) is in
# no figure: the pass stands, and geh-report says which counts it could not compare.
crossroads_cli_test(NAME geh-report.counts-without-a-movement-are-named
  COMMAND sh -c "cp -r ${calib_fixture}/cross @TMP@/s && printf 'X1,NB,U,08:00,08:05,7\\nX1,NB,U,08:05,08:10,5\\n' >> @TMP@/s/counts.csv && ${calib_bin}/geh-report --scenario @TMP@/s --out @TMP@/report"
  EXIT 0
  STDERR "GEH < 5 for 100.0% of 8 movement-intervals.*warning: not compared, since the scenario has no such movement [^:]*: 12 counted vehicles in 1 movement\\(s\\) \\(X1 NBU 12\\)"
  FILES @TMP@/report/summary.json)

crossroads_cli_test(NAME geh-report.threshold-option
  COMMAND sh -c "cp -r ${calib_fixture}/cross @TMP@/s && cp ${calib_fixture}/counts-far.csv @TMP@/s/counts.csv && ${calib_bin}/geh-report --scenario @TMP@/s --out @TMP@/report --min-share-geh5 0.7 --max-total-geh 20"
  EXIT 0
  FILES @TMP@/report/summary.json)

crossroads_cli_test(NAME geh-report.bad-scenario-dir
  COMMAND geh-report --scenario @TMP@/no-such-dir --out @TMP@/report
  EXIT 3
  STDERR "no-such-dir: not a scenario directory"
  NO_FILES @TMP@/report @TMP@/report.partial-*)

crossroads_cli_test(NAME geh-report.missing-routes
  COMMAND sh -c "cp -r ${calib_fixture}/cross @TMP@/s && rm @TMP@/s/routes.rou.xml && ${calib_bin}/geh-report --scenario @TMP@/s --out @TMP@/report"
  EXIT 3
  STDERR "routes.rou.xml: missing route file"
  NO_FILES @TMP@/report @TMP@/report.partial-*)

crossroads_cli_test(NAME geh-report.bad-movement-edge
  COMMAND sh -c "cp -r ${calib_fixture}/cross @TMP@/s && sed -i 's/S2C,C2N/S2C,NOPE/' @TMP@/s/movements.csv && ${calib_bin}/geh-report --scenario @TMP@/s --out @TMP@/report"
  EXIT 3
  STDERR "movements.csv:2: column 'to_edge': edge 'NOPE' is not in the network"
  NO_FILES @TMP@/report)

crossroads_cli_test(NAME geh-report.usage
  COMMAND geh-report --seeds 0 --scenario x
  EXIT 2)

# reconstruct --calibrate K (the calibration stage, lib/calib) on the demo corridor's first half
# hour: the scenario gets the calibration rounds in manifest.json, the route file before
# calibration, and a scenario.sumocfg; geh-report on the result passes.
crossroads_cli_test(NAME reconstruct.calibrate
  COMMAND sh -c "${calib_bin}/reconstruct --map ${PROJECT_SOURCE_DIR}/data/demo/demo.osm.xml --counts ${PROJECT_SOURCE_DIR}/data/demo/counts.csv --sites ${PROJECT_SOURCE_DIR}/data/demo/sites.csv -b 16:00 -e 16:30 --calibrate 2 --out @TMP@/s && grep -q '\"best_round\"' @TMP@/s/manifest.json && ${calib_bin}/geh-report --scenario @TMP@/s --out @TMP@/report"
  EXIT 0
  STDERR "calibration: best round [0-9] of [0-9], GEH < 5 for"
  FILES @TMP@/s/manifest.json @TMP@/s/routes.uncalibrated.rou.xml @TMP@/s/scenario.sumocfg @TMP@/report/summary.json
  NO_FILES @TMP@/s.partial-*)

# --no-diagnosis: the report without the diagnosis measurements (no diagnosis.json).
crossroads_cli_test(NAME geh-report.no-diagnosis
  COMMAND sh -c "cp -r ${calib_fixture}/cross @TMP@/s && ${calib_bin}/geh-report --scenario @TMP@/s --out @TMP@/report --no-diagnosis"
  EXIT 0
  FILES @TMP@/report/report.html
  NO_FILES @TMP@/report/diagnosis.json)
