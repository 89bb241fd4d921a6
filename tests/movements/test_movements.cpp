#include "movements/movements.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"

#include "sumo/tools.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

using namespace crossroads;
using namespace crossroads::movements;
namespace fs = std::filesystem;

namespace {

// A count table with one 15-minute interval per (intersection, approach, movement, count).
counts::Table make_counts(const std::vector<std::tuple<std::string, std::string, char, double>>& rows) {
    counts::Table table;
    table.source = "test.csv";
    long line = 2;
    for (const auto& [site, approach, movement, count] : rows) {
        table.rows.push_back({site, approach, movement, 0, 900, count, line++});
    }
    return table;
}

std::map<std::string, std::string> by_key(const std::vector<MappedMovement>& all) {
    // "NBL" -> "from>to"; fails the test if a key appears twice (the fixtures have one each).
    std::map<std::string, std::string> out;
    for (const auto& m : all) {
        std::string key = m.approach + m.movement;
        EXPECT_FALSE(out.count(key)) << "duplicate " << key;
        out[key] = m.from_edge + ">" + m.to_edge;
    }
    return out;
}

}  // namespace

TEST(ClassifySite, FourWayHasTwelveTurnsAndFourUTurns) {
    net::Network net = net::Network::load(test::fixture_net("cross"));
    auto all = classify_site(net, {"X", "C", {}, ""});
    auto keys = by_key(all);
    EXPECT_EQ(keys.size(), 16u);
    // Northbound arrives from the south leg.
    EXPECT_EQ(keys["NBT"], "S2C>C2N");
    EXPECT_EQ(keys["NBL"], "S2C>C2W");
    EXPECT_EQ(keys["NBR"], "S2C>C2E");
    EXPECT_EQ(keys["NBU"], "S2C>C2S");
    EXPECT_EQ(keys["EBL"], "W2C>C2N");
    EXPECT_EQ(keys["SBR"], "N2C>C2W");
    EXPECT_EQ(keys["WBT"], "E2C>C2W");
    for (const auto& m : all) {
        EXPECT_EQ(m.observed_total, 0.0);
        EXPECT_EQ(m.junction, "C");
    }
}

TEST(ClassifySite, SkewedTeeGetsDistinctBounds) {
    net::Network net = net::Network::load(test::fixture_net("tee"));
    auto keys = by_key(classify_site(net, {"X", "T", {}, ""}));
    // The side street arrives at about 20 degrees: still NB, not a diagonal.
    EXPECT_EQ(keys["NBL"], "S2T>T2W");
    EXPECT_EQ(keys["NBR"], "S2T>T2E");
    EXPECT_EQ(keys["EBR"], "W2T>T2S");
    EXPECT_EQ(keys["WBL"], "E2T>T2S");
    EXPECT_EQ(keys["EBT"], "W2T>T2E");
    EXPECT_FALSE(keys.count("SBT"));
    EXPECT_FALSE(keys.count("EBL"));
}

TEST(ClassifySite, DividedRoadPathsCrossBothJunctions) {
    net::Network net = net::Network::load(test::fixture_net("divided"));
    auto all = classify_site(net, {"X", "A", {"B"}, ""});
    auto keys = by_key(all);
    // Inner edges AB/BA never form a leg of their own.
    for (const auto& m : all) {
        EXPECT_NE(m.from_edge, "AB");
        EXPECT_NE(m.from_edge, "BA");
    }
    // A left turn from the eastbound carriageway crosses A and B: classified by angle.
    EXPECT_EQ(keys["EBL"], "W1A>BN");
    EXPECT_EQ(keys["EBT"], "W1A>AE1");
    EXPECT_EQ(keys["EBR"], "W1A>AS");
    EXPECT_EQ(keys["EBU"], "W1A>BW2");
    EXPECT_EQ(keys["NBT"], "SA>BN");
    EXPECT_EQ(keys["NBL"], "SA>BW2");
    EXPECT_EQ(keys["SBL"], "NB>AE1");
    EXPECT_EQ(keys["WBL"], "E2B>AS");
    for (const auto& m : all) {
        if (m.from_edge == "W1A" && m.to_edge == "BN") {
            EXPECT_EQ(m.dir, 'l');
        }
        if (m.from_edge == "W1A" && m.to_edge == "BW2") {
            EXPECT_EQ(m.dir, 't');
        }
    }
    // Without the extra junction the same site only sees A's own legs (AB/BA are legs then).
    auto single = by_key(classify_site(net, {"X", "A", {}, ""}));
    EXPECT_EQ(single["SBT"], "BA>AS");
}

TEST(ClassifySite, ExtraJunctionsAreLeftOutWhenTheJunctionHasEveryApproach) {
    // C has all four approaches; the leg end N (a driveway-like node) adds none: the movements are
    // C's own, and none starts or ends beyond N.
    net::Network net = net::Network::load(test::fixture_net("cross"));
    auto alone = classify_site(net, {"X", "C", {}, ""});
    auto with_extra = classify_site(net, {"X", "C", {"N"}, ""});
    ASSERT_EQ(alone.size(), with_extra.size());
    for (size_t i = 0; i < alone.size(); ++i) {
        EXPECT_EQ(alone[i].from_edge, with_extra[i].from_edge);
        EXPECT_EQ(alone[i].to_edge, with_extra[i].to_edge);
    }
    // Whereas A of the divided road lacks the westbound approach, so B is needed.
    net::Network divided = net::Network::load(test::fixture_net("divided"));
    auto a_alone = by_key(classify_site(divided, {"X", "A", {}, ""}));
    EXPECT_FALSE(a_alone.count("WBT"));
    EXPECT_EQ(by_key(classify_site(divided, {"X", "A", {"B"}, ""}))["WBT"], "E2B>BW2");
}

TEST(ClassifySite, UnknownJunctionIsAnInputError) {
    net::Network net = net::Network::load(test::fixture_net("cross"));
    EXPECT_THROW(classify_site(net, {"X", "nope", {}, ""}), InputError);
}

TEST(MapMovements, MapsCountsAndListsWhatIsLeft) {
    net::Network net = net::Network::load(test::fixture_net("tee"));
    auto counts = make_counts({{"T1", "NB", 'L', 10},
                               {"T1", "NB", 'R', 5},
                               {"T1", "EB", 'T', 100},
                               {"T1", "EB", 'L', 3},  // the tee has no east-bound left
                               {"T1", "SB", 'T', 7},  // nothing enters travelling south
                               {"T1", "WB", 'T', 80},
                               {"T1", "WB", 'T', 20},   // a second interval of the same movement
                               {"T9", "NB", 'T', 4}});  // a site that was not resolved
    auto table = map_movements(net, counts, {{"T1", "T", {}, ""}});
    ASSERT_EQ(table.rows.size(), 4u);
    const MappedMovement* wbt = table.find({"T1", "WB", 'T'});
    ASSERT_NE(wbt, nullptr);
    EXPECT_EQ(wbt->from_edge, "E2T");
    EXPECT_EQ(wbt->to_edge, "T2W");
    EXPECT_EQ(wbt->dir, 's');
    EXPECT_DOUBLE_EQ(wbt->observed_total, 100.0);
    EXPECT_EQ(table.find({"T1", "NB", 'L'})->to_edge, "T2W");

    ASSERT_EQ(table.unmatched.size(), 3u);
    std::map<std::string, const UnmatchedCount*> why;
    for (const auto& u : table.unmatched) why[u.intersection + u.approach + u.movement] = &u;
    ASSERT_TRUE(why.count("T1EBL"));
    EXPECT_NE(why["T1EBL"]->reason.find("no left turn"), std::string::npos) << why["T1EBL"]->reason;
    EXPECT_DOUBLE_EQ(why["T1EBL"]->total, 3.0);
    ASSERT_TRUE(why.count("T1SBT"));
    EXPECT_NE(why["T1SBT"]->reason.find("travelling SB (no road on that side)"), std::string::npos)
        << why["T1SBT"]->reason;
    ASSERT_TRUE(why.count("T9NBT"));

    // Summary: T1 counted 225, mapped 215.
    ASSERT_EQ(table.summary.size(), 2u);
    EXPECT_EQ(table.summary[0].intersection, "T1");
    EXPECT_DOUBLE_EQ(table.summary[0].counted, 225.0);
    EXPECT_DOUBLE_EQ(table.summary[0].mapped, 215.0);
    EXPECT_NEAR(table.summary[0].share(), 215.0 / 225.0, 1e-12);
    EXPECT_DOUBLE_EQ(table.summary[1].share(), 0.0);

    // Uncovered: every network movement of the tee that no count used (6 turns + U-turns - 4 used).
    auto network = classify_site(net, {"T1", "T", {}, ""});
    EXPECT_EQ(table.uncovered.size(), network.size() - 4);
    bool has_ebr = std::any_of(table.uncovered.begin(), table.uncovered.end(),
                               [](const UncoveredMovement& u) { return u.from_edge == "W2T" && u.to_edge == "T2S"; });
    EXPECT_TRUE(has_ebr);
}

TEST(MapMovements, DividedRoadCountsAndAMissingDiagonal) {
    net::Network net = net::Network::load(test::fixture_net("divided"));
    auto counts = make_counts({{"D", "NE", 'T', 5}, {"D", "NB", 'U', 2}, {"D", "EB", 'L', 30}});
    auto table = map_movements(net, counts, {{"D", "A", {"B"}, ""}});
    ASSERT_EQ(table.rows.size(), 2u);
    EXPECT_EQ(table.find({"D", "EB", 'L'})->to_edge, "BN");
    EXPECT_EQ(table.find({"D", "NB", 'U'})->to_edge, "AS");
    // No leg arrives within 45 degrees of north-east (they are at 0, 90, 180, 270).
    ASSERT_EQ(table.unmatched.size(), 1u);
    EXPECT_EQ(table.unmatched[0].approach, "NE");
}

TEST(MapMovements, UTurnTheNetLacksIsUnmatched) {
    // The four-way crossing built without turnarounds.
    fs::path dir = test::scratch_dir("movements_no_uturn");
    fs::path src = test::source_dir() / "data" / "fixtures";
    sumo::run_tool("netconvert",
                   {"--node-files", (src / "cross.nod.xml").string(), "--edge-files", (src / "cross.edg.xml").string(),
                    "--no-turnarounds", "true", "-o", (dir / "net.net.xml").string(), "--no-warnings", "true"});
    net::Network net = net::Network::load(dir / "net.net.xml");
    auto counts = make_counts({{"X", "NB", 'U', 4}, {"X", "NB", 'T', 40}});
    auto table = map_movements(net, counts, {{"X", "C", {}, ""}});
    ASSERT_EQ(table.rows.size(), 1u);
    ASSERT_EQ(table.unmatched.size(), 1u);
    EXPECT_EQ(table.unmatched[0].movement, 'U');
    EXPECT_NE(table.unmatched[0].reason.find("no U-turn on approach NB"), std::string::npos)
        << table.unmatched[0].reason;
    EXPECT_NEAR(table.summary[0].share(), 40.0 / 44.0, 1e-12);
}

TEST(MapMovements, OneWayLegIsNamed) {
    // The four-way crossing with its south leg one-way away from C (no S2C): a northbound count
    // has nothing to arrive on, and the reason names the edge that only leaves.
    fs::path dir = test::scratch_dir("movements_one_way");
    fs::path src = test::source_dir() / "data" / "fixtures";
    std::string edges = read_file(src / "cross.edg.xml");
    auto pos = edges.find("<edge id=\"S2C\"");
    ASSERT_NE(pos, std::string::npos);
    edges.erase(pos, edges.find('\n', pos) - pos);
    write_file_atomic(dir / "oneway.edg.xml", edges);
    sumo::run_tool("netconvert",
                   {"--node-files", (src / "cross.nod.xml").string(), "--edge-files", (dir / "oneway.edg.xml").string(),
                    "-o", (dir / "net.net.xml").string(), "--no-warnings", "true"});
    net::Network net = net::Network::load(dir / "net.net.xml");
    auto table = map_movements(net, make_counts({{"X", "NB", 'T', 9}, {"X", "SB", 'T', 11}}), {{"X", "C", {}, ""}});
    ASSERT_EQ(table.unmatched.size(), 1u);
    EXPECT_EQ(table.unmatched[0].approach, "NB");
    EXPECT_NE(table.unmatched[0].reason.find("one-way away from the junction: edge C2S only leaves"), std::string::npos)
        << table.unmatched[0].reason;
    EXPECT_EQ(table.find({"X", "SB", 'T'})->to_edge, "C2S");
}

TEST(MapMovements, DiagonalApproachMatchesByBearing) {
    net::Network net = net::Network::load(test::fixture_net("tee"));
    // The side street arrives travelling about 20 degrees east of north: nearest to NE (45) of
    // all legs, within 45 degrees.
    auto counts = make_counts({{"T1", "NE", 'L', 9}});
    auto table = map_movements(net, counts, {{"T1", "T", {}, ""}});
    ASSERT_EQ(table.rows.size(), 1u);
    EXPECT_EQ(table.rows[0].approach, "NE");
    EXPECT_EQ(table.rows[0].from_edge, "S2T");
    EXPECT_EQ(table.rows[0].to_edge, "T2W");
}

TEST(MapMovements, ALegThatACountedDiagonalApproachNamesIsNotTheCardinalOnes) {
    // Five legs: the diagonal road from the north-east outranks the cross street from the north,
    // and both arrive travelling roughly south. The counts name the diagonal leg SW, so SB is the
    // cross street for all three of its turns, not the higher-priority diagonal for two of them.
    net::Network net = net::Network::load(test::fixture_net("fiveleg"));
    auto counts = make_counts({{"X", "SB", 'L', 5}, {"X", "SB", 'T', 9}, {"X", "SB", 'R', 4}, {"X", "SW", 'R', 6}});
    auto table = map_movements(net, counts, {{"X", "C", {}, ""}});
    ASSERT_EQ(table.rows.size(), 4u);
    EXPECT_TRUE(table.unmatched.empty());
    for (char turn : {'L', 'T', 'R'}) {
        const auto* row = table.find({"X", "SB", turn});
        ASSERT_NE(row, nullptr) << turn;
        EXPECT_EQ(row->from_edge, "N2C") << turn;
    }
    EXPECT_EQ(table.find({"X", "SB", 'R'})->to_edge, "C2W");
    EXPECT_EQ(table.find({"X", "SW", 'R'})->from_edge, "NE2C");
}

TEST(MapMovements, OneNetworkMovementCarriesOneCount) {
    // NB and NE name the same skewed leg of the tee: the second count cannot take its movement.
    net::Network net = net::Network::load(test::fixture_net("tee"));
    auto table = map_movements(net, make_counts({{"T1", "NB", 'L', 9}, {"T1", "NE", 'L', 4}}), {{"T1", "T", {}, ""}});
    ASSERT_EQ(table.rows.size(), 1u);
    EXPECT_EQ(table.rows[0].approach, "NB");
    ASSERT_EQ(table.unmatched.size(), 1u);
    EXPECT_EQ(table.unmatched[0].approach, "NE");
    EXPECT_NE(table.unmatched[0].reason.find("already carries the count NBL"), std::string::npos)
        << table.unmatched[0].reason;
}

TEST(MapMovements, CsvRoundTrip) {
    net::Network net = net::Network::load(test::fixture_net("cross"));
    auto counts = make_counts({{"X", "NB", 'L', 12}, {"X", "WB", 'T', 7.5}});
    auto table = map_movements(net, counts, {{"X", "C", {}, ""}});
    std::string csv = to_csv(table);
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "intersection,junction,approach,movement,from_edge,to_edge,dir,observed_total");
    EXPECT_NE(csv.find("X,C,NB,L,S2C,C2W,l,12\n"), std::string::npos) << csv;
    fs::path dir = test::scratch_dir("movements_csv");
    write_file_atomic(dir / "movements.csv", csv);
    auto back = read_csv(dir / "movements.csv");
    ASSERT_EQ(back.rows.size(), 2u);
    EXPECT_EQ(back.rows[1].approach, "WB");
    EXPECT_EQ(back.rows[1].movement, 'T');
    EXPECT_EQ(back.rows[1].from_edge, "E2C");
    EXPECT_DOUBLE_EQ(back.rows[1].observed_total, 7.5);
}

TEST(MapMovements, ReadCsvNamesLineAndColumn) {
    fs::path dir = test::scratch_dir("movements_bad_csv");
    write_file_atomic(dir / "m.csv",
                      "intersection,junction,approach,movement,from_edge,to_edge,dir,observed_total\n"
                      "X,C,NB,L,S2C,C2W,l,12\n"
                      "X,C,NB,Q,S2C,C2W,l,12\n");
    try {
        read_csv(dir / "m.csv");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.field(), "movement");
    }
}
