#pragma once
// Whole vehicles from fitted flows: rounding that keeps totals, departure times inside each
// interval, and the route file (routes.rou.xml) with its one reader for later steps.
#include "counts/counts.hpp"
#include "demand/candidates.hpp"
#include "sumo/xml.hpp"

#include <Eigen/Dense>
#include <pugixml.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace crossroads::demand {

// Integers per route (row) and interval (column): each column's total is its sum rounded to
// the nearest integer, shared out by the largest-remainder (Hamilton) method, so no interval
// gains or loses a vehicle to rounding and no cell moves by a whole vehicle or more.
Eigen::MatrixXi round_flows(const Eigen::MatrixXd& flows);
// The rounding itself for one set of quotas (negative ones count as 0): every quota gets its
// floor, and the largest remainders one more each until the total is the rounded sum. Ties go
// to the earlier quota. round_flows applies it to each interval; the calibration loop to its
// corrected route targets.
std::vector<long> largest_remainder(const std::vector<double>& quotas);

enum class Departures {
    uniform,  // evenly spaced inside the interval, with a seeded random phase per route
    poisson,  // a Poisson process conditioned on the count: sorted uniform draws
};
const char* departures_name(Departures d);

struct Vehicle {
    std::string id;  // "<route>_<interval begin in s>_<n>" (see vehicle_id): a name, never parsed
    std::string route;
    // Inside the count interval the vehicle was fitted for (make_vehicles keeps every departure
    // inside its interval, the calibration loop too), so the interval is the one holding it.
    double depart = 0;
    // Written after depart, in this order; read_routes gives a file's own (departLane, type, ...).
    std::vector<std::pair<std::string, std::string>> attributes{{"departLane", "best"}, {"departSpeed", "max"}};
};

std::string vehicle_id(const std::string& route, double interval_begin, long index);

// Vehicles for `counts` (routes x intervals) with departures spread inside each interval,
// sorted by departure (then id). The same seed gives the same file.
std::vector<Vehicle> make_vehicles(const std::vector<Route>& routes, const Eigen::MatrixXi& counts,
                                   const std::vector<counts::Interval>& intervals, Departures mode, long seed);

struct RouteFile {
    std::vector<Route> routes;
    std::vector<Vehicle> vehicles;  // in file order (sorted by depart)
    // Other elements of a file read_routes read (vTypes, flows, trips, ...), as they were read,
    // so that calibration can rewrite a hand-made scenario's vehicles without losing them.
    sumo::XmlElements other_elements;
    std::vector<std::string> referenced_routes;  // route ids those elements name (written even without vehicles)
    double flow_vehicles = 0;                    // vehicles that <flow number=...> elements define
    const Route* find(const std::string& id) const;
    // Vehicles departing in [begin, end) (flows not included).
    long vehicles_between(double begin, double end) const;
};

// Writes the vTypes among other_elements, <route id edges> for the routes that carry vehicles
// or are referenced, the other elements, then every vehicle as <vehicle id route depart
// ATTRIBUTES/> (by default departLane="best" departSpeed="max"), atomically.
void write_routes(const std::filesystem::path& path, const RouteFile& file, const std::string& comment = "");

// Each departure as write_routes writes it (0.01 s) and read_routes reads it back, so that a
// route file kept in memory is the one SUMO simulates (the calibration loop's).
void round_departures(RouteFile& file);

// A route file's XML, parsed once: read_routes takes its facts from it, and a step that needs
// the elements as written (mix keeps every attribute of a vehicle) reads the same parse.
struct RouteDocument {
    std::filesystem::path path;
    std::string text;  // kept to turn byte offsets into line numbers
    pugi::xml_document xml;
    long line_of(const pugi::xml_node& node) const;
};

// Throws InputError (file, line) for unreadable XML or a file without <routes>.
std::unique_ptr<RouteDocument> parse_route_document(const std::filesystem::path& path);

// Reads a route file written by write_routes or by hand (the mix and calibration steps use it):
// a vehicle with an embedded <route> gets a named route "r_<vehicle id>"; other elements are
// kept verbatim. Throws InputError (file, line, attribute) for unreadable XML, a vehicle without
// a known route or a bad depart.
RouteFile read_routes(const std::filesystem::path& path);
RouteFile read_routes(const RouteDocument& document);

}  // namespace crossroads::demand
