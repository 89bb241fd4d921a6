// Timing without a timing file (signals/counted.hpp) and the lights made or re-guessed before the
// programs (signals/lights.hpp), against hand computations on the cross fixture.
#include "signals/counted.hpp"

#include "core/errors.hpp"
#include "movements/movements.hpp"
#include "net/network.hpp"
#include "signals/greens.hpp"
#include "signals/lanes.hpp"
#include "signals/lights.hpp"
#include "signals/programs.hpp"
#include "sumo/tools.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace fs = std::filesystem;
using namespace crossroads;

namespace {

fs::path signals_fixture(const std::string& name) {
    return test::source_dir() / "data" / "fixtures" / "signals" / name;
}

const signals::LaneGroup* group(const signals::Intersection& in, const std::string& approach, char turn) {
    return in.find_group(approach, turn);
}

// The counted PM-like flows of the test (veh/h): the east-west road carries most.
const signals::GroupVolumes kFlows{{"EBL", 300}, {"EBT", 600}, {"EBR", 100}, {"WBL", 50}, {"WBT", 500}, {"WBR", 80},
                                   {"NBL", 60},  {"NBT", 200}, {"NBR", 40},  {"SBL", 30}, {"SBT", 150}, {"SBR", 50}};

const sites::SiteJunction kSite{"site-c", "C", {}, ""};

}  // namespace

TEST(Webster, OptimumCycleByHand) {
    // C0 = (1.5 L + 5) / (1 - Y)
    auto w = signals::webster_cycle(0.6, 12);
    EXPECT_NEAR(w.optimum, 57.5, 1e-9);  // (18 + 5) / 0.4
    EXPECT_NEAR(w.cycle, 57.5, 1e-9);
    EXPECT_FALSE(w.clamped);
    EXPECT_FALSE(w.over_capacity);
    auto low = signals::webster_cycle(0.2, 8);  // (12 + 5) / 0.8 = 21.25 -> the 40 s minimum
    EXPECT_NEAR(low.optimum, 21.25, 1e-9);
    EXPECT_DOUBLE_EQ(low.cycle, 40);
    EXPECT_TRUE(low.clamped);
    auto high = signals::webster_cycle(0.9, 16);  // (24 + 5) / 0.1 = 290 -> 150
    EXPECT_NEAR(high.optimum, 290, 1e-9);
    EXPECT_DOUBLE_EQ(high.cycle, 150);
    EXPECT_FALSE(high.over_capacity);
    auto over = signals::webster_cycle(1.2, 16);
    EXPECT_TRUE(over.over_capacity);
    EXPECT_TRUE(std::isinf(over.optimum));
    EXPECT_DOUBLE_EQ(over.cycle, 150);
}

TEST(Webster, IteClearances) {
    // y = 1 + v / (2 * 3.05); r = (W + 6.1) / v
    EXPECT_NEAR(signals::ite_yellow(13.89), 1 + 13.89 / 6.1, 1e-9);    // 3.277 s at 50 km/h
    EXPECT_NEAR(signals::ite_yellow(25.0), 1 + 25.0 / 6.1, 1e-9);      // 5.098 s at 90 km/h
    EXPECT_DOUBLE_EQ(signals::ite_yellow(5.0), 3.0);                   // 1.82 s -> the 3 s minimum
    EXPECT_NEAR(signals::ite_all_red(20, 13.89), 26.1 / 13.89, 1e-9);  // 1.879 s
    EXPECT_DOUBLE_EQ(signals::ite_all_red(60, 13.89), 3.0);            // 4.76 s -> 3 s
    EXPECT_DOUBLE_EQ(signals::ite_all_red(2, 20), 1.0);                // 0.41 s -> 1 s
}

TEST(Webster, CriticalPathOfTheCrossPlan) {
    // The fixture's plan (test_resplit.cpp has the flow ratios): barrier 1 ring 1 (D1 + D2:
    // 0.05 + 0.40) beats ring 2 (D5 + D6: 0.10 + 0.30); barrier 2 ring 2 (D8: 0.10) beats ring 1
    // (D4: 0.05). L: D1 3 + 1, D2 4 + 2, D8 3 + 3 = 16 s.
    auto timing = signals::read_utdf(signals_fixture("cross.utdf.csv"));
    signals::GroupVolumes flows{{"EBL", 180}, {"EBT", 720}, {"WBL", 90}, {"WBT", 540},
                                {"NBL", 60},  {"NBT", 120}, {"SBT", 90}};
    auto path = signals::critical_path(*timing.find("7"), flows, {});
    EXPECT_NEAR(path.flow_ratio, 0.55, 1e-9);
    EXPECT_NEAR(path.lost_time, 16, 1e-9);
    EXPECT_EQ(path.phases, (std::vector<int>{1, 2, 8}));
}

TEST(CountedTiming, PhasesOfTheCross) {
    auto net = net::Network::load(test::fixture_net("cross"));
    // The permitted lefts face the opposing flow as it averages over the hour here, so that the
    // hand computations below stay short (APermittedLeftFacesTheOpposingRateOfItsGreen has the
    // default, the rate during the opposing green).
    signals::CountedTimingOptions hourly;
    hourly.opposing_green_share = 1.0;
    auto site = signals::counted_plan(net, kSite, movements::classify_site(net, kSite), kFlows, hourly);
    const auto& in = site.plan;
    // East-west (1,630 veh/h) is barrier 1: EB through 2 and left 5, WB through 6 and left 1.
    // EBL 300 >= 240 veh/h: protected in 5, permitted in 2; WBL 50 x 700 = 35,000 is under the
    // 100,000 cross product for two opposing lanes: permitted only. North-south is barrier 2
    // (NB 4, SB 8), its lefts permitted (60 x 200, 30 x 240).
    std::vector<int> phases;
    for (const auto& [n, t] : in.phases) phases.push_back(n);
    EXPECT_EQ(phases, (std::vector<int>{2, 4, 5, 6, 8}));
    EXPECT_EQ(in.phases.at(2).barrier, 1);
    EXPECT_EQ(in.phases.at(4).barrier, 2);
    EXPECT_EQ(in.phases.at(5).ring, 2);
    EXPECT_EQ(in.phases.at(5).position, 1);
    ASSERT_TRUE(group(in, "EB", 'L'));
    EXPECT_EQ(group(in, "EB", 'L')->protected_phases, std::vector<int>{5});
    EXPECT_EQ(group(in, "EB", 'L')->permitted_phases, std::vector<int>{2});
    EXPECT_TRUE(group(in, "WB", 'L')->protected_phases.empty());
    EXPECT_EQ(group(in, "WB", 'L')->permitted_phases, std::vector<int>{6});
    EXPECT_EQ(group(in, "WB", 'T')->protected_phases, std::vector<int>{6});
    EXPECT_EQ(group(in, "SB", 'R')->protected_phases, std::vector<int>{8});
    EXPECT_TRUE(group(in, "SB", 'R')->allow_rtor);
    EXPECT_EQ(group(in, "NB", 'L')->permitted_phases, std::vector<int>{4});

    // Lanes: EBL 300 veh/h warrants two left-turn lanes (dual from 300). WBL 50 veh/h shares a
    // through lane and waits for gaps in EB's 700 veh/h: each is worth 2.37 throughs (HCM's
    // permitted left, s_p = 700 e^(-700 x 4.5 / 3600) / (1 - e^(-700 x 2.5 / 3600)) = 758 veh/h),
    // 119 >= 100 veh/h: a bay. NBL 60 against 200 veh/h (x 1.50) and SBL 30 against 240 do not.
    EXPECT_NEAR(signals::left_turn_equivalent(700), 1800 / 757.957460952919, 1e-9);
    EXPECT_EQ(signals::left_turn_equivalent(0), 1.0);
    ASSERT_EQ(site.lanes.size(), 2u);
    EXPECT_EQ(site.lanes[0].approach, "EB");
    EXPECT_EQ(site.lanes[0].turn, 'L');
    EXPECT_EQ(site.lanes[0].lanes_before, 0);
    EXPECT_EQ(site.lanes[0].lanes_after, 2);
    EXPECT_EQ(site.lanes[1].approach, "WB");
    EXPECT_EQ(site.lanes[1].turn, 'L');
    EXPECT_EQ(site.lanes[1].lanes_after, 1);
    EXPECT_NE(site.lanes[1].reason.find("x 2.37 through vehicles each against 700 veh/h opposing"), std::string::npos)
        << site.lanes[1].reason;
    EXPECT_EQ(in.lane_counts.at("EBL").lanes, 2);
    EXPECT_EQ(in.lane_counts.at("EBT").lanes, 2);
    EXPECT_EQ(in.lane_counts.at("WBL").lanes, 1);
    EXPECT_EQ(in.lane_counts.at("NBL").lanes, 0);

    // Flow ratios at 1,800 veh/h per lane, a permitted left weighed as left_turn_equivalent
    // throughs against the opposing through and right: EBL 300 / 3600; EBT with EBR 700 / 3600;
    // WBT with WBR 580 / 3600 (WBL 50 x 2.37 / 1800 in its bay is less); NB 200 + 40 + 60 x 1.50
    // (against SB's 200 veh/h) over 3600; SB 150 + 50 + 30 x E(240) over 3600. Critical: barrier
    // 1 ring 2 (D5 + D6 = 0.08333 + 0.16111), barrier 2 ring 1 (D4 = 0.0917). L = the three
    // phases' clearances.
    double nb = 240 + 60 * signals::left_turn_equivalent(200, hourly);
    EXPECT_NEAR(nb, 330, 1);
    double y = 300.0 / 3600 + 580.0 / 3600 + nb / 3600;
    EXPECT_NEAR(site.webster.flow_ratio, y, 1e-9);
    double clearance = in.phases.at(5).yellow + in.phases.at(5).all_red;
    EXPECT_NEAR(in.phases.at(5).yellow, 1 + 13.89 / 6.1, 1e-9);
    EXPECT_GE(in.phases.at(5).all_red, 1.0);
    EXPECT_LE(in.phases.at(5).all_red, 3.0);
    EXPECT_NEAR(site.webster.lost_time, 3 * clearance, 1e-9);
    EXPECT_NEAR(site.webster.cycle, (1.5 * 3 * clearance + 5) / (1 - y), 1e-9);
    EXPECT_GT(site.webster.cycle, 40);
    EXPECT_LT(site.webster.cycle, 60);

    // Greens: the cycle shared by the ratios above the minimums (7 s, 5 s for the left-turn
    // phase 5: min_green_left), then 1.25x as the actuated maximum; the nominal cycle is the sum
    // at the maxima, per barrier the longer ring.
    for (const auto& [n, t] : in.phases) {
        EXPECT_DOUBLE_EQ(t.min_green, n == 5 ? 5 : 7) << n;
        EXPECT_GE(t.max_green, t.min_green * 1.25 - 1e-9) << n;
    }
    EXPECT_GT(in.phases.at(6).max_green, in.phases.at(5).max_green);
    double ring1 = in.phases.at(2).split(), ring2 = in.phases.at(5).split() + in.phases.at(6).split();
    double barrier2 = std::max(in.phases.at(4).split(), in.phases.at(8).split());
    EXPECT_NEAR(site.cycle, std::max(ring1, ring2) + barrier2, 1e-9);
    EXPECT_NEAR(in.plan.cycle, site.cycle, 1e-9);
}

TEST(CountedTiming, APermittedLeftThatWouldSetItsGreenRunsBesideTheOpposingProtectedLeft) {
    // EBL 300 veh/h is protected (>= 240); WBL 120 x EB's 700 = 84,000 is under the cross
    // product for two opposing lanes, so the guidance leaves it permitted. Waiting for gaps in
    // 1,400 veh/h (EB's rate in its green) it weighs as left_turn_equivalent(1400) = 4.6 throughs,
    // 120 x 4.6 / 1800 = 0.31 in its bay: more than WB's through and right (580 / 3600) and the
    // critical ratio of the barrier (ring 2: D5 0.083 + D6 0.31). Protected in D1 beside D5 (dual
    // leading lefts) it needs 120 / 1800 = 0.067: ring 1 (D1 0.067 + D2 700 / 3600) is critical
    // at 0.261, and Webster's optimum cycle is shorter.
    auto net = net::Network::load(test::fixture_net("cross"));
    const signals::GroupVolumes flows{{"EBL", 300}, {"EBT", 600}, {"EBR", 100}, {"WBL", 120},
                                      {"WBT", 500}, {"WBR", 80},  {"NBT", 200}, {"SBT", 150}};
    auto site = signals::counted_plan(net, kSite, movements::classify_site(net, kSite), flows);
    const auto& in = site.plan;
    ASSERT_TRUE(group(in, "WB", 'L'));
    EXPECT_EQ(group(in, "WB", 'L')->protected_phases, std::vector<int>{1});
    EXPECT_EQ(group(in, "WB", 'L')->permitted_phases, std::vector<int>{6});
    EXPECT_EQ(group(in, "EB", 'L')->protected_phases, std::vector<int>{5});
    EXPECT_EQ(in.lane_counts.at("WBL").lanes, 1);
    EXPECT_GT(120 * signals::left_turn_equivalent(1400) / 1800, 580.0 / 3600);
    double barrier1 = 120.0 / 1800 + 700.0 / 3600, barrier2 = 200.0 / 3600;
    EXPECT_NEAR(site.webster.flow_ratio, barrier1 + barrier2, 1e-9);
    EXPECT_NE(std::find(site.notes.begin(), site.notes.end(), "WBL protected (120 veh/h, beside EBL: dual lefts)"),
              site.notes.end());
}

TEST(CountedTiming, LeftsThatWaitForGapsInHeavyTrafficAreProtectedWhereThatShortensTheCycle) {
    // EBL and WBL 70 veh/h each: under 240 veh/h, and 70 x 1,350 = 94,500 under the cross
    // product for two opposing lanes, so the guidance leaves both permitted. Against 2,700
    // veh/h (the opposing 1,350 at its rate in its green) each weighs as
    // left_turn_equivalent(2700) = 16.5 throughs: 70 x 16.5 / 1800 = 0.64 in its bay, which
    // would set the main road's green (Y 0.64 + 0.04, L two clearances: Webster 66.6 s). Both
    // protected (D1 + D5), each ring runs its left and its through: 70 / 1800 + 1350 / 3600 =
    // 0.41, and with a third clearance Webster's optimum is shorter (53.5 s).
    auto net = net::Network::load(test::fixture_net("cross"));
    const signals::GroupVolumes flows{{"EBL", 70},   {"EBT", 1300}, {"EBR", 50},  {"WBL", 70},
                                      {"WBT", 1300}, {"WBR", 50},   {"NBT", 150}, {"SBT", 150}};
    EXPECT_NEAR(70 * signals::left_turn_equivalent(2700) / 1800, 0.64, 0.01);
    auto site = signals::counted_plan(net, kSite, movements::classify_site(net, kSite), flows);
    const auto& in = site.plan;
    EXPECT_EQ(group(in, "EB", 'L')->protected_phases, std::vector<int>{5});
    EXPECT_EQ(group(in, "EB", 'L')->permitted_phases, std::vector<int>{2});
    EXPECT_EQ(group(in, "WB", 'L')->protected_phases, std::vector<int>{1});
    EXPECT_EQ(group(in, "WB", 'L')->permitted_phases, std::vector<int>{6});
    EXPECT_EQ(in.lane_counts.at("EBL").lanes, 1);
    EXPECT_EQ(in.lane_counts.at("WBL").lanes, 1);
    EXPECT_NEAR(site.webster.flow_ratio, 70.0 / 1800 + 1350.0 / 3600 + 150.0 / 3600, 1e-9);
    // Three clearances now (D1 or D5, D2 or D6, D4 or D8), two with the lefts permitted.
    double y_permitted = 70 * signals::left_turn_equivalent(2700) / 1800 + 150.0 / 3600;
    double l_permitted = site.webster.lost_time * 2 / 3;
    EXPECT_NEAR(site.webster.optimum, 53.5, 0.1);
    EXPECT_NEAR((1.5 * l_permitted + 5) / (1 - y_permitted), 66.6, 0.1);
    EXPECT_NE(std::find(site.notes.begin(), site.notes.end(),
                        "EBL protected (70 veh/h, not waiting for gaps in 1350 veh/h: a shorter cycle)"),
              site.notes.end());
    // A light main road keeps its lefts permitted: the guidance's plan is the shorter there
    // (PhasesOfTheCross has WBL 50 veh/h permitted against 700).
    const signals::GroupVolumes light{{"EBL", 70}, {"EBT", 400}, {"WBL", 70}, {"WBT", 400}, {"NBT", 150}, {"SBT", 150}};
    auto quiet = signals::counted_plan(net, kSite, movements::classify_site(net, kSite), light);
    EXPECT_TRUE(group(quiet.plan, "EB", 'L')->protected_phases.empty());
    EXPECT_TRUE(group(quiet.plan, "WB", 'L')->protected_phases.empty());
}

TEST(CountedTiming, ALeftPhaseIsNotAddedWhereItsMinimumGreenWouldLengthenAShortCycle) {
    // A light side street: SBL 70 veh/h waits for gaps in NB's 55 veh/h and weighs as a little
    // more than a through (left_turn_equivalent(110) = 1.2). Protected, it would lower the flow
    // ratios a little (Webster's optimum about 25 s either way), but its 5 s phase and clearance
    // beside NB's 7 s in one ring need a longer cycle than Webster's: the guidance's plan stays.
    auto net = net::Network::load(test::fixture_net("cross"));
    const signals::GroupVolumes flows{{"EBT", 500}, {"WBT", 500}, {"NBT", 40}, {"NBR", 15}, {"SBL", 70}, {"SBT", 30}};
    auto site = signals::counted_plan(net, kSite, movements::classify_site(net, kSite), flows);
    EXPECT_TRUE(group(site.plan, "SB", 'L')->protected_phases.empty());
    EXPECT_EQ(group(site.plan, "SB", 'L')->permitted_phases, std::vector<int>{8});
    EXPECT_LT(site.webster.optimum, 30);
    // The plan's own minimum: one phase per ring and barrier, 7 s and its clearance each.
    double floor = 0;
    for (int n : {2, 4}) floor += 7 + site.plan.phases.at(n).yellow + site.plan.phases.at(n).all_red;
    EXPECT_NEAR(signals::minimum_cycle(site.plan), floor, 1e-9);
}

TEST(CountedTiming, TwoLeftTurnLanesNeedTwoLanesToTurnInto) {
    // As the cross, but the north leg leaves on one lane: EBL's 300 veh/h warrant two lanes, and
    // get the one its exit can take (two would merge inside the junction).
    auto net = net::Network::load(test::fixture_net("cross-narrow"));
    signals::CountedTimingOptions options;
    auto site = signals::counted_plan(net, kSite, movements::classify_site(net, kSite), kFlows, options);
    const signals::LaneChange* eb_left = nullptr;
    for (const auto& change : site.lanes)
        if (change.approach == "EB" && change.turn == 'L') eb_left = &change;
    ASSERT_NE(eb_left, nullptr);
    EXPECT_EQ(eb_left->lanes_before, 0);
    EXPECT_EQ(eb_left->lanes_after, 1);
    EXPECT_NE(eb_left->reason.find("as many as its exit has lanes to turn into"), std::string::npos) << eb_left->reason;
    EXPECT_EQ(site.plan.lane_counts.at("EBL").lanes, 1);
}

TEST(CountedTiming, ABusLaneAtTheKerbIsNoLaneOfTheCountedCars) {
    // W2C's kerb lane is a bus lane: eastbound's 600 veh/h of through cars have one lane, not
    // the cross's two, and its flow ratio is theirs over one lane.
    auto net = net::Network::load(test::fixture_net("cross-buslane"));
    signals::CountedTimingOptions options;
    options.add_lanes = false;
    auto bus = signals::counted_plan(net, kSite, movements::classify_site(net, kSite), kFlows, options);
    auto cross = net::Network::load(test::fixture_net("cross"));
    auto car = signals::counted_plan(cross, kSite, movements::classify_site(cross, kSite), kFlows, options);
    EXPECT_EQ(car.plan.lane_counts.at("EBT").lanes, 2);
    EXPECT_EQ(bus.plan.lane_counts.at("EBT").lanes, 1);
    EXPECT_GT(bus.webster.flow_ratio, car.webster.flow_ratio);
}

TEST(CountedTiming, APermittedLeftFacesTheOpposingRateOfItsGreen) {
    // The opposing traffic reaches the stop line only in its green, half the cycle by default:
    // NBL 60 veh/h against SB's 200 veh/h, 400 veh/h in its green, is worth 1800 / s_p through
    // vehicles with s_p = 400 e^(-400 x 4.5 / 3600) / (1 - e^(-400 x 2.5 / 3600)) = 1000.3 veh/h:
    // 1.80 x 60 = 108 >= 100 veh/h, a bay (against the hourly 200 veh/h: 1.50 x 60 = 90, none).
    // SBL 30 against 480 veh/h in NB's green: 1.94 x 30 = 58, none.
    auto net = net::Network::load(test::fixture_net("cross"));
    auto site = signals::counted_plan(net, kSite, movements::classify_site(net, kSite), kFlows);
    double s_p = 400 * std::exp(-400 * 4.5 / 3600) / (1 - std::exp(-400 * 2.5 / 3600));
    EXPECT_NEAR(signals::left_turn_equivalent(400), 1800 / s_p, 1e-9);
    std::map<std::string, int> bays;
    for (const auto& change : site.lanes)
        if (change.turn == 'L') bays[change.approach] = change.lanes_after;
    EXPECT_EQ(bays, (std::map<std::string, int>{{"EB", 2}, {"NB", 1}, {"WB", 1}}));
    for (const auto& change : site.lanes) {
        if (change.approach != "NB") continue;
        EXPECT_NE(change.reason.find("x 1.8 through vehicles each against 200 veh/h opposing (400 veh/h in its green)"),
                  std::string::npos)
            << change.reason;
    }
}

TEST(CountedTiming, ProgramsOfTheCrossAddUpAndFollowThePhases) {
    auto net = net::Network::load(test::fixture_net("cross"));
    signals::CountedTimingOptions options;
    options.add_lanes = false;
    auto counted = signals::timing_from_counts(net, {kSite}, {{"site-c", kFlows}}, movements::classify_site, options);
    ASSERT_EQ(counted.sites.size(), 1u);
    EXPECT_TRUE(counted.sites[0].lanes.empty());
    EXPECT_TRUE(counted.lane_timing.find("site-c")->lane_counts.empty());
    auto set = signals::build_programs(net, {kSite}, counted.timing, movements::classify_site);
    ASSERT_EQ(set.programs.size(), 1u);
    const auto& p = set.programs[0];
    EXPECT_NEAR(p.total_duration(), counted.sites[0].cycle, 1e-6);
    // Stages: 2+5 (EB through with its protected left), 2+6, then 4+8, each with yellow and all-red.
    std::vector<std::string> greens;
    for (const auto& phase : p.phases)
        if (phase.green()) greens.push_back(phase.name);
    EXPECT_EQ(greens, (std::vector<std::string>{"2+5", "2+6", "4+8"}));
}

TEST(CountedTiming, OverlappingFansOfThroughLanesGreenNoTwoFoes) {
    // The eastbound lanes fan out as 0 -> 0 and 1, 1 -> 1 and 2 (cross-fan): both reach exit lane
    // 1, and the junction's logic makes lane 0's link there yield to lane 1's. With both 'G' the
    // two streams would meet on exit lane 1 (Chattanooga 0415 westbound, links 8 and 9): the link
    // that yields is 'g', the lanes' other links keep their 'G', and the check passes.
    auto net = net::Network::load(test::fixture_net("cross-fan"));
    signals::CountedTimingOptions options;
    options.add_lanes = false;
    auto counted = signals::timing_from_counts(net, {kSite}, {{"site-c", kFlows}}, movements::classify_site, options);
    auto set = signals::build_programs(net, {kSite}, counted.timing, movements::classify_site);
    ASSERT_EQ(set.programs.size(), 1u) << (set.kept.empty() ? "" : set.kept.front().reason);
    std::map<std::pair<int, int>, int> link;  // (from lane, to lane) -> tl link index
    for (const auto& c : net.connections())
        if (c.from == "W2C" && c.to == "C2E") link[{c.from_lane, c.to_lane}] = c.link_index;
    ASSERT_EQ(link.size(), 4u);
    const signals::ProgramPhase* through = nullptr;
    for (const auto& phase : set.programs[0].phases)
        if (phase.name == "2+6") through = &phase;
    ASSERT_TRUE(through);
    auto state = [&](int from, int to) { return through->state[static_cast<size_t>(link.at({from, to}))]; };
    EXPECT_EQ(state(0, 1), 'g') << through->state;
    EXPECT_EQ(state(1, 1), 'G') << through->state;
    EXPECT_EQ(state(0, 0), 'G') << through->state;
    EXPECT_EQ(state(1, 2), 'G') << through->state;
    EXPECT_NO_THROW(signals::check_greens(net, set));
    for (const auto& phase : set.programs[0].phases)
        EXPECT_TRUE(signals::conflicting_greens(net, "C", "utdf", {phase.state}).empty()) << phase.name;
}

TEST(CountedTiming, UnsignalisedSitesGetNoPlan) {
    auto net = net::Network::load(test::fixture_net("tee"));
    sites::SiteJunction tee{"site-t", "T", {}, ""};
    auto counted = signals::timing_from_counts(net, {tee}, {}, movements::classify_site);
    EXPECT_TRUE(counted.sites.empty());
    EXPECT_TRUE(counted.timing.intersections.empty());
}

TEST(Lights, TimedSiteTheMapDoesNotSignaliseBecomesALight) {
    // The cross with C a priority junction, as a map without the signal tag gives it.
    fs::path dir = test::scratch_dir("lights-untimed");
    fs::path src = test::source_dir() / "data" / "fixtures";
    fs::path nodes = test::write_edited(src / "cross.nod.xml", dir / "plain.nod.xml",
                                        {{"type=\"traffic_light\"", "type=\"priority\""}});
    sumo::run_tool("netconvert", {"--node-files", nodes.string(), "--edge-files", (src / "cross.edg.xml").string(),
                                  "--output-file", (dir / "plain.net.xml").string(), "--no-warnings", "true"});
    auto plain = net::Network::load(dir / "plain.net.xml");
    ASSERT_EQ(plain.find_junction("C")->type, "priority");
    auto timing = signals::read_utdf(signals_fixture("cross.utdf.csv"));
    std::vector<sites::SiteJunction> sites{{"site-c", "C", {}, "7"}};
    EXPECT_TRUE(signals::build_programs(plain, sites, timing, movements::classify_site).programs.empty());
    EXPECT_EQ(signals::untimed_lights(plain, sites, timing), std::vector<std::string>{"C"});
    // A site without a plan is not made a light.
    EXPECT_TRUE(signals::untimed_lights(plain, {{"site-x", "C", {}, "99"}}, timing).empty());
    signals::relight(plain, {"C"}, false, dir / "lit.net.xml");
    auto lit = net::Network::load(dir / "lit.net.xml");
    EXPECT_TRUE(signals::untimed_lights(lit, sites, timing).empty());
    EXPECT_EQ(signals::build_programs(lit, sites, timing, movements::classify_site).programs.size(), 1u);
}

TEST(Lights, NemaProgramsAreReGuessed) {
    // A small net with a NEMA program as SUMO 1.20+ tools write it (the cross, its program's type
    // changed); netconvert then writes an actuated program for the same light.
    fs::path dir = test::scratch_dir("lights-nema");
    fs::path nema = test::write_edited(test::fixture_net("cross"), dir / "nema.net.xml",
                                       {{"type=\"static\" programID=\"0\"", "type=\"NEMA\" programID=\"NEMA\""}});
    auto net = net::Network::load(nema);
    auto foreign = signals::foreign_programs(net);
    ASSERT_EQ(foreign.size(), 1u);
    EXPECT_EQ(foreign[0].tl, "C");
    EXPECT_EQ(foreign[0].type, "NEMA");
    EXPECT_EQ(foreign[0].junctions, std::vector<std::string>{"C"});
    signals::relight(net, {}, true, dir / "reguessed.net.xml");
    auto out = net::Network::load(dir / "reguessed.net.xml");
    EXPECT_TRUE(signals::foreign_programs(out).empty());
    ASSERT_EQ(out.tl_logics().size(), 1u);
    EXPECT_EQ(out.tl_logics()[0].id, "C");
    EXPECT_EQ(out.tl_logics()[0].type, "actuated");
}

TEST(Lights, RightTurnsOnRedYieldWhereTheJunctionHasRightOnRedLogic) {
    // The southbound right turn (N2C -> C2W, on the major road) merges with the westbound through
    // (E2C -> C2W). In netconvert's plain traffic-light logic the turn yields to nothing there
    // (the two are never green together in its program and the turn has the priority road), so
    // its 's' during 2+6 would merge blind: the program gives it 'r'. With the right-on-red logic
    // its row names the through, the turn may go on red, and the program greens no two foes.
    fs::path dir = test::scratch_dir("lights-right-on-red");
    auto net = net::Network::load(test::fixture_net("cross"));
    signals::CountedTimingOptions options;
    options.add_lanes = false;
    auto sbr_in_main_street_phase = [&](const net::Network& n) {
        auto counted = signals::timing_from_counts(n, {kSite}, {{"site-c", kFlows}}, movements::classify_site, options);
        auto set = signals::build_programs(n, {kSite}, counted.timing, movements::classify_site);
        EXPECT_NO_THROW(signals::check_greens(n, set));
        int link = -1;
        for (const auto& c : n.connections())
            if (c.from == "N2C" && c.to == "C2W") link = c.link_index;
        EXPECT_EQ(set.programs.size(), 1u);
        for (const auto& phase : set.programs.at(0).phases)
            if (phase.name == "2+6") return phase.state.at(static_cast<size_t>(link));
        return '?';
    };
    EXPECT_EQ(sbr_in_main_street_phase(net), 'r');
    auto junctions = signals::right_on_red_junctions(net, {kSite}, nullptr);
    EXPECT_EQ(junctions, std::vector<std::string>{"C"});
    signals::relight(net, {}, true, dir / "rtor.net.xml", junctions);
    auto rtor = net::Network::load(dir / "rtor.net.xml");
    EXPECT_EQ(rtor.find_junction("C")->type, "traffic_light_right_on_red");
    EXPECT_EQ(sbr_in_main_street_phase(rtor), 's');
}

TEST(Lights, AnUnregulatedCountedLightGetsTheJunctionsRightOfWay) {
    // netedit can make a light of type traffic_light_unregulated: SUMO then gives its links no
    // right of way, and a permitted turn of our programs would drive through its foes.
    fs::path dir = test::scratch_dir("lights-unregulated");
    fs::path unregulated =
        test::write_edited(test::fixture_net("cross"), dir / "unregulated.net.xml",
                           {{"id=\"C\" type=\"traffic_light\"", "id=\"C\" type=\"traffic_light_unregulated\""}});
    auto net = net::Network::load(unregulated);
    ASSERT_EQ(net.find_junction("C")->type, "traffic_light_unregulated");
    EXPECT_EQ(signals::unregulated_lights(net, {kSite}), std::vector<std::string>{"C"});
    EXPECT_TRUE(signals::unregulated_lights(net::Network::load(test::fixture_net("cross")), {kSite}).empty());
    signals::regulate(net, {"C"}, dir / "regulated.net.xml");
    auto regulated = net::Network::load(dir / "regulated.net.xml");
    EXPECT_EQ(regulated.find_junction("C")->type, "traffic_light");
    EXPECT_TRUE(signals::has_light(regulated, "C"));
    EXPECT_TRUE(signals::unregulated_lights(regulated, {kSite}).empty());
}

// Flows the map's lanes cannot carry within the longest cycle: lanes are added one at a time
// where they lower the critical flow ratio most, until Webster's optimum fits 150 s.
TEST(CountedTiming, LanesAreAddedUntilWebstersCycleFits) {
    auto net = net::Network::load(test::fixture_net("cross"));
    signals::GroupVolumes heavy;
    for (const auto& [column, flow] : kFlows) heavy[column] = 2.8 * flow;
    signals::CountedTimingOptions no_capacity;
    no_capacity.max_capacity_lanes = 0;
    auto before = signals::counted_plan(net, kSite, movements::classify_site(net, kSite), heavy, no_capacity);
    auto after = signals::counted_plan(net, kSite, movements::classify_site(net, kSite), heavy);
    // 2.8 times the test's flows: with the warrants' bays and every left protected (the lefts
    // that wait for gaps weigh as many throughs: choose_phasing) the critical flow ratio is 0.93,
    // and Webster's optimum 558 s. A third westbound through lane lowers Y most (0.87), then a
    // third eastbound one (0.78), then a westbound right-turn lane (0.74): the optimum is 144 s
    // and no more lanes are added.
    EXPECT_GT(before.webster.optimum, 150);
    EXPECT_NEAR(before.webster.flow_ratio, 0.93, 0.005);
    EXPECT_LE(after.webster.optimum, 150);
    EXPECT_NEAR(after.webster.flow_ratio, 0.74, 0.005);
    std::map<std::string, std::pair<int, int>> through;
    for (const auto& c : after.lanes)
        if (c.turn == 'T') through[c.approach] = {c.lanes_before, c.lanes_after};
    EXPECT_EQ(through, (std::map<std::string, std::pair<int, int>>{{"EB", {2, 3}}, {"WB", {2, 3}}}));
    EXPECT_EQ(after.plan.lane_counts.at("NBL").lanes, 1);
    EXPECT_EQ(after.plan.lane_counts.at("WBR").lanes, 1);
    for (const auto& c : before.lanes) EXPECT_NE(c.turn, 'T');
    EXPECT_EQ(after.plan.lane_counts.at("EBT").lanes, 3);
    EXPECT_EQ(after.plan.lane_counts.at("WBT").lanes, 3);
    auto wb = std::find_if(after.lanes.begin(), after.lanes.end(),
                           [](const signals::LaneChange& c) { return c.approach == "WB" && c.turn == 'T'; });
    ASSERT_NE(wb, after.lanes.end());
    EXPECT_NE(wb->reason.find("Webster's optimum cycle 558 s > 150 s: critical flow ratio 0.93 -> 0.87"),
              std::string::npos)
        << wb->reason;
}
