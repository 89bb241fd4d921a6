#pragma once
// GEH and the goodness-of-fit figures of simulated against observed turning counts
// (formats.md section 4). Pure arithmetic: no SUMO here, so every number is unit-tested.
#include "counts/counts.hpp"
#include "movements/movements.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace crossroads::geh {

// GEH of hourly flows: the one definition in lib/counts.
using counts::geh;

// Vehicles counted per movement (from_edge, to_edge) and interval in a simulation.
struct SimulatedCounts {
    std::map<std::pair<std::string, std::string>, std::map<counts::Interval, double>> counts;
    double get(const std::string& from_edge, const std::string& to_edge, const counts::Interval& interval) const;
};

// One movement in one interval (or, with whole_period, over the whole period compared).
struct ComparisonRow {
    std::string intersection;
    std::string junction;
    std::string approach;
    char movement = 'T';
    std::string from_edge;
    std::string to_edge;
    double begin = 0;
    double end = 0;
    double observed = 0;      // vehicles in [begin, end)
    double simulated = 0;     // vehicles (mean over seeds)
    double simulated_sd = 0;  // standard deviation over seeds (0 with one seed)
    bool whole_period = false;

    double hours() const { return (end - begin) / 3600.0; }
    double observed_hourly() const { return hours() > 0 ? observed / hours() : 0; }
    double simulated_hourly() const { return hours() > 0 ? simulated / hours() : 0; }
    double geh() const { return geh::geh(simulated_hourly(), observed_hourly()); }
    std::string label() const;  // "0412 NB L"
};

// Compares every mapped movement in every count interval of `period` (the counts of the
// compared period: counts::select_period) with the simulation, and adds one whole-period row
// per movement (after its interval rows). `simulated` holds one SimulatedCounts per seed; the
// rows carry the mean and spread.
std::vector<ComparisonRow> compare(const movements::MovementTable& movements, const counts::Table& period,
                                   const std::vector<SimulatedCounts>& simulated);

struct Statistics {
    size_t movement_intervals = 0;
    double share_geh3 = 0;  // share of movement-intervals with GEH < 3
    double share_geh5 = 0;
    double share_geh10 = 0;
    double mean_geh = 0;
    double max_geh = 0;
    // Sum of all compared movement-intervals, as hourly flows over the period, and their GEH.
    double total_observed_hourly = 0;
    double total_simulated_hourly = 0;
    double total_geh = 0;
    // Ordinary least squares of simulated on observed hourly flows: simulated = intercept +
    // slope * observed; r_squared is that regression's coefficient of determination (the squared
    // correlation). rmse is of simulated - observed (veh/h), i.e. against the y = x line.
    double slope = 0;
    double intercept = 0;
    double r_squared = 0;
    double rmse = 0;
    double observed_vehicles = 0;
    double simulated_vehicles = 0;
};

// Statistics of the movement-interval rows (whole-period rows are ignored), optionally of
// one intersection only.
Statistics statistics(const std::vector<ComparisonRow>& rows, const std::string& intersection = "");

}  // namespace crossroads::geh
