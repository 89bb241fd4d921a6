#include "mix/mix.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/scenario.hpp"
#include "sumo/tools.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <pugixml.hpp>

#include <cmath>
#include <map>
#include <sstream>

using namespace crossroads;
namespace fs = std::filesystem;

namespace {
// A pack as reconstruct writes it, on the four-way fixture: three routes, two 15-minute
// intervals, group sizes chosen so that shares leave remainders.
fs::path make_pack(const std::string& name) {
    auto dir = test::scratch_dir(name);
    fs::copy_file(test::fixture_net("cross"), dir / "net.net.xml");
    write_file_atomic(dir / "counts.csv",
                      "intersection,approach,movement,begin,end,count\n"
                      "C,NB,T,07:00,07:15,13\nC,NB,T,07:15,07:30,7\n"
                      "C,WB,L,07:00,07:15,5\nC,WB,L,07:15,07:30,9\n"
                      "C,EB,R,07:00,07:15,3\nC,EB,R,07:15,07:30,4\n");
    struct Flow {
        std::string route;
        double begin;
        int n;
    };
    std::vector<Flow> flows{{"S_N", 25200, 13}, {"S_N", 26100, 7}, {"E_S", 25200, 5},
                            {"E_S", 26100, 9},  {"W_S", 25200, 3}, {"W_S", 26100, 4}};
    std::multimap<double, std::string> vehicles;
    for (const auto& f : flows)
        for (int k = 0; k < f.n; ++k) {
            double depart = f.begin + 900.0 * k / f.n;
            std::ostringstream v;
            v << "    <vehicle id=\"" << f.route << "." << static_cast<int>(f.begin) << "." << k << "\" route=\""
              << f.route << "\" depart=\"" << depart << "\" departLane=\"best\" departSpeed=\"max\"/>\n";
            vehicles.emplace(depart, v.str());
        }
    std::string xml =
        "<routes>\n    <route id=\"S_N\" edges=\"S2C C2N\"/>\n    <route id=\"E_S\" edges=\"E2C C2S\"/>\n"
        "    <route id=\"W_S\" edges=\"W2C C2S\"/>\n";
    for (const auto& [t, v] : vehicles) xml += v;
    write_file_atomic(dir / "routes.rou.xml", xml + "</routes>\n");
    return dir;
}

struct Typed {
    std::map<std::string, std::map<std::string, std::string>> vtypes;
    std::map<std::string, std::string> type_of;  // vehicle id -> type
};

Typed read_flows(const fs::path& file) {
    pugi::xml_document doc;
    EXPECT_TRUE(doc.load_file(file.c_str())) << file;
    Typed t;
    for (auto vt : doc.child("routes").children("vType"))
        for (auto a : vt.attributes()) t.vtypes[vt.attribute("id").value()][a.name()] = a.value();
    for (auto v : doc.child("routes").children("vehicle"))
        t.type_of[v.attribute("id").value()] = v.attribute("type").value();
    return t;
}

// group "route.begin" -> (vehicles, rvs)
std::map<std::string, std::pair<int, int>> per_group(const Typed& t) {
    std::map<std::string, std::pair<int, int>> g;
    for (const auto& [id, type] : t.type_of) {
        auto key = id.substr(0, id.rfind('.'));
        ++g[key].first;
        g[key].second += type == "rv" ? 1 : 0;
    }
    return g;
}
}  // namespace

TEST(Mix, WritesExactSharesPerRouteInterval) {
    auto dir = make_pack("mix_exact");
    mix::MixConfig config{dir, {0, 0.05, 0.3, 0.55, 1}, 7, {}, {"sigma=0"}};
    auto result = mix::run(config);
    EXPECT_EQ(result.groups, 6u);
    ASSERT_EQ(result.rates.size(), 5u);
    ScenarioPaths pack{dir};
    for (const auto& rate : result.rates) {
        auto rdir = pack.rate_dir(rate.percent / 100.0);
        ASSERT_TRUE(fs::exists(rdir / "flows.rou.xml")) << rdir;
        ASSERT_TRUE(fs::exists(rdir / "scenario.sumocfg")) << rdir;
        auto typed = read_flows(rdir / "flows.rou.xml");
        ASSERT_EQ(typed.type_of.size(), 41u);
        int rvs = 0;
        for (const auto& [key, counts] : per_group(typed)) {
            EXPECT_LT(std::fabs(counts.second - rate.percent / 100.0 * counts.first), 1.0)
                << key << " at " << rate.percent << "%";
            rvs += counts.second;
        }
        // Total exact: 41 vehicles, round half up.
        EXPECT_EQ(rvs, (41 * rate.percent + 50) / 100) << rate.percent;
        EXPECT_EQ(rvs, rate.rvs);
        // The types are in the file with their parameters, the override applied.
        EXPECT_EQ(typed.vtypes["hv"]["carFollowModel"], "IDM");
        EXPECT_EQ(typed.vtypes["rv"]["carFollowModel"], "IDM");
        EXPECT_EQ(typed.vtypes["rv"]["accel"], "2.6");
        EXPECT_EQ(typed.vtypes["rv"]["decel"], "4.5");
        EXPECT_EQ(typed.vtypes["rv"]["sigma"], "0");
        EXPECT_EQ(typed.vtypes["hv"].count("sigma"), 0u);
        // The config points at the pack's net relatively, so the pack can be moved.
        std::string cfg = read_file(rdir / "scenario.sumocfg");
        EXPECT_NE(cfg.find("<net-file value=\"../net.net.xml\"/>"), std::string::npos) << cfg;
        EXPECT_NE(cfg.find("<route-files value=\"flows.rou.xml\"/>"), std::string::npos) << cfg;
        EXPECT_NE(cfg.find("<seed value=\"7\"/>"), std::string::npos);
    }
    EXPECT_TRUE(fs::exists(dir / "mix.json"));
    for (const auto& entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
}

TEST(Mix, SameSeedSameFilesOtherSeedOtherVehicles) {
    auto dir = make_pack("mix_seed");
    mix::run({dir, {0.3}, 11, {}, {}});
    std::string first = read_file(dir / "rv-030" / "flows.rou.xml");
    mix::run({dir, {0.3}, 11, {}, {}});
    EXPECT_EQ(read_file(dir / "rv-030" / "flows.rou.xml"), first);
    mix::run({dir, {0.3}, 12, {}, {}});
    std::string other = read_file(dir / "rv-030" / "flows.rou.xml");
    EXPECT_NE(other, first);
    auto a = read_flows(dir / "rv-030" / "flows.rou.xml");
    int rvs = 0;
    for (const auto& [id, type] : a.type_of) rvs += type == "rv";
    EXPECT_EQ(rvs, 12);  // 30% of 41 = 12.3 -> 12 with either seed
}

TEST(Mix, SumoInsertsTheWrittenTypes) {
    auto written = make_pack("mix_sumo_written");
    // A signal file in the pack is an additional file of every rate's config.
    write_file_atomic(written / "tls.add.xml", "<additional>\n</additional>\n");
    mix::run({written, {0.3}, 5, {}, {}});
    EXPECT_NE(read_file(written / "rv-030" / "scenario.sumocfg").find("<additional-files value=\"../tls.add.xml\"/>"),
              std::string::npos);
    // The pack still runs after it has been moved: its config names the net relatively.
    auto dir = test::scratch_dir("mix_sumo") / "moved";
    fs::rename(written, dir);
    auto rdir = dir / "rv-030";
    // Plain `sumo -c`, as a user would run the pack; tripinfo names each vehicle's type.
    sumo::run_tool("sumo",
                   {"-c", (rdir / "scenario.sumocfg").string(), "--tripinfo-output", (dir / "tripinfo.xml").string()});
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_file((dir / "tripinfo.xml").c_str()));
    auto typed = read_flows(rdir / "flows.rou.xml");
    std::map<std::string, std::pair<int, int>> inserted;  // group -> (vehicles, rvs)
    int total = 0, rvs = 0;
    for (auto trip : doc.child("tripinfos").children("tripinfo")) {
        std::string id = trip.attribute("id").value();
        std::string type = trip.attribute("vType").value();
        EXPECT_EQ(type, typed.type_of[id]) << id;
        auto key = id.substr(0, id.rfind('.'));
        ++inserted[key].first;
        inserted[key].second += type == "rv";
        ++total;
        rvs += type == "rv";
    }
    EXPECT_EQ(total, 41);
    EXPECT_EQ(rvs, 12);
    for (const auto& [key, c] : inserted) EXPECT_LT(std::fabs(c.second - 0.3 * c.first), 1.0) << key;
}

TEST(Mix, TheCalibratedDefaultDriversStayAndOtherTypesAreRefused) {
    // reconstruct's driver calibration writes a DEFAULT_VEHTYPE: mix keeps it (every vehicle gets
    // hv or rv, so none uses it); any other vType is an error naming its line.
    auto dir = make_pack("mix_default_vtype");
    std::string routes = read_file(dir / "routes.rou.xml");
    auto at = routes.find("<routes>") + std::string("<routes>").size();
    write_file_atomic(
        dir / "routes.rou.xml",
        routes.substr(0, at) + "\n    <vType id=\"DEFAULT_VEHTYPE\" sigma=\"0.342\"/>" + routes.substr(at));
    mix::run({dir, {0.5}, 1, {}, {}});
    auto typed = read_flows(dir / "rv-050" / "flows.rou.xml");
    EXPECT_EQ(typed.vtypes["DEFAULT_VEHTYPE"]["sigma"], "0.342");
    for (const auto& [id, type] : typed.type_of) EXPECT_TRUE(type == "hv" || type == "rv") << id;
    write_file_atomic(dir / "routes.rou.xml",
                      routes.substr(0, at) + "\n    <vType id=\"car\" sigma=\"0.3\"/>" + routes.substr(at));
    try {
        mix::run({dir, {0.5}, 1, {}, {}});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        long routes_line =
            1 + static_cast<long>(std::count(routes.begin(), routes.begin() + static_cast<long>(at), '\n'));
        EXPECT_EQ(e.line(), routes_line + 1);
        EXPECT_NE(std::string(e.what()).find("vType"), std::string::npos);
    }
}

TEST(Mix, BadOptionsAndInputsWriteNothing) {
    auto dir = make_pack("mix_errors");
    EXPECT_THROW(mix::run({dir, {0.1, 1.5}, 1, {}, {}}), UsageError);
    EXPECT_THROW(mix::run({dir, {0.125}, 1, {}, {}}), UsageError);
    EXPECT_THROW(mix::run({dir, {0.1, 0.1}, 1, {}, {}}), UsageError);
    EXPECT_THROW(mix::run({dir, {}, 1, {}, {}}), UsageError);
    EXPECT_THROW(mix::run({dir, {0.1}, 1, {"acel=2"}, {}}), UsageError);
    EXPECT_THROW(mix::run({dir / "nope", {0.1}, 1, {}, {}}), UsageError);
    // -1 was written as 18446744073709551615 in mix.json and as -1 in the configs (issue 12).
    try {
        mix::run({dir, {0.1}, -1, {}, {}});
        FAIL() << "accepted --seed -1";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "--seed: expected a whole number from 0 to 2147483647, got -1");
    }
    EXPECT_FALSE(fs::exists(dir / "rv-010"));

    // A route file with a flow: mix needs individual vehicles. Named by file, line and field.
    write_file_atomic(dir / "routes.rou.xml",
                      "<routes>\n<route id=\"r\" edges=\"S2C C2N\"/>\n"
                      "<vehicle id=\"a\" route=\"r\" depart=\"25200\"/>\n"
                      "<vehicle id=\"b\" route=\"x\" depart=\"25201\"/>\n</routes>\n");
    try {
        mix::run({dir, {0.1}, 1, {}, {}});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 4);
        EXPECT_EQ(e.field(), "route");
        EXPECT_NE(e.file().find("routes.rou.xml"), std::string::npos);
    }
    write_file_atomic(dir / "routes.rou.xml",
                      "<routes>\n<route id=\"r\" edges=\"S2C C2N\"/>\n"
                      "<flow id=\"f\" route=\"r\" begin=\"0\" end=\"9\" number=\"3\"/>\n</routes>\n");
    EXPECT_THROW(mix::run({dir, {0.1}, 1, {}, {}}), InputError);
    fs::remove(dir / "counts.csv");
    EXPECT_THROW(mix::run({dir, {0.1}, 1, {}, {}}), InputError);
    for (const auto& entry : fs::directory_iterator(dir)) {
        auto name = entry.path().filename().string();
        EXPECT_TRUE(name.rfind("rv-", 0) != 0) << name;
        EXPECT_NE(name, "mix.json");
    }
}
