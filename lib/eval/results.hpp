#pragma once
// The runner's outputs (policy-runner.md "Outputs"): results.csv, series.csv, summary.json and
// report.html in one directory, written atomically. The CSV files are also what `eval --merge`
// reads back, so a sweep split across machines joins into the same report as one run.
#include "core/output.hpp"
#include "eval/collisions.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace crossroads::eval {

struct ResultRow {
    std::string policy;
    double rv_rate = 0;
    long seed = 0;
    std::string intersection;  // junction id, or "all"
    std::string stream;        // "N-C" ... or "all"
    long vehicles = 0;         // passages counted
    double avg_waiting_time = 0;
    double throughput_vph = 0;
    double mean_speed = 0;
    std::optional<double> conflict_rate;  // per intersection and overall; empty on stream rows
    long collisions = 0;                  // whole scenario: collision events (a pair of vehicles counted once)
    long teleports = 0;                   // whole scenario
    // The collisions by class (collisions.hpp); they add up to `collisions`.
    long collisions_foe_links = 0;
    long collisions_junction_other = 0;
    long collisions_lane = 0;
};

struct SeriesRow {
    std::string policy;
    double rv_rate = 0;
    long seed = 0;
    long step = 0;
    long vehicles = 0;            // vehicles in the control zones
    double avg_waiting_time = 0;  // their mean waiting time in the current passage, s
    double mean_speed_zone = 0;   // their mean speed, m/s
    double rv_share = 0;          // RV share of the vehicles in the network
    // With --obs v2v: the mean relative error (%) of the RVs' V2V estimates of queue length and
    // waiting time against the ground truth this step (policy/observation.hpp EstimationError); empty
    // without v2v or when no stream had a true value above zero.
    std::optional<double> queue_error;
    std::optional<double> waiting_error;
};

// One run's scalars that are not in the CSV rows (what happened when, and the verdicts).
struct RunInfo {
    std::string policy;
    double rv_rate = 0;
    long seed = 0;
    int steps = 0;
    int warmup = 0;
    std::optional<int> event_step;                // blackout or RV drop
    std::string event;                            // "blackout", "rv-drop" or empty
    double mean_speed_zone = 0;                   // over the measured steps
    std::optional<double> mean_speed_zone_after;  // over measured steps after the event
    bool congested = false;                       // mean speed in the zones < 1 m/s (after the event if any)
    double avg_waiting_time = 0;                  // whole scenario
    long vehicles_inserted = 0;
    double wall_seconds = 0;   // the whole run, loading included
    double loop_seconds = 0;   // the step loop only (what bench/eval.sh compares)
    double sumo_seconds = 0;   // of which inside SUMO's own step (the rest is the runner's)
    double vehicle_steps = 0;  // sum over steps of the vehicles in the network
};

struct Results {
    std::vector<ResultRow> rows;
    std::vector<SeriesRow> series;
    std::vector<RunInfo> runs;
    std::vector<CollisionRow> collisions;  // every collision event, classified
    void append(const Results& other);
};

// Mean and spread (sample standard deviation; 0 for fewer than two values) over seeds, as
// summary.json gives them; also used by the paper's tables (lib/experiments).
double mean(const std::vector<double>& values);
double spread(const std::vector<double>& values);

inline constexpr double kCongestedSpeed = 1.0;  // m/s (paper 4.6)

std::string results_csv(const std::vector<ResultRow>& rows);
std::string series_csv(const std::vector<SeriesRow>& rows);
std::string collisions_csv(const std::vector<CollisionRow>& rows);
// Reads them back; InputError with file, line and column on a malformed file.
std::vector<ResultRow> read_results_csv(const std::filesystem::path& path);
std::vector<SeriesRow> read_series_csv(const std::filesystem::path& path);
std::vector<CollisionRow> read_collisions_csv(const std::filesystem::path& path);

// summary.json: the runs, and per policy and rate the mean and spread (sample standard
// deviation) over seeds of the scenario-wide figures. `meta` is added as "config".
std::string summary_json(const Results& results, const std::string& meta_json = "{}");
std::vector<RunInfo> read_runs(const std::filesystem::path& summary_json_path);
// The SVG plots: waiting time against RV rate per policy (runs without an event, mean over
// seeds), and waiting time and zone speed over time for runs with a blackout or an RV drop.
// Empty strings where there is nothing to plot.
struct Plots {
    std::string waiting_vs_rate;
    std::string waiting_over_time;
    std::string speed_over_time;
    std::string event;  // "blackout at step 100"
};
Plots plots(const Results& results);
// report.html with the SVG plots: waiting time against RV rate per policy, and waiting time
// (and zone speed) over time for runs with a blackout or an RV drop.
std::string report_html(const Results& results, const std::string& title);

// Writes results.csv, series.csv, collisions.csv, summary.json, report.html and the plots as .svg
// files (waiting_vs_rv_rate.svg, waiting_over_time.svg, zone_speed_over_time.svg) into `staging`
// and commits it: the claimed directory appears whole, replacing a previous eval output.
void write_outputs(StagingDir& staging, const Results& results, const std::string& meta_json, const std::string& title);
// Reads an output directory back (results.csv, series.csv, summary.json).
Results read_outputs(const std::filesystem::path& dir);

}  // namespace crossroads::eval
