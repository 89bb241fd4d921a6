// n-step transitions of one RV's trajectory.
#include "learn/nstep.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crossroads::learn;

namespace {

Observation obs(float tag) {
    Observation o{};
    o[0] = tag;
    return o;
}

}  // namespace

TEST(NStep, OneStepTransitionsBootstrapFromTheNextDecision) {
    NStepBuilder b(1, 0.9);
    std::vector<Transition> out;
    b.decide(obs(0), 1, out);
    b.reward(0.5);
    EXPECT_TRUE(out.empty());
    b.decide(obs(1), 0, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].obs[0], 0.f);
    EXPECT_EQ(out[0].action, 1);
    EXPECT_FLOAT_EQ(out[0].reward, 0.5f);
    EXPECT_FLOAT_EQ(out[0].discount, 0.9f);
    EXPECT_EQ(out[0].next[0], 1.f);
}

TEST(NStep, ThreeStepReturnsAndTheTerminalTail) {
    const double g = 0.5;
    NStepBuilder b(3, g);
    std::vector<Transition> out;
    const double r[] = {1, 2, 4, 8};
    for (int t = 0; t < 4; ++t) {
        b.decide(obs(static_cast<float>(t)), t % 2, out);
        b.reward(r[t]);
    }
    b.decide(obs(4), 0, out);  // o_4: completes t = 0 (o_3 came too early for it) and t = 1
    ASSERT_EQ(out.size(), 2u);
    EXPECT_FLOAT_EQ(out[0].reward, static_cast<float>(1 + g * 2 + g * g * 4));
    EXPECT_FLOAT_EQ(out[0].discount, static_cast<float>(g * g * g));
    EXPECT_EQ(out[0].next[0], 3.f);
    EXPECT_FLOAT_EQ(out[1].reward, static_cast<float>(2 + g * 4 + g * g * 8));
    EXPECT_EQ(out[1].next[0], 4.f);
    b.reward(16);
    b.finish(out);  // the RV left the zone: t = 2, 3, 4 end with discount 0
    ASSERT_EQ(out.size(), 5u);
    EXPECT_FLOAT_EQ(out[2].reward, static_cast<float>(4 + g * 8 + g * g * 16));
    EXPECT_FLOAT_EQ(out[3].reward, static_cast<float>(8 + g * 16));
    EXPECT_FLOAT_EQ(out[4].reward, 16.f);
    for (size_t i = 2; i < 5; ++i) EXPECT_EQ(out[i].discount, 0.f);
    EXPECT_TRUE(b.empty());
}

TEST(NStep, ADecisionWithoutItsRewardIsNotATransition) {
    NStepBuilder b(2, 0.99);
    std::vector<Transition> out;
    b.decide(obs(0), 1, out);
    b.finish(out);
    EXPECT_TRUE(out.empty());
}
