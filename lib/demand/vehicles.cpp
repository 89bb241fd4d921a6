#include "demand/vehicles.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"
#include "sumo/xml.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace crossroads::demand {

std::vector<long> largest_remainder(const std::vector<double>& quotas) {
    std::vector<long> out(quotas.size(), 0);
    std::vector<std::pair<double, size_t>> remainders;
    double sum = 0;
    long assigned = 0;
    for (size_t i = 0; i < quotas.size(); ++i) {
        double q = std::max(quotas[i], 0.0);
        double whole = std::floor(q);
        sum += q;
        out[i] = static_cast<long>(whole);
        assigned += out[i];
        remainders.push_back({q - whole, i});
    }
    long total = std::lround(sum);
    // Largest remainders first; ties by position so the result does not depend on sort details.
    std::stable_sort(remainders.begin(), remainders.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (size_t i = 0; assigned < total && i < remainders.size(); ++i, ++assigned) out[remainders[i].second] += 1;
    return out;
}

Eigen::MatrixXi round_flows(const Eigen::MatrixXd& flows) {
    Eigen::MatrixXi out = Eigen::MatrixXi::Zero(flows.rows(), flows.cols());
    for (Eigen::Index k = 0; k < flows.cols(); ++k) {
        std::vector<double> quotas(flows.col(k).data(), flows.col(k).data() + flows.rows());
        auto whole = largest_remainder(quotas);
        for (Eigen::Index r = 0; r < flows.rows(); ++r) out(r, k) = static_cast<int>(whole[static_cast<size_t>(r)]);
    }
    return out;
}

const char* departures_name(Departures d) {
    return d == Departures::uniform ? "uniform" : "poisson";
}

std::string vehicle_id(const std::string& route, double interval_begin, long index) {
    return route + "_" + std::to_string(std::lround(interval_begin)) + "_" + std::to_string(index);
}

std::vector<Vehicle> make_vehicles(const std::vector<Route>& routes, const Eigen::MatrixXi& counts,
                                   const std::vector<counts::Interval>& intervals, Departures mode, long seed) {
    std::vector<Vehicle> out;
    std::mt19937_64 rng(static_cast<unsigned long long>(seed));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (Eigen::Index k = 0; k < counts.cols(); ++k) {
        const double b = intervals[static_cast<size_t>(k)].begin, e = intervals[static_cast<size_t>(k)].end;
        const double span = e - b;
        for (Eigen::Index r = 0; r < counts.rows(); ++r) {
            const int n = counts(r, k);
            if (n <= 0) continue;
            std::vector<double> times(static_cast<size_t>(n));
            if (mode == Departures::uniform) {
                double phase = unit(rng);
                for (int i = 0; i < n; ++i) times[static_cast<size_t>(i)] = b + (i + phase) * span / n;
            } else {
                for (auto& t : times) t = b + unit(rng) * span;
                std::sort(times.begin(), times.end());
            }
            for (int i = 0; i < n; ++i) {
                // Two decimals as in the file, kept strictly inside [b, e).
                double t = std::floor(times[static_cast<size_t>(i)] * 100.0) / 100.0;
                t = std::clamp(t, b, std::nextafter(e, b));
                const auto& id = routes[static_cast<size_t>(r)].id;
                out.push_back({vehicle_id(id, b, i), id, t});
            }
        }
    }
    std::sort(out.begin(), out.end(), [](const Vehicle& a, const Vehicle& b) {
        return a.depart != b.depart ? a.depart < b.depart : a.id < b.id;
    });
    return out;
}

const Route* RouteFile::find(const std::string& id) const {
    for (const auto& r : routes)
        if (r.id == id) return &r;
    return nullptr;
}

long RouteFile::vehicles_between(double begin, double end) const {
    long n = 0;
    for (const auto& v : vehicles) n += v.depart >= begin && v.depart < end;
    return n;
}

namespace {

std::string format_depart(double t) {
    return format_fixed(t, 2);
}

}  // namespace

void round_departures(RouteFile& file) {
    for (auto& v : file.vehicles) v.depart = parse_double(format_depart(v.depart)).value_or(v.depart);
}

void write_routes(const std::filesystem::path& path, const RouteFile& file, const std::string& comment) {
    // SUMO refuses a second vehicle of one id, half-way through a simulation ("Another vehicle
    // with the id ..."): such a file is never written. Counts that would give one are refused at
    // reading (counts::to_common_grid), so reaching this is a bug.
    std::unordered_set<std::string> ids;
    for (const auto& v : file.vehicles)
        if (!ids.insert(v.id).second)
            throw Error(path.string() + ": vehicle id '" + v.id +
                        "' would be written twice; refusing to write a route file with duplicate vehicle ids");
    std::unordered_map<std::string, size_t> used;
    for (const auto& v : file.vehicles) ++used[v.route];
    for (const auto& r : file.referenced_routes) ++used[r];
    auto is_vtype = [](const pugi::xml_node& e) { return std::string(e.name()) == "vType"; };
    sumo::XmlWriter xml("routes", comment);
    for (pugi::xml_node e : file.other_elements.nodes())
        if (is_vtype(e)) xml.add_element(e);  // types before the vehicles that use them
    for (const auto& r : file.routes)
        if (used.count(r.id)) {
            pugi::xml_node route = xml.add("route");
            route.append_attribute("id") = r.id.c_str();
            route.append_attribute("edges") = join(r.edges, " ").c_str();
        }
    for (pugi::xml_node e : file.other_elements.nodes())
        if (!is_vtype(e)) xml.add_element(e);
    for (const auto& v : file.vehicles) {
        pugi::xml_node vehicle = xml.add("vehicle");
        vehicle.append_attribute("id") = v.id.c_str();
        vehicle.append_attribute("route") = v.route.c_str();
        vehicle.append_attribute("depart") = format_depart(v.depart).c_str();
        for (const auto& [name, value] : v.attributes) vehicle.append_attribute(name.c_str()) = value.c_str();
    }
    xml.write(path);
}

long RouteDocument::line_of(const pugi::xml_node& node) const {
    return line_at(text, node.offset_debug());
}

std::unique_ptr<RouteDocument> parse_route_document(const std::filesystem::path& path) {
    auto doc = std::make_unique<RouteDocument>();
    doc->path = path;
    doc->text = read_file(path);
    auto parsed = doc->xml.load_buffer(doc->text.data(), doc->text.size());
    if (!parsed)
        throw InputError(path.string(), line_at(doc->text, parsed.offset), "",
                         std::string("not readable XML: ") + parsed.description());
    if (!doc->xml.child("routes")) throw InputError(path.string(), 1, "", "no <routes> element: not a SUMO route file");
    return doc;
}

RouteFile read_routes(const std::filesystem::path& path) {
    return read_routes(*parse_route_document(path));
}

RouteFile read_routes(const RouteDocument& document) {
    const std::filesystem::path& path = document.path;
    auto root = document.xml.child("routes");
    RouteFile file;
    std::unordered_map<std::string, size_t> index;
    for (auto r : root.children("route")) {
        std::string id = r.attribute("id").as_string();
        long line = document.line_of(r);
        if (id.empty()) throw InputError(path.string(), line, "id", "a <route> without id");
        Route route{id, split(r.attribute("edges").as_string(), ' ')};
        route.edges.erase(std::remove(route.edges.begin(), route.edges.end(), std::string()), route.edges.end());
        if (route.edges.empty()) throw InputError(path.string(), line, "edges", "route '" + id + "' has no edges");
        if (!index.emplace(id, file.routes.size()).second)
            throw InputError(path.string(), line, "id", "route '" + id + "' defined twice");
        file.routes.push_back(std::move(route));
    }
    for (auto v : root.children()) {
        if (v.type() != pugi::node_element) continue;
        std::string tag = v.name();
        long line = document.line_of(v);
        if (tag == "route") continue;  // read above
        if (tag != "vehicle") {
            // Kept as it is; a flow's vehicles still count for the report's vehicle total.
            if (tag == "flow") file.flow_vehicles += v.attribute("number").as_double();
            if (auto r = v.attribute("route")) file.referenced_routes.push_back(r.as_string());
            file.other_elements.add_copy(v);
            continue;
        }
        Vehicle veh;
        veh.id = v.attribute("id").as_string();
        if (veh.id.empty()) throw InputError(path.string(), line, "id", "a <vehicle> without id");
        if (auto inner = v.child("route")) {
            // An embedded route becomes a named one so every vehicle refers to a <route>.
            veh.route = "r_" + veh.id;
            Route route{veh.route, split(inner.attribute("edges").as_string(), ' ')};
            route.edges.erase(std::remove(route.edges.begin(), route.edges.end(), std::string()), route.edges.end());
            if (route.edges.empty())
                throw InputError(path.string(), line, "edges", "vehicle '" + veh.id + "' has a route without edges");
            if (!index.emplace(veh.route, file.routes.size()).second)
                throw InputError(path.string(), line, "id", "route '" + veh.route + "' defined twice");
            file.routes.push_back(std::move(route));
        } else {
            veh.route = v.attribute("route").as_string();
        }
        if (!index.count(veh.route))
            throw InputError(path.string(), line, "route",
                             "vehicle '" + veh.id + "' names unknown route '" + veh.route + "'");
        auto depart = parse_double(v.attribute("depart").as_string());
        if (!depart || *depart < 0)
            throw InputError(
                path.string(), line, "depart",
                "expected a time in seconds, got '" + std::string(v.attribute("depart").as_string()) + "'");
        veh.depart = *depart;
        veh.attributes.clear();
        for (auto a : v.attributes()) {
            std::string name = a.name();
            if (name != "id" && name != "depart" && name != "route") veh.attributes.emplace_back(name, a.value());
        }
        file.vehicles.push_back(std::move(veh));
    }
    return file;
}

}  // namespace crossroads::demand
