// geh-report and the calibration loop on a small scenario directory (data/fixtures/calib/cross:
// the cross fixture net, four counted movements, two 5-minute intervals, one vehicle per count).
#include "calib/calibrate.hpp"
#include "calib/report.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/scenario.hpp"
#include "sumo/tools.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include <algorithm>
#include <sstream>
#include <unordered_set>

using namespace crossroads;
namespace fs = std::filesystem;

namespace {
fs::path scenario(const std::string& name, bool far_counts = false) {
    auto dir = test::scratch_dir(name) / "scenario";
    fs::copy(test::source_dir() / "data/fixtures/calib/cross", dir, fs::copy_options::recursive);
    if (far_counts)
        fs::copy_file(test::source_dir() / "data/fixtures/calib/counts-far.csv", dir / "counts.csv",
                      fs::copy_options::overwrite_existing);
    return dir;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

// Every <svg>...</svg> in an HTML page, parsed as XML.
std::vector<std::string> svgs(const std::string& html) {
    std::vector<std::string> out;
    for (size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
        out.push_back(html.substr(at, html.find("</svg>", at) + 6 - at));
    return out;
}
}  // namespace

TEST(Report, MatchingDemandPassesAndWritesEveryFile) {
    auto dir = scenario("calib_report_pass");
    calib::GehReportConfig config;
    config.scenario = dir;
    config.out = dir.parent_path() / "report";
    EXPECT_EQ(calib::run_geh_report(config), 0);
    for (const char* f : {"geh.csv", "summary.json", "report.md", "report.html"})
        EXPECT_TRUE(fs::exists(config.out / f)) << f;
    EXPECT_TRUE(fs::exists(dir / ScenarioPaths::config_file()));
    sumo::run_tool("sumo", {"-c", (dir / ScenarioPaths::config_file()).string()});  // runs by hand as well

    auto csv = lines(read_file(config.out / "geh.csv"));
    ASSERT_EQ(csv.size(), 1u + 8 + 4);  // header, 4 movements x 2 intervals, 4 whole-period rows
    EXPECT_EQ(csv[0],
              "intersection,junction,approach,movement,from_edge,to_edge,begin,end,observed,simulated,"
              "observed_hourly,simulated_hourly,geh");
    EXPECT_EQ(csv[1], "X1,C,NB,T,S2C,C2N,08:00,08:05,12,12,144,144,0");

    auto j = nlohmann::json::parse(read_file(config.out / "summary.json"));
    EXPECT_EQ(j["movement_intervals"], 8);
    EXPECT_DOUBLE_EQ(j["share_geh_below_5"].get<double>(), 1.0);
    EXPECT_LT(j["total_geh"].get<double>(), 0.5);
    EXPECT_EQ(j["vehicles"]["route_file"], 47);  // 12+8 + 6+6 + 4+6 + 3+2
    EXPECT_EQ(j["vehicles"]["inserted"], 47);
    EXPECT_EQ(j["vehicles"]["counts_total"], 47);
    EXPECT_EQ(j["teleports"], 0);
    EXPECT_EQ(j["seed"], 42);
    EXPECT_EQ(j["sumo_version"].get<std::string>().substr(0, 4), "1.15");
    EXPECT_TRUE(j["acceptance"]["passed"].get<bool>());
}

TEST(Report, SvgScattersAreWellFormedWithOnePointPerMovement) {
    auto dir = scenario("calib_report_svg");
    calib::GehReportConfig config;
    config.scenario = dir;
    auto report = calib::evaluate(config);
    auto found = svgs(calib::report_html(report));
    // The corridor map (test_diagnosis.cpp) is not a scatter.
    found.erase(std::remove_if(found.begin(), found.end(),
                               [](const std::string& svg) { return svg.find("class=\"map\"") != std::string::npos; }),
                found.end());
    ASSERT_EQ(found.size(), 2u);  // all movement-intervals, then intersection X1
    std::vector<size_t> expected_points{8, 4};
    for (size_t k = 0; k < found.size(); ++k) {
        pugi::xml_document doc;
        ASSERT_TRUE(doc.load_string(found[k].c_str())) << found[k];
        size_t points = 0, identity = 0;
        for (auto n : doc.select_nodes("//circle[@class='point']")) points += !!n.node();
        for (auto n : doc.select_nodes("//line[@class='identity']")) identity += !!n.node();
        EXPECT_EQ(points, expected_points[k]);
        EXPECT_EQ(identity, 1u);  // the y = x line
    }
    auto md = calib::report_markdown(report);
    EXPECT_NE(md.find("## Intersection X1"), std::string::npos);
    EXPECT_NE(md.find("**PASS**"), std::string::npos);
}

TEST(Report, FarCountsFailWithTheCriterionNamedAndWorstFirst) {
    auto dir = scenario("calib_report_fail", true);
    calib::GehReportConfig config;
    config.scenario = dir;
    config.out = dir.parent_path() / "report";
    config.seeds = 2;
    EXPECT_EQ(calib::run_geh_report(config), static_cast<int>(ExitCode::acceptance));
    auto j = nlohmann::json::parse(read_file(config.out / "summary.json"));
    EXPECT_DOUBLE_EQ(j["share_geh_below_5"].get<double>(), 0.75);  // NB T fails in both intervals
    EXPECT_EQ(j["seeds"].size(), 2u);
    EXPECT_EQ(j["runs"].size(), 2u);
    EXPECT_TRUE(j.contains("spread_over_seeds"));
    ASSERT_EQ(j["acceptance"]["failures"].size(), 2u);  // the share, and the total (282 vs 618 veh/h)
    auto md = read_file(config.out / "report.md");
    EXPECT_NE(md.find("failed: GEH < 5 for 75.0%"), std::string::npos);
    // Worst movement first: NB T heads the intersection's table.
    auto table = md.substr(md.find("## Intersection X1"));
    EXPECT_LT(table.find("| NB | T |"), table.find("| EB | R |"));
}

// Each option's documented range, in one message form (issue 12: CLI11 printed a 300-digit range
// for --seeds 0).
TEST(Report, OptionsOutOfRangeAreUsageErrors) {
    calib::GehReportConfig c;
    c.scenario = "p";
    EXPECT_NO_THROW(calib::validate(c));
    auto message = [](const calib::GehReportConfig& bad) {
        try {
            calib::validate(bad);
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    auto bad = c;
    bad.seeds = 0;
    EXPECT_EQ(message(bad), "--seeds: expected a whole number from 1 to 100, got 0");
    bad = c;
    bad.drain = -5;
    EXPECT_EQ(message(bad), "--drain: expected a number from 0 to 86400, got -5");
    bad = c;
    bad.acceptance.min_share_geh5 = 1.5;
    EXPECT_EQ(message(bad), "--min-share-geh5: expected a number from 0 to 1, got 1.5");
    bad = c;
    bad.time_to_teleport = -1;
    EXPECT_EQ(message(bad), "accepted");
}

TEST(Report, BadScenarioDirectoryIsAnInputError) {
    calib::GehReportConfig config;
    config.scenario = test::scratch_dir("calib_report_bad") / "nothing";
    EXPECT_THROW(calib::evaluate(config), InputError);
    auto dir = scenario("calib_report_bad_routes");
    fs::remove(dir / "routes.rou.xml");
    config.scenario = dir;
    try {
        calib::evaluate(config);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(e.file().find("routes.rou.xml"), std::string::npos);
    }
}

TEST(Calibrate, CorrectionScalesRouteIntervalsWithinTheStepLimit) {
    auto dir = scenario("calib_correct");
    auto routes = demand::read_routes(dir / "routes.rou.xml");
    ASSERT_EQ(routes.vehicles.size(), 47u);
    std::vector<calib::CountedMovement> moves{{"S2C", "C2N", 0}, {"W2C", "C2S", 0}};
    auto row = [](std::string from, std::string to, double b, double obs, double sim) {
        calib::ComparisonRow r;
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
    std::vector<calib::ComparisonRow> rows{row("S2C", "C2N", 28800, 40, 12), row("S2C", "C2N", 29100, 8, 8),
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

TEST(Calibrate, LoopReachesTheCountsAndRecordsEveryRound) {
    auto dir = scenario("calib_loop", true);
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
    calib::GehReportConfig again;
    again.scenario = dir;
    EXPECT_TRUE(calib::evaluate(again).verdict.passed);
}

TEST(Calibrate, InMemoryScenarioIsUsedAsHandedOver) {
    auto dir = scenario("calib_in_memory", true);
    calib::Scenario s = calib::load_scenario(dir);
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
