// eval: the policy runner. Options into EvalConfig, one call to eval::run, errors to exit codes.
#include "eval/eval.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "eval/options.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
    crossroads::handle_interrupts();  // first, before any thread exists
    using namespace crossroads;
    eval::EvalConfig config;
    std::string policies, rates, mechanism = "on", blackout, drop, notl = "allway";
    std::vector<std::string> merge;
    CLI::App app{
        "eval: evaluates traffic-light, no-light and robot-vehicle policies on a scenario pack "
        "(policy-runner.md). Exit codes: 0 ok, 1 internal, 2 usage, 3 input, 4 SUMO failed."};
    app.add_option("--scenario", config.scenario, "the scenario pack (networks/NAME)");
    app.add_option("--policy", policies, "tl, notl, go, queue, mlp:FILE or torch:FILE.pt; a comma list sweeps");
    app.add_option("--rv-rate", rates, "RV rate(s) in [0, 1]: 0.5, a list 0.2,0.6,1 or a range 0.2:1:0.1");
    app.add_option("--steps", config.steps, "measured steps (1 s each)")->capture_default_str();
    app.add_option("--warmup", config.warmup, "steps before measuring")->capture_default_str();
    app.add_option("--seeds", config.seeds, "number of SUMO seeds (seed, seed+1, ...)")->capture_default_str();
    app.add_option("--seed", config.seed, "the first SUMO seed")->capture_default_str();
    app.add_option("--obs", config.obs, "observation: truth or v2v")->capture_default_str();
    app.add_option("--v2v", config.v2v, "V2V model: long (one hop, 150 m) or short (3 hops of 50 m)")
        ->capture_default_str();
    app.add_option("--per", config.per, "V2V packet error rate per hop")->capture_default_str();
    app.add_option("--notl", notl,
                   "how the lights are off for notl, RV policies and blackouts: allway (every vehicle stops at the "
                   "line, then right of way), priority (SUMO's off program) or all-green (the paper's code)")
        ->capture_default_str();
    app.add_option("--blackout-at", blackout, "signals run until step T, then off and RV control takes over");
    app.add_option("--rv-drop", drop, "A:B@T: at step T the RV share drops from A to B");
    app.add_option("--mechanism", mechanism, "conflict-resolution mechanism: on or off")->capture_default_str();
    app.add_flag("--control-right", config.control_right, "control right turns too (12 streams)");
    app.add_option("--conflicts", config.conflicts, "conflict sets: paper or net")->capture_default_str();
    app.add_option("--zone", config.zone, "control zone length before the stop line, m")->capture_default_str();
    app.add_option("--junctions", config.junctions,
                   "controlled junctions: signals (the signalised controllable ones; all when none is), all, or id,id")
        ->capture_default_str();
    app.add_option("--demand-scale", config.demand_scale, "multiply the pack's flows (SUMO --scale)")
        ->capture_default_str();
    app.add_option("-j,--jobs", config.jobs, "parallel processes for a sweep")->capture_default_str();
    app.add_option("-o,--out", config.out, "output directory (results.csv, series.csv, summary.json, report.html)");
    app.add_option("--emit-jobs", config.emit_jobs, "write the sweep as one command line per run into FILE");
    app.add_option("--bench", config.bench,
                   "plain or runner: time one run's step loop, print it, write nothing (bench/eval.sh)");
    app.add_option("--merge", merge, "join these output directories into --out")->expected(1, -1);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : static_cast<int>(ExitCode::usage);
    }
    try {
        std::error_code ec;
        config.self = std::filesystem::read_symlink("/proc/self/exe", ec);
        for (const auto& m : merge) config.merge.emplace_back(m);
        if (config.merge.empty()) {
            if (config.scenario.empty()) throw UsageError("--scenario DIR is required");
            if (policies.empty()) throw UsageError("--policy is required (tl, notl, go, queue or mlp:FILE)");
            if (rates.empty()) throw UsageError("--rv-rate is required");
            for (const auto& p : crossroads::split(policies, ',')) config.policies.push_back(crossroads::trim(p));
            config.rv_rates = eval::parse_rates(rates);
            if (mechanism != "on" && mechanism != "off")
                throw UsageError("--mechanism: expected on or off, got '" + mechanism + "'");
            config.mechanism = mechanism == "on";
            config.notl = eval::parse_lights_off(notl);
            if (!blackout.empty()) {
                auto t = crossroads::parse_integer(blackout);
                if (!t) throw UsageError("--blackout-at: expected a step number, got '" + blackout + "'");
                config.blackout_at = static_cast<int>(*t);
            }
            if (!drop.empty()) config.rv_drop = eval::parse_rv_drop(drop);
        }
        eval::run(config);
    } catch (const std::exception& e) {
        return crossroads::report_failure("eval", e);
    }
    return 0;
}
