// The calibration loop on the cross scenario: route intervals scaled toward the counts within
// the step limit, every round recorded, and the scenario reconstruct hands over used in memory.
#include "calib/calibrate.hpp"

#include "core/output.hpp"
#include "demand/vehicles.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <unordered_set>

using namespace crossroads;
namespace fs = std::filesystem;

TEST(Calibrate, CorrectionScalesRouteIntervalsWithinTheStepLimit) {
    auto dir = test::cross_scenario("calib_correct");
    auto routes = demand::read_routes(dir / "routes.rou.xml");
    ASSERT_EQ(routes.vehicles.size(), 47u);
    std::vector<geh::CountedMovement> moves{{"S2C", "C2N", 0}, {"W2C", "C2S", 0}};
    auto row = [](std::string from, std::string to, double b, double obs, double sim) {
        geh::ComparisonRow r;
        r.from_edge = from;
        r.to_edge = to;
        r.begin = b;
        r.end = b + 300;
        r.observed = obs;
        r.simulated = sim;
        return r;
    };
    // NB T: observed 40, simulated 12 -> factor (41/13) limited to 2: 24 vehicles.
    // EB R second interval: observed 2, simulated 6 -> factor 3/7: 6 * 0.4286 = 2.57 -> 3 (largest remainder).
    std::vector<geh::ComparisonRow> rows{row("S2C", "C2N", 28800, 40, 12), row("S2C", "C2N", 29100, 8, 8),
                                         row("W2C", "C2S", 28800, 6, 6), row("W2C", "C2S", 29100, 2, 6)};
    auto out = calib::correct_routes(routes, rows, moves, 2.0, 1);
    auto count = [&](const demand::RouteFile& f, const std::string& route, double b) {
        long n = 0;
        for (const auto& v : f.vehicles) n += v.route == route && v.depart >= b && v.depart < b + 300;
        return n;
    };
    EXPECT_EQ(count(out, "S2C_C2N", 28800), 24);
    EXPECT_EQ(count(out, "S2C_C2N", 29100), 8);
    EXPECT_EQ(count(out, "W2C_C2S", 28800), 6);
    EXPECT_EQ(count(out, "W2C_C2S", 29100), 3);
    EXPECT_EQ(count(out, "E2C_C2N", 28800), 4);  // not compared: unchanged
    for (size_t k = 1; k < out.vehicles.size(); ++k) ASSERT_LE(out.vehicles[k - 1].depart, out.vehicles[k].depart);
    // Without growth only the over-served route-interval changes.
    auto shrink_only = calib::correct_routes(routes, rows, moves, 2.0, 1, nullptr, false);
    EXPECT_EQ(count(shrink_only, "S2C_C2N", 28800), 12);
    EXPECT_EQ(count(shrink_only, "W2C_C2S", 29100), 3);
    // A route-interval with a vehicle never inserted (well before the end) does not grow.
    std::unordered_set<std::string> inserted;
    for (const auto& v : routes.vehicles) inserted.insert(v.id);
    inserted.erase("S2C_C2N.0.0");
    auto saturated = calib::correct_routes(routes, rows, moves, 2.0, 1, &inserted);
    EXPECT_EQ(count(saturated, "S2C_C2N", 28800), 12);
    // The written file reads back the same.
    demand::write_routes(dir / "out.rou.xml", out);
    auto back = demand::read_routes(dir / "out.rou.xml");
    ASSERT_EQ(back.vehicles.size(), out.vehicles.size());
    for (size_t i = 0; i < out.vehicles.size(); ++i) {
        EXPECT_EQ(back.vehicles[i].id, out.vehicles[i].id);
        EXPECT_EQ(back.vehicles[i].attributes, out.vehicles[i].attributes);
    }
}

TEST(Calibrate, RoutesGrowOnlyAfterARunThatLeftNoVehicleOutside) {
    geh::RunStats run;
    run.inserted = 11010;
    EXPECT_TRUE(calib::routes_may_grow(run));
    run.backlog = 1;  // one vehicle of 11,011 never inserted
    EXPECT_FALSE(calib::routes_may_grow(run));
}

TEST(Calibrate, LoopReachesTheCountsAndRecordsEveryRound) {
    auto dir = test::cross_scenario("calib_loop", true);
    calib::CalibrateOptions options;
    options.report.scenario = dir;
    options.rounds = 3;
    auto result = calib::calibrate(options);
    ASSERT_GE(result.rounds.size(), 2u);
    EXPECT_FALSE(result.rounds.front().verdict.passed);
    EXPECT_TRUE(result.passed);
    EXPECT_DOUBLE_EQ(result.rounds[result.best_round].overall.share_geh5, 1.0);
    EXPECT_TRUE(fs::exists(dir / "routes.uncalibrated.rou.xml"));
    auto manifest = nlohmann::json::parse(read_file(dir / "manifest.json"));
    EXPECT_EQ(manifest["calibration"]["rounds"].size(), result.rounds.size());
    EXPECT_EQ(manifest["calibration"]["best_round"], result.best_round);
    // The kept route file is the best round's: geh-report on it passes.
    geh::GehReportConfig again;
    again.scenario = dir;
    EXPECT_TRUE(geh::evaluate(again).verdict.passed);
}

TEST(Calibrate, InMemoryScenarioIsUsedAsHandedOver) {
    auto dir = test::cross_scenario("calib_in_memory", true);
    geh::Scenario s = geh::load_scenario(dir);
    // What reconstruct hands over is used as it is, not read back: a manifest entry only the
    // memory holds ends up in manifest.json.
    s.manifest = {{"tool", "in memory"}};
    calib::CalibrateOptions options;
    options.report.scenario = dir;
    options.rounds = 3;
    auto result = calib::calibrate(options, s);
    ASSERT_GE(result.rounds.size(), 2u);
    EXPECT_TRUE(result.passed);
    auto manifest = nlohmann::json::parse(read_file(dir / "manifest.json"));
    EXPECT_EQ(manifest["tool"], "in memory");
    EXPECT_EQ(manifest["calibration"]["rounds"].size(), result.rounds.size());
    // The routes in memory are the best round's, as the file holds them.
    auto file = demand::read_routes(dir / "routes.rou.xml");
    ASSERT_EQ(file.vehicles.size(), s.routes.vehicles.size());
    for (size_t i = 0; i < file.vehicles.size(); ++i) {
        EXPECT_EQ(file.vehicles[i].id, s.routes.vehicles[i].id);
        EXPECT_EQ(file.vehicles[i].depart, s.routes.vehicles[i].depart);
    }
}
