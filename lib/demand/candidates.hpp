#pragma once
// Candidate routes for a corridor of counted intersections (the paper's section 4.1.1: routes
// whose start and end edges are moved so that main-road streams run from one end of the
// corridor to the other and side-street streams from the upstream to the downstream
// intersection), validated by duarouter so that every route is drivable.
#include "movements/movements.hpp"
#include "net/network.hpp"

#include <filesystem>
#include <string>
#include <unordered_set>
#include <vector>

namespace crossroads::demand {

enum class Endpoints {
    paper,     // main road: corridor ends; side streets: their approach/exit up to the previous junction
    boundary,  // every route extended to the network's fringe (shortest path)
};

struct CandidateOptions {
    Endpoints endpoints = Endpoints::paper;
    // Name of the main road (case-insensitive, a part of the edge name is enough). Empty: the
    // road whose edges link the most pairs of consecutive counted intersections.
    std::string main_road;
    // How far (m) the main road is followed beyond the first and last counted intersection.
    // It stops earlier at the network's fringe, at a junction with traffic lights that is not
    // counted (so that no route starts behind a signal nobody counted), or where the road's
    // name changes.
    double max_extension = 1000;
    // A side street's approach is followed upstream through plain nodes (one way in, one way
    // out) up to the previous junction, but not further than this (m).
    double max_side_extension = 500;
    // Vehicles enter and leave the corridor at uncounted junctions (driveways) by right turns
    // only unless this is set: a left turn out of a driveway across both directions of a busy
    // main road waits for gaps that rarely come, and into one it holds the through lane. On the
    // Chattanooga PM peak the fit sent 116 vehicles left out of two mall driveways beside 0415
    // and 0416; they waited 300 s, teleported, and on one seed of three set off a gridlock
    // (GEH < 5 90.5% against 95.8%).
    bool driveway_left_turns = false;
    // A route joins the main road (from a side street or driveway, or by a turn) and leaves it
    // again within this many counted intersections, unless it runs on to the main road's end:
    // trips from one side street to another far down the corridor are rare, and without the
    // limit their number grows with the square of the corridor's length.
    size_t max_turn_span = 8;
    size_t max_routes = 50000;  // enumeration limit (an error beyond, not a silent cut)
};

struct Route {
    std::string id;
    std::vector<std::string> edges;
};

// One direction of the main road between two consecutive counted intersections.
struct Link {
    std::string from_site;  // intersection ids
    std::string to_site;
    std::vector<std::string> edges;                // leaving from_site ... entering to_site
    std::vector<std::string> uncounted_junctions;  // junctions passed on the way
    double length = 0;
};

enum class EndpointKind { main_road, side_street, uncounted };
const char* endpoint_kind_name(EndpointKind kind);

// Where routes may start (entry) or end (exit).
struct Endpoint {
    std::string edge;  // first edge of a route (entry) or last edge (exit)
    bool entry = true;
    EndpointKind kind = EndpointKind::side_street;
    std::string junction;      // the junction it attaches to (site or uncounted junction)
    std::string intersection;  // the count site, empty for uncounted junctions
    // The edge at the junction it attaches to: for an entry the edge that arrives there (a
    // counted approach at a site), for an exit the edge that leaves it.
    std::string attach_edge;
};

struct Corridor {
    std::string main_road_name;                 // the name that identified the main road
    std::vector<std::string> chain;             // counted intersections on the main road
    std::unordered_set<std::string> main_road;  // edges of the main road (links and extensions)
    std::vector<Link> links;
    std::vector<Endpoint> endpoints;
    std::unordered_set<std::string> edges;  // every edge a candidate may use
};

// Edges of a movement: from_edge, the short internal path of a multi-junction site, to_edge.
struct MovementPath {
    size_t row = 0;                  // index in MovementTable::rows
    std::vector<std::string> edges;  // empty when the network cannot drive it inside the site
    // Edges inside the site (both ends in its junction group): a route may use any of them
    // between from_edge and to_edge and still make the movement.
    std::unordered_set<std::string> internal;
};

struct UnservedRow {
    size_t row = 0;
    std::string reason;
};

// A counted movement that no route of the endpoint rule makes, routed for itself alone: from
// the nearest corridor entry (or the network's fringe) to the nearest exit (or the fringe).
struct MovementFallback {
    size_t row = 0;
    std::string route;        // id of the route made for it
    std::string entry, exit;  // its first and last edge
    bool entry_at_fringe = false, exit_at_fringe = false;
    bool through_uncounted = false;  // it crosses a counted site by a movement nobody counted
};

struct CandidateSet {
    Corridor corridor;
    std::vector<Route> routes;
    std::vector<MovementPath> movement_paths;  // one per movement row
    std::vector<MovementFallback> fallbacks;   // movement rows carried only by a route of their own
    std::vector<UnservedRow> unserved;         // movement rows no candidate carries, with why
    std::vector<std::string> rejected;         // routes duarouter did not confirm, with why
    std::vector<std::string> warnings;
};

// The junction ids of each count site (its junction and extra_junctions), by intersection id.
std::vector<std::unordered_set<std::string>> site_groups(const std::vector<sites::SiteJunction>& sites);

// The path of every movement row inside its site (from_edge ... to_edge).
std::vector<MovementPath> movement_paths(const net::Network& net, const movements::MovementTable& table,
                                         const std::vector<sites::SiteJunction>& sites);

// The main road, its links, and the entries and exits of the endpoint rule.
Corridor find_corridor(const net::Network& net, const movements::MovementTable& table,
                       const std::vector<sites::SiteJunction>& sites, const CandidateOptions& options);

// Every path through the corridor from an entry to an exit that passes each counted site by a
// counted movement and carries at least one of them (no duarouter; ids r0, r1, ...).
std::vector<Route> enumerate_routes(const net::Network& net, const movements::MovementTable& table,
                                    const std::vector<sites::SiteJunction>& sites, const Corridor& corridor,
                                    const CandidateOptions& options);

// The whole step: corridor, enumeration, boundary extension if asked, one duarouter call that
// confirms every route (files in work_dir), and the rows that no route carries.
CandidateSet build_candidates(const net::Network& net, const movements::MovementTable& table,
                              const std::vector<sites::SiteJunction>& sites, const CandidateOptions& options,
                              const std::filesystem::path& work_dir);

// For each route, the movement rows it carries: its edges contain from_edge and then to_edge,
// with only edges inside the site between them.
std::vector<std::vector<size_t>> route_movements(const std::vector<Route>& routes,
                                                 const std::vector<MovementPath>& paths);

}  // namespace crossroads::demand
