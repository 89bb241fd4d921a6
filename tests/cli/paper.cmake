# Command-line cases of `paper` on the tiny committed pack: usage errors and --emit-jobs, which
# writes the first stage's runs without running any (the quick grid: 6 no-light probes, 24 map
# runs, 8 V2V runs; Table 3, blackout and drop wait for the probe's congested demand).
set(PAPER_PACK @SRC@/tests/eval/packs/cross)

crossroads_cli_test(NAME paper.no-pack EXIT 2
  COMMAND paper --out @TMP@/out
  STDERR "--pack DIR is required"
  NO_FILES @TMP@/out)

crossroads_cli_test(NAME paper.emit-jobs-first-stage
  COMMAND sh -c "@BIN@/paper --pack ${PAPER_PACK} --quick --out @TMP@/paper --emit-jobs @TMP@/jobs.txt && test $(wc -l < @TMP@/jobs.txt) -eq 38 && grep -- '--demand-scale 2 ' @TMP@/jobs.txt | grep -q -- '--notl priority'"
  STDERR "38 runs written to .*jobs.txt; run them .*then run this command again: it merges them and writes the runs that need the congested demand"
  FILES @TMP@/jobs.txt
  NO_FILES @TMP@/paper/report.html)
