# The train command (issue 16) on the tiny committed pack: usage and input errors, a short run
# that is reproducible with --seed and resumes exactly (a run stopped after a checkpoint and
# resumed gives the same policy.pt as one run straight through), and eval's torch: policy.
set(train_pack "${PROJECT_SOURCE_DIR}/tests/eval/packs/cross")
# Small enough for seconds: 2 rounds of 2 episodes of 40 steps, a 16-unit network.
set(train_base --scenario ${train_pack} --rv-rates 0.5,1 --episode-warmup 20
    --hidden 16 --learn-start 50 --updates-per-round 20 --batch 8 --checkpoint-every 1)
set(train_tiny ${train_base} --rounds 2 --episode-steps 40)
string(REPLACE ";" " " train_tiny_text "${train_tiny}")

crossroads_cli_test(NAME eval.torch-policy-refuses-a-file-that-is-no-torchscript EXIT 3
  COMMAND eval --scenario ${train_pack} --policy torch:@SRC@/tests/eval/data/mlp-96-inputs.json --rv-rate 1 --steps 10 --out @TMP@/out
  STDERR "mlp-96-inputs.json: not a TorchScript module"
  NO_FILES @TMP@/out)

if(NOT TARGET train)
  crossroads_cli_test(NAME eval.torch-policy-without-libtorch EXIT 2
    COMMAND eval --scenario ${train_pack} --policy torch:x.pt --rv-rate 1 --steps 10 --out @TMP@/out
    STDERR "has no libtorch")
  return()
endif()

crossroads_cli_test(NAME train.needs-a-scenario EXIT 2 COMMAND train --rv-rates 0.5 --out @TMP@/out
  STDERR "--scenario networks/NAME is required" NO_FILES @TMP@/out)
crossroads_cli_test(NAME train.refuses-rate-zero EXIT 2 COMMAND train --scenario ${train_pack} --rv-rates 0,1 --out @TMP@/out
  STDERR "a rate of 0 has no RV" NO_FILES @TMP@/out)
crossroads_cli_test(NAME train.names-a-missing-rate-folder EXIT 3 COMMAND train --scenario ${train_pack} --rv-rates 0.7 --out @TMP@/out
  STDERR "no rate folder for --rv-rate 0.7.*the pack has the rates 0, 0.5, 1" NO_FILES @TMP@/out)
crossroads_cli_test(NAME train.option-out-of-range EXIT 2 COMMAND train --scenario ${train_pack} --gamma 1.5 --out @TMP@/out
  STDERR "--gamma: expected a number from 0 to 1, got 1.5" NO_FILES @TMP@/out)
crossroads_cli_test(NAME train.bad-hidden-sizes EXIT 2 COMMAND train --scenario ${train_pack} --hidden 64,x --out @TMP@/out
  STDERR "--hidden: expected layer sizes")
crossroads_cli_test(NAME train.resume-needs-a-checkpoint EXIT 2
  COMMAND train ${train_tiny} --resume --out @TMP@/out STDERR "holds no checkpoint of train")

# Reproducible and resumable: A straight through; B stopped after round 1 (its checkpoint), then
# resumed; both policy.pt files and replay buffers byte-identical. Then eval runs the result.
crossroads_cli_test(NAME train.reproducible-and-resumable
  COMMAND sh -c "train=@BIN@/train && $train ${train_tiny_text} --seed 3 --out @TMP@/a && $train ${train_tiny_text} --seed 3 --stop-after 1 --out @TMP@/b && test \"$(wc -l < @TMP@/b/curve.csv)\" = 2 && $train ${train_tiny_text} --seed 3 --resume --out @TMP@/b && cmp @TMP@/a/policy.pt @TMP@/b/policy.pt && cmp @TMP@/a/checkpoint/replay.bin @TMP@/b/checkpoint/replay.bin && @BIN@/eval --scenario ${train_pack} --policy torch:@TMP@/a/policy.pt --rv-rate 1 --steps 30 --out @TMP@/e"
  STDERR "train: round 2/2.*run 1/1 done: torch:.*policy.pt at 100% RVs"
  FILES @TMP@/a/report.html @TMP@/a/train.json @TMP@/a/curve.csv @TMP@/a/checkpoint/state.json @TMP@/e/results.csv
  NO_FILES @TMP@/a.partial-* @TMP@/b.partial-*)

# A rollout that fails inside SUMO (a route through an edge the net does not have, which only
# loading the scenario finds): the worker's message and SUMO's exit code reach the user, the
# workers are gone and nothing is written.
crossroads_cli_test(NAME train.a-failing-rollout-names-its-cause EXIT 4
  COMMAND sh -c "cp -r ${train_pack} @TMP@/bad && sed -i 's/edges=\"N2C C2S\"/edges=\"N2C NOSUCHEDGE\"/' @TMP@/bad/rv-100/flows.rou.xml && @BIN@/train --scenario @TMP@/bad --rv-rates 1 --episode-warmup 20 --hidden 16 --learn-start 50 --batch 8 --rounds 1 --episode-steps 40 --out @TMP@/out"
  STDERR "rollout worker 0 failed \\(exit 4\\):.*The edge 'NOSUCHEDGE' within the route 'r0' is not known"
  NO_FILES @TMP@/out @TMP@/out.partial-*)

# Killed while its rollout workers run: the previous output stays, nothing partial after the next run.
foreach(sig INT TERM KILL)
  crossroads_cli_test(NAME outputs.kill-train-${sig}
    COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/interrupt.sh ${sig} @TMP@/out "@TMP@/out.partial-*/.work/episode-*/episode.json" --
            @BIN@/train ${train_base} --rounds 1 --episode-steps 100 --out @TMP@/out
    STDOUT "SIG${sig}: exit 1[0-9][0-9], previous output intact, nothing left after the next run")
endforeach()
