#pragma once
// What `train` writes besides the networks: curve.csv (one row per round), train.json (the
// training record: command, seed, options, rounds, time) and report.html with the learning curve
// as SVG (lib/format/svg.hpp).
#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace crossroads::qnet {

struct TrainConfig;

struct RoundStats {
    int round = 0;           // 1-based
    double epsilon = 0;      // 0: a greedy evaluation round
    double mean_reward = 0;  // per decision
    double conflict_rate = 0;
    double avg_waiting_time = 0;  // s, mean over the round's episodes
    double steps_per_second = 0;  // vehicle-steps of all rollouts per second of the round
    double vehicle_steps = 0;
    long decisions = 0;
    long replay = 0;
    long updates = 0;
    double seconds = 0;
    double learn_seconds = 0;  // of the Adam steps (run while the workers simulate)
};

nlohmann::json curve_json(const std::vector<RoundStats>& curve);
std::vector<RoundStats> curve_from_json(const nlohmann::json& j);
// curve.csv, train.json and report.html into `dir`.
void write_report(const std::filesystem::path& dir, const TrainConfig& config, const std::vector<RoundStats>& curve,
                  double seconds);

}  // namespace crossroads::qnet
