// The reward of equations 3-5 on hand-made snapshots.
#include "learn/reward.hpp"

#include <gtest/gtest.h>

using namespace crossroads;
using crossroads::policy::Action;

namespace {

policy::ZoneVehicle vehicle(int stream, double waiting, bool rv = true) {
    policy::ZoneVehicle v;
    v.stream = stream;
    v.waiting = waiting;
    v.is_rv = rv;
    return v;
}

}  // namespace

TEST(Reward, StreamWaitingIsTheMeanOverEveryVehicleOfTheStream) {
    policy::JunctionSnapshot snap;
    snap.zone = {vehicle(3, 40), vehicle(3, 20, false), vehicle(3, 0), vehicle(0, 100)};
    EXPECT_DOUBLE_EQ(learn::stream_waiting(snap, 3), 20.0);  // (40 + 20 + 0) / 3, HVs included
    EXPECT_DOUBLE_EQ(learn::stream_waiting(snap, 0), 100.0);
    EXPECT_DOUBLE_EQ(learn::stream_waiting(snap, 7), 0.0);  // nobody on it
}

TEST(Reward, StopIsPunishedAndGoRewardedByTheNormalizedWaitingTime) {
    EXPECT_DOUBLE_EQ(learn::reward(Action::stop, 50, false), -0.25);  // -50 / 200
    EXPECT_DOUBLE_EQ(learn::reward(Action::go, 50, false), 0.25);
    EXPECT_DOUBLE_EQ(learn::reward(Action::go, 0, false), 0.0);
}

TEST(Reward, AConflictCostsMinusOne) {
    EXPECT_DOUBLE_EQ(learn::reward(Action::go, 50, true), 0.25 - 1.0);
    EXPECT_DOUBLE_EQ(learn::reward(Action::go, 0, true), -1.0);
}

TEST(Reward, WaitingBeyondWMaxIsClippedAndTheOptionsApply) {
    EXPECT_DOUBLE_EQ(learn::reward(Action::stop, 500, false), -1.0);
    learn::RewardOptions o;
    o.lambda_local = 2;
    o.w_max = 100;
    o.conflict_punishment = -0.5;
    EXPECT_DOUBLE_EQ(learn::reward(Action::go, 50, true, o), 2 * 0.5 - 0.5);
}

TEST(Reward, TheGlobalTermChargesTheZonesWaitingWhicheverTheAction) {
    policy::JunctionSnapshot snap;
    snap.zone = {vehicle(3, 40), vehicle(0, 100, false), vehicle(5, 10)};
    EXPECT_DOUBLE_EQ(learn::zone_waiting(snap), 50.0);
    EXPECT_DOUBLE_EQ(learn::zone_waiting(policy::JunctionSnapshot{}), 0.0);
    learn::RewardOptions o;
    EXPECT_DOUBLE_EQ(learn::reward(Action::go, 50, false, o, 100), 0.25);  // off by default: the paper's
    o.lambda_global = 2;
    EXPECT_DOUBLE_EQ(learn::reward(Action::go, 50, false, o, 100), 0.25 - 2 * 0.5);
    EXPECT_DOUBLE_EQ(learn::reward(Action::stop, 50, true, o, 100), -0.25 - 1.0 - 2 * 0.5);
    EXPECT_DOUBLE_EQ(learn::reward(Action::stop, 0, false, o, 900), -2.0);  // clipped at w_max
}
