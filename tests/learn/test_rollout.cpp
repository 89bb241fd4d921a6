// A training rollout runs eval's own CaseRun: with a Q-function that always prefers Go and no
// exploration it decides as eval's `go` policy does, so the conflict rates agree exactly.
#include "learn/rollout.hpp"

#include "eval/runner.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <cstring>

using namespace crossroads;

namespace {

learn::EpisodeSpec spec() {
    learn::EpisodeSpec s;
    s.scenario = test::source_dir() / "tests" / "eval" / "packs" / "cross";
    s.rv_rate = 1.0;
    s.seed = 42;
    s.warmup = 50;
    s.steps = 250;
    s.epsilon = 0;
    return s;
}

const learn::QFunction always_go = [](const float*) { return std::array<float, 2>{0.f, 1.f}; };

// eval's `go` on the episode's pack, rate, seed and steps: the scenario-wide row of its run.
eval::ResultRow eval_go(bool control_right) {
    eval::EvalConfig c;
    c.scenario = spec().scenario;
    c.policies = {"go"};
    c.rv_rates = {1.0};
    c.warmup = spec().warmup;
    c.steps = spec().steps;
    c.control_right = control_right;
    for (const auto& row : eval::run_case(c, {"go", 1.0, spec().seed}).rows)
        if (row.intersection == "all" && row.stream == "all") return row;
    ADD_FAILURE() << "no scenario-wide row";
    return {};
}

}  // namespace

TEST(Rollout, DecidesAsEvalsGoPolicyWithTheSameMechanism) {
    std::vector<learn::Transition> transitions;
    auto stats = learn::run_episode(spec(), {}, always_go, transitions);
    ASSERT_GT(stats.decisions, 100);
    ASSERT_FALSE(transitions.empty());
    for (const auto& t : transitions) EXPECT_EQ(t.action, 1);

    auto all = eval_go(false);
    ASSERT_TRUE(all.conflict_rate);
    EXPECT_DOUBLE_EQ(stats.conflict_rate(), *all.conflict_rate);
    EXPECT_DOUBLE_EQ(stats.avg_waiting_time, all.avg_waiting_time);
}

TEST(Rollout, ControllingRightTurnsDecidesAsEvalDoesWithControlRight) {
    learn::RolloutOptions options;
    options.control_right = true;
    std::vector<learn::Transition> eight, twelve;
    auto s8 = learn::run_episode(spec(), {}, always_go, eight);
    auto s12 = learn::run_episode(spec(), options, always_go, twelve);
    EXPECT_GT(s12.decisions, s8.decisions);  // the right-turning RVs decide too

    auto all = eval_go(true);
    ASSERT_TRUE(all.conflict_rate);
    EXPECT_DOUBLE_EQ(s12.conflict_rate(), *all.conflict_rate);
    EXPECT_DOUBLE_EQ(s12.avg_waiting_time, all.avg_waiting_time);
}

TEST(Rollout, RewardsFollowEquationThreeAndTheRunIsReproducible) {
    auto s = spec();
    s.epsilon = 0.5;
    s.explore_seed = 9;
    std::vector<learn::Transition> a, b;
    auto sa = learn::run_episode(s, {1, 0.99, {}}, always_go, a);
    auto sb = learn::run_episode(s, {1, 0.99, {}}, always_go, b);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(learn::Transition)), 0);
    EXPECT_EQ(sa.reward_sum, sb.reward_sum);
    bool stops = false;
    for (const auto& t : a) {
        // One-step rewards: a Stop's is -w/w_max in [-1, 0]; a Go's is w/w_max, minus 1 on a conflict.
        if (t.action == 0) {
            stops = true;
            EXPECT_LE(t.reward, 0.f);
            EXPECT_GE(t.reward, -1.f);
        } else {
            EXPECT_GE(t.reward, -1.f);
            EXPECT_LE(t.reward, 1.f);
        }
        EXPECT_TRUE(t.discount == 0.f || std::abs(t.discount - 0.99f) < 1e-6f);
    }
    EXPECT_TRUE(stops);  // epsilon 0.5: about a quarter of the decisions are random Stops
}

TEST(Rollout, EpisodeFilesRoundTrip) {
    auto dir = test::scratch_dir("learn-episode-files");
    std::vector<learn::Transition> ts(3);
    ts[1].obs[5] = 0.25f;
    ts[2].action = 1;
    ts[2].discount = 0.5f;
    learn::write_transitions(dir / "t.bin", ts);
    auto back = learn::read_transitions(dir / "t.bin");
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back[1].obs[5], 0.25f);
    EXPECT_EQ(back[2].action, 1);
    auto s = spec();
    learn::write_episode_spec(dir / "e.json", s, {5, 0.9, {2, 100, -3}, true});
    auto [s2, o2] = learn::read_episode_spec(dir / "e.json");
    EXPECT_EQ(s2.scenario, s.scenario);
    EXPECT_EQ(o2.n_step, 5);
    EXPECT_EQ(o2.reward.conflict_punishment, -3);
    EXPECT_TRUE(o2.control_right);
}
