// The real corridor: the Synchro timing of all six Chattanooga intersections becomes programs on
// a network built from OSM by lib/mapbuild, every phase opens exactly its movements' links, and
// SUMO loads the result.
#include "signals/lanes.hpp"
#include "signals/lights.hpp"
#include "signals/programs.hpp"

#include "core/output.hpp"
#include "core/text.hpp"
#include "movements/movements.hpp"
#include "net/network.hpp"
#include "reconstruct/reconstruct.hpp"
#include "sumo/tools.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <memory>

namespace fs = std::filesystem;
using namespace crossroads;

namespace {

struct Corridor {
    fs::path dir;
    net::Network net;
    std::vector<sites::SiteJunction> sites;
    signals::Timing timing;
    std::vector<std::string> signalised;  // junctions made lights (timed, not signalised in OSM)
};

// Built once per test binary with reconstruct's own stages: the OSM net (a few seconds), the
// sites of intersections.csv by OSM node with their Synchro INTID as signal_id, resolved as
// reconstruct resolves them, and the timing file.
const Corridor& corridor() {
    static std::unique_ptr<Corridor> built;
    if (built) return *built;
    fs::path data = test::chattanooga_dir();
    fs::path dir = test::scratch_dir("signals_chattanooga");
    std::string sites_csv = "intersection,osm_node,signal_id\n";
    std::vector<std::string> lines = split(read_file(data / "intersections.csv"), '\n');
    for (size_t i = 1; i < lines.size(); ++i) {
        auto f = split(trim(lines[i]), ',');
        if (f.size() >= 7) sites_csv += f[1] + "," + f[6] + "," + f[3] + "\n";
    }
    write_file_atomic(dir / "sites.csv", sites_csv);
    reconstruct::ReconstructConfig config;
    config.map = data / "osm" / "shallowford.osm.xml";
    config.counts = data / "tmc_15min_long.csv";
    config.sites = dir / "sites.csv";
    config.out = dir / "unused";
    // OSM does not tag Lifestyle Way (node 1717049926) as a signal, but it is one (Synchro INTID
    // 19, README of the data): the timed site is made a light, as reconstruct does.
    reconstruct::Inputs inputs = reconstruct::load_inputs(config);
    reconstruct::prepare_network(config, dir / "net.net.xml");
    net::Network osm = net::Network::load(dir / "net.net.xml");
    auto timing = signals::read_utdf(data / "signal" / "Synchro_signal.csv");
    auto signalised = signals::untimed_lights(osm, reconstruct::resolve_sites(osm, inputs, config), timing);
    signals::relight(osm, signalised, false, dir / "net.net.xml");
    net::Network net = net::Network::load(dir / "net.net.xml");
    auto sites = reconstruct::resolve_sites(net, inputs, config);
    built = std::make_unique<Corridor>(Corridor{dir, std::move(net), std::move(sites), std::move(timing), signalised});
    return *built;
}

// The tl links on the shortest connection paths from `from` to `to` inside the site's junctions
// (breadth-first, level by level): one junction gives the direct connections.
std::set<int> path_links(const net::Network& net, const sites::SiteJunction& site, const std::string& from,
                         const std::string& to) {
    std::set<std::string> group{site.junction};
    group.insert(site.extra_junctions.begin(), site.extra_junctions.end());
    std::vector<std::vector<const net::Connection*>> level{{}};
    std::vector<std::string> heads{from};
    for (int depth = 0; depth < 4; ++depth) {
        std::vector<std::vector<const net::Connection*>> next_level;
        std::vector<std::string> next_heads;
        std::set<int> found;
        bool reached = false;
        for (size_t k = 0; k < heads.size(); ++k) {
            for (const net::Connection* c : net.connections_from(heads[k])) {
                auto path = level[k];
                path.push_back(c);
                if (c->to == to) {
                    reached = true;
                    for (const auto* p : path)
                        if (!p->tl.empty() && p->link_index >= 0) found.insert(p->link_index);
                } else if (const net::Edge* e = net.find_edge(c->to); e && group.count(e->to)) {
                    next_level.push_back(path);
                    next_heads.push_back(c->to);
                }
            }
        }
        if (reached) return found;
        level = std::move(next_level);
        heads = std::move(next_heads);
    }
    return {};
}

bool serves(const signals::LaneGroup& g, const std::vector<int>& running) {
    for (int p : running)
        if (std::count(g.protected_phases.begin(), g.protected_phases.end(), p) ||
            std::count(g.permitted_phases.begin(), g.permitted_phases.end(), p))
            return true;
    return false;
}

}  // namespace

TEST(ChattanoogaSignals, AllSixIntersectionsGetTheirSynchroPrograms) {
    CROSSROADS_REQUIRE_REAL_DATA();
    const Corridor& c = corridor();
    ASSERT_EQ(c.sites.size(), 6u);
    signals::ProgramSet set = signals::build_programs(c.net, c.sites, c.timing, movements::classify_site);
    for (const auto& w : set.warnings) std::cerr << w << "\n";
    EXPECT_TRUE(set.kept.empty());
    ASSERT_EQ(set.programs.size(), 6u);
    for (const auto& p : set.programs) {
        const signals::Intersection* in = c.timing.find(p.signal_id);
        ASSERT_NE(in, nullptr);
        EXPECT_NEAR(p.total_duration(), in->plan.cycle, 0.01) << p.intersection;
        // The program covers every link of the light.
        size_t n_links = 0;
        for (const auto& logic : c.net.tl_logics())
            if (logic.id == p.tl_id) n_links = logic.phases.front().state.size();
        ASSERT_GT(n_links, 0u) << p.tl_id;
        for (const auto& ph : p.phases) EXPECT_EQ(ph.state.size(), n_links) << p.intersection << " " << ph.name;
        // Each link carries exactly one movement of the site (own or followed), also where the
        // site spans several junctions: no link is opened by two lane groups, none stays red.
        ASSERT_EQ(p.links.size(), n_links) << p.intersection;
        for (const auto& l : p.links) {
            EXPECT_FALSE(l.movement.empty()) << p.intersection << " link " << l.link_index;
            EXPECT_EQ(l.movement.find('/'), std::string::npos)
                << p.intersection << " link " << l.link_index << " " << l.movement;
        }
    }
}

// Every site, also those whose movements cross a neighbouring junction (extra_junctions).
TEST(ChattanoogaSignals, LifestyleWayIsMadeALightBecauseTheTimingTimesIt) {
    CROSSROADS_REQUIRE_REAL_DATA();
    EXPECT_EQ(corridor().signalised, std::vector<std::string>{"1717049926"});
    EXPECT_TRUE(signals::untimed_lights(corridor().net, corridor().sites, corridor().timing).empty());
}

TEST(ChattanoogaSignals, RealTwinNemaProgramsAreFound) {
    CROSSROADS_REQUIRE_REAL_DATA();
    auto net = net::Network::load(test::chattanooga_dir() / "sumo" / "chatt.net.xml");
    std::vector<std::string> tls;
    for (const auto& p : signals::foreign_programs(net)) {
        EXPECT_EQ(p.type, "NEMA");
        ASSERT_EQ(p.junctions.size(), 1u) << p.tl;
        EXPECT_EQ(p.junctions[0], p.tl);
        tls.push_back(p.tl);
    }
    EXPECT_EQ(tls, (std::vector<std::string>{"10", "12", "2", "3", "8", "9"}));
}

TEST(ChattanoogaSignals, EveryPhaseOpensExactlyItsMovementsLinks) {
    CROSSROADS_REQUIRE_REAL_DATA();
    const Corridor& c = corridor();
    int sites_checked = 0;
    std::string names;
    for (const auto& site : c.sites) {
        signals::ProgramSet set = signals::build_programs(c.net, {site}, c.timing, movements::classify_site);
        ASSERT_EQ(set.programs.size(), 1u) << site.intersection;
        const signals::TlProgram& p = set.programs[0];
        const signals::Intersection& in = *c.timing.find(site.signal_id);
        auto moves = movements::classify_site(c.net, site);
        int checked = 0;
        for (const auto& ph : p.phases) {
            if (!ph.green()) continue;
            // Expected: the links of every movement whose lane group runs in this phase, and of
            // the movements the timing lacks by the rule (U-turn with the left, else with the
            // through).
            std::set<int> expected;
            for (const auto& m : moves) {
                const signals::LaneGroup* g = in.find_group(m.approach, m.movement);
                if (!g && m.movement == 'U') g = in.find_group(m.approach, 'L');
                if (!g) g = in.find_group(m.approach, 'T');
                if (g && serves(*g, ph.nema)) {
                    auto l = path_links(c.net, site, m.from_edge, m.to_edge);
                    expected.insert(l.begin(), l.end());
                }
            }
            std::set<int> green;
            for (size_t i = 0; i < ph.state.size(); ++i)
                if (ph.state[i] == 'G' || ph.state[i] == 'g') green.insert(static_cast<int>(i));
            EXPECT_EQ(green, expected) << site.intersection << " phase " << ph.name;
            ++checked;
        }
        EXPECT_GE(checked, 2) << site.intersection;
        // The program starts where the first coordinated phase (2 or 6) turns green: Synchro's
        // offset refers to it. At the ramps ring 2 has only phase 6, so that is 1+6.
        const auto& first = p.phases[0].nema;
        EXPECT_TRUE(std::count(first.begin(), first.end(), 2) || std::count(first.begin(), first.end(), 6))
            << site.intersection << " starts with " << p.phases[0].name;
        ++sites_checked;
        names += " " + site.intersection;
        if (site.intersection == "0417") {
            // Gunbarrel: barrier 1 runs 1+5 then 2+6; barrier 2 phase 4 before phase 3 (BRP 211, 212).
            EXPECT_EQ(checked, 4);
            std::vector<std::string> names;
            for (const auto& ph : p.phases)
                if (ph.green()) names.push_back(ph.name);
            EXPECT_EQ(names, (std::vector<std::string>{"2+6", "4", "3", "1+5"}));
            EXPECT_NEAR(p.total_duration(), 100.0, 0.01);
        }
    }
    std::cerr << sites_checked << " of " << c.sites.size() << " sites checked phase by phase:" << names << "\n";
    EXPECT_EQ(sites_checked, 6);
}

TEST(ChattanoogaSignals, SumoLoadsTheCorridorWithTheProgramsActive) {
    CROSSROADS_REQUIRE_REAL_DATA();
    const Corridor& c = corridor();
    signals::ProgramSet set = signals::build_programs(c.net, c.sites, c.timing, movements::classify_site);
    ASSERT_EQ(set.programs.size(), 6u);
    signals::write_tls(set, c.dir / "tls.add.xml");
    std::string events = "<additional>\n";
    for (const auto& p : set.programs)
        events += "  <timedEvent type=\"SaveTLSStates\" source=\"" + p.tl_id + "\" dest=\"states.xml\"/>\n";
    events += "</additional>\n";
    std::ofstream(c.dir / "states.add.xml") << events;
    auto run = sumo::run_tool(
        "sumo", {"-n", "net.net.xml", "-a", "tls.add.xml,states.add.xml", "-e", "240", "--no-step-log"}, c.dir);
    for (const auto& line : run.output) EXPECT_EQ(line.rfind("Error", 0), std::string::npos) << line;
    std::string states = read_file(c.dir / "states.xml");
    for (const auto& p : set.programs) {
        std::string active = "id=\"" + p.tl_id + "\" programID=\"utdf\"";
        EXPECT_NE(states.find(active), std::string::npos) << p.tl_id;
    }
}

TEST(ChattanoogaSignals, StopBarLanesComeFromSynchro) {
    const Corridor& c = corridor();
    auto plan = signals::plan_stop_bar_lanes(c.net, c.sites, c.timing, movements::classify_site);
    auto find = [&](const std::string& site, const std::string& approach) -> const signals::WidenedApproach* {
        for (const auto& w : plan.approaches)
            if (w.intersection == site && w.approach == approach) return &w;
        return nullptr;
    };
    // 0415 westbound: OSM has 2 lanes; Synchro a left pocket and 4 through lanes (the right turn
    // shares the rightmost). 0414 westbound: 3 through lanes and a right-turn lane.
    const auto* wb15 = find("0415", "WB");
    ASSERT_NE(wb15, nullptr);
    EXPECT_EQ(wb15->lanes_before, 2);
    EXPECT_EQ(wb15->lanes_after, 5);
    EXPECT_EQ(wb15->lanes_of.at('L'), (std::vector<int>{4}));
    EXPECT_EQ(wb15->lanes_of.at('R'), (std::vector<int>{0}));
    const auto* wb14 = find("0414", "WB");
    ASSERT_NE(wb14, nullptr);
    EXPECT_EQ(wb14->lanes_after, 4);
    EXPECT_EQ(wb14->lanes_of.at('R'), (std::vector<int>{0}));
    EXPECT_EQ(wb14->lanes_of.at('T'), (std::vector<int>{1, 2, 3}));
    // 0413's approaches already have Synchro's lane counts in OSM; only the off-ramp (SB) is laid
    // out anew: Synchro's left turn has the left lane and the through lane it shares, the map's
    // the left lane alone.
    for (const auto& w : plan.approaches)
        if (w.intersection == "0413") {
            EXPECT_EQ(w.approach, "SB");
        }
    const auto* sb13 = find("0413", "SB");
    ASSERT_NE(sb13, nullptr);
    EXPECT_TRUE(sb13->relaid);
    EXPECT_EQ(sb13->lanes_after, 3);
    EXPECT_EQ(sb13->lanes_of.at('L'), (std::vector<int>{1, 2}));
    EXPECT_EQ(sb13->lanes_of.at('R'), (std::vector<int>{0}));
    // The widened net keeps every edge id and has the new lanes; 0415's four through lanes
    // continue one to one onto 0414's four lanes.
    fs::path out = c.dir / "lanes.net.xml";
    signals::apply_lane_plan(c.net, plan, out);
    auto net = net::Network::load(out);
    for (const auto& e : c.net.edges())
        if (!e.is_internal()) {
            EXPECT_NE(net.find_edge(e.id), nullptr) << e.id;
        }
    // 0414 eastbound's two through lanes fan out onto 0415's five (R R T T L) without sharing an
    // exit lane, each with a through lane of 0415.
    const auto* eb14 = find("0414", "EB");
    const auto* eb15 = find("0415", "EB");
    ASSERT_TRUE(eb14 && eb15);
    std::map<int, std::set<int>> fan;
    for (const auto* con : net.connections_from(eb14->edge))
        if (con->to == eb15->edge) fan[con->from_lane].insert(con->to_lane);
    EXPECT_EQ(fan, (std::map<int, std::set<int>>{{0, {0, 1, 2}}, {1, {3, 4}}}));
    EXPECT_EQ(net.find_edge(wb15->edge)->lanes.size(), 5u);
    EXPECT_EQ(net.find_edge(wb14->edge)->lanes.size(), 4u);
    std::set<std::pair<int, int>> through;
    for (const auto* k : net.connections_from(wb15->edge))
        if (k->to == wb14->edge) through.insert({k->from_lane, k->to_lane});
    EXPECT_EQ(through, (std::set<std::pair<int, int>>{{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
}
