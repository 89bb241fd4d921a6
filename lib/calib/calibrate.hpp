#pragma once
// The calibration loop behind `reconstruct --calibrate K`: simulate, compare with the counts,
// correct the route flows, and repeat, stopping early when the acceptance criteria pass.
//
// The correction scales the vehicles of each route in each count interval by the geometric
// mean, over the counted movements the route carries, of (observed + 1) / (simulated + 1),
// limited to [1 / max_step, max_step] per round, and rounds per interval so that the
// interval's new total is kept (largest remainder). This is iterative proportional fitting on
// the simulated rather than the assigned counts, so it corrects what the fit cannot see:
// vehicles that do not get through, or arrive in a later interval. The best round (share of
// GEH < 5, then mean GEH) is kept in DIR/routes.rou.xml; the route file before calibration is
// kept as DIR/routes.uncalibrated.rou.xml, and manifest.json gets every round's figures.
#include "demand/vehicles.hpp"
#include "geh/report.hpp"

#include <string>
#include <unordered_set>
#include <vector>

namespace crossroads::calib {

struct CalibrateOptions {
    int rounds = 3;               // K: corrections at most; K + 1 simulations at most
    geh::GehReportConfig report;  // scenario, seeds, period, acceptance
    double max_step = 2.0;        // largest factor by which one route-interval changes per round
};

struct RoundFigures {
    int round = 0;  // 0 = the route file as given
    geh::Statistics overall;
    std::vector<std::pair<std::string, geh::Statistics>> per_intersection;
    geh::RunStats run;  // first seed's run
    double route_vehicles = 0;
    geh::Verdict verdict;
};

struct CalibrationResult {
    std::vector<RoundFigures> rounds;
    int best_round = 0;
    bool passed = false;
    geh::Report best_report;
};

// One correction step (exposed for tests): the new route file given the comparison rows of a
// simulation of `routes`, for the count intervals in `intervals`.
// A route-interval some of whose vehicles were never inserted (`inserted` given and lacking
// them) is not scaled up: its entry is saturated, and more vehicles would only lengthen the
// backlog and block the queues further.
// With allow_growth false no route-interval grows (used when the run left any vehicle outside:
// measured on the Chattanooga corridor, growing under-served routes then only lengthened the
// backlog and the queues, round after round, while shrinking over-served ones relieves them).
demand::RouteFile correct_routes(const demand::RouteFile& routes, const std::vector<geh::ComparisonRow>& rows,
                                 const std::vector<geh::CountedMovement>& movements, double max_step, int round,
                                 const std::unordered_set<std::string>* inserted = nullptr, bool allow_growth = true);

// Whether the next correction may grow route-intervals after this run: not when it left any
// vehicle outside, since an entry or a queue is then saturated. (Up to 2026-12-25 growth stopped
// only above a backlog of 1% of the vehicles; below it, on the Chattanooga evenings without
// timing, one round of growth took 44-96 vehicles left outside to 281-616.)
bool routes_may_grow(const geh::RunStats& run);

// Runs the loop on the scenario directory in place. Prints one line per round on stderr.
CalibrationResult calibrate(const CalibrateOptions& options);
// The same on the scenario in memory (reconstruct's, just written to scenario.paths.dir): the
// net, movements and counts are used as they are, the routes changed in memory and written
// for each simulation, the manifest given its "calibration" entry and written. On return
// scenario.routes holds the best round's routes.
CalibrationResult calibrate(const CalibrateOptions& options, geh::Scenario& scenario);

// The rounds (the manifest's "calibration" entry, without the options).
nlohmann::json calibration_entry(const CalibrationResult& result);

}  // namespace crossroads::calib
