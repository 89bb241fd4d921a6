// train: learns the RV policy (issue 16). Options into TrainConfig, one call to qnet::train (or,
// for the rollout processes it starts, qnet::run_worker), errors to exit codes.
#include "qnet/train.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "eval/options.hpp"
#include "qnet/network.hpp"
#include "qnet/workers.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>

namespace {

std::vector<double> parse_scales(const std::string& text) {
    std::vector<double> out;
    for (const auto& part : crossroads::split(text, ',')) {
        auto v = crossroads::parse_double(crossroads::trim(part));
        if (!v) throw crossroads::UsageError("--demand-scale: expected factors such as 1,2.5,3.75, got '" + text + "'");
        out.push_back(*v);
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    crossroads::handle_interrupts();  // first, before any thread exists
    using namespace crossroads;
    qnet::TrainConfig c;
    std::vector<std::string> scenarios;
    std::string rates = "0.5:1:0.1", scales = "1", hidden = "512,512,512";
    int worker_channel = -1;
    bool no_dueling = false, no_double = false;
    CLI::App app{
        "train: learns the RV policy (DQN with double Q, dueling head, prioritised replay and n-step returns) "
        "from rollouts run as eval runs them. Exit codes: 0 ok, 1 internal, 2 usage, 3 input, 4 SUMO failed."};
    app.add_option("--scenario", scenarios, "a scenario pack (networks/NAME); repeat for more")->take_all();
    app.add_option("--rv-rates", rates, "RV rates to sample: a list 0.5,0.8 or a range 0.5:1:0.1")
        ->capture_default_str();
    app.add_option("--demand-scale", scales, "demand factors to sample (SUMO --scale), a comma list")
        ->capture_default_str();
    app.add_option("-o,--out", c.out, "output directory (policy.pt, report.html, curve.csv, train.json, checkpoint/)");
    app.add_option("--seed", c.seed, "seed of everything: network, episodes, exploration, replay")
        ->capture_default_str();
    app.add_option("-j,--jobs", c.jobs, "rollout worker processes (episodes per round)")->capture_default_str();
    app.add_option("--rounds", c.rounds, "rounds (each: --jobs episodes, --updates-per-round Adam steps)")
        ->capture_default_str();
    app.add_option("--episode-steps", c.episode_steps, "steps per episode that give transitions")
        ->capture_default_str();
    app.add_option("--episode-warmup", c.episode_warmup, "steps before them (the network fills)")
        ->capture_default_str();
    app.add_option("--hidden", hidden, "hidden layer sizes (ReLU)")->capture_default_str();
    app.add_flag("--no-dueling", no_dueling, "a plain linear Q head instead of the dueling head");
    app.add_flag("--no-double-q", no_double, "plain DQN targets instead of double Q-learning");
    app.add_option("--n-step", c.rollout.n_step, "n of the n-step returns")->capture_default_str();
    app.add_option("--gamma", c.rollout.gamma, "discount factor")->capture_default_str();
    app.add_option("--lr", c.dqn.learning_rate, "Adam learning rate")->capture_default_str();
    app.add_option("--batch", c.batch, "minibatch size")->capture_default_str();
    app.add_option("--replay-capacity", c.replay_capacity, "prioritised replay capacity")->capture_default_str();
    app.add_option("--priority-alpha", c.priority_alpha, "prioritised replay alpha")->capture_default_str();
    app.add_option("--priority-beta", c.priority_beta, "importance-sampling beta at the start (annealed to 1)")
        ->capture_default_str();
    app.add_option("--epsilon-start", c.epsilon_start, "exploration: epsilon of the first round")
        ->capture_default_str();
    app.add_option("--epsilon-end", c.epsilon_end, "exploration: epsilon after the decay")->capture_default_str();
    app.add_option("--epsilon-fraction", c.epsilon_fraction, "exploration: share of the rounds epsilon decays over")
        ->capture_default_str();
    app.add_option("--updates-per-round", c.updates_per_round, "Adam steps per round, run while the workers simulate")
        ->capture_default_str();
    app.add_option("--target-update", c.target_update,
                   "Adam steps between copies of the online into the target network")
        ->capture_default_str();
    app.add_option("--learn-start", c.learn_start, "transitions in the replay before the first update")
        ->capture_default_str();
    app.add_option("--eval-every", c.eval_every, "every N-th round is an evaluation round (greedy, epsilon 0); 0: none")
        ->capture_default_str();
    app.add_option("--checkpoint-every", c.checkpoint_every,
                   "rounds between checkpoints (DIR replaced whole each time)")
        ->capture_default_str();
    app.add_flag("--resume", c.resume, "continue the run whose checkpoint is in --out");
    app.add_option("--stop-after", c.stop_after,
                   "end with a checkpoint after N rounds of this run (0: run to --rounds)")
        ->capture_default_str();
    app.add_option("--lambda-local", c.rollout.reward.lambda_local, "reward: lambda_L (equation 3)")
        ->capture_default_str();
    app.add_option("--w-max", c.rollout.reward.w_max, "reward: w_max, s (equation 4)")->capture_default_str();
    app.add_option("--conflict-punishment", c.rollout.reward.conflict_punishment,
                   "reward: p_c of a conflict (equation 5)")
        ->capture_default_str();
    app.add_flag("--control-right", c.rollout.control_right,
                 "the RVs decide on right turns too (12 streams), as eval --control-right");
    app.add_option("--lambda-global", c.rollout.reward.lambda_global,
                   "reward: lambda_G of the zone's mean waiting (not in the paper; 0: the paper's reward)")
        ->capture_default_str();
    app.add_option("--worker-channel", worker_channel, "(internal) be a rollout worker on descriptor FD")->group("");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : static_cast<int>(ExitCode::usage);
    }
    try {
        if (worker_channel >= 0) {
            qnet::serve_rollouts(worker_channel);
            return 0;
        }
        std::error_code ec;
        c.self = std::filesystem::read_symlink("/proc/self/exe", ec);
        for (const auto& s : scenarios) c.scenarios.emplace_back(s);
        c.rv_rates = eval::parse_rates(rates, "--rv-rates");
        c.demand_scales = parse_scales(scales);
        c.shape.hidden = qnet::parse_hidden(hidden);
        c.shape.dueling = !no_dueling;
        c.dqn.double_q = !no_double;
        for (int i = 0; i < argc; ++i) c.command_line += (i ? " " : "") + std::string(i ? argv[i] : "train");
        qnet::train(c);
    } catch (const std::exception& e) {
        return crossroads::report_failure("train", e);
    }
    return 0;
}
