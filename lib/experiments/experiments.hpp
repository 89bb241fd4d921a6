#pragma once
// `paper`: the paper's experiments (Table 3, Figure 13's congestion map, Figures 9-11's blackout
// and RV drop, Figure 21's V2V error) run as eval sweeps and reported beside the paper's own
// numbers (docs/paper.md).
#include <filesystem>
#include <vector>

namespace crossroads::experiments {

struct PaperConfig {
    std::vector<std::filesystem::path> packs;  // the first one also runs blackout, drop and V2V
    std::filesystem::path out;                 // the report (claimed: written whole)
    std::filesystem::path runs;                // the cells' eval outputs (kept; default OUT-runs)
    std::filesystem::path policies_dir;        // every file in it joins as mlp:FILE
    bool quick = false;                        // Settings: quick_settings() (make test)
    int jobs = 1;
    std::filesystem::path emit_jobs;     // write the runs not yet done as command lines instead
    std::filesystem::path eval_program;  // the eval binary the sweeps start
};

// Throws crossroads::Error with the exit code to use.
void run(const PaperConfig& config);

}  // namespace crossroads::experiments
