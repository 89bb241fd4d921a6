// The diagnosis of failing movements (geh/diagnosis.hpp, geh/probe.hpp) and the corridor
// map of report.html. The jammed scenario is the calib cross fixture with more left-turners
// from the south than the permissive left turn can carry against the opposing through flow: the
// queue on S2C fills its 200 m back to the network's edge, insertion backs up there, and the
// right lane S2C_0 stays empty (only left-turners arrive, on lane 1).
#include "geh/corridor_map.hpp"
#include "geh/diagnosis.hpp"
#include "geh/report.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "net/network.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include <algorithm>

using namespace crossroads;
namespace fs = std::filesystem;

namespace {
fs::path cross_scenario(const std::string& name) {
    auto dir = test::scratch_dir(name) / "scenario";
    fs::copy(test::source_dir() / "data/fixtures/calib/cross", dir, fs::copy_options::recursive);
    return dir;
}

// 08:00-08:20: 900 veh/h turning left from the south against 1400 veh/h through from the north.
fs::path jammed_scenario(const std::string& name) {
    auto dir = cross_scenario(name);
    write_file_atomic(dir / "movements.csv",
                      "intersection,junction,approach,movement,from_edge,to_edge,dir,observed_total\n"
                      "X1,C,NB,L,S2C,C2W,l,300\nX1,C,SB,T,N2C,C2S,s,467\n");
    std::string counts = "intersection,approach,movement,begin,end,count\n";
    for (const char* t : {"08:00,08:05", "08:05,08:10", "08:10,08:15", "08:15,08:20"})
        counts += std::string("X1,NB,L,") + t + ",75\nX1,SB,T," + t + ",117\n";
    write_file_atomic(dir / "counts.csv", counts);
    write_file_atomic(dir / "routes.rou.xml", R"(<routes>
  <route id="SL" edges="S2C C2W"/>
  <route id="NT" edges="N2C C2S"/>
  <flow id="fSL" route="SL" begin="28800" end="30000" vehsPerHour="900" departLane="best" departSpeed="max"/>
  <flow id="fNT" route="NT" begin="28800" end="30000" vehsPerHour="1400" departLane="best" departSpeed="max"/>
</routes>
)");
    return dir;
}

const geh::IntersectionDiagnosis& site(const geh::Report& r, const std::string& id) {
    for (const auto& s : r.diagnosis->intersections)
        if (s.site == id) return s;
    throw std::runtime_error("no site " + id);
}

size_t count_nodes(const std::string& svg, const char* xpath) {
    pugi::xml_document doc;
    EXPECT_TRUE(doc.load_string(svg.c_str()));
    return doc.select_nodes(xpath).size();
}

std::string map_svg(const std::string& html) {
    auto at = html.find("<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"map\"");
    return at == std::string::npos ? "" : html.substr(at, html.find("</svg>", at) + 6 - at);
}
}  // namespace

TEST(Diagnosis, LinksRunThroughPlainNodesToTheNextJunction) {
    std::filesystem::create_directories(test::fixture_dir() / "calib");
    auto net = net::Network::load(test::fixture_net("calib/corridor"));
    auto main = geh::link_through(net, "W2A");  // W only continues the road
    EXPECT_EQ(main.edges, (std::vector<std::string>{"X2W", "W2A"}));
    EXPECT_EQ(main.from_junction, "X");
    EXPECT_TRUE(main.from_fringe);
    auto side = geh::link_through(net, "N12A");  // N1 is plain, N2 has further branches
    EXPECT_EQ(side.edges, (std::vector<std::string>{"N22N1", "N12A"}));
    EXPECT_EQ(side.from_junction, "N2");
    EXPECT_FALSE(side.from_fringe);
    auto between = geh::link_through(net, "A2D");  // D has a driveway: a junction
    EXPECT_EQ(between.edges, (std::vector<std::string>{"A2D"}));
    EXPECT_EQ(between.to_junction, "D");
}

TEST(Diagnosis, TeleportWarningsGiveCauseLaneAndTime) {
    auto t = geh::parse_teleports(
        "Warning: Teleporting vehicle 'a.1'; waited too long (yield), lane='S2C_1', time=28886.00.\n"
        "Warning: Vehicle 'a.1' ends teleporting on edge 'C2W', time=28886.00.\n"
        "Warning: Teleporting vehicle 'b'; waited too long (wrongLane), lane='E2C_0', time=29000.00.\n"
        "Warning: Teleporting vehicle 'c'; collision with vehicle 'd', lane=':C_3_0', gap=-1.20, time=29010.00, "
        "stage=move.\n");
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].vehicle, "a.1");
    EXPECT_EQ(t[0].cause, "yield");
    EXPECT_EQ(t[0].lane, "S2C_1");
    EXPECT_DOUBLE_EQ(t[0].time, 28886);
    EXPECT_EQ(t[1].cause, "wrongLane");
    EXPECT_EQ(t[2].cause, "collision");
    EXPECT_EQ(t[2].lane, ":C_3_0");
    EXPECT_DOUBLE_EQ(t[2].time, 29010);
}

TEST(Diagnosis, RoutesMakeTheMovementsTheyPassWithinTheGap) {
    std::vector<geh::CountedMovement> m{{"A", "B", 0}, {"A", "C", 1}, {"B", "D", 0}};
    EXPECT_EQ(geh::movements_on_route({"A", "B", "C"}, m), (std::vector<size_t>{0, 1}));
    EXPECT_EQ(geh::movements_on_route({"A", "X", "Y", "C"}, m), (std::vector<size_t>{}));
}

TEST(Diagnosis, JammedApproachSpillsBackToTheEntryAndBacksUpInsertion) {
    auto dir = jammed_scenario("calib_diagnosis_jam");
    geh::GehReportConfig config;
    config.scenario = dir;
    config.out = dir.parent_path() / "report";
    config.drain = 0;
    EXPECT_EQ(geh::run_geh_report(config), static_cast<int>(ExitCode::acceptance));
    auto report = geh::evaluate(config);
    ASSERT_TRUE(report.diagnosis);
    const auto& x1 = site(report, "X1");
    ASSERT_FALSE(x1.spillbacks.empty());
    EXPECT_EQ(x1.spillbacks.front().edge, "S2C");
    EXPECT_TRUE(x1.spillbacks.front().at_fringe);
    EXPECT_GT(x1.spillbacks.front().seconds, 60);
    EXPECT_GT(x1.never_inserted, 0);
    EXPECT_GT(report.diagnosis->never_inserted.at("S2C"), 0);
    EXPECT_FALSE(report.diagnosis->never_inserted.count("N2C"));  // the through flow is served
    ASSERT_EQ(x1.unused_lanes.size(), 1u);
    EXPECT_EQ(x1.unused_lanes.front().lane, "S2C_0");

    auto nb_left =
        std::find_if(x1.failing.begin(), x1.failing.end(), [](const auto& f) { return f.from_edge == "S2C"; });
    ASSERT_NE(nb_left, x1.failing.end());
    EXPECT_LT(nb_left->simulated_hourly, nb_left->observed_hourly);
    ASSERT_GE(nb_left->causes.size(), 2u);
    EXPECT_EQ(nb_left->causes[0], "insertion-backlog");
    EXPECT_EQ(nb_left->causes[1], "spill-back");
    EXPECT_NE(nb_left->reasons[1].find("S2C"), std::string::npos);

    auto j = nlohmann::json::parse(read_file(config.out / "diagnosis.json"));
    const auto& jx = j["intersections"]["X1"];
    EXPECT_EQ(jx["spillbacks"][0]["edge"], "S2C");
    EXPECT_EQ(jx["failing_movements"][0]["causes"][0], "insertion-backlog");
    EXPECT_GT(j["backlog"]["per_entry"]["S2C"].back().get<long>(), 0);
    auto md = read_file(config.out / "report.md");
    EXPECT_NE(md.find("**spill-back**: the queue reached back to the network's edge (entry S2C)"), std::string::npos);
    auto svg = map_svg(read_file(config.out / "report.html"));
    EXPECT_EQ(count_nodes(svg, "//path[@class='spillback']"), 1u);  // S2C: its link is that one edge
}

TEST(Diagnosis, ReportMapHasOneColouredPathPerCountedApproach) {
    auto dir = cross_scenario("calib_diagnosis_map");
    geh::GehReportConfig config;
    config.scenario = dir;
    auto report = geh::evaluate(config);
    auto svg = map_svg(geh::report_html(report));
    ASSERT_FALSE(svg.empty());
    EXPECT_EQ(count_nodes(svg, "//path[@class='approach']"), 4u);                     // NB, EB, WB, SB of X1
    EXPECT_EQ(count_nodes(svg, "//path[@class='approach'][@stroke='#2ca02c']"), 4u);  // all GEH < 5
    EXPECT_EQ(count_nodes(svg, "//path[@class='spillback']"), 0u);
    EXPECT_EQ(count_nodes(svg, "//text[@class='site-label']"), 1u);
    ASSERT_TRUE(report.diagnosis);
    EXPECT_TRUE(site(report, "X1").failing.empty());
    EXPECT_EQ(report.diagnosis->never_inserted.size(), 0u);
}

TEST(Diagnosis, NoDiagnosisWritesNoDiagnosisFile) {
    auto dir = cross_scenario("calib_diagnosis_off");
    geh::GehReportConfig config;
    config.scenario = dir;
    config.out = dir.parent_path() / "report";
    config.diagnose = false;
    EXPECT_EQ(geh::run_geh_report(config), 0);
    EXPECT_FALSE(fs::exists(config.out / "diagnosis.json"));
    EXPECT_FALSE(map_svg(read_file(config.out / "report.html")).empty());  // the map needs no run
}
