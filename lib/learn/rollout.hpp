#pragma once
// One training episode: a pack's scenario run by the policy runner's own CaseRun (eval/case_run.hpp:
// the same observations, mechanism and RV commands as `eval`), with an exploring policy in every
// controlled junction; each RV's decisions become n-step transitions with the reward of
// learn/reward.hpp.
#include "learn/nstep.hpp"
#include "learn/reward.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace crossroads::learn {

// Q(o) = (Q_stop, Q_go) of one observation.
using QFunction = std::function<std::array<float, 2>(const float* observation)>;

struct EpisodeSpec {
    std::filesystem::path scenario;  // the pack
    double rv_rate = 0.5;
    double demand_scale = 1.0;
    long seed = 42;             // SUMO seed
    int warmup = 0;             // steps before transitions are kept (the network fills)
    int steps = 600;            // steps with transitions
    double epsilon = 0.1;       // probability of a random action
    uint64_t explore_seed = 1;  // the exploration draws
};

struct EpisodeStats {
    double reward_sum = 0;
    long decisions = 0;
    long conflicts = 0;           // Go decisions the mechanism turned into Stop
    double avg_waiting_time = 0;  // eval's measure over the kept steps, s
    double vehicle_steps = 0;
    double seconds = 0;  // wall time of the episode
    double conflict_rate() const { return decisions > 0 ? static_cast<double>(conflicts) / decisions : 0.0; }
    double mean_reward() const { return decisions > 0 ? reward_sum / decisions : 0.0; }
};

struct RolloutOptions {
    int n_step = 3;
    double gamma = 0.99;
    RewardOptions reward;
    bool control_right = false;  // the RVs decide on right turns too (eval --control-right)
};

// Runs the episode; appends its transitions to `out`.
EpisodeStats run_episode(const EpisodeSpec& spec, const RolloutOptions& options, const QFunction& q,
                         std::vector<Transition>& out);

// The files a worker process exchanges with the learner: the spec (JSON), the transitions
// (binary: "CRTR1", count, then the Transition records) and the stats (JSON).
void write_episode_spec(const std::filesystem::path& file, const EpisodeSpec& spec, const RolloutOptions& options);
std::pair<EpisodeSpec, RolloutOptions> read_episode_spec(const std::filesystem::path& file);
void write_transitions(const std::filesystem::path& file, const std::vector<Transition>& transitions);
std::vector<Transition> read_transitions(const std::filesystem::path& file);
void write_stats(const std::filesystem::path& file, const EpisodeStats& stats);
EpisodeStats read_stats(const std::filesystem::path& file);

}  // namespace crossroads::learn
