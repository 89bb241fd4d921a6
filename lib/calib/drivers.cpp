#include "calib/drivers.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"
#include "format/csv.hpp"
#include "sumo/tools.hpp"
#include "sumo/xml.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cstdio>

namespace crossroads::calib {
namespace fs = std::filesystem;

namespace {

constexpr int queued = 60;           // cars waiting at the red
constexpr size_t first_counted = 4;  // 0-based: the 5th car, after the start-up loss
constexpr size_t last_counted = 39;  // the 40th

// The test road: A -> B (600 m, signal at B) -> C, one lane; built once per directory.
fs::path test_net(const fs::path& dir, double speed) {
    fs::create_directories(dir);
    fs::path net = dir / "queue.net.xml";
    if (fs::exists(net)) return net;
    const std::string speed_text = format_fixed(speed, 2);
    sumo::XmlWriter nodes("nodes");
    nodes.add("node", {{"id", "A"}, {"x", "0"}, {"y", "0"}});
    nodes.add("node", {{"id", "B"}, {"x", "600"}, {"y", "0"}, {"type", "traffic_light"}});
    nodes.add("node", {{"id", "C"}, {"x", "900"}, {"y", "0"}});
    nodes.write(dir / "queue.nod.xml");
    sumo::XmlWriter edges("edges");
    edges.add("edge", {{"id", "AB"}, {"from", "A"}, {"to", "B"}, {"numLanes", "1"}, {"speed", speed_text}});
    edges.add("edge", {{"id", "BC"}, {"from", "B"}, {"to", "C"}, {"numLanes", "1"}, {"speed", speed_text}});
    edges.write(dir / "queue.edg.xml");
    sumo::XmlWriter programs("additional");
    pugi::xml_node logic =
        programs.add("tlLogic", {{"id", "B"}, {"type", "static"}, {"programID", "queue"}, {"offset", "0"}});
    sumo::append_element(logic, "phase", {{"duration", "200"}, {"state", "r"}});
    sumo::append_element(logic, "phase", {{"duration", "400"}, {"state", "G"}});
    programs.write(dir / "queue.add.xml");
    fs::path tmp = dir / "queue.tmp.net.xml";
    sumo::run_tool("netconvert",
                   {"--node-files", (dir / "queue.nod.xml").string(), "--edge-files", (dir / "queue.edg.xml").string(),
                    "--output-file", tmp.string(), "--no-warnings", "true"});
    fs::rename(tmp, net);
    return net;
}

}  // namespace

double measure_saturation_flow(double sigma, const fs::path& work_dir, const SaturationOptions& options) {
    fs::path net = test_net(work_dir, options.speed);
    sumo::XmlWriter routes("routes");
    routes.add("vType", {{"id", "DEFAULT_VEHTYPE"}, {"sigma", format::csv_number(sigma, 4)}});
    routes.add("route", {{"id", "r"}, {"edges", "AB BC"}});
    routes.add("flow", {{"id", "f"},
                        {"route", "r"},
                        {"begin", "0"},
                        {"end", "190"},
                        {"number", std::to_string(queued)},
                        {"departLane", "best"},
                        {"departSpeed", "max"}});
    fs::path route_file = work_dir / "queue.rou.xml", out = work_dir / "queue.vehroute.xml";
    routes.write(route_file);
    double sum = 0;
    for (int seed : options.seeds) {
        sumo::run_tool("sumo", {"--net-file", net.string(), "--route-files", route_file.string(), "--additional-files",
                                (work_dir / "queue.add.xml").string(), "--end", "600", "--seed", std::to_string(seed),
                                "--vehroute-output", out.string(), "--vehroute-output.exit-times", "true",
                                "--no-step-log", "true", "--no-warnings", "true"});
        pugi::xml_document doc;
        if (!doc.load_file(out.c_str())) throw Error("cannot read " + out.string());
        std::vector<double> exits;  // leaving AB: the stop line
        for (auto v : doc.child("routes").children("vehicle"))
            if (auto times = split(v.child("route").attribute("exitTimes").as_string(), ' '); !times.empty())
                if (auto t = parse_double(times.front())) exits.push_back(*t);
        std::sort(exits.begin(), exits.end());
        if (exits.size() <= last_counted)
            throw Error("the saturation-flow test discharged only " + std::to_string(exits.size()) + " cars");
        double headway =
            (exits[last_counted] - exits[first_counted]) / static_cast<double>(last_counted - first_counted);
        sum += 3600.0 / headway;
    }
    return sum / static_cast<double>(options.seeds.size());
}

DriverCalibration calibrate_sigma(double target_flow, const fs::path& work_dir, const SaturationOptions& options) {
    DriverCalibration c;
    c.target = target_flow;
    double lo = 0, hi = 1;
    double at_lo = measure_saturation_flow(lo, work_dir, options),
           at_hi = measure_saturation_flow(hi, work_dir, options);
    if (target_flow >= at_lo || target_flow <= at_hi) {
        c.clamped = true;
        c.sigma = target_flow >= at_lo ? lo : hi;
        c.measured = target_flow >= at_lo ? at_lo : at_hi;
        return c;
    }
    for (int i = 0; i < options.iterations; ++i) {
        double mid = (lo + hi) / 2, flow = measure_saturation_flow(mid, work_dir, options);
        (flow > target_flow ? lo : hi) = mid;  // flow falls as sigma rises
    }
    c.sigma = (lo + hi) / 2;
    c.measured = measure_saturation_flow(c.sigma, work_dir, options);
    return c;
}

sumo::XmlElements default_vtype(const DriverCalibration& calibration) {
    sumo::XmlElements vtype;
    vtype.add("vType", {{"id", "DEFAULT_VEHTYPE"}, {"sigma", format::csv_number(calibration.sigma, 3)}});
    return vtype;
}

}  // namespace crossroads::calib
