#pragma once
// The paper's tables and figures computed from the cells' eval results (pure logic: no files,
// no simulation). docs/paper.md says what each one is and how it compares with the paper.
#include "eval/results.hpp"
#include "experiments/plan.hpp"

#include <optional>
#include <string>
#include <vector>

namespace crossroads::experiments {

struct CellResults {
    Cell cell;
    eval::Results results;
};

// Mean zone speed of one junction at one point of the congestion map (paper Figure 13), mean
// over seeds. Rate 0 is the notl run of the mode (no RV is controlled without RVs).
struct MapPoint {
    std::string pack;
    std::string mode;    // allway | priority | all-green
    std::string policy;  // go, queue, mlp:...; "notl" for the no-light probe
    double scale = 1;
    double rate = 0;
    std::string junction;
    double speed = 0;    // m/s
    double waiting = 0;  // s, mean over seeds
    int seeds = 0;
    bool congested() const { return speed < eval::kCongestedSpeed; }
};
std::vector<MapPoint> map_points(const std::vector<CellResults>& cells);

// The lowest demand scale at which the no-light probe (`mode`) congests the pack's reference
// junction; nullopt when no scale of the grid congests it.
std::optional<double> congestion_onset(const std::vector<MapPoint>& points, const PackInfo& pack,
                                       const std::string& mode);

// "The congested demand" of a pack: the onset with --notl allway, or the grid's largest scale
// when nothing congests (found false).
struct CongestedDemand {
    double scale = 1;
    bool found = false;
};
CongestedDemand congested_demand(const std::vector<MapPoint>& points, const PackInfo& pack,
                                 const std::vector<double>& scales);

// For each demand of the map: the lowest RV rate at which `policy` keeps the reference junction
// free (speed >= 1 m/s), 0 when notl already is, nullopt when no rate of the grid does.
struct FreeRate {
    std::string pack, mode, policy;
    double scale = 1;
    std::optional<double> rate;
};
std::vector<FreeRate> free_rates(const std::vector<MapPoint>& points, const PackInfo& pack);

// Table 3: reduced average waiting time (%) of an RV policy against tl at the same RV rate, or
// against notl at 100% RVs, per junction; mean and spread (sample standard deviation) over seeds.
// Sorted by (pack, junction, policy, streams, baseline, rate).
struct Table3Entry {
    std::string pack, junction, label, policy, baseline;  // baseline: "tl" | "notl"
    int streams = 8;  // streams the RVs control: 8 (the paper's default) or 12 (table3-right cells)
    double rate = 1;
    double reduction = 0;  // %, mean over seeds
    double spread = 0;
    int seeds = 0;
    double waiting = 0;  // the policy's mean waiting, s
    double baseline_waiting = 0;
};
std::vector<Table3Entry> table3(const std::vector<CellResults>& cells, const std::vector<PackInfo>& packs);

// Figures 9-11: the scenario-wide waiting time over time, mean over seeds, one line per
// (cell, policy, rate), labelled like "go 50% RVs" or "go 90%->50% RVs".
struct TimeLine {
    std::string pack, label;
    std::vector<double> step, waiting, speed;
};
std::vector<TimeLine> event_lines(const std::vector<CellResults>& cells);

// Figure 21: mean V2V estimation error (%) over the measured steps and runs of a cell.
struct V2VPoint {
    std::string pack, range;  // long | short
    double per = 0;
    std::optional<double> queue_error, waiting_error;
    double avg_waiting = 0;  // scenario-wide, mean over the cell's runs
};
std::vector<V2VPoint> v2v_points(const std::vector<CellResults>& cells);

}  // namespace crossroads::experiments
