#pragma once
// The runner's configuration: what `eval` was asked to do, parsed from the command line into
// one struct (tools/eval.cpp), and the cases (policy, RV rate, seed) a sweep expands into.
#include "eval/lights_off.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace crossroads::eval {

// --rv-drop A:B@T: at step T the RV share drops from A to B.
struct RvDrop {
    double from = 0;
    double to = 0;
    int at_step = 0;
    bool operator==(const RvDrop&) const = default;
};

struct EvalConfig {
    std::filesystem::path scenario;      // the pack (networks/<name>)
    std::vector<std::string> policies;   // tl, notl, go, queue, mlp:FILE
    std::vector<double> rv_rates;        // each picks the pack's rv-XXX folder
    int steps = 1000;                    // measured steps (1 s each) after the warm-up
    int warmup = 0;                      // steps before measuring
    int seeds = 1;                       // SUMO seeds seed, seed+1, ...
    long seed = 42;                      // the first seed
    std::string obs = "truth";           // truth | v2v
    std::string v2v = "long";            // long | short (with --obs v2v)
    double per = 0;                      // packet error rate of the V2V model
    LightsOff notl = LightsOff::allway;  // how the lights are off (notl, RV runs, blackouts)
    std::optional<int> blackout_at;      // tl until this step, then off + RV control
    std::optional<RvDrop> rv_drop;
    bool mechanism = true;                     // conflict-resolution mechanism (paper 3.3)
    bool control_right = false;                // control all 12 streams
    std::string conflicts = "paper";           // paper | net
    double zone = 30;                          // control zone length, m
    std::string junctions = "signals";         // signals | all | id,id,...: which junctions are controlled
    double demand_scale = 1;                   // SUMO --scale
    int jobs = 1;                              // parallel processes for a sweep
    std::filesystem::path out;                 // output directory
    std::filesystem::path emit_jobs;           // write the sweep as command lines instead
    std::vector<std::filesystem::path> merge;  // join these output directories into `out`
    std::filesystem::path self;                // this program (for the child processes)
    std::string bench;                         // plain | runner: one timed run, no outputs (bench/eval.sh)
    // Every field compared, so that a test can check a command line round trip (command_line.hpp).
    bool operator==(const EvalConfig&) const = default;
};

// One run: a policy at an RV rate with a seed.
struct CaseSpec {
    std::string policy;
    double rv_rate = 0;
    long seed = 42;
    // A short, file-name-safe label such as "go-rv100-s42".
    std::string label() const;
};

// The sweep: every policy x rate x seed, in that nesting order.
std::vector<CaseSpec> expand_cases(const EvalConfig& config);

// "0.2,0.3" -> {0.2, 0.3}; a range "0.2:1:0.1" (start:stop:step, inclusive) is allowed too.
// Throws UsageError naming `option` on a bad value or a rate outside [0, 1].
std::vector<double> parse_rates(const std::string& text, const std::string& option = "--rv-rate");
// "tl,go,mlp:w.json" -> {tl, go, mlp:w.json}. A comma that no policy name follows belongs to
// the file of the mlp: or torch: policy before it ("mlp:runs/a,b/w.json" is one policy).
std::vector<std::string> parse_policies(const std::string& text);
// "0.5:0.2@300" -> {0.5, 0.2, 300}. Throws UsageError.
RvDrop parse_rv_drop(const std::string& text);
// Checks combinations and values (policies known, shares in range, ...). Throws UsageError.
void validate(const EvalConfig& config);

// Percent of a rate as the pack folders spell it (0.5 -> 50).
int rate_percent(double rate);

}  // namespace crossroads::eval
