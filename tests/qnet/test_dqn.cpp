// The DQN update's pieces: double-Q targets, the in-place Adam step, and a short training run that
// is deterministic and lowers the loss on a fixed batch.
#include "qnet/dqn.hpp"
#include "qnet/dqn_math.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crossroads;
using namespace crossroads::qnet;

TEST(DoubleQ, TheOnlineNetworkPicksTheTargetNetworkValues) {
    auto reward = torch::tensor({1.0f, 0.5f, 2.0f});
    auto discount = torch::tensor({0.9f, 0.9f, 0.0f});  // the last one is terminal
    auto online = torch::tensor({{1.0f, 2.0f}, {3.0f, 0.0f}, {0.0f, 5.0f}});
    auto target = torch::tensor({{10.0f, 20.0f}, {30.0f, 40.0f}, {50.0f, 60.0f}});
    auto y = double_q_targets(reward, discount, online, target, true);
    // a* = go, stop, go (online); values from target: 20, 30, (terminal)
    EXPECT_FLOAT_EQ(y[0].item<float>(), 1.0f + 0.9f * 20.0f);
    EXPECT_FLOAT_EQ(y[1].item<float>(), 0.5f + 0.9f * 30.0f);
    EXPECT_FLOAT_EQ(y[2].item<float>(), 2.0f);
    // Plain DQN takes the target network's own maximum: 40 for the second.
    auto plain = double_q_targets(reward, discount, online, target, false);
    EXPECT_FLOAT_EQ(plain[1].item<float>(), 0.5f + 0.9f * 40.0f);
}

TEST(Adam, TheInPlaceStepIsKingmaAndBas) {
    auto p = torch::tensor({1.0f, -2.0f});
    auto m = torch::zeros({2}), v = torch::zeros({2});
    auto g = torch::tensor({0.5f, -1.0f});
    adam_step(p, g, m, v, 1, 0.1, 0.9, 0.999, 1e-8);
    // Step 1: m_hat = g, v_hat = g^2, so p -= lr * g / (|g| + eps) = lr * sign(g).
    EXPECT_NEAR(p[0].item<float>(), 0.9f, 1e-6);
    EXPECT_NEAR(p[1].item<float>(), -1.9f, 1e-6);
    adam_step(p, g, m, v, 2, 0.1, 0.9, 0.999, 1e-8);  // the same gradient again: the same step
    EXPECT_NEAR(p[0].item<float>(), 0.8f, 1e-5);
    EXPECT_NEAR(m[0].item<float>(), 0.5f * (1 - 0.81f), 1e-6);  // 0.9 * 0.05 + 0.1 * 0.5
}

namespace {

std::vector<learn::Transition> batch_of(int n) {
    std::vector<learn::Transition> out(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        auto& t = out[static_cast<size_t>(i)];
        for (size_t k = 0; k < t.obs.size(); ++k)
            t.obs[k] = static_cast<float>((i * 31 + static_cast<int>(k) * 7) % 11) / 11.0f;
        t.action = static_cast<uint8_t>(i % 2);
        t.reward = i % 2 ? 0.5f : -0.5f;
        t.discount = 0;  // terminal: the targets are the rewards, so the loss can go to zero
    }
    return out;
}

std::vector<float> train_steps(int steps, std::vector<float>* first = nullptr) {
    NetShape shape;
    shape.hidden = {32, 32};
    DqnLearner learner(shape, DqnOptions{}, 5);
    auto data = batch_of(16);
    std::vector<const learn::Transition*> batch;
    for (const auto& t : data) batch.push_back(&t);
    std::vector<float> weights(batch.size(), 1.0f), td;
    for (int s = 0; s < steps; ++s) {
        td = learner.train(batch, weights);
        if (s == 0 && first) *first = td;
    }
    EXPECT_EQ(learner.updates(), steps);
    return td;
}

double mean_abs(const std::vector<float>& v) {
    double s = 0;
    for (float x : v) s += std::fabs(x);
    return s / static_cast<double>(v.size());
}

}  // namespace

TEST(Dqn, TrainingIsDeterministicAndFitsAFixedBatch) {
    std::vector<float> first;
    auto a = train_steps(200, &first);
    auto b = train_steps(200);
    EXPECT_EQ(a, b);  // same seed, one thread: the same numbers
    EXPECT_LT(mean_abs(a), 0.2 * mean_abs(first));
}

TEST(Dqn, SaveAndLoadContinueTheSameRun) {
    NetShape shape;
    shape.hidden = {16};
    auto data = batch_of(8);
    std::vector<const learn::Transition*> batch;
    for (const auto& t : data) batch.push_back(&t);
    std::vector<float> weights(batch.size(), 1.0f);
    DqnLearner a(shape, DqnOptions{}, 3), b(shape, DqnOptions{}, 99);
    for (int s = 0; s < 5; ++s) a.train(batch, weights);
    auto dir = std::filesystem::temp_directory_path() / ("qnet-save-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    a.save(dir);
    b.load(dir);
    std::filesystem::remove_all(dir);
    EXPECT_EQ(b.updates(), 5);
    EXPECT_EQ(a.train(batch, weights), b.train(batch, weights));  // networks and Adam's moments restored
}
