#pragma once
// The demand stage of reconstruct: candidate routes, the fit (or the jtrrouter baseline),
// whole vehicles, routes.rou.xml and fit.json.
#include "counts/counts.hpp"
#include "demand/candidates.hpp"
#include "demand/fit.hpp"
#include "demand/vehicles.hpp"
#include "movements/movements.hpp"
#include "net/network.hpp"
#include "sumo/xml.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace crossroads::demand {

enum class Router {
    fit,  // the de-duplicated fit (default)
    jtr,  // SUMO's jtrrouter with turn ratios from the counts: the baseline to compare with
};
const char* router_name(Router r);
const char* endpoints_name(Endpoints e);

struct DemandOptions {
    Router router = Router::fit;
    CandidateOptions candidates;
    FitOptions fit;
    Departures departures = Departures::uniform;
    long seed = 42;
    bool travel_time_shift = false;
    // The period (seconds since midnight); count intervals outside [begin, end) are ignored.
    std::optional<double> begin;
    std::optional<double> end;
    // <vType> elements written first in routes.rou.xml (reconstruct's calibrated default drivers).
    sumo::XmlElements vtypes;
};

struct DemandInputs {
    const net::Network& net;
    const movements::MovementTable& movements;
    const counts::Table& counts;
    const std::vector<sites::SiteJunction>& sites;
};

// Targets (movement rows x intervals, NaN where not counted) and the sorted intervals.
struct Targets {
    std::vector<counts::Interval> intervals;
    Eigen::MatrixXd counts;
};
// The figures of one demand (fit or jtr) against the counts.
struct DemandFigures {
    long vehicles = 0;
    double sum_counts = 0;
    double sum_entry_counts = 0;
    double minimum_vehicles = 0;
    double geh_share_below_5 = 0;  // of counted movement-intervals
    double geh_mean = 0;
    double geh_max = 0;
    size_t movement_intervals = 0;
};

struct DemandResult {
    DemandFigures figures;
    nlohmann::json summary;  // what fit.json holds
    RouteFile routes;
    CandidateSet candidates;
    Targets targets;
    FitProblem problem;    // router fit only
    FitSolution solution;  // the continuous flows before rounding (router fit only)
};

Targets targets_from_counts(const movements::MovementTable& table, const counts::Table& counts,
                            std::optional<double> begin = std::nullopt, std::optional<double> end = std::nullopt);

// The fewest vehicles the counts imply: what enters at the corridor's ends and side streets,
// plus on each link between two counted intersections, per interval, any excess of what
// arrives over what the upstream intersection sent (it must have entered in between).
struct MinimumVehicles {
    double entering = 0;  // sum of entry counts
    double excess = 0;    // summed over links and intervals
    double total() const { return entering + excess; }
    struct LinkBalance {
        std::string from_site, to_site;
        double length = 0;
        size_t uncounted_junctions = 0;
        double sent = 0, arrived = 0;  // period totals
        double excess_arriving = 0;    // sum over intervals of max(0, arrived - sent)
        double excess_leaving = 0;     // sum over intervals of max(0, sent - arrived)
    };
    std::vector<LinkBalance> links;
};
MinimumVehicles minimum_vehicles(const Corridor& corridor, const movements::MovementTable& table,
                                 const Targets& targets);

// GEH on hourly-equivalent flows (docs/formats.md section 4).
double geh(double simulated, double observed, double interval_seconds);

// For the calibration loop: everything the fit needs, built once (candidates with one
// duarouter call, the counts as targets, the incidence). Re-fit with corrected targets by
//     auto sol = solve(prep.problem, corrected, geh_weights(corrected), options.fit);
//     write_routes(path, route_file(prep.problem, sol.flows, options));
struct PreparedFit {
    CandidateSet candidates;
    Targets targets;
    FitProblem problem;
};
PreparedFit prepare_fit(const DemandInputs& inputs, const DemandOptions& options,
                        const std::filesystem::path& work_dir);

// Whole vehicles from flows (routes x intervals of the problem): rounded keeping every
// interval's total, departures spread by options.departures and options.seed.
RouteFile route_file(const FitProblem& problem, const Eigen::MatrixXd& flows, const DemandOptions& options);

// The whole stage: writes out_dir/routes.rou.xml and out_dir/fit.json (atomically) and returns
// the figures. Movement rows that no route can carry and counts that cannot all be met are
// reported in fit.json and on stderr, never silently. work_dir holds duarouter/jtrrouter files.
DemandResult run_demand(const DemandInputs& inputs, const DemandOptions& options, const std::filesystem::path& out_dir,
                        const std::filesystem::path& work_dir);

// The options as recorded in manifest.json.
nlohmann::json options_json(const DemandOptions& options);

}  // namespace crossroads::demand
