#include "demand/vehicles.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

using namespace crossroads;
using namespace crossroads::demand;

TEST(Rounding, KeepsEveryIntervalTotalAndMovesNoCellByAWholeVehicle) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 7);
    Eigen::MatrixXd f(23, 6);
    for (Eigen::Index i = 0; i < f.size(); ++i) f.data()[i] = u(rng);
    auto n = round_flows(f);
    for (Eigen::Index k = 0; k < f.cols(); ++k) {
        EXPECT_EQ(n.col(k).sum(), std::lround(f.col(k).sum()));
        for (Eigen::Index r = 0; r < f.rows(); ++r) EXPECT_LT(std::abs(n(r, k) - f(r, k)), 1.0);
    }
}

TEST(Rounding, LargestRemainderGetsTheSpareVehicle) {
    Eigen::MatrixXd f(3, 1);
    f << 0.4, 0.35, 1.25;  // total 2: floors give 1, the spare goes to 0.4
    auto n = round_flows(f);
    EXPECT_EQ(n(0, 0), 1);
    EXPECT_EQ(n(1, 0), 0);
    EXPECT_EQ(n(2, 0), 1);
}

namespace {
std::vector<Route> two_routes() {
    return {{"r0", {"a", "b"}}, {"r1", {"c"}}};
}
}  // namespace

TEST(Departures, UniformAreInsideTheIntervalEvenlySpacedAndSeeded) {
    Eigen::MatrixXi n(2, 2);
    n << 4, 0, 3, 5;
    std::vector<counts::Interval> iv{{0, 900}, {900, 1800}};
    auto v = make_vehicles(two_routes(), n, iv, Departures::uniform, 42);
    ASSERT_EQ(v.size(), 12u);
    for (size_t i = 1; i < v.size(); ++i) EXPECT_LE(v[i - 1].depart, v[i].depart);
    std::map<std::pair<std::string, double>, std::vector<double>> by;
    // A vehicle departs inside the interval it was fitted for.
    for (const auto& x : v) by[{x.route, x.depart < 900 ? 0.0 : 900.0}].push_back(x.depart);
    auto& t = by[std::make_pair(std::string("r0"), 0.0)];
    ASSERT_EQ(t.size(), 4u);
    for (size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] - t[i - 1], 225.0, 0.02);
    for (auto& [key, times] : by)
        for (double d : times) {
            EXPECT_GE(d, key.second);
            EXPECT_LT(d, key.second + 900);
        }
    auto again = make_vehicles(two_routes(), n, iv, Departures::uniform, 42);
    auto other = make_vehicles(two_routes(), n, iv, Departures::uniform, 43);
    EXPECT_EQ(again.front().depart, v.front().depart);
    EXPECT_NE(other.front().depart, v.front().depart);
    EXPECT_EQ(by[std::make_pair(std::string("r1"), 900.0)].size(), 5u);
    EXPECT_EQ(vehicle_id("r1", 900, 4), "r1_900_4");
}

TEST(Departures, PoissonKeepsTheCountAndHasExponentialGaps) {
    Eigen::MatrixXi n(1, 1);
    n << 2000;
    std::vector<counts::Interval> iv{{3600, 7200}};
    auto v = make_vehicles({{"r0", {"a"}}}, n, iv, Departures::poisson, 5);
    ASSERT_EQ(v.size(), 2000u);
    // Gaps of a Poisson process: mean 1.8 s, and about e^-1 of them longer than the mean.
    double longer = 0;
    for (size_t i = 1; i < v.size(); ++i) longer += (v[i].depart - v[i - 1].depart) > 1.8;
    EXPECT_NEAR(longer / 1999.0, std::exp(-1.0), 0.04);
    EXPECT_GE(v.front().depart, 3600);
    EXPECT_LT(v.back().depart, 7200);
    auto again = make_vehicles({{"r0", {"a"}}}, n, iv, Departures::poisson, 5);
    EXPECT_EQ(again[100].depart, v[100].depart);
}

TEST(RouteFile, WritesAndReadsBack) {
    auto dir = test::scratch_dir("demand-routefile");
    Eigen::MatrixXi n(2, 1);
    n << 2, 1;
    RouteFile file;
    file.routes = two_routes();
    file.routes.push_back({"r2", {"x"}});  // no vehicles: not written
    file.vehicles = make_vehicles(two_routes(), n, {{57600, 58500}}, Departures::uniform, 1);
    write_routes(dir / "routes.rou.xml", file, "test");
    auto back = read_routes(dir / "routes.rou.xml");
    ASSERT_EQ(back.routes.size(), 2u);
    EXPECT_EQ(back.find("r0")->edges, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(back.find("r2"), nullptr);
    ASSERT_EQ(back.vehicles.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(back.vehicles[i].id, file.vehicles[i].id);
        EXPECT_EQ(back.vehicles[i].route, file.vehicles[i].route);
        EXPECT_NEAR(back.vehicles[i].depart, file.vehicles[i].depart, 0.005);
        EXPECT_GE(back.vehicles[i].depart, 57600.0);
        EXPECT_LT(back.vehicles[i].depart, 58500.0);
    }
    auto text = read_file(dir / "routes.rou.xml");
    EXPECT_NE(text.find("departLane=\"best\" departSpeed=\"max\""), std::string::npos);
    EXPECT_EQ(text.find("vType"), std::string::npos);
}

// Two vehicles of one id (what mixed interval lengths gave: issue 12, finding 2) are never
// written; SUMO would stop half-way with "Another vehicle with the id ...".
TEST(RouteFile, DuplicateVehicleIdsAreNeverWritten) {
    auto dir = test::scratch_dir("demand-duplicate-ids");
    RouteFile file;
    file.routes = two_routes();
    file.vehicles = {{"r0_28800_0", "r0", 28800}, {"r1_28800_0", "r1", 28801}, {"r0_28800_0", "r0", 28802}};
    try {
        write_routes(dir / "routes.rou.xml", file);
        FAIL() << "written";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::failure);
        EXPECT_NE(std::string(e.what()).find("vehicle id 'r0_28800_0' would be written twice"), std::string::npos);
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "routes.rou.xml"));
}

TEST(RouteFile, HandMadeFilesKeepTypesFlowsEmbeddedRoutesAndAttributes) {
    auto dir = test::scratch_dir("demand-routefile-handmade");
    write_file_atomic(
        dir / "h.rou.xml",
        "<routes>\n  <vType id=\"car\" accel=\"2.6\"/>\n  <route id=\"r0\" edges=\"a  b\"/>\n"
        "  <route id=\"rf\" edges=\"c\"/>\n"
        "  <flow id=\"f\" route=\"rf\" begin=\"0\" end=\"100\" number=\"7\"><param key=\"k\" value=\"v\"/></flow>\n"
        "  <vehicle id=\"v1\" route=\"r0\" depart=\"10\" type=\"car\"/>\n"
        "  <vehicle id=\"v2\" depart=\"50.5\"><route edges=\"x y\"/></vehicle>\n</routes>\n");
    auto file = read_routes(dir / "h.rou.xml");
    ASSERT_EQ(file.vehicles.size(), 2u);
    EXPECT_EQ(file.vehicles[0].attributes, (std::vector<std::pair<std::string, std::string>>{{"type", "car"}}));
    EXPECT_TRUE(file.vehicles[1].attributes.empty());
    EXPECT_EQ(file.vehicles[1].route, "r_v2");
    EXPECT_EQ(file.find("r_v2")->edges, (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(file.find("r0")->edges, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(file.flow_vehicles, 7.0);
    EXPECT_EQ(file.other_elements.size(), 2u);
    EXPECT_EQ(file.vehicles_between(0, 50), 1);
    EXPECT_EQ(file.vehicles_between(0, 60), 2);
    // Written back: the type before the vehicles, the flow's route kept though no vehicle uses it.
    write_routes(dir / "back.rou.xml", file);
    auto text = read_file(dir / "back.rou.xml");
    EXPECT_LT(text.find("<vType"), text.find("<vehicle"));
    EXPECT_LT(text.find("<route id=\"rf\""), text.find("<flow"));
    EXPECT_NE(text.find("depart=\"10.00\" type=\"car\"/>"), std::string::npos);
    // A kept element keeps its children, laid out as SUMO writes them.
    EXPECT_NE(text.find("number=\"7\">\n        <param key=\"k\" value=\"v\"/>\n    </flow>\n"), std::string::npos)
        << text;
    auto back = read_routes(dir / "back.rou.xml");
    EXPECT_EQ(back.vehicles.size(), 2u);
    EXPECT_EQ(back.flow_vehicles, 7.0);
    EXPECT_EQ(back.find("r_v2")->edges, (std::vector<std::string>{"x", "y"}));
}

TEST(RouteFile, BadFilesNameLineAndAttribute) {
    auto dir = test::scratch_dir("demand-routefile-bad");
    write_file_atomic(
        dir / "a.rou.xml",
        "<routes>\n  <route id=\"r0\" edges=\"a\"/>\n  <vehicle id=\"v\" route=\"zz\" depart=\"1\"/>\n</routes>\n");
    try {
        read_routes(dir / "a.rou.xml");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.field(), "route");
    }
    write_file_atomic(
        dir / "b.rou.xml",
        "<routes>\n  <route id=\"r0\" edges=\"a\"/>\n  <vehicle id=\"v\" route=\"r0\" depart=\"soon\"/>\n</routes>\n");
    try {
        read_routes(dir / "b.rou.xml");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "depart");
        EXPECT_EQ(e.code(), ExitCode::input);
    }
    write_file_atomic(dir / "c.rou.xml", "<routes><route id=\"r0\" edges=\"a\">");
    EXPECT_THROW(read_routes(dir / "c.rou.xml"), InputError);
}

TEST(Rounding, LargestRemainderKeepsTheRoundedTotal) {
    // 1.6 + 2.3 + 0.6 + 1.5 = 6.0: floors 1, 2, 0, 1 (4), then the two largest remainders
    // (0.6 at index 0 and 0.6 at index 2, the earlier first) get one more each.
    EXPECT_EQ(crossroads::demand::largest_remainder({1.6, 2.3, 0.6, 1.5}), (std::vector<long>{2, 2, 1, 1}));
    EXPECT_EQ(crossroads::demand::largest_remainder({-1.0, 0.5, 0.5}), (std::vector<long>{0, 1, 0}));
    EXPECT_TRUE(crossroads::demand::largest_remainder({}).empty());
}

TEST(RouteFile, RoundedDeparturesAreWhatTheFileReadsBack) {
    auto dir = test::scratch_dir("demand-round-departures");
    RouteFile file;
    file.routes = two_routes();
    file.vehicles = {{"v0", "r0", 57599.996}, {"v1", "r1", 57600.123456}, {"v2", "r0", 58499.99999}};
    round_departures(file);
    EXPECT_EQ(file.vehicles[0].depart, 57600.0);
    EXPECT_EQ(file.vehicles[1].depart, 57600.12);
    EXPECT_EQ(file.vehicles[2].depart, 58500.0);  // the next interval's, as SUMO departs it
    write_routes(dir / "routes.rou.xml", file);
    auto back = read_routes(dir / "routes.rou.xml");
    ASSERT_EQ(back.vehicles.size(), 3u);
    for (size_t i = 0; i < 3; ++i) EXPECT_EQ(back.vehicles[i].depart, file.vehicles[i].depart);
}
