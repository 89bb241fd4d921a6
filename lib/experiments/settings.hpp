#pragma once
// How large the paper's experiments are (docs/paper.md): the full grid for `make paper` and the
// quick one `make test` runs. Sizes were chosen from measured eval speed on this 2-core machine
// (docs/paper.md "Run time").
#include "eval/lights_off.hpp"
#include "eval/options.hpp"

#include <vector>

namespace crossroads::experiments {

struct Settings {
    int steps = 1000;                // measured steps of the Table 3, map and V2V runs (the paper's 1000 s)
    int warmup = 300;                // steps before measuring: the packs start empty
    int seeds = 3;                   // Table 3, the no-light probe of the map, blackout and drop
    int map_seeds = 1;               // the RV policies on the map grid (the grid is large; docs/paper.md)
    double lowest_demand_vph = 150;  // the paper's Figure 13 starts there
    std::vector<double> demand_fractions{0.25, 0.5, 0.75, 1, 1.25, 1.5, 2};  // of the pack's demand
    std::vector<double> map_rates{0.05, 0.1, 0.2, 0.5, 1};                   // RV rates of the map (0 is notl)
    std::vector<double> table_rates{0.5, 0.6, 0.7, 0.8, 0.9, 1};             // Table 3's columns against tl
    std::vector<eval::LightsOff> modes{eval::LightsOff::allway, eval::LightsOff::priority, eval::LightsOff::all_green};
    // Blackout and RV drop (Figures 9-11): a warm-up that loads the network, the event at the
    // 100th measured step, then half an hour.
    int event_warmup = 600;
    int event_at = 700;
    int event_steps = 1800;
    std::vector<double> blackout_rates{0, 0.5};
    std::vector<eval::RvDrop> drops{{0.9, 0.5, 700}, {0.9, 0.1, 700}};
    // V2V (Figure 21): the paper's 60% RVs, both ranges, packet error rates 0-20%.
    double v2v_rate = 0.6;
    std::vector<double> pers{0, 0.01, 0.05, 0.1, 0.15, 0.2};
};

Settings full_settings();
// One seed, short runs, two demands, rates every pack has (0, 0.5, 1): for make test.
Settings quick_settings();

}  // namespace crossroads::experiments
