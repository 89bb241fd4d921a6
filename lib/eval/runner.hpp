#pragma once
// One run of the policy runner: a pack's rv-XXX scenario in libsumo, the controlled junctions'
// snapshots filled from plain getters every step, the policy's actions applied, the metrics
// collected (policy-runner.md).
#include "eval/case_run.hpp"
#include "eval/options.hpp"
#include "eval/results.hpp"

#include "policy/snapshot.hpp"
#include "policy/streams.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace crossroads::eval {

// The rv-XXX/scenario.sumocfg of `rate`. InputError (naming the missing folder and listing the
// rates the pack has) when there is none.
std::filesystem::path rate_config(const std::filesystem::path& pack, double rate);
// The rates a pack has (its rv-XXX folders with a scenario.sumocfg), ascending.
std::vector<double> pack_rates(const std::filesystem::path& pack);

// Checks everything a sweep needs before any simulation starts: the pack's net loads, it has a
// controllable junction, every rate folder exists, every policy can be built (weights files
// loaded and matched). Throws InputError / UsageError; returns the controlled junction ids.
std::vector<std::string> check_inputs(const EvalConfig& config);

// Runs one case in this process (libsumo: one simulation per process at a time).
Results run_case(const EvalConfig& config, const CaseSpec& spec, const StepHook& hook = {});

// The SUMO options every run adds to the pack's scenario.sumocfg (seed, --scale, junction
// collision checks), shared with the plain-stepping benchmark so that both run the same thing.
std::vector<std::string> sumo_options(const EvalConfig& config, const CaseSpec& spec);

// Benchmark baseline (bench/eval.sh): the same scenario stepped through libsumo with nothing
// read or commanded. Returns vehicle-steps and the seconds of the step loop.
struct PlainRun {
    double vehicle_steps = 0;
    double loop_seconds = 0;
};
PlainRun run_plain(const EvalConfig& config, const CaseSpec& spec);

}  // namespace crossroads::eval
