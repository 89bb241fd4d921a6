#pragma once
// The `train` command (issue 16): episodes sampled over packs, RV rates and demands, run by worker
// processes as `eval` runs them (learn/rollout.hpp), learnt from by a DQN (dqn.hpp) in this process
// while the workers simulate the next episodes. Output (--out DIR, claimed as every command's):
// policy.pt (TorchScript, for `eval --policy torch:DIR/policy.pt`), curve.csv, report.html with the
// learning curve, train.json (the command, seed, options, time) and checkpoint/ (everything a
// stopped run resumes from with --resume). DIR is replaced whole at every checkpoint, so a run
// killed at any moment leaves the last complete checkpoint and nothing partial.
#include "learn/reward.hpp"
#include "learn/rollout.hpp"
#include "qnet/dqn.hpp"
#include "qnet/network.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace crossroads::qnet {

struct TrainConfig {
    std::vector<std::filesystem::path> scenarios;
    std::vector<double> rv_rates{0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
    std::vector<double> demand_scales{1.0};
    std::filesystem::path out;
    long seed = 1;
    int jobs = 2;  // rollout worker processes per round
    int rounds = 40;
    int episode_steps = 600;   // steps with transitions per episode
    int episode_warmup = 100;  // steps before (the network fills)
    NetShape shape;
    DqnOptions dqn;
    learn::RolloutOptions rollout;  // n-step (3), discount (0.99), reward (lambda_L 1, w_max 200, -1)
    int batch = 32;
    size_t replay_capacity = 50000;
    double priority_alpha = 0.5;
    double priority_beta = 0.4;  // importance-sampling exponent, annealed to 1 over the rounds
    double epsilon_start = 1.0;  // exploration: linear from start to end over the first
    double epsilon_end = 0.05;   // epsilon_fraction of the rounds
    double epsilon_fraction = 0.5;
    int updates_per_round = 300;  // Adam steps while the workers run a round
    int target_update = 500;      // Adam steps between target-network copies
    size_t learn_start = 1000;    // transitions in the replay before the first update
    int eval_every = 5;           // every N-th round is greedy (epsilon 0): the curve's evaluation points
    int checkpoint_every = 5;     // rounds between checkpoints (DIR replaced whole)
    bool resume = false;
    int stop_after = 0;          // > 0: end with a checkpoint after this many rounds of this run (resume later)
    std::filesystem::path self;  // this program, for the workers
    std::string command_line;    // for train.json
};

// Throws crossroads::Error with the exit code to use.
void train(const TrainConfig& config);

// One episode of a rollout worker (qnet/workers.hpp): runs DIR/episode.json with the policy
// DIR/../policy.pt, writes DIR/transitions.bin and DIR/stats.json.
void run_worker(const std::filesystem::path& dir);

}  // namespace crossroads::qnet
