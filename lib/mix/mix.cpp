#include "mix/mix.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/progress.hpp"
#include "core/ranges.hpp"
#include "core/scenario.hpp"
#include "counts/counts.hpp"
#include "mix/routes.hpp"
#include "mix/shares.hpp"
#include "mix/vtypes.hpp"
#include "sumo/config.hpp"
#include "sumo/tools.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

namespace crossroads::mix {
namespace fs = std::filesystem;

std::vector<int> rate_percents(const std::vector<double>& rates) {
    if (rates.empty()) throw UsageError("--rv-rates: give at least one rate, e.g. 0,0.05,0.1");
    std::vector<int> out;
    std::set<int> seen;
    for (double r : rates) {
        if (!std::isfinite(r) || r < 0 || r > 1)
            throw UsageError("--rv-rates: " + std::to_string(r) + " is not a share between 0 and 1");
        double scaled = r * 100;
        int percent = static_cast<int>(std::lround(scaled));
        if (std::fabs(scaled - percent) > 1e-6)
            throw UsageError("--rv-rates: " + std::to_string(r) +
                             " is not a whole percent (the packs are rv-000 ... rv-100)");
        if (!seen.insert(percent).second) throw UsageError("--rv-rates: " + std::to_string(r) + " is given twice");
        out.push_back(percent);
    }
    return out;
}

namespace {
// The count interval a departure belongs to: the last interval starting at or before it
// (departures before the first interval belong to the first).
std::size_t interval_of(const std::vector<counts::Interval>& intervals, double depart) {
    auto it = std::upper_bound(intervals.begin(), intervals.end(), depart,
                               [](double t, const counts::Interval& i) { return t < i.begin; });
    return it == intervals.begin() ? 0 : static_cast<std::size_t>(it - intervals.begin() - 1);
}

// Groups: one per (route, count interval) that has vehicles. The interval is the one the
// vehicle was fitted for: the one its departure lies in (demand::Vehicle). Returns each
// vehicle's group; `groups` gets their number.
std::vector<std::size_t> route_interval_groups(const FittedRoutes& routes,
                                               const std::vector<counts::Interval>& intervals, std::size_t& groups) {
    std::map<std::pair<std::string, std::size_t>, std::size_t> group_index;
    std::vector<std::size_t> group_of;
    group_of.reserve(routes.vehicles().size());
    for (const auto& v : routes.vehicles()) {
        auto key = std::make_pair(v.route, interval_of(intervals, v.depart));
        auto [it, added] = group_index.emplace(key, group_index.size());
        group_of.push_back(it->second);
    }
    groups = group_index.size();
    return group_of;
}

// DIR/mix.json: the seed, the groups, the two vTypes and every rate written.
void write_mix_json(const MixConfig& config, const ScenarioPaths& pack, const VehicleType& hv, const VehicleType& rv,
                    const MixResult& result) {
    nlohmann::ordered_json j;
    j["seed"] = config.seed;
    j["route_intervals"] = result.groups;
    j["interval_source"] = pack.counts().filename().string();
    for (const auto* type : {&hv, &rv}) {
        nlohmann::ordered_json t;
        for (const auto& [n, v] : type->attributes) t[n] = v;
        j["vtypes"][type->id] = t;
    }
    for (const auto& s : result.rates)
        j["rates"].push_back({{"rate", s.percent / 100.0},
                              {"dir", s.dir.filename().string()},
                              {"vehicles", s.vehicles},
                              {"rvs", s.rvs}});
    write_file_atomic(pack.dir / "mix.json", j.dump(2) + "\n");
}
}  // namespace

MixResult run(const MixConfig& config) {
    // Options first: nothing is read or written when they are wrong.
    auto percents = rate_percents(config.rates);
    // Signed, so that -1 is refused rather than read as 18446744073709551615.
    check_range("--seed", config.seed, 0, kMaxSeed);
    VehicleType hv = default_hv();
    VehicleType rv = default_rv();
    for (const auto& p : config.hv_params) set_param(hv, p, "--hv-param");
    for (const auto& p : config.rv_params) set_param(rv, p, "--rv-param");

    ScenarioPaths pack{config.scenario};
    if (config.scenario.empty() || !fs::is_directory(config.scenario))
        throw UsageError("--scenario " + config.scenario.string() + ": no such scenario directory");
    for (const auto& required : {pack.net(), pack.routes(), pack.counts()})
        if (!fs::is_regular_file(required))
            throw InputError(required.string(), "missing from the scenario pack (run reconstruct first)");

    auto routes = FittedRoutes::read(pack.routes());
    auto intervals = counts::read_counts(pack.counts()).intervals();
    if (intervals.empty()) throw InputError(pack.counts().string(), "no count intervals");

    MixResult result;
    const std::vector<std::size_t> group_of = route_interval_groups(routes, intervals, result.groups);

    sumo::SimulationConfig sim;
    sim.net_file = pack.net();
    if (fs::is_regular_file(pack.tls())) sim.additional_files = {pack.tls()};
    sim.relative_root = pack.dir;
    sim.seed = static_cast<long>(config.seed);
    // Start at the first count interval: simulating the empty hours before it costs time.
    double first_depart = routes.vehicles().front().depart;
    for (const auto& v : routes.vehicles()) first_depart = std::min(first_depart, v.depart);
    sim.begin = std::min(intervals.front().begin, std::floor(first_depart));

    // Every rate directory is claimed before any is written: one that is not a previous mix
    // output (or is being written by another run) stops the command before it changed anything.
    std::vector<std::unique_ptr<OutputClaim>> claims;
    for (int percent : percents)
        claims.push_back(std::make_unique<OutputClaim>(
            pack.rate_dir(percent / 100.0), "mix", std::vector<fs::path>{pack.net(), pack.routes(), pack.counts()}));
    std::vector<std::unique_ptr<StagingDir>> staged;
    Progress progress("mix", static_cast<double>(percents.size()));
    for (std::size_t r = 0; r < percents.size(); ++r) {
        int percent = percents[r];
        auto is_rv = choose_rvs(group_of, result.groups, percent, config.seed);
        auto target = pack.rate_dir(percent / 100.0);
        auto stage = std::make_unique<StagingDir>(*claims[r]);
        write_file_atomic(*stage / ScenarioPaths::flows_file(), routes.typed_xml(hv, rv, is_rv));
        sim.route_files = {stage->path() / ScenarioPaths::flows_file()};
        sumo::write_sumocfg(sim, *stage / ScenarioPaths::config_file());
        RateSummary summary{percent, target, static_cast<long>(is_rv.size()),
                            static_cast<long>(std::count(is_rv.begin(), is_rv.end(), true))};
        result.rates.push_back(summary);
        staged.push_back(std::move(stage));
        progress.update(static_cast<double>(r + 1), target.filename().string());
    }
    for (auto& stage : staged) stage->commit();
    progress.finish();

    write_mix_json(config, pack, hv, rv, result);
    return result;
}

}  // namespace crossroads::mix
