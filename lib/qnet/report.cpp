#include "qnet/report.hpp"

#include "core/output.hpp"
#include "format/csv.hpp"
#include "format/svg.hpp"
#include "qnet/train.hpp"

#include <sstream>

namespace crossroads::qnet {
namespace fs = std::filesystem;
using json = nlohmann::json;

json curve_json(const std::vector<RoundStats>& curve) {
    json out = json::array();
    for (const auto& s : curve)
        out.push_back({{"round", s.round},
                       {"epsilon", s.epsilon},
                       {"mean_reward", s.mean_reward},
                       {"conflict_rate", s.conflict_rate},
                       {"avg_waiting_time", s.avg_waiting_time},
                       {"steps_per_second", s.steps_per_second},
                       {"vehicle_steps", s.vehicle_steps},
                       {"decisions", s.decisions},
                       {"replay", s.replay},
                       {"updates", s.updates},
                       {"seconds", s.seconds},
                       {"learn_seconds", s.learn_seconds}});
    return out;
}

std::vector<RoundStats> curve_from_json(const json& j) {
    std::vector<RoundStats> out;
    for (const auto& e : j) {
        RoundStats s;
        s.round = e.at("round");
        s.epsilon = e.at("epsilon");
        s.mean_reward = e.at("mean_reward");
        s.conflict_rate = e.at("conflict_rate");
        s.avg_waiting_time = e.at("avg_waiting_time");
        s.steps_per_second = e.at("steps_per_second");
        s.vehicle_steps = e.at("vehicle_steps");
        s.decisions = e.at("decisions");
        s.replay = e.at("replay");
        s.updates = e.at("updates");
        s.seconds = e.at("seconds");
        s.learn_seconds = e.at("learn_seconds");
        out.push_back(s);
    }
    return out;
}

namespace {

std::string curve_csv(const std::vector<RoundStats>& curve) {
    std::string out =
        "round,epsilon,mean_reward,conflict_rate,avg_waiting_time,vehicle_steps_per_second,decisions,replay,updates,"
        "seconds,learn_seconds\n";
    for (const auto& s : curve)
        out += std::to_string(s.round) + "," + format::csv_number(s.epsilon, 4) + "," +
               format::csv_number(s.mean_reward, 6) + "," + format::csv_number(s.conflict_rate, 6) + "," +
               format::csv_number(s.avg_waiting_time, 4) + "," + format::csv_number(s.steps_per_second, 0) + "," +
               std::to_string(s.decisions) + "," + std::to_string(s.replay) + "," + std::to_string(s.updates) + "," +
               format::csv_number(s.seconds, 2) + "," + format::csv_number(s.learn_seconds, 2) + "\n";
    return out;
}

// One curve per measure, exploring rounds and greedy (evaluation) rounds as two lines.
std::string plot(const std::vector<RoundStats>& curve, double RoundStats::*field, const std::string& title,
                 const std::string& y_label) {
    format::Series exploring{"exploring rounds", {}, {}}, greedy{"greedy rounds (epsilon 0)", {}, {}};
    for (const auto& s : curve) {
        auto& line = s.epsilon == 0 ? greedy : exploring;
        line.x.push_back(s.round);
        line.y.push_back(s.*field);
    }
    std::vector<format::Series> series;
    if (!exploring.x.empty()) series.push_back(exploring);
    if (!greedy.x.empty()) series.push_back(greedy);
    format::LineOptions o;
    o.title = title;
    o.x_label = "round";
    o.y_label = y_label;
    return format::svg_lines(series, o);
}

json record(const TrainConfig& c, const std::vector<RoundStats>& curve, double seconds) {
    std::vector<std::string> scenarios;
    for (const auto& s : c.scenarios) scenarios.push_back(s.string());
    return {{"command", c.command_line},
            {"seed", c.seed},
            {"scenarios", scenarios},
            {"rv_rates", c.rv_rates},
            {"demand_scales", c.demand_scales},
            {"rounds", c.rounds},
            {"rounds_done", curve.size()},
            {"jobs", c.jobs},
            {"episode_steps", c.episode_steps},
            {"episode_warmup", c.episode_warmup},
            {"hidden", c.shape.hidden},
            {"dueling", c.shape.dueling},
            {"double_q", c.dqn.double_q},
            {"n_step", c.rollout.n_step},
            {"gamma", c.rollout.gamma},
            {"learning_rate", c.dqn.learning_rate},
            {"batch", c.batch},
            {"replay_capacity", c.replay_capacity},
            {"priority_alpha", c.priority_alpha},
            {"priority_beta", c.priority_beta},
            {"epsilon_start", c.epsilon_start},
            {"epsilon_end", c.epsilon_end},
            {"epsilon_fraction", c.epsilon_fraction},
            {"updates_per_round", c.updates_per_round},
            {"target_update", c.target_update},
            {"learn_start", c.learn_start},
            {"eval_every", c.eval_every},
            {"lambda_local", c.rollout.reward.lambda_local},
            {"w_max", c.rollout.reward.w_max},
            {"conflict_punishment", c.rollout.reward.conflict_punishment},
            {"lambda_global", c.rollout.reward.lambda_global},
            {"control_right", c.rollout.control_right},
            {"training_seconds", seconds},
            {"policy", "policy.pt"},
            {"policy_format", "TorchScript: observation [N, 97] (wang2024-97) -> Q [N, 2] (stop, go)"}};
}

}  // namespace

void write_report(const fs::path& dir, const TrainConfig& c, const std::vector<RoundStats>& curve, double seconds) {
    write_file_atomic(dir / "curve.csv", curve_csv(curve));
    write_file_atomic(dir / "train.json", record(c, curve, seconds).dump(1) + "\n");
    std::ostringstream body;
    body << "<p>" << curve.size() << " of " << c.rounds << " rounds, " << format::csv_number(seconds / 60, 1)
         << " min of training; the command is in train.json.</p>\n";
    body << "<h2>Mean reward per decision</h2>\n" << plot(curve, &RoundStats::mean_reward, "Mean reward", "reward");
    body << "<h2>Conflict rate</h2>\n"
         << plot(curve, &RoundStats::conflict_rate, "Conflict rate", "conflict decisions / decisions");
    body << "<h2>Average waiting time</h2>\n"
         << plot(curve, &RoundStats::avg_waiting_time, "Average waiting time", "s");
    write_file_atomic(dir / "report.html", format::html_page("train: learning curve", body.str()));
}

}  // namespace crossroads::qnet
