#include "experiments/settings.hpp"

namespace crossroads::experiments {

Settings full_settings() {
    return Settings{};
}

Settings quick_settings() {
    Settings s;
    s.steps = 200;
    s.warmup = 60;
    s.seeds = 1;
    s.map_seeds = 1;
    s.demand_fractions = {0.5, 2};
    s.map_rates = {0.5, 1};
    s.table_rates = {0.5, 1};
    s.event_warmup = 60;
    s.event_at = 100;
    s.event_steps = 200;
    s.blackout_rates = {0, 0.5};
    s.drops = {{1, 0.5, 100}};
    s.v2v_rate = 0.5;
    s.pers = {0, 0.2};
    return s;
}

}  // namespace crossroads::experiments
