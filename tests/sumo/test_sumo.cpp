#include "sumo/config.hpp"
#include "sumo/simulation.hpp"
#include "sumo/tools.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

using namespace crossroads;

TEST(Tools, ReportsExitCodeAndLastLines) {
    try {
        sumo::run_tool("netconvert", {"--node-files", "/nonexistent.nod.xml", "-o", "/tmp/x.net.xml"});
        FAIL() << "expected a ToolError";
    } catch (const ToolError& e) {
        EXPECT_EQ(e.program(), "netconvert");
        EXPECT_NE(e.status(), 0);
        ASSERT_FALSE(e.last_lines().empty());
        EXPECT_NE(std::string(e.what()).find("nonexistent"), std::string::npos);
    }
    EXPECT_THROW(sumo::run_tool("no-such-program-crossroads", {}), ToolError);
}

// The tool's messages reach run_tool through a file that has no name while the tool runs (its
// stdout is a deleted file), so nothing is left in /tmp even when this process is killed.
TEST(Tools, CapturesBothStreamsThroughAFileWithoutAName) {
    auto run = sumo::run_tool("sh", {"-c", "echo out; echo err >&2; readlink /proc/self/fd/1"});
    ASSERT_EQ(run.output.size(), 3u);
    EXPECT_EQ(run.output[0], "out");
    EXPECT_EQ(run.output[1], "err");
    EXPECT_NE(run.output[2].find("crossroads-tool-"), std::string::npos) << run.output[2];
    EXPECT_NE(run.output[2].find("(deleted)"), std::string::npos) << run.output[2];
    EXPECT_FALSE(std::filesystem::exists(run.output[2].substr(0, run.output[2].find(' '))));
}

TEST(Tools, KnowsTheSumoVersion) {
    EXPECT_EQ(sumo::version().substr(0, 4), "1.15");
}

TEST(Config, RunsWithPlainSumoAndInProcess) {
    auto dir = test::scratch_dir("sumo_config");
    auto net = test::fixture_net("cross");
    write_file_atomic(dir / "r.rou.xml", R"(<routes>
<route id="sn" edges="S2C C2N"/>
<flow id="f" route="sn" begin="0" end="100" number="10"/>
</routes>)");
    sumo::SimulationConfig config;
    config.net_file = net;
    config.route_files = {dir / "r.rou.xml"};
    config.end = 400;
    sumo::write_sumocfg(config, dir / "s.sumocfg");
    std::string xml = read_file(dir / "s.sumocfg");
    EXPECT_NE(xml.find("<route-files value=\"r.rou.xml\"/>"), std::string::npos);  // relative inside the folder
    sumo::run_tool("sumo", {"-c", (dir / "s.sumocfg").string()});

    sumo::Simulation sim(dir / "s.sumocfg");
    EXPECT_THROW(sumo::Simulation(dir / "s.sumocfg"), Error);  // one per process
    int steps = 0;
    while (sim.expected_vehicles() > 0 || sim.time() < 1) {
        sim.step();
        ++steps;
        ASSERT_LT(steps, 400);
    }
    EXPECT_GT(sim.time(), 100);
    sim.close();
}
