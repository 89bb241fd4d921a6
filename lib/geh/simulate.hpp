#pragma once
// One SUMO run of a scenario with movements counted in-process (libsumo), plus the figures
// that show whether a good GEH comes from a plausible demand: vehicles inserted, the backlog
// never inserted, teleports, mean route length and time loss (from SUMO's statistic output).
#include "geh/counter.hpp"
#include "geh/diagnosis.hpp"
#include "sumo/config.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <unordered_set>

namespace crossroads::geh {

struct RunStats {
    long seed = 0;
    long loaded = 0;  // vehicles SUMO loaded (departing before the end)
    long inserted = 0;
    long running = 0;  // still on the network at the end
    long backlog = 0;  // loaded but never inserted (SUMO's "waiting")
    long teleports = 0;
    long arrived = 0;              // trips completed (the route length and time loss are theirs)
    double mean_route_length = 0;  // m
    double mean_time_loss = 0;     // s
    double mean_duration = 0;      // s
    double wall_seconds = 0;
    double steps_per_second = 0;
};

struct RunResult {
    SimulatedCounts counts;
    RunStats stats;
    std::unordered_set<std::string> inserted;  // ids of the vehicles that entered the network
    std::optional<RunDiagnosis> diagnosis;     // when simulate() was given a plan
};

// Runs `config` from config.begin to *config.end (required) in this process, counting
// `movements` in `intervals`. SUMO's statistic output goes to `statistics_file`. Prints
// progress on stderr. libsumo allows one simulation at a time, so runs are sequential. With a
// `diagnosis` plan the same run also takes the diagnosis measurements (geh/probe.hpp).
RunResult simulate(const sumo::SimulationConfig& config, const std::vector<CountedMovement>& movements,
                   const std::vector<counts::Interval>& intervals, const std::filesystem::path& statistics_file,
                   const DiagnosisPlan* diagnosis = nullptr, const DiagnosisOptions& diagnosis_options = {});

// Reads SUMO's --statistic-output file into `stats` (vehicles, teleports, trip statistics).
void read_statistics(const std::filesystem::path& file, RunStats& stats);

}  // namespace crossroads::geh
