#include "qnet/train.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/progress.hpp"
#include "core/ranges.hpp"
#include "eval/runner.hpp"
#include "learn/replay.hpp"
#include "policy/mlp.hpp"
#include "qnet/report.hpp"
#include "qnet/workers.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

namespace crossroads::qnet {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The documented ranges (docs/option-ranges.md), before anything is read or written.
void check_ranges(const TrainConfig& c) {
    using L = long long;
    check_range("--seed", static_cast<L>(c.seed), 0, kMaxSeed);
    check_range("--jobs", static_cast<L>(c.jobs), 1, 64);
    check_range("--rounds", static_cast<L>(c.rounds), 1, 100000);
    check_range("--stop-after", static_cast<L>(c.stop_after), 0, 100000);
    check_range("--episode-steps", static_cast<L>(c.episode_steps), 1, 86400);
    check_range("--episode-warmup", static_cast<L>(c.episode_warmup), 0, 86400);
    check_range("--n-step", static_cast<L>(c.rollout.n_step), 1, 100);
    check_range("--gamma", c.rollout.gamma, 0.0, 1.0);
    check_range("--lr", c.dqn.learning_rate, 1e-7, 1.0);
    check_range("--batch", static_cast<L>(c.batch), 1, 4096);
    check_range("--replay-capacity", static_cast<L>(c.replay_capacity), 1, 10000000);
    check_range("--priority-alpha", c.priority_alpha, 0.0, 1.0);
    check_range("--priority-beta", c.priority_beta, 0.0, 1.0);
    check_range("--epsilon-start", c.epsilon_start, 0.0, 1.0);
    check_range("--epsilon-end", c.epsilon_end, 0.0, 1.0);
    check_range("--epsilon-fraction", c.epsilon_fraction, 0.0, 1.0);
    check_range("--updates-per-round", static_cast<L>(c.updates_per_round), 0, 1000000);
    check_range("--target-update", static_cast<L>(c.target_update), 1, 10000000);
    check_range("--learn-start", static_cast<L>(c.learn_start), 1, 10000000);
    check_range("--eval-every", static_cast<L>(c.eval_every), 0, 100000);
    check_range("--checkpoint-every", static_cast<L>(c.checkpoint_every), 1, 100000);
    check_range("--lambda-local", c.rollout.reward.lambda_local, 0.0, 100.0);
    check_range("--w-max", c.rollout.reward.w_max, 1.0, 86400.0);
    check_range("--conflict-punishment", c.rollout.reward.conflict_punishment, -100.0, 0.0);
    check_range("--lambda-global", c.rollout.reward.lambda_global, 0.0, 100.0);
    for (double f : c.demand_scales) check_range("--demand-scale", f, 0.01, 10.0);
}

void validate(const TrainConfig& c) {
    if (c.scenarios.empty()) throw UsageError("--scenario networks/NAME is required (repeat it for more packs)");
    if (c.rv_rates.empty()) throw UsageError("--rv-rates is required");
    if (c.out.empty()) throw UsageError("--out DIR is required");
    check_ranges(c);
    for (double r : c.rv_rates)
        if (r <= 0) throw UsageError("--rv-rates: a rate of 0 has no RV to learn from");
    for (const auto& s : c.scenarios)
        for (double r : c.rv_rates) sumo::check_config_inputs(eval::rate_config(s, r));
}

double epsilon_at(const TrainConfig& c, int round) {
    if (c.eval_every > 0 && (round + 1) % c.eval_every == 0) return 0.0;  // an evaluation round
    double span = std::max(1.0, c.epsilon_fraction * c.rounds);
    double f = std::min(1.0, round / span);
    return c.epsilon_start + (c.epsilon_end - c.epsilon_start) * f;
}

// The round's episodes: pack, rate and demand drawn from (seed, round) alone, so a resumed run
// draws what the uninterrupted one would have.
std::vector<learn::EpisodeSpec> sample_episodes(const TrainConfig& c, int round) {
    std::mt19937_64 rng(static_cast<uint64_t>(c.seed) * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(round) + 1);
    std::vector<learn::EpisodeSpec> out;
    for (int i = 0; i < c.jobs; ++i) {
        learn::EpisodeSpec e;
        e.scenario = c.scenarios[rng() % c.scenarios.size()];
        e.rv_rate = c.rv_rates[rng() % c.rv_rates.size()];
        e.demand_scale = c.demand_scales[rng() % c.demand_scales.size()];
        e.seed = static_cast<long>(rng() % 1000000);
        e.warmup = c.episode_warmup;
        e.steps = c.episode_steps;
        e.epsilon = epsilon_at(c, round);
        e.explore_seed = rng();
        out.push_back(e);
    }
    return out;
}

class Trainer {
public:
    explicit Trainer(const TrainConfig& c)
        : m_c(c),
          m_learner(c.shape, c.dqn, static_cast<uint64_t>(c.seed)),
          m_replay(c.replay_capacity, c.priority_alpha),
          m_rng(static_cast<uint64_t>(c.seed) + 17) {}
    void run();

private:
    RoundStats round(int r, const fs::path& work, RolloutWorkers& workers);
    void learn(int updates, int round);
    void collect(RolloutWorkers& workers, size_t episodes, const fs::path& work, RoundStats& stats);
    void checkpoint(StagingDir& staging, int next_round);
    void resume();

    const TrainConfig& m_c;
    DqnLearner m_learner;
    learn::PrioritizedReplay m_replay;
    std::mt19937_64 m_rng;
    std::vector<RoundStats> m_curve;
    int m_start = 0;
    double m_seconds_before = 0;  // of the run(s) this one resumes
};

// Adam steps on the replay as it is (the workers add this round's transitions afterwards).
void Trainer::learn(int updates, int round) {
    if (m_replay.size() < std::max<size_t>(m_c.learn_start, static_cast<size_t>(m_c.batch))) return;
    double f = std::min(1.0, static_cast<double>(round) / std::max(1, m_c.rounds - 1));
    double beta = m_c.priority_beta + (1.0 - m_c.priority_beta) * f;
    std::vector<const learn::Transition*> batch;
    for (int u = 0; u < updates; ++u) {
        auto sample = m_replay.sample(static_cast<size_t>(m_c.batch), beta, m_rng);
        batch.clear();
        for (size_t index : sample.indices) batch.push_back(&m_replay.at(index));
        m_replay.update(sample.indices, m_learner.train(batch, sample.weights));
        if (m_learner.updates() % m_c.target_update == 0) m_learner.sync_target();
    }
}

void Trainer::collect(RolloutWorkers& workers, size_t episodes, const fs::path& work, RoundStats& stats) {
    for (size_t i = 0; i < episodes; ++i) workers.finish(i);
    learn::EpisodeStats sum;
    double waiting = 0;
    for (size_t i = 0; i < episodes; ++i) {
        fs::path dir = work / ("episode-" + std::to_string(i));
        for (const auto& t : learn::read_transitions(dir / "transitions.bin")) m_replay.add(t);
        auto s = learn::read_stats(dir / "stats.json");
        sum.reward_sum += s.reward_sum;
        sum.decisions += s.decisions;
        sum.conflicts += s.conflicts;
        sum.vehicle_steps += s.vehicle_steps;
        waiting += s.avg_waiting_time / static_cast<double>(episodes);
    }
    stats.mean_reward = sum.mean_reward();
    stats.conflict_rate = sum.conflict_rate();
    stats.avg_waiting_time = waiting;
    stats.decisions = sum.decisions;
    stats.vehicle_steps = sum.vehicle_steps;
}

RoundStats Trainer::round(int r, const fs::path& work, RolloutWorkers& workers) {
    auto start = std::chrono::steady_clock::now();
    fs::create_directories(work);
    m_learner.online().save(work / "policy.pt");
    auto episodes = sample_episodes(m_c, r);
    for (size_t i = 0; i < episodes.size(); ++i) {
        fs::path dir = work / ("episode-" + std::to_string(i));
        fs::create_directories(dir);
        learn::write_episode_spec(dir / "episode.json", episodes[i], m_c.rollout);
        workers.start(i, dir);
    }
    auto learn_start = std::chrono::steady_clock::now();
    learn(m_c.updates_per_round, r);
    RoundStats stats;
    stats.learn_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - learn_start).count();
    stats.round = r + 1;
    stats.epsilon = episodes.front().epsilon;
    collect(workers, episodes.size(), work, stats);
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats.steps_per_second = stats.seconds > 0 ? stats.vehicle_steps / stats.seconds : 0;
    stats.replay = static_cast<long>(m_replay.size());
    stats.updates = m_learner.updates();
    fs::remove_all(work);
    return stats;
}

}  // namespace

namespace {

// Everything a resumed run needs, written into the staging directory that then replaces DIR.
void Trainer::checkpoint(StagingDir& staging, int next_round) {
    fs::path dir = staging / "checkpoint";
    fs::create_directories(dir);
    m_learner.save(dir);
    {
        AtomicFile f(dir / "replay.bin");
        m_replay.write(f.stream());
        f.commit();
    }
    std::ostringstream rng;
    rng << m_rng;
    double seconds = m_seconds_before;
    for (size_t i = 0; i < m_curve.size(); ++i)
        if (static_cast<int>(i) >= m_start) seconds += m_curve[i].seconds;
    json state{{"next_round", next_round},
               {"rng", rng.str()},
               {"curve", curve_json(m_curve)},
               {"hidden", m_c.shape.hidden},
               {"dueling", m_c.shape.dueling},
               {"replay_capacity", m_c.replay_capacity},
               {"seconds", seconds}};
    write_file_atomic(dir / "state.json", state.dump(1) + "\n");
    m_learner.online().save(staging / "policy.pt");
    write_report(staging.path(), m_c, m_curve, seconds);
}

void Trainer::resume() {
    fs::path dir = m_c.out / "checkpoint";
    if (!fs::exists(dir / "state.json"))
        throw UsageError("--resume: " + m_c.out.string() + " holds no checkpoint of train (checkpoint/state.json)");
    json state = json::parse(read_file(dir / "state.json"));
    if (state.at("hidden").get<std::vector<int>>() != m_c.shape.hidden ||
        state.at("dueling").get<bool>() != m_c.shape.dueling ||
        state.at("replay_capacity").get<size_t>() != m_c.replay_capacity)
        throw UsageError("--resume: the checkpoint in " + m_c.out.string() +
                         " has another network or replay capacity (--hidden, --dueling, --replay-capacity)");
    m_learner.load(dir);
    std::ifstream replay(dir / "replay.bin", std::ios::binary);
    m_replay.read(replay);
    std::istringstream rng(state.at("rng").get<std::string>());
    rng >> m_rng;
    m_curve = curve_from_json(state.at("curve"));
    m_start = state.at("next_round");
    m_seconds_before = state.at("seconds");
}

void print_round(const RoundStats& s, int rounds) {
    if (quiet()) return;
    std::fprintf(
        stderr,
        "train: round %d/%d%s: mean reward %.4f, conflict rate %.2f%%, avg waiting %.2f s, %.0f vehicle-steps/s, "
        "epsilon %.2f, replay %ld, updates %ld [%.1f s, learning %.1f s]\n",
        s.round, rounds, s.epsilon == 0 ? " (greedy)" : "", s.mean_reward, 100 * s.conflict_rate, s.avg_waiting_time,
        s.steps_per_second, s.epsilon, s.replay, s.updates, s.seconds, s.learn_seconds);
}

void Trainer::run() {
    OutputClaim claim(m_c.out, "train", m_c.scenarios);
    if (m_c.resume) resume();
    auto staging = std::make_unique<StagingDir>(claim);
    // After the staging directory, so that on an error the workers writing into it stop first.
    RolloutWorkers workers(m_c.self, m_c.jobs);
    const int end = m_c.stop_after > 0 ? std::min(m_c.rounds, m_start + m_c.stop_after) : m_c.rounds;
    for (int r = m_start; r < end; ++r) {
        m_curve.push_back(round(r, staging->path() / ".work", workers));
        print_round(m_curve.back(), m_c.rounds);
        if ((r + 1) % m_c.checkpoint_every == 0 || r + 1 == end) {
            checkpoint(*staging, r + 1);
            staging->commit();
            if (r + 1 < end) staging = std::make_unique<StagingDir>(claim);
        }
    }
}

}  // namespace

void train(const TrainConfig& c) {
    validate(c);
    if (c.self.empty()) throw Error("train needs the path of its own program for the rollout workers");
    use_one_thread();
    Trainer trainer(c);
    trainer.run();
}

void run_worker(const fs::path& dir) {
    use_one_thread();
    auto [spec, options] = learn::read_episode_spec(dir / "episode.json");
    Net net = Net::load(dir.parent_path() / "policy.pt");
    // The worker only acts: the Eigen copy of the network decides as the TorchScript one does,
    // at a fraction of the cost per step.
    auto mlp = net.to_mlp();
    learn::QFunction q = [&net, &mlp](const float* observation) {
        return mlp ? mlp->q_values(observation) : net.q_values(observation);
    };
    std::vector<learn::Transition> transitions;
    auto stats = learn::run_episode(spec, options, q, transitions);
    learn::write_transitions(dir / "transitions.bin", transitions);
    learn::write_stats(dir / "stats.json", stats);
}

}  // namespace crossroads::qnet
