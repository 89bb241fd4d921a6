// geh-report and the calibration loop on a small scenario directory (data/fixtures/calib/cross:
// the cross fixture net, four counted movements, two 5-minute intervals, one vehicle per count).
#include "geh/report.hpp"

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

using namespace crossroads;
namespace fs = std::filesystem;

namespace {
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
    auto dir = test::cross_scenario("calib_report_pass");
    geh::GehReportConfig config;
    config.scenario = dir;
    config.out = dir.parent_path() / "report";
    EXPECT_EQ(geh::run_geh_report(config), 0);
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
    auto dir = test::cross_scenario("calib_report_svg");
    geh::GehReportConfig config;
    config.scenario = dir;
    auto report = geh::evaluate(config);
    auto found = svgs(geh::report_html(report));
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
    auto md = geh::report_markdown(report);
    EXPECT_NE(md.find("## Intersection X1"), std::string::npos);
    EXPECT_NE(md.find("**PASS**"), std::string::npos);
}

TEST(Report, FarCountsFailWithTheCriterionNamedAndWorstFirst) {
    auto dir = test::cross_scenario("calib_report_fail", true);
    geh::GehReportConfig config;
    config.scenario = dir;
    config.out = dir.parent_path() / "report";
    config.seeds = 2;
    EXPECT_EQ(geh::run_geh_report(config), static_cast<int>(ExitCode::acceptance));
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
    geh::GehReportConfig c;
    c.scenario = "p";
    EXPECT_NO_THROW(geh::validate(c));
    auto message = [](const geh::GehReportConfig& bad) {
        try {
            geh::validate(bad);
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
    geh::GehReportConfig config;
    config.scenario = test::scratch_dir("calib_report_bad") / "nothing";
    EXPECT_THROW(geh::evaluate(config), InputError);
    auto dir = test::cross_scenario("calib_report_bad_routes");
    fs::remove(dir / "routes.rou.xml");
    config.scenario = dir;
    try {
        geh::evaluate(config);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(e.file().find("routes.rou.xml"), std::string::npos);
    }
}
