#include "demand/demand.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "support.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace crossroads;
using namespace crossroads::demand;

namespace {

bool has_endpoint(const Corridor& c, const std::string& edge, bool entry, EndpointKind kind) {
    return std::any_of(c.endpoints.begin(), c.endpoints.end(),
                       [&](const Endpoint& e) { return e.edge == edge && e.entry == entry && e.kind == kind; });
}

// Counts (one per movement row and interval) from known route flows.
counts::Table counts_from(const movements::MovementTable& t, const Eigen::MatrixXd& per_row,
                          const std::vector<counts::Interval>& iv) {
    counts::Table c;
    c.source = "hand-made";
    for (size_t i = 0; i < t.rows.size(); ++i)
        for (size_t k = 0; k < iv.size(); ++k)
            c.rows.push_back({t.rows[i].intersection, t.rows[i].approach, t.rows[i].movement, iv[k].begin, iv[k].end,
                              per_row(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)), 0});
    return c;
}

struct Chain {
    net::Network net;
    movements::MovementTable table;
    std::vector<sites::SiteJunction> sites;
};

Chain chain(const std::string& name, const std::vector<std::string>& junctions) {
    Chain c{net::Network::load(test::fixture_net(name)), {}, test::sites_of(junctions)};
    c.table = test::all_movements(c.net, junctions);
    return c;
}

}  // namespace

TEST(Corridor, FindsTheMainRoadAndTheEndpointRuleOnThreeInARow) {
    auto c = chain("chain3", {"A", "B", "C"});
    auto corridor = find_corridor(c.net, c.table, c.sites, {});
    EXPECT_EQ(corridor.main_road_name, "Main St");
    EXPECT_EQ(corridor.links.size(), 4u);  // A-B and B-C, both ways
    EXPECT_TRUE(corridor.main_road.count("W2A") && corridor.main_road.count("C2E") && corridor.main_road.count("B2A"));
    EXPECT_FALSE(corridor.main_road.count("BN2B"));
    // Main road streams start and end at the corridor's ends ...
    EXPECT_TRUE(has_endpoint(corridor, "W2A", true, EndpointKind::main_road));
    EXPECT_TRUE(has_endpoint(corridor, "E2C", true, EndpointKind::main_road));
    EXPECT_TRUE(has_endpoint(corridor, "A2W", false, EndpointKind::main_road));
    EXPECT_TRUE(has_endpoint(corridor, "C2E", false, EndpointKind::main_road));
    // ... side streets at their approach, followed upstream through the plain node P.
    EXPECT_TRUE(has_endpoint(corridor, "AN2P", true, EndpointKind::side_street));
    EXPECT_TRUE(has_endpoint(corridor, "P2AN", false, EndpointKind::side_street));
    EXPECT_TRUE(has_endpoint(corridor, "BS2B", true, EndpointKind::side_street));
    EXPECT_FALSE(has_endpoint(corridor, "A2B", true, EndpointKind::main_road));
    EXPECT_TRUE(std::none_of(corridor.endpoints.begin(), corridor.endpoints.end(),
                             [](const Endpoint& e) { return e.kind == EndpointKind::uncounted; }));
    ASSERT_EQ(corridor.chain.size(), 3u);
    EXPECT_EQ(corridor.chain[1], "B");
}

TEST(Corridor, UncountedJunctionBetweenSitesIsAnEntryAndExit) {
    auto c = chain("chain2", {"A", "B"});
    auto corridor = find_corridor(c.net, c.table, c.sites, {});
    EXPECT_TRUE(has_endpoint(corridor, "DS2D", true, EndpointKind::uncounted));
    EXPECT_TRUE(has_endpoint(corridor, "D2DS", false, EndpointKind::uncounted));
    ASSERT_EQ(corridor.links.size(), 2u);
    EXPECT_EQ(corridor.links[0].uncounted_junctions, (std::vector<std::string>{"D"}));
    // Naming the main road gives the same corridor.
    CandidateOptions named;
    named.main_road = "main";
    auto again = find_corridor(c.net, c.table, c.sites, named);
    EXPECT_EQ(again.main_road, corridor.main_road);
}

TEST(Candidates, EveryRouteIsConfirmedByDuarouterAndRunsEntryToExit) {
    auto c = chain("chain3", {"A", "B", "C"});
    auto set = build_candidates(c.net, c.table, c.sites, {}, test::scratch_dir("demand-cand3"));
    EXPECT_TRUE(set.rejected.empty());
    ASSERT_GT(set.routes.size(), 20u);
    std::set<std::string> entries, exits;
    for (const auto& e : set.corridor.endpoints) (e.entry ? entries : exits).insert(e.edge);
    for (const auto& r : set.routes) {
        EXPECT_TRUE(entries.count(r.edges.front())) << r.id;
        EXPECT_TRUE(exits.count(r.edges.back())) << r.id;
    }
    // The long main-road trip is among them.
    EXPECT_TRUE(std::any_of(set.routes.begin(), set.routes.end(), [](const Route& r) {
        return r.edges == std::vector<std::string>{"W2A", "A2B", "B2C", "C2E"};
    }));
    // U-turns are movements of the net; every movement is carried by some route.
    EXPECT_TRUE(set.unserved.empty()) << set.unserved.front().reason;
}

TEST(Candidates, BoundaryEndpointsReachTheFringe) {
    auto c = chain("chain3", {"A", "B", "C"});
    CandidateOptions o;
    o.endpoints = Endpoints::boundary;
    auto set = build_candidates(c.net, c.table, c.sites, o, test::scratch_dir("demand-cand3b"));
    ASSERT_FALSE(set.routes.empty());
    for (const auto& r : set.routes) {
        const auto* first = c.net.find_edge(r.edges.front());
        EXPECT_TRUE(first->from == "W" || first->from == "E" || first->from.size() == 2) << r.id << " " << first->from;
    }
    EXPECT_TRUE(
        std::any_of(set.routes.begin(), set.routes.end(), [](const Route& r) { return r.edges.front() == "AN2P"; }));
}

TEST(Candidates, AMovementNoPathCarriesIsReportedWithItsReason) {
    auto c = chain("chain3", {"A", "B", "C"});
    auto row = c.table.rows.front();
    row.approach = "NB";
    row.movement = 'L';
    row.from_edge = "BS2B";
    row.to_edge = "C2E";  // not a movement of B
    c.table.rows.push_back(row);
    auto set = build_candidates(c.net, c.table, c.sites, {}, test::scratch_dir("demand-cand-err"));
    ASSERT_EQ(set.unserved.size(), 1u);
    EXPECT_EQ(set.unserved[0].row, c.table.rows.size() - 1);
    EXPECT_NE(set.unserved[0].reason.find("cannot drive from BS2B to C2E"), std::string::npos)
        << set.unserved[0].reason;
}

namespace {

// Known route flows on the chain's candidate routes (no route starting or ending at an
// uncounted junction), their counts, and the fit of those counts.
struct KnownAnswer {
    double true_vehicles = 0;
    double duplicated_vehicles = 0;  // a flow at every counted approach (jtcrouter style)
    DemandResult result;
};

KnownAnswer known_answer(const std::string& name, const std::vector<std::string>& junctions, unsigned seed) {
    auto c = chain(name, junctions);
    auto work = test::scratch_dir("demand-known-" + name);
    auto set = build_candidates(c.net, c.table, c.sites, {}, work);
    std::vector<counts::Interval> iv{{57600, 58500}, {58500, 59400}};
    auto problem = make_problem(c.net, set, iv, false);
    std::set<std::string> uncounted;
    for (const auto& e : set.corridor.endpoints)
        if (e.kind == EndpointKind::uncounted) uncounted.insert(e.edge);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> flow(0, 30);
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(set.routes.size()), 2);
    KnownAnswer k;
    for (size_t r = 0; r < set.routes.size(); ++r) {
        const auto& e = set.routes[r].edges;
        if (uncounted.count(e.front()) || uncounted.count(e.back())) continue;
        for (int j = 0; j < 2; ++j)
            if (flow(rng) < 8) x(static_cast<Eigen::Index>(r), j) = flow(rng);
    }
    k.true_vehicles = x.sum();
    Eigen::MatrixXd per_row = problem.incidence * x;
    k.duplicated_vehicles = per_row.sum();
    auto counts = counts_from(c.table, per_row, iv);
    DemandInputs in{c.net, c.table, counts, c.sites};
    k.result = run_demand(in, {}, work / "out", work);
    return k;
}

// The continuous fit meets every count (to the price-per-vehicle bias, 0.05% + rounding of
// the solver), and the whole vehicles keep every movement-interval below GEH 5.
void expect_exact_fit(const DemandResult& r) {
    const auto& t = r.targets.counts;
    for (Eigen::Index i = 0; i < t.rows(); ++i)
        for (Eigen::Index k = 0; k < t.cols(); ++k)
            EXPECT_NEAR(r.solution.fitted(i, k), t(i, k), 0.01 + 1e-3 * t(i, k)) << "row " << i << " interval " << k;
    EXPECT_DOUBLE_EQ(r.figures.geh_share_below_5, 1.0);
    EXPECT_LT(r.figures.geh_max, 2.0);
    EXPECT_NEAR(r.solution.flows.sum(), static_cast<double>(r.figures.vehicles), 1.0);
}

}  // namespace

TEST(Fit, TwoIntersectionsWithADrivewayGiveTheUnduplicatedAnswer) {
    auto k = known_answer("chain2", {"A", "B"}, 11);
    const auto& f = k.result.figures;
    expect_exact_fit(k.result);
    // The counts are met by as many vehicles as really drove, not one per counted approach.
    EXPECT_NEAR(static_cast<double>(f.vehicles), k.true_vehicles, 2.0);
    EXPECT_GT(k.duplicated_vehicles, 1.3 * k.true_vehicles);
    EXPECT_NEAR(f.minimum_vehicles, k.true_vehicles, 0.5);
    EXPECT_EQ(k.result.summary["uncounted_endpoint_vehicles"].get<long>(), 0);
}

TEST(Fit, ThreeIntersectionsInARowGiveTheUnduplicatedAnswer) {
    auto k = known_answer("chain3", {"A", "B", "C"}, 5);
    const auto& f = k.result.figures;
    expect_exact_fit(k.result);
    EXPECT_NEAR(static_cast<double>(f.vehicles), k.true_vehicles, 2.0);
    EXPECT_GT(k.duplicated_vehicles, 1.5 * k.true_vehicles);
    EXPECT_NEAR(f.sum_entry_counts, k.true_vehicles, 0.5);
}

TEST(Fit, ContradictingCountsAreFittedAsWellAsPossibleAndReported) {
    auto c = chain("chain3", {"A", "B", "C"});
    auto work = test::scratch_dir("demand-contradict");
    std::vector<counts::Interval> iv{{0, 900}};
    Eigen::MatrixXd per_row = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(c.table.rows.size()), 1);
    // 200 through vehicles eastbound at A, but B counts 20 arriving from A: no junction between
    // them can absorb the 180.
    per_row(static_cast<Eigen::Index>(test::row_index(c.table, "W2A", "A2B")), 0) = 200;
    per_row(static_cast<Eigen::Index>(test::row_index(c.table, "A2B", "B2C")), 0) = 20;
    per_row(static_cast<Eigen::Index>(test::row_index(c.table, "B2C", "C2E")), 0) = 20;
    auto counts = counts_from(c.table, per_row, iv);
    DemandInputs in{c.net, c.table, counts, c.sites};
    auto result = run_demand(in, {}, work / "out", work);
    ASSERT_FALSE(result.summary["unmet"].empty());
    bool found_link = false;
    for (const auto& l : result.summary["links"])
        if (l["from"] == "A" && l["to"] == "B") {
            EXPECT_NEAR(l["excess_leaving"].get<double>(), 180, 1e-9);
            found_link = true;
        }
    EXPECT_TRUE(found_link);
    EXPECT_TRUE(std::filesystem::exists(work / "out" / "routes.rou.xml"));
    auto fit = nlohmann::json::parse(read_file(work / "out" / "fit.json"));
    EXPECT_EQ(fit["unmet"].size(), result.summary["unmet"].size());
    // The fitted through flow lies between the two counts (a compromise, not a crash).
    double fitted = 0;
    for (const auto& m : fit["movements"])
        if (m["from_edge"] == "W2A" && m["to_edge"] == "A2B") fitted = m["fitted"].get<double>();
    EXPECT_GT(fitted, 20);
    EXPECT_LT(fitted, 200);
}

TEST(Jtr, BaselineRunsJtrrouterWithTheCountsTurnRatios) {
    auto c = chain("chain3", {"A", "B", "C"});
    auto work = test::scratch_dir("demand-jtr");
    std::vector<counts::Interval> iv{{0, 900}};
    Eigen::MatrixXd per_row = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(c.table.rows.size()), 1);
    per_row(static_cast<Eigen::Index>(test::row_index(c.table, "W2A", "A2B")), 0) = 100;
    per_row(static_cast<Eigen::Index>(test::row_index(c.table, "A2B", "B2C")), 0) = 50;
    per_row(static_cast<Eigen::Index>(test::row_index(c.table, "A2B", "B2BN")), 0) = 50;
    per_row(static_cast<Eigen::Index>(test::row_index(c.table, "B2C", "C2E")), 0) = 50;
    auto counts = counts_from(c.table, per_row, iv);
    DemandInputs in{c.net, c.table, counts, c.sites};
    DemandOptions o;
    o.router = Router::jtr;
    auto result = run_demand(in, o, work / "out", work);
    // jtrrouter starts 100 at the west end only (the only counted entry) and splits them at B.
    EXPECT_EQ(result.figures.vehicles, 100);
    auto file = read_routes(work / "out" / "routes.rou.xml");
    long to_north = 0;
    for (const auto& v : file.vehicles)
        if (file.find(v.route)->edges.back() == "B2BN") ++to_north;
    EXPECT_NEAR(static_cast<double>(to_north), 50, 20);  // random split, p = 0.5
}

TEST(Fit, PreparedOnceRefitsWithCorrectedTargets) {
    // The calibration loop's use: build once, solve again with scaled targets.
    auto c = chain("chain3", {"A", "B", "C"});
    auto work = test::scratch_dir("demand-refit");
    std::vector<counts::Interval> iv{{0, 900}};
    Eigen::MatrixXd per_row = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(c.table.rows.size()), 1);
    per_row(static_cast<Eigen::Index>(test::row_index(c.table, "W2A", "A2B")), 0) = 100;
    per_row(static_cast<Eigen::Index>(test::row_index(c.table, "A2B", "B2C")), 0) = 100;
    per_row(static_cast<Eigen::Index>(test::row_index(c.table, "B2C", "C2E")), 0) = 100;
    auto counts = counts_from(c.table, per_row, iv);
    DemandInputs in{c.net, c.table, counts, c.sites};
    DemandOptions o;
    auto prep = prepare_fit(in, o, work);
    Eigen::MatrixXd corrected = prep.targets.counts * 1.2;
    auto sol = solve(prep.problem, corrected, geh_weights(corrected), o.fit);
    EXPECT_NEAR(sol.flows.sum(), 120, 0.2);  // one route W -> E carries all three counts
    auto file = route_file(prep.problem, sol.flows, o);
    ASSERT_EQ(file.vehicles.size(), 120u);
    EXPECT_EQ(file.find(file.vehicles.front().route)->edges, (std::vector<std::string>{"W2A", "A2B", "B2C", "C2E"}));
}
