// Runs the runner in-process on the tiny committed pack (tests/eval/packs/cross: the four-way
// fixture junction C, 1920 vehicles per hour, rv-000/050/100). A few hundred steps each.
#include "eval/runner.hpp"
#include "policy/observation.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <libsumo/libsumo.h>

using namespace crossroads;
using namespace crossroads::eval;

namespace {

EvalConfig config(const std::string& policy, double rate, int steps = 300) {
    EvalConfig c;
    c.scenario = test::source_dir() / "tests" / "eval" / "packs" / "cross";
    c.policies = {policy};
    c.rv_rates = {rate};
    c.steps = steps;
    c.out = "unused";
    return c;
}

const ResultRow& find(const Results& r, const std::string& intersection, const std::string& stream) {
    for (const auto& row : r.rows)
        if (row.intersection == intersection && row.stream == stream) return row;
    throw std::runtime_error("no row " + intersection + "/" + stream);
}

}  // namespace

// Every case in one test: libsumo holds one simulation per process, started and closed in turn.
TEST(Run, PoliciesOnTheCrossPack) {
    // tl: the net's own program, no control.
    auto c = config("tl", 0.5);
    c.warmup = 50;
    Results tl = run_case(c, {"tl", 0.5, 42});
    ASSERT_EQ(tl.runs.size(), 1u);
    ASSERT_EQ(tl.series.size(), 350u);  // warm-up steps are in the series too
    EXPECT_EQ(tl.series.front().step, 0);
    // 12 stream rows + the junction row, 12 scenario stream rows + the scenario row
    EXPECT_EQ(tl.rows.size(), 26u);
    const auto& all = find(tl, "all", "all");
    const auto& junction = find(tl, "C", "all");
    EXPECT_EQ(all.vehicles, junction.vehicles);
    EXPECT_FALSE(all.conflict_rate);  // no RV control, no decisions
    // 1920 veh/h demand: in 300 measured seconds about 160 vehicles pass (they are spaced evenly)
    EXPECT_GT(all.vehicles, 120);
    EXPECT_LT(all.vehicles, 200);
    EXPECT_GT(all.throughput_vph, 1200);
    EXPECT_LT(all.throughput_vph, 2400);
    // Under signals somebody waits at red; the per-stream counts add up to the junction's.
    EXPECT_GT(all.avg_waiting_time, 1.0);
    long sum = 0;
    for (const char* s : {"N-C", "N-L", "N-R", "E-C", "E-L", "E-R", "S-C", "S-L", "S-R", "W-C", "W-L", "W-R"})
        sum += find(tl, "C", s).vehicles;
    EXPECT_EQ(sum, junction.vehicles);
    // The RV share of the network follows the pack's rate (exact per flow; the vehicles in the
    // network at one moment are a few dozen, so it is checked on the mean over the run).
    double share = 0;
    for (const auto& s : tl.series) share += s.rv_share;
    EXPECT_NEAR(share / static_cast<double>(tl.series.size()), 0.5, 0.03);

    // go at 100% RVs: every RV on a controlled stream decides, the mechanism turns some Go into Stop.
    Results go = run_case(config("go", 1.0), {"go", 1.0, 42});
    const auto& go_all = find(go, "all", "all");
    ASSERT_TRUE(go_all.conflict_rate);
    EXPECT_GT(*go_all.conflict_rate, 0.0);
    EXPECT_LT(*go_all.conflict_rate, 1.0);
    EXPECT_GT(go_all.vehicles, 80);
    EXPECT_DOUBLE_EQ(go.series.back().rv_share, 1.0);

    // An RV drop from 100% to 20% at step 100: the network's RV share falls to 0.2 at once and
    // stays near it as new (all-RV) vehicles keep being converted.
    auto d = config("go", 1.0, 200);
    d.rv_drop = RvDrop{1.0, 0.2, 100};
    Results drop = run_case(d, {"go", 1.0, 42});
    EXPECT_DOUBLE_EQ(drop.series[99].rv_share, 1.0);
    EXPECT_NEAR(drop.series[100].rv_share, 0.2, 0.03);
    EXPECT_NEAR(drop.series.back().rv_share, 0.2, 0.05);
    ASSERT_TRUE(drop.runs[0].event_step);
    EXPECT_EQ(*drop.runs[0].event_step, 100);
    EXPECT_EQ(drop.runs[0].event, "rv-drop");
    EXPECT_TRUE(drop.runs[0].mean_speed_zone_after);

    // Seeds change SUMO's draws; the same seed repeats the run exactly.
    Results again = run_case(config("go", 1.0), {"go", 1.0, 42});
    EXPECT_DOUBLE_EQ(find(again, "all", "all").avg_waiting_time, go_all.avg_waiting_time);
    EXPECT_EQ(find(again, "all", "all").vehicles, go_all.vehicles);
}

// The snapshot the runner fills every step, checked against libsumo's own getters while the
// simulation runs, and the observation built from it (layout wang2024-97) on the live scenario.
TEST(Run, SnapshotMatchesTheSimulation) {
    auto c = config("tl", 0.5, 150);
    long checked_vehicles = 0, checked_inside = 0, observations = 0;
    auto hook = [&](int step, const policy::ControlledJunction& junction, const policy::JunctionSnapshot& snap) {
        if (step < 20) return;
        // Every vehicle within the zone on an incoming lane that continues through the junction
        // is in the snapshot, with its lane, distance, speed and type.
        std::multiset<std::tuple<int, long, bool>> expected, got;  // lane, distance in mm, rv
        for (size_t li = 0; li < junction.lanes().size(); ++li) {
            const auto& lane = junction.lanes()[li];
            for (const auto& id : libsumo::Vehicle::getIDList()) {
                if (libsumo::Vehicle::getLaneID(id) != lane.id) continue;
                double distance = lane.length - libsumo::Vehicle::getLanePosition(id);
                if (distance > c.zone) continue;
                auto route = libsumo::Vehicle::getRoute(id);
                size_t index = static_cast<size_t>(libsumo::Vehicle::getRouteIndex(id));
                if (index + 1 >= route.size()) continue;
                expected.insert(
                    {static_cast<int>(li), std::lround(distance * 1000), libsumo::Vehicle::getTypeID(id) == "rv"});
            }
        }
        for (const auto& zv : snap.zone) {
            got.insert({zv.lane, std::lround(zv.distance * 1000), zv.is_rv});
            EXPECT_GE(zv.stream, 0);
            EXPECT_LE(zv.distance, c.zone);
            if (zv.speed < 0.1) {
                EXPECT_GE(zv.waiting, 1.0);
            }
            EXPECT_LE(zv.waiting, step + 1.0);
        }
        EXPECT_EQ(got, expected) << "step " << step;
        checked_vehicles += static_cast<long>(snap.zone.size());
        // inside[j]: some vehicle on an internal lane of stream j
        std::array<bool, policy::kStreams> inside{};
        policy::JunctionSnapshot expected_occupancy;
        for (size_t ii = 0; ii < junction.internal_lanes().size(); ++ii) {
            const auto& lane = junction.internal_lanes()[ii];
            if (libsumo::Lane::getLastStepVehicleNumber(lane.id) > 0) inside[lane.stream] = true;
            for (const auto& id : libsumo::Lane::getLastStepVehicleIDs(lane.id))
                junction.occupy(expected_occupancy, static_cast<int>(ii), libsumo::Vehicle::getLanePosition(id));
        }
        EXPECT_EQ(inside, snap.inside) << "step " << step;
        EXPECT_EQ(expected_occupancy.occupancy, snap.occupancy) << "step " << step;
        for (bool b : inside) checked_inside += b;
        // The observation of the first RV: 97 values in [0, 1], d = distance / zone, and its
        // own crossing stream's occupancy map (slot 0) as in the snapshot.
        for (const auto& zv : snap.zone) {
            if (!zv.is_rv) continue;
            policy::StreamStats stats;
            policy::truth_stats(snap, c.zone, stats);
            std::array<float, policy::kObservationSize> obs{};
            int leg = policy::stream_leg(zv.stream);
            policy::build_observation(snap, stats, leg, zv.distance, c.zone, obs.data());
            for (float v : obs) {
                EXPECT_GE(v, 0.0f);
                EXPECT_LE(v, 1.0f);
            }
            EXPECT_NEAR(obs[96], zv.distance / c.zone, 1e-6);
            int own_crossing = policy::observation_streams(leg)[0];
            EXPECT_EQ(own_crossing, policy::stream_index(leg, 0));
            for (int s = 0; s < policy::kSegments; ++s)
                EXPECT_EQ(obs[16 + s], static_cast<float>(snap.occupancy[own_crossing][s])) << "segment " << s;
            ++observations;
            break;
        }
    };
    run_case(c, {"tl", 0.5, 7}, hook);
    EXPECT_GT(checked_vehicles, 500);  // the zones were busy, not empty
    EXPECT_GT(checked_inside, 50);
    EXPECT_GT(observations, 100);
}

// tl keeps the pack's program, notl and the RV policies switch it off from the start (here with
// --notl priority: SUMO's "off" program), a blackout switches it off at its step; --demand-scale multiplies the
// inserted vehicles.
TEST(Run, SignalsBlackoutAndDemandScale) {
    auto program_log = [](const std::string& policy, std::optional<int> blackout) {
        auto c = config(policy, 0.5, 40);
        c.blackout_at = blackout;
        c.notl = LightsOff::priority;
        std::vector<std::string> programs;
        run_case(c, {policy, 0.5, 42}, [&](int, const policy::ControlledJunction& j, const policy::JunctionSnapshot&) {
            programs.push_back(libsumo::TrafficLight::getProgram(j.id()));
        });
        return programs;
    };
    auto tl = program_log("tl", std::nullopt);
    ASSERT_EQ(tl.size(), 40u);
    for (const auto& p : tl) EXPECT_EQ(p, "0");
    for (const auto& p : program_log("notl", std::nullopt)) EXPECT_EQ(p, "off");
    for (const auto& p : program_log("go", std::nullopt)) EXPECT_EQ(p, "off");
    auto blackout = program_log("go", 15);
    EXPECT_EQ(blackout[14], "0");
    EXPECT_EQ(blackout[15], "off");
    EXPECT_EQ(blackout.back(), "off");

    // Vehicles loaded (what the scaled demand asks for; insertion may lag behind at scale 2),
    // counted after step 100: every flow loads its first vehicle at its begin, at any scale.
    auto loaded = [](double scale) {
        auto c = config("tl", 0.5, 400);
        c.demand_scale = scale;
        long n = 0;
        run_case(c, {"tl", 0.5, 42}, [&](int step, const policy::ControlledJunction&, const policy::JunctionSnapshot&) {
            if (step >= 100) n += libsumo::Simulation::getLoadedNumber();
        });
        return n;
    };
    long base = loaded(1), doubled = loaded(2);
    EXPECT_GT(base, 40);
    // Flows are spaced evenly, so a 300 s window holds the doubled count to within a vehicle or
    // two per flow.
    EXPECT_NEAR(static_cast<double>(doubled) / static_cast<double>(base), 2.0, 0.15);
}

// A pack's tls.add.xml is the tl baseline even when its scenario.sumocfg does not list it.
TEST(Run, TlUsesThePacksSignalPrograms) {
    namespace fs = std::filesystem;
    fs::path pack = test::scratch_dir("eval_tls_pack") / "cross";
    fs::copy(test::source_dir() / "tests" / "eval" / "packs" / "cross", pack, fs::copy_options::recursive);
    write_file_atomic(pack / "tls.add.xml", R"(<additional>
    <tlLogic id="C" type="static" programID="surveyed" offset="0">
        <phase duration="20" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="20" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
</additional>
)");
    auto c = config("tl", 0.5, 30);
    c.scenario = pack;
    std::set<std::string> programs;
    run_case(c, {"tl", 0.5, 42}, [&](int, const policy::ControlledJunction& j, const policy::JunctionSnapshot&) {
        programs.insert(libsumo::TrafficLight::getProgram(j.id()));
    });
    EXPECT_EQ(programs, std::set<std::string>{"surveyed"});
}

// A Go RV runs with the right of way off (speed mode 23) and keeps it while it crosses; Stop,
// HVs and vehicles past the junction have SUMO's default 31 (control.hpp kGoSpeedMode).
TEST(Run, GoSpeedModeHeldWhileCrossing) {
    for (const std::string policy : {"go", "notl"}) {
        auto c = config(policy, 1.0, 200);
        c.warmup = 50;
        std::set<std::string> incoming;
        std::map<std::string, std::string> lane_before;  // vehicle -> lane at the previous step
        long crossing = 0, crossing_off = 0, away = 0, away_default = 0;
        int last_step = -1;
        run_case(c, {policy, 1.0, 42},
                 [&](int step, const policy::ControlledJunction& j, const policy::JunctionSnapshot&) {
                     if (incoming.empty())
                         for (const auto& lane : j.lanes()) incoming.insert(lane.id);
                     ASSERT_NE(step, last_step);  // one controlled junction
                     last_step = step;
                     std::map<std::string, std::string> lane_now;
                     for (const auto& id : libsumo::Vehicle::getIDList()) {
                         std::string lane = libsumo::Vehicle::getLaneID(id);
                         int mode = libsumo::Vehicle::getSpeedMode(id);
                         lane_now[id] = lane;
                         int internal = j.internal_index(lane);
                         // Right turns are uncontrolled by default: they never get a Go.
                         if (internal >= 0 && j.controlled(j.internal_lanes()[size_t(internal)].stream)) {
                             ++crossing;
                             if (mode == 23) ++crossing_off;
                         }
                         // Neither in a zone nor inside at the previous step: given back by the end of it.
                         auto before = lane_before.find(id);
                         if (before != lane_before.end() && j.internal_index(before->second) < 0 &&
                             !incoming.count(before->second)) {
                             ++away;
                             if (mode == 31) ++away_default;
                         }
                     }
                     lane_before = std::move(lane_now);
                 });
        ASSERT_GT(crossing, 50) << policy;
        ASSERT_GT(away, 200) << policy;
        EXPECT_EQ(away_default, away) << policy;
        if (policy == "go")
            EXPECT_EQ(crossing_off, crossing);  // every RV crossing on a controlled stream entered on a Go
        else
            EXPECT_EQ(crossing_off, 0);
    }
}

// The three ways the lights are off (--notl, lights_off.hpp), notl at twice the cross pack's
// demand (priority at its own): allway makes every vehicle halt at the line and keeps conflicting streams apart (no
// collision); priority is SUMO's "off" program, where the major flows drive through without
// stopping; all-green lets every link go, and vehicles drive into each other (counted, classified).
TEST(Run, LightsOffModes) {
    struct Seen {
        bool halted = false;  // stood (< 0.1 m/s) within 5 m of the line
        int last_step = -1;
    };
    auto run = [](LightsOff mode, std::map<long, Seen>& seen, std::set<std::string>& states, double scale = 2) {
        auto c = config("notl", 0.0, 300);
        c.demand_scale = scale;
        c.notl = mode;
        return run_case(c, {"notl", 0.0, 42},
                        [&](int step, const policy::ControlledJunction& j, const policy::JunctionSnapshot& snap) {
                            states.insert(libsumo::TrafficLight::getRedYellowGreenState(j.id()));
                            for (const auto& zv : snap.zone) {
                                Seen& s = seen[zv.id_rank];
                                s.last_step = step;
                                if (zv.distance <= 5.0 && zv.speed < 0.1) s.halted = true;
                            }
                        });
    };
    auto passed_halted = [](const std::map<long, Seen>& seen) {  // of the vehicles that left the zone
        long passed = 0, halted = 0;
        for (const auto& [rank, s] : seen)
            if (s.last_step < 299) ++passed, halted += s.halted;
        return std::pair{passed, halted};
    };

    std::map<long, Seen> seen;
    std::set<std::string> states;
    Results allway = run(LightsOff::allway, seen, states);
    EXPECT_EQ(states, std::set<std::string>{std::string(20, 's')});
    auto [passed, halted] = passed_halted(seen);
    EXPECT_GT(passed, 50);      // an all-way stop serves far less than the signal: 77 in 300 s
    EXPECT_EQ(halted, passed);  // every vehicle stopped at the line
    EXPECT_EQ(find(allway, "all", "all").collisions, 0) << (allway.collisions.empty() ? "" : allway.collisions[0].lane);

    seen.clear();
    states.clear();
    Results priority = run(LightsOff::priority, seen, states, 1);  // at the pack's own demand
    std::tie(passed, halted) = passed_halted(seen);
    EXPECT_GT(passed, 100);
    EXPECT_LT(halted, passed / 2);  // most drive through

    seen.clear();
    states.clear();
    Results green = run(LightsOff::all_green, seen, states);
    EXPECT_EQ(states, std::set<std::string>{std::string(20, 'G')});
    const auto& all = find(green, "all", "all");
    EXPECT_GT(all.collisions, 5);
    EXPECT_EQ(all.collisions, static_cast<long>(green.collisions.size()));
    EXPECT_EQ(all.collisions, all.collisions_foe_links + all.collisions_junction_other + all.collisions_lane);
    EXPECT_GT(all.collisions_foe_links, 0);
    for (const auto& c : green.collisions) EXPECT_EQ(c.policy, "notl");
}
