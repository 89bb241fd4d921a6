// reconstruct --signals: the stage writes tls.add.xml next to the net, a bad timing file fails
// before anything is built, and an INTID that matches no site leaves netconvert's program with
// the reason in reconstruct.json.
#include "reconstruct/reconstruct.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "net/network.hpp"
#include "signals/lights.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace fs = std::filesystem;
using namespace crossroads;

namespace {

fs::path fixture(const std::string& name) {
    return test::source_dir() / "data" / "fixtures" / name;
}

reconstruct::ReconstructConfig crossing_config(const fs::path& out, const fs::path& signals) {
    reconstruct::ReconstructConfig config;
    config.map = fixture("crossing.osm.xml");
    config.counts = fixture("crossing_counts.csv");
    config.sites = fixture("crossing_sites_osm.csv");
    config.out = out;
    config.signals = signals;
    return config;
}

}  // namespace

TEST(ReconstructSignals, WritesTheProgramsIntoTheScenario) {
    fs::path dir = test::scratch_dir("reconstruct_signals");
    // The crossing's only site is X1 (OSM node 1); the timing names it as INTID X1.
    auto result = reconstruct::run(crossing_config(dir / "out", fixture("signals/crossing.utdf.csv")));
    std::string tls = read_file(result.paths.tls());
    EXPECT_NE(tls.find("type=\"actuated\" programID=\"utdf\" offset=\"12\""), std::string::npos) << tls;
    EXPECT_NE(tls.find("intersection X1, signal X1"), std::string::npos);
    std::string log = read_file(result.paths.reconstruct_log());
    EXPECT_EQ(log.find("keeps netconvert's program"), std::string::npos);
    std::string manifest = read_file(result.paths.manifest());
    EXPECT_NE(manifest.find("crossing.utdf.csv"), std::string::npos);
}

TEST(ReconstructSignals, ATimingFileWithoutTheSiteKeepsNetconvertsProgram) {
    fs::path dir = test::scratch_dir("reconstruct_signals_unmatched");
    // INTID 7 is no site of the crossing: nothing can be mapped, and the log says why.
    auto result = reconstruct::run(crossing_config(dir / "out", fixture("signals/cross.utdf.csv")));
    EXPECT_EQ(read_file(result.paths.tls()).find("<tlLogic"), std::string::npos);
    std::string log = read_file(result.paths.reconstruct_log());
    EXPECT_NE(log.find("X1"), std::string::npos);
    EXPECT_NE(log.find("keeps netconvert's program: the timing file has no INTID 'X1'"), std::string::npos) << log;
}

TEST(ReconstructSignals, ABadTimingFileFailsWithNoScenarioLeft) {
    fs::path dir = test::scratch_dir("reconstruct_signals_bad");
    test::write_edited(fixture("signals/crossing.utdf.csv"), dir / "bad.csv", {{"MaxGreen,X1,10", "MaxGreen,X1,1o"}});
    try {
        reconstruct::run(crossing_config(dir / "out", dir / "bad.csv"));
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "D1");
        EXPECT_EQ(e.line(), 25);
        EXPECT_EQ(e.code(), ExitCode::input);
    }
    EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(ReconstructSignals, LanesDriversAndSplitsFromTheTimingAreRecorded) {
    fs::path dir = test::scratch_dir("reconstruct_signals_lanes");
    // The crossing's timing with two through lanes eastbound and westbound (the map has one per
    // direction on that road, plus the left lane) and Synchro's IdealFlow.
    test::write_edited(fixture("signals/crossing.utdf.csv"), dir / "timing.csv",
                       {{"Lanes,X1,0,1,0,0,1,0,1,1,0,1,1,0",
                         "Lanes,X1,0,1,0,0,1,0,1,2,0,1,2,0\nIdealFlow,X1,1900,1900,1900,1900,1900,1900,1900,1900,1900,"
                         "1900,1900,1900"}});
    auto config = crossing_config(dir / "out", dir / "timing.csv");
    config.resplit = true;
    auto result = reconstruct::run(config);
    ASSERT_FALSE(result.widened.empty());
    for (const auto& w : result.widened)
        EXPECT_TRUE(w.relaid ? w.lanes_after == w.lanes_before : w.lanes_after > w.lanes_before) << w.approach;
    auto log = nlohmann::json::parse(read_file(result.paths.reconstruct_log()));
    EXPECT_EQ(log["intersections"][0]["widened_approaches"].size(), result.widened.size());
    // Drivers calibrated to 1900 veh/h per lane, written as the default vType of the routes.
    ASSERT_TRUE(result.drivers.has_value());
    EXPECT_NEAR(result.drivers->measured, 1900, 0.02 * 1900);
    EXPECT_NE(read_file(result.paths.routes()).find("<vType id=\"DEFAULT_VEHTYPE\" sigma=\""), std::string::npos);
    auto manifest = nlohmann::json::parse(read_file(result.paths.manifest()));
    EXPECT_DOUBLE_EQ(manifest["drivers"]["saturation_flow_target"].get<double>(), 1900);
    EXPECT_TRUE(manifest["options"]["resplit"].get<bool>());
    ASSERT_EQ(manifest["resplit"].size(), 1u);
    EXPECT_NE(manifest["resplit"][0].get<std::string>().find("INTID X1"), std::string::npos);

    // --keep-map-lanes and --saturation-flow 0: the map's lanes and SUMO's drivers.
    config.out = dir / "kept";
    config.keep_map_lanes = true;
    config.saturation_flow = 0;
    auto kept = reconstruct::run(config);
    EXPECT_TRUE(kept.widened.empty());
    EXPECT_FALSE(kept.drivers.has_value());
    EXPECT_EQ(read_file(kept.paths.routes()).find("<vType"), std::string::npos);
}

// Without a timing file, a counted junction the map leaves without a light (the crossing's
// traffic_signals tag removed) becomes one when a two-way stop cannot carry its counts: 1,000
// veh/h each way on the main road and 160 veh/h turning left out of each side street
// (signals/warrant.hpp); the fixture's own light counts fit a stop and leave the map as it is.
TEST(ReconstructSignals, ACountedJunctionAStopCannotCarryBecomesALight) {
    fs::path dir = test::scratch_dir("reconstruct_signals_warrant");
    auto map = test::write_edited(fixture("crossing.osm.xml"), dir / "untagged.osm.xml",
                                  {{"<tag k=\"highway\" v=\"traffic_signals\"/>", ""}});
    {
        std::ofstream counts(dir / "busy.csv");
        counts << "intersection,approach,movement,begin,end,count\n";
        for (const char* begin : {"08:00", "08:15"}) {
            std::string end = std::string(begin) == "08:00" ? "08:15" : "08:30";
            for (const char* row : {"EB,T,250", "WB,T,250", "NB,L,40", "SB,L,40", "NB,T,5", "SB,T,5"})
                counts << "X1," << std::string(row).substr(0, 5) << begin << "," << end << ","
                       << std::string(row).substr(5) << "\n";
        }
    }
    auto config = crossing_config(dir / "busy", {});
    config.map = map;
    config.counts = dir / "busy.csv";
    auto busy = reconstruct::run(config);
    ASSERT_EQ(busy.made_lights.size(), 1u);
    EXPECT_NE(busy.made_lights.begin()->second.find("HCM two-way stop capacity"), std::string::npos);
    EXPECT_TRUE(signals::has_light(net::Network::load(busy.paths.net()), busy.made_lights.begin()->first));
    auto log = nlohmann::json::parse(read_file(busy.paths.reconstruct_log()));
    EXPECT_NE(log.dump().find("made_traffic_light"), std::string::npos);
    EXPECT_NE(read_file(busy.paths.tls()).find("intersection X1"), std::string::npos);  // timed for the counts

    config.out = dir / "kept";
    config.keep_map_control = true;
    auto kept = reconstruct::run(config);
    EXPECT_TRUE(kept.made_lights.empty());
    EXPECT_FALSE(signals::has_light(net::Network::load(kept.paths.net()), busy.made_lights.begin()->first));

    auto light = crossing_config(dir / "light", {});
    light.map = map;
    EXPECT_TRUE(reconstruct::run(light).made_lights.empty());
}
