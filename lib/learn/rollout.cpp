#include "learn/rollout.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "eval/case_run.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

namespace crossroads::learn {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// A decision the exploring policy took this step, before the mechanism saw it.
struct Decision {
    int index;  // into the snapshot's zone
    int action;
    Observation obs;
};

// Epsilon-greedy on Q; records every decision with its observation for the rollout.
class ExploringPolicy : public policy::Policy {
public:
    ExploringPolicy(const QFunction& q, double epsilon, uint64_t seed, std::vector<Decision>& record)
        : m_q(q), m_epsilon(epsilon), m_rng(seed), m_record(record) {}
    std::string name() const override { return "train"; }
    bool needs_observation() const override { return true; }
    policy::Action decide_one(const policy::PolicyInput&, int index, const float* observation) override {
        int action;
        if (m_uniform(m_rng) < m_epsilon) {
            action = m_uniform(m_rng) < 0.5 ? 1 : 0;
        } else {
            auto q = m_q(observation);
            action = q[1] > q[0] ? 1 : 0;
        }
        Decision d{index, action, {}};
        std::memcpy(d.obs.data(), observation, sizeof(float) * d.obs.size());
        m_record.push_back(d);
        return action ? policy::Action::go : policy::Action::stop;
    }

private:
    const QFunction& m_q;
    double m_epsilon;
    std::mt19937_64 m_rng;
    std::uniform_real_distribution<double> m_uniform{0.0, 1.0};
    std::vector<Decision>& m_record;
};

// Per RV (by the runner's id rank): its trajectory and the decision waiting for its reward.
struct Trajectory {
    NStepBuilder steps;
    int stream = -1;
    int action = -1;  // the latest decision's action, -1 when none waits for a reward
    bool conflict = false;
    long last_step = -1;
};

class Collector {
public:
    Collector(const RolloutOptions& o, const EpisodeSpec& spec, std::vector<Transition>& out, EpisodeStats& stats)
        : m_options(o), m_spec(spec), m_out(out), m_stats(stats) {}
    std::vector<Decision>& record(size_t junction) {
        if (m_records.size() <= junction) m_records.resize(junction + 1);
        return m_records[junction];
    }
    void decided(int step, size_t junction, const policy::JunctionSnapshot& snap,
                 const std::vector<policy::Action>& actions);
    // The run was cut off: the RVs still in a zone have no end to their trajectories, and a
    // terminal transition would tell the learner that waiting ends there; they are dropped.
    void finish() { m_trajectories.clear(); }

private:
    const RolloutOptions& m_options;
    const EpisodeSpec& m_spec;
    std::vector<Transition>& m_out;
    EpisodeStats& m_stats;
    std::deque<std::vector<Decision>> m_records;  // a deque: the policies hold references while it grows
    std::vector<std::map<long, Trajectory>> m_trajectories;
    std::vector<Transition> m_discard;  // transitions completed during the warm-up
};

// At step k, for junction j: the rewards of step k-1's decisions (their stream's waiting time
// now), the trajectories of RVs no longer controlled closed, and this step's decisions added.
void Collector::decided(int step, size_t j, const policy::JunctionSnapshot& snap,
                        const std::vector<policy::Action>& actions) {
    if (m_trajectories.size() <= j) m_trajectories.resize(j + 1);
    auto& trajectories = m_trajectories[j];
    const bool keep = step >= m_spec.warmup;
    const double zone = m_options.reward.lambda_global != 0 ? zone_waiting(snap) : 0.0;
    for (auto& [rank, t] : trajectories) {
        if (t.action < 0) continue;
        double r = reward(t.action ? policy::Action::go : policy::Action::stop, stream_waiting(snap, t.stream),
                          t.conflict, m_options.reward, zone);
        t.steps.reward(r);
        t.action = -1;
        if (keep) m_stats.reward_sum += r;
    }
    for (const auto& d : record(j)) {
        const auto& zv = snap.zone[static_cast<size_t>(d.index)];
        auto [it, fresh] =
            trajectories.try_emplace(zv.id_rank, Trajectory{NStepBuilder(m_options.n_step, m_options.gamma)});
        Trajectory& t = it->second;
        t.stream = zv.stream;
        t.action = d.action;
        t.conflict = d.action == 1 && actions[static_cast<size_t>(d.index)] == policy::Action::stop;
        t.last_step = step;
        std::vector<Transition>& sink = keep ? m_out : m_discard;
        t.steps.decide(d.obs, d.action, sink);
        if (keep) {
            ++m_stats.decisions;
            if (t.conflict) ++m_stats.conflicts;
        }
    }
    record(j).clear();
    for (auto it = trajectories.begin(); it != trajectories.end();) {
        if (it->second.last_step < step) {  // left the zone (crossed) or became an HV
            it->second.steps.finish(keep ? m_out : m_discard);
            it = trajectories.erase(it);
        } else {
            ++it;
        }
    }
    m_discard.clear();
}

}  // namespace

EpisodeStats run_episode(const EpisodeSpec& spec, const RolloutOptions& options, const QFunction& q,
                         std::vector<Transition>& out) {
    auto start = std::chrono::steady_clock::now();
    eval::EvalConfig config;
    config.scenario = spec.scenario;
    config.warmup = spec.warmup;
    config.steps = spec.steps;
    config.demand_scale = spec.demand_scale;
    config.control_right = options.control_right;
    eval::CaseSpec case_spec{"train", spec.rv_rate, spec.seed};
    EpisodeStats stats;
    Collector collector(options, spec, out, stats);
    auto factory = [&](size_t j, const policy::ControlledJunction&) -> std::unique_ptr<policy::Policy> {
        return std::make_unique<ExploringPolicy>(q, spec.epsilon, spec.explore_seed * 1000003ull + j,
                                                 collector.record(j));
    };
    eval::CaseRun run(config, case_spec, factory);
    auto decided = [&](int step, size_t j, const policy::JunctionSnapshot& snap, const std::vector<uint8_t>&,
                       const std::vector<policy::Action>& actions) { collector.decided(step, j, snap, actions); };
    while (!run.done()) run.step({}, decided);
    collector.finish();
    eval::Results results = run.finish();
    stats.avg_waiting_time = results.runs.front().avg_waiting_time;
    stats.vehicle_steps = results.runs.front().vehicle_steps;
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

void write_episode_spec(const fs::path& file, const EpisodeSpec& s, const RolloutOptions& o) {
    json j{{"scenario", s.scenario.string()},
           {"rv_rate", s.rv_rate},
           {"demand_scale", s.demand_scale},
           {"seed", s.seed},
           {"warmup", s.warmup},
           {"steps", s.steps},
           {"epsilon", s.epsilon},
           {"explore_seed", s.explore_seed},
           {"n_step", o.n_step},
           {"gamma", o.gamma},
           {"lambda_local", o.reward.lambda_local},
           {"w_max", o.reward.w_max},
           {"conflict_punishment", o.reward.conflict_punishment},
           {"lambda_global", o.reward.lambda_global},
           {"control_right", o.control_right}};
    write_file_atomic(file, j.dump(1) + "\n");
}

std::pair<EpisodeSpec, RolloutOptions> read_episode_spec(const fs::path& file) {
    json j = json::parse(read_file(file));
    EpisodeSpec s;
    RolloutOptions o;
    s.scenario = j.at("scenario").get<std::string>();
    s.rv_rate = j.at("rv_rate");
    s.demand_scale = j.at("demand_scale");
    s.seed = j.at("seed");
    s.warmup = j.at("warmup");
    s.steps = j.at("steps");
    s.epsilon = j.at("epsilon");
    s.explore_seed = j.at("explore_seed");
    o.n_step = j.at("n_step");
    o.gamma = j.at("gamma");
    o.reward.lambda_local = j.at("lambda_local");
    o.reward.w_max = j.at("w_max");
    o.reward.conflict_punishment = j.at("conflict_punishment");
    o.reward.lambda_global = j.value("lambda_global", 0.0);
    o.control_right = j.value("control_right", false);
    return {s, o};
}

namespace {
constexpr char kTransitionsMagic[8] = {'C', 'R', 'T', 'R', '1', 0, 0, 0};
}

void write_transitions(const fs::path& file, const std::vector<Transition>& transitions) {
    AtomicFile f(file);
    uint64_t n = transitions.size();
    f.stream().write(kTransitionsMagic, sizeof kTransitionsMagic);
    f.stream().write(reinterpret_cast<const char*>(&n), sizeof n);
    f.stream().write(reinterpret_cast<const char*>(transitions.data()),
                     static_cast<std::streamsize>(n * sizeof(Transition)));
    f.commit();
}

std::vector<Transition> read_transitions(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    char magic[8] = {};
    uint64_t n = 0;
    in.read(magic, sizeof magic);
    in.read(reinterpret_cast<char*>(&n), sizeof n);
    if (!in || std::memcmp(magic, kTransitionsMagic, sizeof magic) != 0)
        throw Error("not a transitions file: " + file.string());
    std::vector<Transition> out(n);
    in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(n * sizeof(Transition)));
    if (!in) throw Error("truncated transitions file: " + file.string());
    return out;
}

void write_stats(const fs::path& file, const EpisodeStats& s) {
    json j{{"reward_sum", s.reward_sum},       {"decisions", s.decisions},
           {"conflicts", s.conflicts},         {"avg_waiting_time", s.avg_waiting_time},
           {"vehicle_steps", s.vehicle_steps}, {"seconds", s.seconds}};
    write_file_atomic(file, j.dump(1) + "\n");
}

EpisodeStats read_stats(const fs::path& file) {
    json j = json::parse(read_file(file));
    EpisodeStats s;
    s.reward_sum = j.at("reward_sum");
    s.decisions = j.at("decisions");
    s.conflicts = j.at("conflicts");
    s.avg_waiting_time = j.at("avg_waiting_time");
    s.vehicle_steps = j.at("vehicle_steps");
    s.seconds = j.at("seconds");
    return s;
}

}  // namespace crossroads::learn
