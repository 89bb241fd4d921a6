#include "eval/options.hpp"

#include "core/errors.hpp"
#include "core/ranges.hpp"
#include "core/text.hpp"
#include "format/csv.hpp"

#include <cmath>

namespace crossroads::eval {

int rate_percent(double rate) {
    return static_cast<int>(std::lround(rate * 100));
}

std::string CaseSpec::label() const {
    std::string name;
    for (char c : policy) name += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
    if (name.size() > 40) name = name.substr(name.size() - 40);  // mlp:/long/path/w.json -> its tail
    char tail[64];
    std::snprintf(tail, sizeof tail, "-rv%03d-s%ld", rate_percent(rv_rate), seed);
    return name + tail;
}

std::vector<CaseSpec> expand_cases(const EvalConfig& config) {
    std::vector<CaseSpec> cases;
    for (const auto& policy : config.policies)
        for (double rate : config.rv_rates)
            for (int k = 0; k < config.seeds; ++k) cases.push_back({policy, rate, config.seed + k});
    return cases;
}

namespace {

double parse_share(const std::string& text, const std::string& option) {
    auto value = parse_double(text);
    if (!value || *value < 0 || *value > 1)
        throw UsageError(option + ": '" + text + "' is not a share between 0 and 1");
    return *value;
}

// The same case twice would be run twice and reported as two samples (spread 0, sums doubled).
void refuse_repeats(const EvalConfig& c) {
    for (size_t i = 0; i < c.policies.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (c.policies[i] == c.policies[j]) throw UsageError("--policy: '" + c.policies[i] + "' is given twice");
    for (size_t i = 0; i < c.rv_rates.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (rate_percent(c.rv_rates[i]) == rate_percent(c.rv_rates[j]))
                throw UsageError("--rv-rate: " + format::csv_number(c.rv_rates[i], 4) + " is given twice (as " +
                                 format::csv_number(c.rv_rates[j], 4) + " too)");
}

}  // namespace

std::vector<double> parse_rates(const std::string& text, const std::string& option) {
    std::vector<double> rates;
    for (const auto& part : split(text, ',')) {
        auto item = trim(part);
        if (item.empty()) throw UsageError(option + ": empty entry in '" + text + "'");
        auto range = split(item, ':');
        if (range.size() == 3) {
            double start = parse_share(range[0], option), stop = parse_share(range[1], option);
            auto step = parse_double(range[2]);
            if (!step || *step <= 0) throw UsageError(option + ": bad step in '" + item + "'");
            // Whole percents, so that 0.1 steps do not drift past the last folder.
            for (int p = rate_percent(start); p <= rate_percent(stop); p += std::max(1, rate_percent(*step)))
                rates.push_back(p / 100.0);
        } else if (range.size() == 1) {
            rates.push_back(parse_share(item, option));
        } else {
            throw UsageError(option + ": '" + item + "' is neither a rate nor start:stop:step");
        }
    }
    return rates;
}

std::vector<std::string> parse_policies(const std::string& text) {
    // A comma starts a new policy only where a policy's name follows it, so that the file of
    // mlp:FILE or torch:FILE may hold commas of its own.
    auto starts_policy = [](const std::string& item) {
        for (const char* name : {"tl", "notl", "go", "queue"})
            if (item == name) return true;
        return item.rfind("mlp:", 0) == 0 || item.rfind("torch:", 0) == 0;
    };
    std::vector<std::string> policies;
    for (const auto& part : split(text, ',')) {
        std::string item = trim(part);
        if (policies.empty() || starts_policy(item) ||
            !(policies.back().rfind("mlp:", 0) == 0 || policies.back().rfind("torch:", 0) == 0))
            policies.push_back(item);
        else
            policies.back() += "," + part;
    }
    return policies;
}

RvDrop parse_rv_drop(const std::string& text) {
    auto at = text.find('@');
    auto colon = text.find(':');
    if (at == std::string::npos || colon == std::string::npos || colon > at)
        throw UsageError("--rv-drop: expected A:B@T (for instance 0.5:0.2@100), got '" + text + "'");
    RvDrop drop;
    drop.from = parse_share(text.substr(0, colon), "--rv-drop");
    drop.to = parse_share(text.substr(colon + 1, at - colon - 1), "--rv-drop");
    auto step = parse_integer(text.substr(at + 1));
    if (!step || *step < 0)
        throw UsageError("--rv-drop: the step after '@' must be a whole number, got '" + text + "'");
    drop.at_step = static_cast<int>(*step);
    if (drop.to > drop.from) throw UsageError("--rv-drop: the share can only drop (A >= B), got '" + text + "'");
    return drop;
}

void validate(const EvalConfig& c) {
    if (c.policies.empty()) throw UsageError("--policy: at least one policy is needed");
    if (c.rv_rates.empty()) throw UsageError("--rv-rate: at least one rate is needed");
    check_range("--steps", static_cast<long long>(c.steps), 1, 86400);
    check_range("--warmup", static_cast<long long>(c.warmup), 0, 86400);
    check_range("--seeds", static_cast<long long>(c.seeds), 1, 1000);
    check_range("--seed", static_cast<long long>(c.seed), 0, kMaxSeed - c.seeds + 1);
    check_range("--jobs", static_cast<long long>(c.jobs), 1, 64);
    check_range("--per", c.per, 0, 1);
    check_range("--zone", c.zone, 1, 1000);
    // SUMO --scale multiplies every vehicle: ten times a counted day is already far past capacity.
    check_range("--demand-scale", c.demand_scale, 0.01, 10);
    refuse_repeats(c);
    if (c.obs != "truth" && c.obs != "v2v") throw UsageError("--obs: expected truth or v2v, got '" + c.obs + "'");
    if (c.v2v != "long" && c.v2v != "short") throw UsageError("--v2v: expected long or short, got '" + c.v2v + "'");
    if (c.conflicts != "paper" && c.conflicts != "net")
        throw UsageError("--conflicts: expected paper or net, got '" + c.conflicts + "'");
    if (trim(c.junctions).empty()) throw UsageError("--junctions: expected signals, all or a list of junction ids");
    if (c.blackout_at && (*c.blackout_at < 0 || *c.blackout_at > c.warmup + c.steps))
        throw UsageError("--blackout-at must be a step within the run (0.." + std::to_string(c.warmup + c.steps) + ")");
    if (c.rv_drop && c.rv_drop->at_step > c.warmup + c.steps)
        throw UsageError("--rv-drop: step " + std::to_string(c.rv_drop->at_step) + " is after the end of the run");
    for (const auto& p : c.policies) {
        bool known = p == "tl" || p == "notl" || p == "go" || p == "queue" || p.rfind("mlp:", 0) == 0 ||
                     p.rfind("torch:", 0) == 0;
        if (!known)
            throw UsageError("--policy: unknown policy '" + p +
                             "' (expected tl, notl, go, queue, mlp:FILE or torch:FILE)");
        if (p == "mlp:") throw UsageError("--policy: mlp needs a weights file, as mlp:FILE");
    }
    if (c.blackout_at)
        for (const auto& p : c.policies)
            if (p == "tl" || p == "notl")
                throw UsageError("--blackout-at: the policy (" + p +
                                 ") is the RV control that takes over after the blackout; use go, queue or mlp:FILE");
    if (c.rv_drop)
        for (double r : c.rv_rates)
            if (rate_percent(r) != rate_percent(c.rv_drop->from))
                throw UsageError("--rv-drop: the share drops from " + format::csv_number(c.rv_drop->from, 4) +
                                 ", so --rv-rate must be that rate (got " + format::csv_number(r, 4) + ")");
    if (!c.bench.empty()) {
        if (c.bench != "plain" && c.bench != "runner") throw UsageError("--bench: expected plain or runner");
        if (c.policies.size() != 1 || c.rv_rates.size() != 1 || c.seeds != 1)
            throw UsageError("--bench times one run: one policy, one rate, one seed");
        return;
    }
    if (c.out.empty() && c.emit_jobs.empty()) throw UsageError("--out DIR is required");
}

}  // namespace crossroads::eval
