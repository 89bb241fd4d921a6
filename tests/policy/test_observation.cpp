// The observation's layout and values on a hand-made situation, and the V2V delivery model.
#include "support.hpp"

#include "policy/observation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crossroads;
using namespace crossroads::policy;
using crossroads::policy::test::fixture;
using crossroads::policy::test::S;
using crossroads::policy::test::vehicle;

TEST(Observation, StreamOrderIsRelativeToTheEgosLeg) {
    auto order = [](int leg) {
        std::vector<std::string> out;
        for (int s : observation_streams(leg)) out.push_back(stream_name(s));
        return out;
    };
    EXPECT_EQ(order(int(LegId::S)), (std::vector<std::string>{"S-C", "S-L", "W-C", "W-L", "N-C", "N-L", "E-C", "E-L"}));
    EXPECT_EQ(order(int(LegId::N)), (std::vector<std::string>{"N-C", "N-L", "E-C", "E-L", "S-C", "S-L", "W-C", "W-L"}));
    EXPECT_EQ(order(int(LegId::W)), (std::vector<std::string>{"W-C", "W-L", "N-C", "N-L", "E-C", "E-L", "S-C", "S-L"}));
    EXPECT_EQ(kObservationSize, 97);
}

TEST(Observation, TruthValuesOnAHandMadeSituation) {
    auto j = ControlledJunction::build(fixture("cross"), "C");
    JunctionSnapshot snap;
    // S-C: HV 2 m, RV 8 m (waited 10 s), HV 14 m, RV 20 m (waited 4 s), HV 26 m behind the last RV.
    snap.zone.push_back(vehicle(j, "S-C", 2, false, 0, 30));
    snap.zone.push_back(vehicle(j, "S-C", 8, true, 0, 10));
    snap.zone.push_back(vehicle(j, "S-C", 14, false, 0, 12));
    snap.zone.push_back(vehicle(j, "S-C", 20, true, 0, 4));
    snap.zone.push_back(vehicle(j, "S-C", 26, false, 0, 1));
    // E-L: one RV at the line that has waited 500 s (clipped to 1), nobody ahead.
    snap.zone.push_back(vehicle(j, "E-L", 0.5, true, 0, 500));
    // N-C: HVs only: no RV, so nothing is known (l = w = 0).
    snap.zone.push_back(vehicle(j, "N-C", 3, false, 0, 50));
    // W-C: 9 vehicles ahead of the last RV: more than the zone's capacity of 6, clipped to 1.
    for (int k = 0; k < 9; ++k) snap.zone.push_back(vehicle(j, "W-C", 1 + 3 * k, false));
    snap.zone.push_back(vehicle(j, "W-C", 29, true, 0, 100));
    snap.occupancy[size_t(S("W-L"))][3] = 1;
    snap.occupancy[size_t(S("N-C"))][0] = 1;
    snap.occupancy[size_t(S("S-C"))][9] = 1;

    StreamStats stats;
    truth_stats(snap, 30, stats);
    EXPECT_NEAR(stats.queue[size_t(S("S-C"))], 3.0 / 6.0, 1e-12);
    EXPECT_NEAR(stats.waiting[size_t(S("S-C"))], (10.0 + 4.0) / 2 / 200, 1e-12);
    EXPECT_NEAR(stats.queue[size_t(S("E-L"))], 0.0, 1e-12);
    EXPECT_NEAR(stats.waiting[size_t(S("E-L"))], 1.0, 1e-12);
    EXPECT_EQ(stats.queue[size_t(S("N-C"))], 0.0);
    EXPECT_EQ(stats.waiting[size_t(S("N-C"))], 0.0);
    EXPECT_NEAR(stats.queue[size_t(S("W-C"))], 1.0, 1e-12);
    EXPECT_NEAR(stats.waiting[size_t(S("W-C"))], 0.5, 1e-12);

    // The standing queue: everyone stands (speed 0) here, so it is the vehicles ahead of the
    // farthest one.
    std::array<double, kStreams> queue;
    standing_queue(snap, 30, queue);
    EXPECT_NEAR(queue[size_t(S("S-C"))], 4.0 / 6.0, 1e-12);  // HVs included, the HV at 26 m is its end
    EXPECT_EQ(queue[size_t(S("E-L"))], 0.0);                 // a queue of one has nobody ahead
    EXPECT_EQ(queue[size_t(S("N-C"))], 0.0);
    // Lanes queue apart: two more S-C vehicles standing on another lane are a queue of 1 there,
    // and the stream's queue is its longest lane's.
    for (double d : {1.0, 4.0}) {
        snap.zone.push_back(vehicle(j, "S-C", d, false));
        snap.zone.back().lane = 1000;
    }
    standing_queue(snap, 30, queue);
    EXPECT_NEAR(queue[size_t(S("S-C"))], 4.0 / 6.0, 1e-12);
    snap.zone.resize(snap.zone.size() - 2);
    EXPECT_NEAR(queue[size_t(S("W-C"))], 1.0, 1e-12);  // nine ahead, clipped

    // The ego: the RV at 8 m on S-C. Its order: S-C S-L W-C W-L N-C N-L E-C E-L.
    std::array<float, kObservationSize> o;
    o.fill(-1);
    build_observation(snap, stats, int(LegId::S), 8.0, 30, o.data());
    const float tol = 1e-6f;
    EXPECT_NEAR(o[0], 0.5f, tol);    // l S-C
    EXPECT_NEAR(o[1], 0.035f, tol);  // w S-C
    EXPECT_NEAR(o[2], 0.0f, tol);    // l S-L
    EXPECT_NEAR(o[4], 1.0f, tol);    // l W-C
    EXPECT_NEAR(o[5], 0.5f, tol);    // w W-C
    EXPECT_NEAR(o[8], 0.0f, tol);    // l N-C (HVs only)
    EXPECT_NEAR(o[15], 1.0f, tol);   // w E-L, clipped
    // Occupancy maps start at 16: m of slot k at 16 + 10 k.
    EXPECT_EQ(o[16 + 9], 1.0f);           // S-C segment 9
    EXPECT_EQ(o[16 + 10 * 3 + 3], 1.0f);  // W-L (slot 3) segment 3
    EXPECT_EQ(o[16 + 10 * 4 + 0], 1.0f);  // N-C (slot 4) segment 0
    float ones = 0;
    for (int k = 16; k < 96; ++k) ones += o[size_t(k)];
    EXPECT_EQ(ones, 3.0f);
    EXPECT_NEAR(o[96], 8.0f / 30.0f, tol);  // d
    for (float v : o) {
        EXPECT_GE(v, 0.0f);
        EXPECT_LE(v, 1.0f);
    }

    // The same situation seen from the E-L RV: its own leg first.
    build_observation(snap, stats, int(LegId::E), 0.5, 30, o.data());
    EXPECT_NEAR(o[3], 1.0f, tol);         // w E-L is slot 1
    EXPECT_NEAR(o[4], 0.5f, tol);         // S-C is slot 2 (E, S, W, N)
    EXPECT_EQ(o[16 + 10 * 2 + 9], 1.0f);  // S-C occupancy in slot 2
    EXPECT_NEAR(o[96], 0.5f / 30.0f, tol);
}

namespace {

JunctionSnapshot two_rvs(const ControlledJunction& j, double d_sender, double d_receiver) {
    JunctionSnapshot snap;
    snap.zone.push_back(vehicle(j, "N-C", d_sender, true, 0.0, 40));   // stopped: broadcasts
    snap.zone.push_back(vehicle(j, "S-C", d_receiver, true, 5.0, 0));  // moving receiver
    return snap;
}

}  // namespace

TEST(V2V, HopsByRange) {
    auto j = ControlledJunction::build(fixture("cross"), "C");
    std::array<int, kStreams> leads;
    // The stop lines of N2C and S2C are about 21 m apart (across the junction).
    auto near = two_rvs(j, 10, 10);
    V2VEstimator::find_leads(near, leads);
    EXPECT_EQ(leads[size_t(S("N-C"))], 0);
    V2VEstimator lr(false, 0.0, 1), sr(true, 0.0, 1);
    EXPECT_EQ(lr.hops(j, near, leads, 0, 1), 1);
    EXPECT_EQ(lr.hops(j, near, leads, 0, 0), 0);
    EXPECT_EQ(sr.hops(j, near, leads, 0, 1), 1);  // about 41 m: one short hop
    // 90 m + 90 m + the junction: beyond one long hop.
    auto far = two_rvs(j, 90, 90);
    V2VEstimator::find_leads(far, leads);
    EXPECT_EQ(lr.hops(j, far, leads, 0, 1), -1);
    // Short range through the lead RVs of both streams: sender 45 m up N, lead of N-C at 5 m,
    // lead of S-C at 5 m, receiver 45 m down S: three hops of at most 50 m.
    JunctionSnapshot relay;
    relay.zone.push_back(vehicle(j, "N-C", 45, true, 0.0, 40));
    relay.zone.push_back(vehicle(j, "N-C", 5, true, 0.0, 10));
    relay.zone.push_back(vehicle(j, "S-C", 5, true, 0.0, 0));
    relay.zone.push_back(vehicle(j, "S-C", 45, true, 0.0, 0));
    V2VEstimator::find_leads(relay, leads);
    EXPECT_EQ(sr.hops(j, relay, leads, 0, 3), 3);
    EXPECT_EQ(sr.hops(j, relay, leads, 1, 3), 2);
    EXPECT_EQ(lr.hops(j, relay, leads, 0, 3), 1);
    // Without the S-C lead the gap from the N-C lead to the receiver is over 50 m.
    relay.zone.erase(relay.zone.begin() + 2);
    V2VEstimator::find_leads(relay, leads);
    EXPECT_EQ(sr.hops(j, relay, leads, 0, 2), -1);
}

TEST(V2V, DeliveryProbability) {
    V2VEstimator v(true, 0.2, 7);
    EXPECT_DOUBLE_EQ(v.delivery_probability(0), 1.0);
    EXPECT_NEAR(v.delivery_probability(1), 0.8, 1e-12);
    EXPECT_NEAR(v.delivery_probability(3), 0.512, 1e-12);
    EXPECT_EQ(v.delivery_probability(-1), 0.0);

    // Empirically: one hop with PER 0.3 arrives 70% of the time (20000 draws: sd 0.0032, so a
    // tolerance of 0.015 is over 4 sd and the seed makes it deterministic anyway).
    auto j = ControlledJunction::build(fixture("cross"), "C");
    auto snap = two_rvs(j, 10, 10);
    std::array<int, kStreams> leads;
    V2VEstimator::find_leads(snap, leads);
    V2VEstimator lossy(false, 0.3, 42);
    StreamStats est;
    int received = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        lossy.estimate(j, snap, leads, 1, 30, est);
        if (est.waiting[size_t(S("N-C"))] > 0) {
            ++received;
            EXPECT_NEAR(est.waiting[size_t(S("N-C"))], 40.0 / 200, 1e-12);
            EXPECT_NEAR(est.queue[size_t(S("N-C"))], (10.0 / 5) / 6, 1e-12);  // d / 5 m over capacity
        }
    }
    EXPECT_NEAR(double(received) / n, 0.7, 0.015);
}

TEST(V2V, OnlyStoppedRvsBroadcastAndEstimatesAggregate) {
    auto j = ControlledJunction::build(fixture("cross"), "C");
    JunctionSnapshot snap;
    snap.zone.push_back(vehicle(j, "N-C", 4, true, 0.0, 20));    // stopped RV
    snap.zone.push_back(vehicle(j, "N-C", 14, true, 0.05, 10));  // stopped RV (below 0.1 m/s)
    snap.zone.push_back(vehicle(j, "N-C", 24, true, 3.0, 5));    // moving: silent
    snap.zone.push_back(vehicle(j, "N-C", 9, false, 0.0, 60));   // HV: silent
    snap.zone.push_back(vehicle(j, "S-C", 2, true, 4.0, 0));     // the receiver
    std::array<int, kStreams> leads;
    V2VEstimator::find_leads(snap, leads);
    V2VEstimator perfect(false, 0.0, 1);
    StreamStats est;
    perfect.estimate(j, snap, leads, 4, 30, est);
    EXPECT_NEAR(est.queue[size_t(S("N-C"))], (14.0 / 5) / 6, 1e-12);  // the largest d_i / 5 m
    EXPECT_NEAR(est.waiting[size_t(S("N-C"))], (20.0 + 10.0) / 2 / 200, 1e-12);
    EXPECT_EQ(est.queue[size_t(S("S-C"))], 0.0);  // the receiver moves: it does not report itself
    // The ground truth of N-C: the two vehicles ahead of the farthest standing one (the RV at
    // 14 m); the moving RV at 24 m is behind the queue (l_j of truth_stats counts 3, ahead of it).
    std::array<double, kStreams> queue;
    standing_queue(snap, 30, queue);
    EXPECT_NEAR(queue[size_t(S("N-C"))], 2.0 / 6.0, 1e-12);
    EXPECT_EQ(queue[size_t(S("S-C"))], 0.0);  // nobody stands on S-C
    EstimationError error;
    StreamStats ground;  // waiting 0 everywhere: no waiting error is counted
    ground.queue = queue;
    perfect.estimate(j, snap, leads, 4, 30, est);
    error.add(ground, est);
    ASSERT_EQ(error.queue_count, 1);  // only N-C has a queue
    EXPECT_EQ(error.waiting_count, 0);
    EXPECT_NEAR(error.queue_sum, std::fabs(2.0 - 14.0 / 5) / 2.0, 1e-12);  // 40%: 5 m is not 7.5
    // PER 1: nothing arrives, only what the receiver knows of itself.
    V2VEstimator deaf(false, 1.0, 1);
    snap.zone[4].speed = 0;
    snap.zone[4].waiting = 8;
    deaf.estimate(j, snap, leads, 4, 30, est);
    EXPECT_EQ(est.waiting[size_t(S("N-C"))], 0.0);
    EXPECT_NEAR(est.waiting[size_t(S("S-C"))], 8.0 / 200, 1e-12);
}
