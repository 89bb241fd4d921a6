#pragma once
// The paper's experiments as eval runs (docs/paper.md): each "cell" is one eval invocation (a
// sweep over policies x rates x seeds at one demand, lights-off mode and observation), written
// to its own output directory under the runs folder, so that a finished cell is kept and an
// interrupted `make paper` goes on where it stopped.
#include "eval/options.hpp"
#include "experiments/demand.hpp"
#include "experiments/settings.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace crossroads::experiments {

// Which experiment a cell belongs to.
// table3_right: Table 3's RV policies with right turns controlled too (eval --control-right, the
// paper's 4.11), since under --notl allway a right turn no RV commands stops at the dark line.
enum class Experiment { map_notl, map_rv, table3, table3_right, table3_notl, blackout, drop, drop_notl, v2v };
const char* experiment_name(Experiment e);

struct Cell {
    Experiment experiment = Experiment::map_rv;
    std::string pack;         // PackInfo::name
    std::string name;         // its folder under the runs directory: PACK/EXPERIMENT-...
    eval::EvalConfig config;  // out is the cell's folder
};

// What the plan needs besides the settings.
struct PlanInput {
    Settings settings;
    std::vector<PackInfo> packs;
    std::vector<std::string> rv_policies;  // go, queue, mlp:FILE ...
    std::filesystem::path runs;            // where the cells write
    std::filesystem::path eval_program;
    int jobs = 1;
    // The pack's "congested demand" (demand scale), once the no-light probe has run; the cells
    // that need it (Table 3, blackout, drop) are planned only then.
    std::map<std::string, double> congested_scale;
};

// The demand scales of the map for a pack: the lowest demand (150 veh/h) where the pack's
// counted demand is known, then the settings' fractions of the pack's demand; ascending.
std::vector<double> map_scales(const Settings& settings, const PackInfo& pack);

// The RV policies: go, queue, and mlp:FILE for every regular file in `policies_dir` (name
// order; the folder may be missing).
std::vector<std::string> rv_policies(const std::filesystem::path& policies_dir);

// The cells of the no-light probe (first stage), and of everything else (what is known: cells
// needing a pack's congested demand are left out until PlanInput::congested_scale has it).
// Blackout, drop and V2V run on the first pack only (the paper ran them at its I-IV, the demo).
std::vector<Cell> probe_cells(const PlanInput& in);
std::vector<Cell> main_cells(const PlanInput& in);

}  // namespace crossroads::experiments
