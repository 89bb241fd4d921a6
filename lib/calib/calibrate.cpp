#include "calib/calibrate.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/scenario.hpp"
#include "core/text.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

namespace crossroads::calib {
namespace fs = std::filesystem;

namespace {
// Indices into `movements` of the counted movements a route's edge list carries.
std::vector<size_t> carried(const std::vector<std::string>& edges, const std::vector<geh::CountedMovement>& movements) {
    std::vector<size_t> out;
    for (size_t m = 0; m < movements.size(); ++m) {
        const auto& mv = movements[m];
        for (size_t a = 0; a < edges.size(); ++a) {
            if (edges[a] != mv.from_edge) continue;
            size_t last = std::min(edges.size() - 1, a + 1 + static_cast<size_t>(mv.max_edges_between));
            bool found = false;
            for (size_t b = a + 1; b <= last && !found; ++b) found = edges[b] == mv.to_edge;
            if (found) {
                out.push_back(m);
                break;
            }
        }
    }
    return out;
}
}  // namespace

namespace {
using Interval = counts::Interval;

// (movement index, interval) -> the logs of the correction ratios (observed + 1) / (simulated
// + 1); several sites may count the same edge pair, each gives its own ratio. `intervals` gets
// every interval compared.
std::map<std::pair<size_t, Interval>, std::vector<double>> log_ratios(
    const std::vector<geh::ComparisonRow>& rows, const std::vector<geh::CountedMovement>& movements,
    std::set<Interval>& intervals) {
    std::map<std::pair<std::string, std::string>, size_t> movement_index;
    for (size_t m = 0; m < movements.size(); ++m) movement_index[{movements[m].from_edge, movements[m].to_edge}] = m;
    std::map<std::pair<size_t, Interval>, std::vector<double>> out;
    for (const auto& r : rows) {
        if (r.whole_period) continue;
        auto it = movement_index.find({r.from_edge, r.to_edge});
        if (it == movement_index.end()) continue;
        intervals.insert({r.begin, r.end});
        out[{it->second, {r.begin, r.end}}].push_back(std::log((r.observed + 1.0) / (r.simulated + 1.0)));
    }
    return out;
}

// Vehicles (indices) by interval and route, for the vehicles departing in one of `intervals`;
// `in_period` marks them.
std::map<Interval, std::map<std::string, std::vector<size_t>>> group_vehicles(const demand::RouteFile& routes,
                                                                              const std::set<Interval>& intervals,
                                                                              std::vector<bool>& in_period) {
    std::map<Interval, std::map<std::string, std::vector<size_t>>> groups;
    in_period.assign(routes.vehicles.size(), false);
    for (size_t v = 0; v < routes.vehicles.size(); ++v) {
        const auto& veh = routes.vehicles[v];
        for (const auto& i : intervals)
            if (veh.depart >= i.begin && veh.depart < i.end) {
                groups[i][veh.route].push_back(v);
                in_period[v] = true;
                break;
            }
    }
    return groups;
}

// `want` vehicles of a route-interval group: an even pick of its own when fewer, else all of them
// and copies of its first one departing evenly inside the interval.
void resample(const demand::RouteFile& routes, const std::vector<size_t>& vehicles, long want, const Interval& interval,
              int round, std::vector<demand::Vehicle>& out) {
    long have = static_cast<long>(vehicles.size());
    if (want <= have) {
        // Keep `want` vehicles spread evenly over the group's departures.
        for (long j = 0; j < want; ++j) {
            size_t pick = static_cast<size_t>((static_cast<double>(j) + 0.5) * have / want);
            out.push_back(routes.vehicles[vehicles[pick]]);
        }
        return;
    }
    for (size_t idx : vehicles) out.push_back(routes.vehicles[idx]);
    long extra = want - have;
    for (long j = 0; j < extra; ++j) {
        auto v = routes.vehicles[vehicles.front()];
        v.id += ".c" + std::to_string(round) + "." + std::to_string(j);
        v.depart = interval.begin +
                   (static_cast<double>(j) + 0.5) * (interval.end - interval.begin) / static_cast<double>(extra);
        out.push_back(std::move(v));
    }
}
}  // namespace

demand::RouteFile correct_routes(const demand::RouteFile& routes, const std::vector<geh::ComparisonRow>& rows,
                                 const std::vector<geh::CountedMovement>& movements, double max_step, int round,
                                 const std::unordered_set<std::string>* inserted, bool allow_growth) {
    std::set<Interval> intervals;
    const auto log_ratio = log_ratios(rows, movements, intervals);
    std::map<std::string, std::vector<size_t>> route_movements;
    for (const auto& route : routes.routes) route_movements[route.id] = carried(route.edges, movements);
    std::vector<bool> in_period;
    const auto groups = group_vehicles(routes, intervals, in_period);

    const double limit = std::log(std::max(1.0, max_step));
    const double period_end = intervals.empty() ? 0 : intervals.rbegin()->end;
    // The factor of one route-interval: the geometric mean of its movements' ratios, limited.
    auto factor_of = [&](const std::string& route, const std::vector<size_t>& vehicles, const Interval& interval) {
        double sum = 0;
        int n = 0;
        for (size_t m : route_movements[route]) {
            auto it = log_ratio.find({m, interval});
            if (it == log_ratio.end()) continue;
            for (double l : it->second) {
                sum += l;
                ++n;
            }
        }
        double factor = n > 0 ? std::exp(std::clamp(sum / n, -limit, limit)) : 1.0;
        if (!allow_growth) factor = std::min(factor, 1.0);
        if (inserted && factor > 1.0)
            for (size_t idx : vehicles)
                // (one that departs in the last minute may just not have had its turn)
                if (routes.vehicles[idx].depart < period_end - 60 && !inserted->count(routes.vehicles[idx].id))
                    return 1.0;  // saturated entry
        return factor;
    };
    demand::RouteFile out = routes;
    out.vehicles.clear();
    for (size_t v = 0; v < routes.vehicles.size(); ++v)
        if (!in_period[v]) out.vehicles.push_back(routes.vehicles[v]);
    for (const auto& [interval, by_route] : groups) {
        // Target (real) vehicles per route, then whole vehicles by largest remainder.
        std::vector<double> quotas;
        for (const auto& [route, vehicles] : by_route)
            quotas.push_back(static_cast<double>(vehicles.size()) * factor_of(route, vehicles, interval));
        std::vector<long> n = demand::largest_remainder(quotas);
        size_t k = 0;
        for (const auto& [route, vehicles] : by_route)
            resample(routes, vehicles, n[k++], interval, round, out.vehicles);
    }
    std::stable_sort(out.vehicles.begin(), out.vehicles.end(),
                     [](const auto& a, const auto& b) { return a.depart < b.depart; });
    return out;
}

bool routes_may_grow(const geh::RunStats& run) {
    return run.backlog == 0;
}

namespace {
bool better(const geh::Statistics& a, const geh::Statistics& b) {
    if (a.share_geh5 != b.share_geh5) return a.share_geh5 > b.share_geh5;
    return a.mean_geh < b.mean_geh;
}

nlohmann::json round_json(const RoundFigures& r) {
    nlohmann::json j = {{"round", r.round},
                        {"route_vehicles", r.route_vehicles},
                        {"share_geh_below_5", r.overall.share_geh5},
                        {"mean_geh", r.overall.mean_geh},
                        {"max_geh", r.overall.max_geh},
                        {"total_geh", r.overall.total_geh},
                        {"r_squared", r.overall.r_squared},
                        {"slope", r.overall.slope},
                        {"rmse", r.overall.rmse},
                        {"inserted", r.run.inserted},
                        {"backlog", r.run.backlog},
                        {"teleports", r.run.teleports},
                        {"passed", r.verdict.passed},
                        {"failures", r.verdict.failures}};
    for (const auto& [site, s] : r.per_intersection)
        j["per_intersection"][site] = {{"share_geh_below_5", s.share_geh5}, {"mean_geh", s.mean_geh}};
    return j;
}
}  // namespace

nlohmann::json calibration_entry(const CalibrationResult& result) {
    nlohmann::json j = {
        {"best_round", result.best_round}, {"passed", result.passed}, {"rounds", nlohmann::json::array()}};
    for (const auto& r : result.rounds) j["rounds"].push_back(round_json(r));
    return j;
}

namespace {
RoundFigures round_figures(int round, const geh::Report& report) {
    RoundFigures fig;
    fig.round = round;
    fig.overall = report.overall;
    fig.per_intersection = report.per_intersection;
    fig.run = report.runs.front();
    fig.route_vehicles = report.route_vehicles;
    fig.verdict = report.verdict;
    std::fprintf(stderr,
                 "calibrate: round %d: GEH < 5 for %.1f%%, mean GEH %.2f, total GEH %.2f, %.0f vehicles, %ld "
                 "never inserted, %ld teleports%s\n",
                 round, 100 * fig.overall.share_geh5, fig.overall.mean_geh, fig.overall.total_geh, fig.route_vehicles,
                 fig.run.backlog, fig.run.teleports, fig.verdict.passed ? " (passes)" : "");
    return fig;
}

// Every round in the manifest (created when the scenario has none), written to DIR.
void record_rounds(const CalibrateOptions& options, const CalibrationResult& result, const fs::path& original,
                   geh::Scenario& scenario) {
    nlohmann::json& manifest = scenario.manifest;
    if (manifest.is_null()) manifest = nlohmann::json::object();
    nlohmann::json& entry = manifest["calibration"] = calibration_entry(result);
    entry["max_step"] = options.max_step;
    entry["acceptance"] = {{"min_share_geh5", options.report.acceptance.min_share_geh5},
                           {"max_total_geh", options.report.acceptance.max_total_geh}};
    entry["routes_before"] = {{"file", original.filename().string()}, {"sha256", sha256_file(original.string())}};
    write_file_atomic(scenario.paths.manifest(), manifest.dump(2) + "\n");
}
}  // namespace

CalibrationResult calibrate(const CalibrateOptions& options) {
    if (options.rounds < 0) throw UsageError("--calibrate needs a number of rounds >= 0");
    geh::Scenario scenario = geh::load_scenario(options.report.scenario);
    return calibrate(options, scenario);
}

CalibrationResult calibrate(const CalibrateOptions& options, geh::Scenario& scenario) {
    if (options.rounds < 0) throw UsageError("--calibrate needs a number of rounds >= 0");
    const ScenarioPaths& paths = scenario.paths;
    fs::path original = paths.dir / "routes.uncalibrated.rou.xml";
    std::string original_text = read_file(paths.routes());
    if (!fs::exists(original)) write_file_atomic(original, original_text);

    CalibrationResult result;
    std::string best_text = original_text;
    demand::RouteFile best_routes = scenario.routes;
    auto counted = geh::counted_movements(scenario.net, scenario.movements, paths.movements().string());
    for (int round = 0; round <= options.rounds; ++round) {
        geh::GehReportConfig config = options.report;
        config.write_scenario_config = round == 0 && options.report.write_scenario_config;
        config.diagnose = false;  // the loop needs the figures only
        geh::Report report = geh::evaluate(config, scenario);
        RoundFigures fig = round_figures(round, report);
        if (result.rounds.empty() || better(fig.overall, result.rounds[result.best_round].overall)) {
            result.best_round = round;
            best_text = round == 0 ? original_text : read_file(paths.routes());
            result.best_report = report;
            best_routes = scenario.routes;
        }
        result.rounds.push_back(fig);
        if (fig.verdict.passed || round == options.rounds) break;
        scenario.routes = correct_routes(scenario.routes, report.rows, counted, options.max_step, round + 1,
                                         &report.inserted, routes_may_grow(fig.run));
        demand::round_departures(scenario.routes);  // what SUMO reads of the file written next
        demand::write_routes(paths.routes(), scenario.routes);
    }
    // Keep the best round's routes (a correction can make things worse where capacity binds).
    write_file_atomic(paths.routes(), best_text);
    scenario.routes = std::move(best_routes);
    result.passed = result.rounds[result.best_round].verdict.passed;
    record_rounds(options, result, original, scenario);
    return result;
}

}  // namespace crossroads::calib
