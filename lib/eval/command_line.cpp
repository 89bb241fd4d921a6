#include "eval/command_line.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"

#include <CLI/CLI.hpp>

#include <functional>

namespace crossroads::eval {

namespace {

// One option: how it is defined on the parser, and the arguments that give a child process
// the same value (none for an option that belongs to the parent alone, like --jobs).
struct OptionDefinition {
    std::function<void(CLI::App&, EvalConfig&)> define;
    std::function<std::vector<std::string>(const EvalConfig&)> write;
};

using Arguments = std::vector<std::string>;

// "-j,--jobs" -> "--jobs": children get the long name.
std::string long_name(const std::string& names) {
    return names.substr(names.rfind(',') + 1);
}

std::string text(const std::string& value) {
    return value;
}
std::string text(const std::filesystem::path& value) {
    return value.string();
}
std::string text(int value) {
    return std::to_string(value);
}
std::string text(long value) {
    return std::to_string(value);
}
std::string text(double value) {
    return format_exact(value);
}

// An option bound to a field CLI11 converts itself (numbers, words, paths).
template <typename T>
OptionDefinition field(std::string names, std::string help, T EvalConfig::*member, bool passed_on = true) {
    return {[=](CLI::App& app, EvalConfig& c) { app.add_option(names, c.*member, help)->capture_default_str(); },
            [=](const EvalConfig& c) {
                return passed_on ? Arguments{long_name(names), text(c.*member)} : Arguments{};
            }};
}

// An option whose text goes through one of the runner's own parsers; `write` gives the text
// back for a child, or nothing when the value is unset.
OptionDefinition parsed(std::string names, std::string help, std::string shown_default,
                        std::function<void(EvalConfig&, const std::string&)> read,
                        std::function<std::optional<std::string>(const EvalConfig&)> write) {
    return {[=](CLI::App& app, EvalConfig& c) {
                auto* option = app.add_option_function<std::string>(
                    names, [&c, read](const std::string& v) { read(c, v); }, help);
                if (!shown_default.empty()) option->default_str(shown_default);
            },
            [=](const EvalConfig& c) {
                auto value = write ? write(c) : std::nullopt;
                return value ? Arguments{long_name(names), *value} : Arguments{};
            }};
}

std::string join_rates(const std::vector<double>& rates) {
    std::vector<std::string> items;
    for (double r : rates) items.push_back(format_exact(r));
    return join(items, ",");
}

std::string rv_drop_text(const RvDrop& d) {
    return format_exact(d.from) + ":" + format_exact(d.to) + "@" + std::to_string(d.at_step);
}

const std::vector<OptionDefinition>& definitions() {
    static const std::vector<OptionDefinition> all{
        field("--scenario", "the scenario pack (networks/NAME)", &EvalConfig::scenario),
        parsed(
            "--policy", "tl, notl, go, queue, mlp:FILE or torch:FILE.pt; a comma list sweeps", "",
            [](EvalConfig& c, const std::string& v) { c.policies = parse_policies(v); },
            [](const EvalConfig& c) { return std::optional<std::string>(join(c.policies, ",")); }),
        parsed(
            "--rv-rate", "RV rate(s) in [0, 1]: 0.5, a list 0.2,0.6,1 or a range 0.2:1:0.1", "",
            [](EvalConfig& c, const std::string& v) { c.rv_rates = parse_rates(v); },
            [](const EvalConfig& c) { return std::optional<std::string>(join_rates(c.rv_rates)); }),
        field("--steps", "measured steps (1 s each)", &EvalConfig::steps),
        field("--warmup", "steps before measuring", &EvalConfig::warmup),
        field("--seeds", "number of SUMO seeds (seed, seed+1, ...)", &EvalConfig::seeds),
        field("--seed", "the first SUMO seed", &EvalConfig::seed),
        field("--obs", "observation: truth or v2v", &EvalConfig::obs),
        field("--v2v", "V2V model: long (one hop, 150 m) or short (3 hops of 50 m)", &EvalConfig::v2v),
        field("--per", "V2V packet error rate per hop", &EvalConfig::per),
        parsed(
            "--notl",
            "how the lights are off for notl, RV policies and blackouts: allway (every vehicle stops at the "
            "line, then right of way), priority (SUMO's off program) or all-green (the paper's code)",
            lights_off_name(LightsOff::allway),
            [](EvalConfig& c, const std::string& v) { c.notl = parse_lights_off(v); },
            [](const EvalConfig& c) { return std::optional<std::string>(lights_off_name(c.notl)); }),
        parsed(
            "--blackout-at", "signals run until step T, then off and RV control takes over", "",
            [](EvalConfig& c, const std::string& v) {
                auto t = parse_integer(v);
                if (!t) throw UsageError("--blackout-at: expected a step number, got '" + v + "'");
                c.blackout_at = static_cast<int>(*t);
            },
            [](const EvalConfig& c) {
                return c.blackout_at ? std::optional<std::string>(std::to_string(*c.blackout_at)) : std::nullopt;
            }),
        parsed(
            "--rv-drop", "A:B@T: at step T the RV share drops from A to B", "",
            [](EvalConfig& c, const std::string& v) { c.rv_drop = parse_rv_drop(v); },
            [](const EvalConfig& c) {
                return c.rv_drop ? std::optional<std::string>(rv_drop_text(*c.rv_drop)) : std::nullopt;
            }),
        parsed(
            "--mechanism", "conflict-resolution mechanism: on or off", "on",
            [](EvalConfig& c, const std::string& v) {
                if (v != "on" && v != "off") throw UsageError("--mechanism: expected on or off, got '" + v + "'");
                c.mechanism = v == "on";
            },
            [](const EvalConfig& c) { return std::optional<std::string>(c.mechanism ? "on" : "off"); }),
        {[](CLI::App& app, EvalConfig& c) {
             app.add_flag("--control-right", c.control_right, "control right turns too (12 streams)");
         },
         [](const EvalConfig& c) { return c.control_right ? Arguments{"--control-right"} : Arguments{}; }},
        field("--conflicts", "conflict sets: paper or net", &EvalConfig::conflicts),
        field("--zone", "control zone length before the stop line, m", &EvalConfig::zone),
        field("--junctions",
              "controlled junctions: signals (the signalised controllable ones; all when none is), all, or id,id",
              &EvalConfig::junctions),
        field("--demand-scale", "multiply the pack's flows (SUMO --scale)", &EvalConfig::demand_scale),
        field("-j,--jobs", "parallel processes for a sweep", &EvalConfig::jobs, false),
        field("-o,--out", "output directory (results.csv, series.csv, summary.json, report.html)", &EvalConfig::out),
        field("--emit-jobs", "write the sweep as one command line per run into FILE", &EvalConfig::emit_jobs, false),
        field("--bench", "plain or runner: time one run's step loop, print it, write nothing (bench/eval.sh)",
              &EvalConfig::bench, false),
        {[](CLI::App& app, EvalConfig& c) {
             app.add_option_function<std::vector<std::string>>(
                    "--merge", [&c](const std::vector<std::string>& dirs) { c.merge.assign(dirs.begin(), dirs.end()); },
                    "join these output directories into --out")
                 ->expected(1, -1);
         },
         [](const EvalConfig&) { return Arguments{}; }},
    };
    return all;
}

}  // namespace

void define_options(CLI::App& app, EvalConfig& config) {
    for (const auto& option : definitions()) option.define(app, config);
}

void require_run_options(const EvalConfig& config) {
    if (!config.merge.empty()) return;
    if (config.scenario.empty()) throw UsageError("--scenario DIR is required");
    if (config.policies.empty()) throw UsageError("--policy is required (tl, notl, go, queue or mlp:FILE)");
    if (config.rv_rates.empty()) throw UsageError("--rv-rate is required");
}

std::vector<std::string> case_arguments(const EvalConfig& config, const CaseSpec& spec,
                                        const std::filesystem::path& out) {
    EvalConfig one = config;
    one.policies = {spec.policy};
    one.rv_rates = {spec.rv_rate};
    one.seed = spec.seed;
    one.seeds = 1;
    one.out = out;
    Arguments arguments;
    for (const auto& option : definitions())
        for (auto& a : option.write(one)) arguments.push_back(std::move(a));
    return arguments;
}

}  // namespace crossroads::eval
