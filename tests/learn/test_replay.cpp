// Prioritised replay: priorities, sampling frequencies, importance-sampling weights, the ring and
// the checkpoint form.
#include "learn/replay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

using namespace crossroads::learn;

namespace {

Transition tagged(float tag) {
    Transition t;
    t.obs[0] = tag;
    t.reward = tag;
    return t;
}

}  // namespace

TEST(Replay, NewTransitionsGetTheLargestPrioritySeen) {
    PrioritizedReplay r(8, 0.5);
    r.add(tagged(0));
    EXPECT_DOUBLE_EQ(r.weight_of(0), 1.0);  // max priority 1 at the start, 1^0.5
    r.update({0}, {3.0f});
    EXPECT_NEAR(r.weight_of(0), std::sqrt(3.0 + PrioritizedReplay::kEpsilon), 1e-9);
    r.add(tagged(1));
    EXPECT_NEAR(r.weight_of(1), std::sqrt(3.0 + PrioritizedReplay::kEpsilon), 1e-9);
    EXPECT_NEAR(r.total(), 2 * std::sqrt(3.0 + PrioritizedReplay::kEpsilon), 1e-9);
}

TEST(Replay, SamplesInProportionToPriorityToTheAlphaWithMatchingWeights) {
    PrioritizedReplay r(4, 0.5);
    for (int i = 0; i < 4; ++i) r.add(tagged(static_cast<float>(i)));
    r.update({0, 1, 2, 3}, {1.0f, 4.0f, 9.0f, 16.0f});  // p^0.5 = 1, 2, 3, 4 (+ epsilon): shares 0.1 .. 0.4
    std::mt19937_64 rng(7);
    std::map<size_t, int> counts;
    const int batches = 5000;
    for (int b = 0; b < batches; ++b) {
        auto s = r.sample(4, 1.0, rng);
        for (size_t k = 0; k < s.indices.size(); ++k) {
            ++counts[s.indices[k]];
            EXPECT_LE(s.weights[k], 1.0f);
            EXPECT_GT(s.weights[k], 0.0f);
        }
    }
    for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(counts[i] / (4.0 * batches), (i + 1) / 10.0, 0.01) << "index " << i;
}

TEST(Replay, ImportanceWeightsAreNormalizedByTheirMaximum) {
    PrioritizedReplay r(2, 1.0);
    r.add(tagged(0));
    r.add(tagged(1));
    r.update({0, 1}, {1.0f, 3.0f});  // P = 0.25, 0.75
    std::mt19937_64 rng(1);
    auto s = r.sample(2, 1.0, rng);  // stratified: one from each half of the mass: index 0, then 1
    ASSERT_EQ(s.indices, (std::vector<size_t>{0, 1}));
    EXPECT_FLOAT_EQ(s.weights[0], 1.0f);
    EXPECT_NEAR(s.weights[1], (1 / (2 * 0.75)) / (1 / (2 * 0.25)), 1e-5);  // = 1/3
}

TEST(Replay, TheRingReplacesTheOldestAndTheCheckpointFormRoundTrips) {
    PrioritizedReplay r(3, 0.5);
    for (int i = 0; i < 5; ++i) r.add(tagged(static_cast<float>(i)));
    EXPECT_EQ(r.size(), 3u);
    EXPECT_EQ(r.at(0).reward, 3.f);  // slots 0, 1 overwritten by 3, 4
    EXPECT_EQ(r.at(2).reward, 2.f);
    r.update({1}, {8.0f});
    std::stringstream buffer;
    r.write(buffer);
    PrioritizedReplay back(3, 0.5);
    back.read(buffer);
    EXPECT_EQ(back.size(), 3u);
    EXPECT_DOUBLE_EQ(back.total(), r.total());
    EXPECT_EQ(back.at(1).reward, 4.f);
    back.add(tagged(9));  // continues the ring where it was (slot 2) with the max priority (8)
    EXPECT_EQ(back.at(2).reward, 9.f);
    EXPECT_NEAR(back.weight_of(2), std::sqrt(8.0 + PrioritizedReplay::kEpsilon), 1e-9);
}
