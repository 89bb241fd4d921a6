// Programs from UTDF timing on the fixture cross: every phase opens exactly the links of its
// movements, the cycle is the plan's, SUMO loads the result, and unmappable sites keep
// netconvert's program with a reason.
#include "signals/programs.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "movements/movements.hpp"
#include "net/network.hpp"
#include "sumo/tools.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

namespace fs = std::filesystem;
using namespace crossroads;

namespace {

fs::path fixture(const std::string& name) {
    return test::source_dir() / "data" / "fixtures" / "signals" / name;
}

// The tl link indices of the connections from `from` to `to`, read straight from the net.
std::set<int> links(const net::Network& net, const std::string& from, const std::string& to) {
    std::set<int> out;
    for (const auto& c : net.connections())
        if (c.from == from && c.to == to && c.link_index >= 0) out.insert(c.link_index);
    return out;
}

std::set<int> green_links(const std::string& state) {
    std::set<int> out;
    for (size_t i = 0; i < state.size(); ++i)
        if (state[i] == 'G' || state[i] == 'g') out.insert(static_cast<int>(i));
    return out;
}

struct Cross {
    net::Network net = net::Network::load(test::fixture_net("cross"));
    signals::Timing timing = signals::read_utdf(fixture("cross.utdf.csv"));
    std::vector<sites::SiteJunction> sites{{"site-c", "C", {}, "7"}};
    signals::ProgramSet build(const signals::BuildOptions& options = {}) const {
        return signals::build_programs(net, sites, timing, movements::classify_site, options);
    }
};

const signals::ProgramPhase* green_phase(const signals::TlProgram& p, const std::string& name) {
    for (const auto& ph : p.phases)
        if (ph.green() && ph.name == name) return &ph;
    return nullptr;
}

}  // namespace

TEST(Programs, EveryPhaseOpensExactlyTheLinksOfItsMovements) {
    Cross cross;
    signals::ProgramSet set = cross.build();
    ASSERT_EQ(set.programs.size(), 1u) << (set.warnings.empty() ? "" : set.warnings.front());
    EXPECT_TRUE(set.kept.empty());
    const signals::TlProgram& p = set.programs.front();
    EXPECT_EQ(p.tl_id, "C");
    EXPECT_EQ(p.program_id, "utdf");
    const auto& net = cross.net;
    // The fixture's movements by leg: N2C arrives travelling south (SB), E2C WB, S2C NB, W2C EB.
    auto u = [&](std::set<int> a, const std::set<int>& b) {
        a.insert(b.begin(), b.end());
        return a;
    };
    std::set<int> ebt = links(net, "W2C", "C2E"), ebl = links(net, "W2C", "C2N"), ebr = links(net, "W2C", "C2S");
    std::set<int> wbt = links(net, "E2C", "C2W"), wbl = links(net, "E2C", "C2S"), wbr = links(net, "E2C", "C2N");
    std::set<int> sbt = links(net, "N2C", "C2S"), sbl = links(net, "N2C", "C2E"), sbr = links(net, "N2C", "C2W");
    std::set<int> nbt = links(net, "S2C", "C2N"), nbl = links(net, "S2C", "C2W"), nbr = links(net, "S2C", "C2E");
    // The timing has no U-turns; the net's turnarounds follow the left of their approach.
    std::set<int> ebu = links(net, "W2C", "C2W"), wbu = links(net, "E2C", "C2E");
    std::set<int> sbu = links(net, "N2C", "C2N"), nbu = links(net, "S2C", "C2S");
    ASSERT_EQ(ebt.size(), 2u);
    ASSERT_EQ(ebl.size(), 1u);

    // Synchro phases -> the links of their movements (protected or permitted).
    EXPECT_EQ(p.phase_links.at(2), u(u(ebt, ebr), ebl));
    EXPECT_EQ(p.phase_links.at(6), u(u(wbt, wbr), wbl));
    EXPECT_EQ(p.phase_links.at(5), ebl);
    EXPECT_EQ(p.phase_links.at(1), wbl);
    EXPECT_EQ(p.phase_links.at(4), u(u(sbt, sbr), sbl));
    EXPECT_EQ(p.phase_links.at(8), u(u(nbt, nbr), nbl));

    // Program green phases: exactly their NEMA phases' links plus the U-turns that follow.
    const signals::ProgramPhase* main = green_phase(p, "2+6");
    const signals::ProgramPhase* lefts = green_phase(p, "1+5");
    const signals::ProgramPhase* side = green_phase(p, "4+8");
    ASSERT_TRUE(main && lefts && side);
    EXPECT_EQ(green_links(main->state), u(u(u(p.phase_links.at(2), p.phase_links.at(6)), ebu), wbu));
    EXPECT_EQ(green_links(lefts->state), u(u(u(ebl, wbl), ebu), wbu));
    EXPECT_EQ(green_links(side->state), u(u(u(p.phase_links.at(4), p.phase_links.at(8)), sbu), nbu));

    // Protected lefts go, permitted ones yield; throughs go.
    for (int i : ebl) {
        EXPECT_EQ(lefts->state[static_cast<size_t>(i)], 'G');
        EXPECT_EQ(main->state[static_cast<size_t>(i)], 'g');
    }
    for (int i : nbl) EXPECT_EQ(side->state[static_cast<size_t>(i)], 'g');
    for (int i : u(ebt, wbt)) EXPECT_EQ(main->state[static_cast<size_t>(i)], 'G');
    // Right turn on red would be 's', but the cross's <request> rows (from netconvert's program)
    // do not make the north and south right turns yield to the east-west throughs they merge
    // with, so in this stage they wait for their own phase (greens.hpp).
    for (int i : u(nbr, sbr)) EXPECT_EQ(main->state[static_cast<size_t>(i)], 'r');
    for (int i : u(nbt, sbt)) EXPECT_EQ(main->state[static_cast<size_t>(i)], 'r');
    for (int i : ebu) EXPECT_EQ(main->state[static_cast<size_t>(i)], 'g');
}

TEST(Programs, TheCycleIsThePlansAndTheSequenceStartsAtTheCoordinatedPhases) {
    Cross cross;
    signals::ProgramSet set = cross.build();
    const signals::TlProgram& p = set.programs.at(0);
    EXPECT_NEAR(p.total_duration(), 90.0, 1e-6);
    EXPECT_DOUBLE_EQ(p.cycle, 90.0);
    EXPECT_DOUBLE_EQ(p.offset, 12.0);
    ASSERT_EQ(p.phases.size(), 9u);  // 3 green stages, each with yellow and all-red
    EXPECT_EQ(p.phases[0].name, "2+6");
    // Barrier 1 is 56 s in both rings (14 + 42, 16 + 40): 1+5 gets the longer MaxGreen (12) and
    // the longest clearance (3 + 1); 2+6 what is left after its own clearance (4 + 2).
    EXPECT_NEAR(green_phase(p, "1+5")->duration, 12.0, 1e-9);
    EXPECT_NEAR(p.phases[0].duration, 56.0 - 16.0 - 6.0, 1e-9);
    EXPECT_NEAR(p.phases[1].duration, 4.0, 1e-9);  // yellow
    EXPECT_NEAR(p.phases[2].duration, 2.0, 1e-9);  // all-red
    // The coordinated phases get at least their split and may take what the actuated stages
    // give back: 1+5 runs 4-12 s, 4+8 6-28 s, so up to 8 + 22 = 30 s more. The others are
    // actuated between Min and MaxGreen.
    EXPECT_DOUBLE_EQ(p.phases[0].min_duration, p.phases[0].duration);
    EXPECT_NEAR(p.phases[0].max_duration, p.phases[0].duration + 30.0, 1e-9);
    EXPECT_NEAR(green_phase(p, "1+5")->min_duration, 4.0, 1e-9);
    const signals::ProgramPhase* side = green_phase(p, "4+8");
    EXPECT_NEAR(side->duration, 28.0, 1e-9);
    EXPECT_NEAR(side->min_duration, 6.0, 1e-9);
    EXPECT_NEAR(side->max_duration, 28.0, 1e-9);
    // Yellow for the links that stop, red for those that wait.
    const std::string& main = p.phases[0].state;
    const std::string& yellow = p.phases[1].state;
    for (size_t i = 0; i < main.size(); ++i) {
        if (main[i] == 'G' || main[i] == 'g')
            EXPECT_EQ(yellow[i], 'y') << i;
        else
            EXPECT_EQ(yellow[i], main[i]) << i;
    }
    // Vehicle extension becomes SUMO's per-lane max-gap, plus 2 s of detector occupancy: EB
    // through lanes serve phase 2 (VehExt 3 s).
    bool found = false;
    for (const auto& [key, value] : p.params)
        if (key == "max-gap:W2C_0") {
            found = true;
            EXPECT_EQ(value, "5");
        }
    EXPECT_TRUE(found);
    signals::BuildOptions as_written;
    as_written.gap_occupancy = 0;
    const signals::ProgramSet written = cross.build(as_written);
    for (const auto& [key, value] : written.programs.at(0).params)
        if (key == "max-gap:W2C_0") {
            EXPECT_EQ(value, "3");
        }
}

TEST(Programs, WithoutRightTurnOnRedRightTurnsWaitForTheirPhase) {
    Cross cross;
    signals::BuildOptions options;
    options.right_turn_on_red = false;
    signals::ProgramSet set = cross.build(options);
    const signals::TlProgram& p = set.programs.at(0);
    for (int i : links(cross.net, "S2C", "C2E")) EXPECT_EQ(p.phases[0].state[static_cast<size_t>(i)], 'r');
}

TEST(Programs, SumoLoadsTheProgramAndRunsIt) {
    Cross cross;
    fs::path dir = test::scratch_dir("signals_sumo");
    signals::write_tls(cross.build(), dir / "tls.add.xml");
    std::ofstream(dir / "routes.rou.xml")
        << "<routes>\n"
           "  <flow id=\"we\" from=\"W2C\" to=\"C2E\" begin=\"0\" end=\"300\" vehsPerHour=\"600\"/>\n"
           "  <flow id=\"ns\" from=\"N2C\" to=\"C2S\" begin=\"0\" end=\"300\" vehsPerHour=\"300\"/>\n"
           "  <flow id=\"el\" from=\"E2C\" to=\"C2S\" begin=\"0\" end=\"300\" vehsPerHour=\"200\"/>\n"
           "</routes>\n";
    std::ofstream(dir / "states.add.xml")
        << "<additional><timedEvent type=\"SaveTLSStates\" source=\"C\" dest=\"states.xml\"/></additional>\n";
    auto run = sumo::run_tool("sumo",
                              {"-n", test::fixture_net("cross").string(), "-r", "routes.rou.xml", "-a",
                               "tls.add.xml,states.add.xml", "-e", "200", "--no-step-log"},
                              dir);
    for (const auto& line : run.output) EXPECT_EQ(line.rfind("Error", 0), std::string::npos) << line;
    // The new program is the active one: every state written names it.
    std::string states = read_file(dir / "states.xml");
    EXPECT_NE(states.find("programID=\"utdf\""), std::string::npos);
    EXPECT_EQ(states.find("programID=\"0\""), std::string::npos);
}

TEST(Programs, ASiteWithoutTimingKeepsNetconvertsProgram) {
    Cross cross;
    cross.sites = {{"site-c", "C", {}, "99"}};
    signals::ProgramSet set = cross.build();
    EXPECT_TRUE(set.programs.empty());
    ASSERT_EQ(set.kept.size(), 1u);
    EXPECT_NE(set.kept[0].reason.find("no INTID '99'"), std::string::npos) << set.kept[0].reason;
    ASSERT_FALSE(set.warnings.empty());
    EXPECT_NE(set.warnings[0].find("keeps netconvert's program"), std::string::npos);
    // The file is still valid and holds no program.
    EXPECT_EQ(signals::to_xml(set).find("<tlLogic"), std::string::npos);
}

TEST(Programs, AnUnsignalisedJunctionCannotBeMapped) {
    Cross cross;
    cross.sites = {{"site-n", "N", {}, "7"}};
    signals::ProgramSet set = cross.build();
    EXPECT_TRUE(set.programs.empty());
    ASSERT_EQ(set.kept.size(), 1u);
    EXPECT_NE(set.kept[0].reason.find("no traffic light"), std::string::npos) << set.kept[0].reason;
}

TEST(Programs, TimingWhoseMovementsTheJunctionLacksCannotBeMapped) {
    // Only diagonal approaches: nothing on the cross carries them.
    fs::path dir = test::scratch_dir("signals_diagonal");
    test::write_edited(
        fixture("cross.utdf.csv"), dir / "timing.csv",
        {{"NBL,NBT,NBR,SBL,SBT,SBR,EBL,EBT,EBR,WBL,WBT,WBR", "NEL,NET,NER,SWL,SWT,SWR,SEL,SET,SER,NWL,NWT,NWR"}});
    Cross cross;
    cross.timing = signals::read_utdf(dir / "timing.csv");
    signals::ProgramSet set = cross.build();
    EXPECT_TRUE(set.programs.empty());
    ASSERT_EQ(set.kept.size(), 1u);
    EXPECT_NE(set.kept[0].reason.find("no movement of the timing"), std::string::npos) << set.kept[0].reason;
}

TEST(Programs, TheFileNamesTheTlAndTheNewProgram) {
    Cross cross;
    std::string xml = signals::to_xml(cross.build());
    std::regex logic(R"(<tlLogic id="C" type="actuated" programID="utdf" offset="12">)");
    EXPECT_TRUE(std::regex_search(xml, logic)) << xml;
    EXPECT_NE(xml.find("name=\"2+6\""), std::string::npos);
}

TEST(Programs, TimingThatCrossesThroughStreamsKeepsNetconvertsProgram) {
    // NBT in phase 2 with EBT: two crossing throughs green together cannot be served.
    fs::path dir = test::scratch_dir("signals_crossing_throughs");
    test::write_edited(fixture("cross.utdf.csv"), dir / "timing.csv", {{"Phase1,7,,8,8", "Phase1,7,,2,8"}});
    Cross cross;
    cross.timing = signals::read_utdf(dir / "timing.csv");
    signals::ProgramSet set = cross.build();
    EXPECT_TRUE(set.programs.empty());
    ASSERT_EQ(set.kept.size(), 1u);
    EXPECT_NE(set.kept[0].reason.find("crossing through movements"), std::string::npos) << set.kept[0].reason;
    EXPECT_NE(set.kept[0].reason.find("phase 2+6"), std::string::npos) << set.kept[0].reason;
}

TEST(Programs, OfTwoThroughLanesMergingBehindTheJunctionOneYields) {
    // Both eastbound through lanes feed the one lane of C2E; the junction's logic makes link
    // W2C_0 yield to W2C_1. Green together, the one that yields is 'g', the other 'G'.
    Cross cross;
    cross.net = net::Network::load(test::fixture_net("cross-merge"));
    signals::ProgramSet set = cross.build();
    ASSERT_EQ(set.programs.size(), 1u) << (set.kept.empty() ? "" : set.kept.front().reason);
    const signals::ProgramPhase* main = green_phase(set.programs.front(), "2+6");
    ASSERT_TRUE(main);
    int yielding = -1, leading = -1;
    for (const auto& c : cross.net.connections()) {
        if (c.from != "W2C" || c.to != "C2E") continue;
        (c.from_lane == 0 ? yielding : leading) = c.link_index;
    }
    ASSERT_GE(yielding, 0);
    ASSERT_GE(leading, 0);
    EXPECT_EQ(main->state[static_cast<size_t>(yielding)], 'g') << main->state;
    EXPECT_EQ(main->state[static_cast<size_t>(leading)], 'G') << main->state;

    // In SUMO the merge then goes without emergency braking (with both 'G' the two streams
    // notice each other inside the junction and brake at 9 m/s^2).
    fs::path dir = test::scratch_dir("signals_merge");
    signals::write_tls(set, dir / "tls.add.xml");
    std::ofstream(dir / "routes.rou.xml") << "<routes>\n"
                                             "  <flow id=\"we\" from=\"W2C\" to=\"C2E\" begin=\"0\" end=\"600\" "
                                             "vehsPerHour=\"1400\" departLane=\"random\"/>\n"
                                             "</routes>\n";
    auto run = sumo::run_tool("sumo",
                              {"-n", test::fixture_net("cross-merge").string(), "-r", "routes.rou.xml", "-a",
                               "tls.add.xml", "-e", "700", "--no-step-log", "--seed", "1"},
                              dir);
    for (const auto& line : run.output) {
        EXPECT_EQ(line.find("emergency braking"), std::string::npos) << line;
        EXPECT_EQ(line.find("collision"), std::string::npos) << line;
    }
}
