#include "movements/movements.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"
#include "counts/fields.hpp"
#include "csv/reader.hpp"
#include "format/csv.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

namespace crossroads::movements {
namespace fs = std::filesystem;

namespace {

// Paths through a junction group longer than this many connections are not movements of one
// intersection (a divided-road crossing needs at most three junctions in a row).
constexpr size_t max_path_connections = 3;

// Signed turn angle from arrival to departure bearing, in (-180, 180]; positive is clockwise,
// i.e. a right turn.
double signed_turn(double arrival, double departure) {
    double d = std::fmod(departure - arrival, 360.0);
    if (d <= -180.0) d += 360.0;
    if (d > 180.0) d -= 360.0;
    return d;
}

// The turn a path through several junctions makes, from its angle: the connection dirs of the
// single junctions would call the two halves of a left turn across a median "left" and "left".
net::Turn turn_from_angle(double angle) {
    double a = std::fabs(angle);
    if (a < net::kThroughBelowDegrees) return net::Turn::through;
    if (a >= net::kUturnFromDegrees) return net::Turn::uturn;
    return angle > 0 ? net::Turn::right : net::Turn::left;
}

char dir_of_turn(net::Turn turn) {
    switch (turn) {
        case net::Turn::left:
            return 'l';
        case net::Turn::right:
            return 'r';
        case net::Turn::uturn:
            return 't';
        case net::Turn::through:
            break;
    }
    return 's';
}

// The angle a movement of this turn ideally has; used to prefer the clearest of several
// candidates.
double ideal_angle(char movement) {
    switch (movement) {
        case 'L':
            return -90.0;
        case 'R':
            return 90.0;
        case 'U':
            return 180.0;
        default:
            return 0.0;
    }
}

// Travel bearing a (possibly diagonal) approach names: NB 0, NE 45, ... NW 315.
std::optional<double> approach_bearing(const std::string& approach) {
    static const std::vector<std::pair<std::string, double>> table{{"NB", 0},   {"NE", 45},  {"EB", 90},  {"SE", 135},
                                                                   {"SB", 180}, {"SW", 225}, {"WB", 270}, {"NW", 315}};
    for (const auto& [name, deg] : table)
        if (name == approach) return deg;
    return std::nullopt;
}

bool is_diagonal(const std::string& approach) {
    return approach.size() == 2 && approach[1] != 'B';
}

std::string turn_word(char movement) {
    switch (movement) {
        case 'L':
            return "left turn";
        case 'R':
            return "right turn";
        case 'U':
            return "U-turn";
        default:
            return "through movement";
    }
}

struct Candidate {
    const MappedMovement* movement;
    int from_priority;
    int to_priority;
    size_t to_lanes;
    double deviation;
};

}  // namespace

const MappedMovement* MovementTable::find(const counts::MovementKey& key) const {
    for (const auto& row : rows)
        if (row.key() == key) return &row;
    return nullptr;
}

namespace {

// The movements of the junction group `group` (the site's junction first).
std::vector<MappedMovement> classify_group(const net::Network& net, const sites::SiteJunction& site,
                                           const std::set<std::string>& group) {
    // The legs of the group: edges that enter it from outside. For one junction these are
    // exactly Network::legs; for a group each junction's legs are filtered to those coming from
    // outside and the axes are assigned again over all of them, so that the inner edges of a
    // divided road do not take an axis.
    std::vector<net::Leg> legs;
    if (group.size() == 1) {
        legs = net.legs(site.junction);
    } else {
        std::vector<double> bearings;
        for (const auto& id : group) {
            for (auto& leg : net.legs(id)) {
                const net::Edge* edge = net.find_edge(leg.edge);
                if (!edge || group.count(edge->from)) continue;
                bearings.push_back(leg.bearing);
                legs.push_back(std::move(leg));
            }
        }
        auto axes = net::assign_axes(bearings);
        for (size_t i = 0; i < legs.size(); ++i) legs[i].bound = net::axis_bound(axes[i]);
    }

    std::vector<MappedMovement> out;
    for (const auto& leg : legs) {
        const net::Edge* entering = net.find_edge(leg.edge);
        // Breadth-first over connections, so the first path found to a leaving edge is the
        // shortest; each leaving edge is one movement.
        struct Path {
            const net::Edge* edge;
            std::vector<char> dirs;
            std::set<std::string> visited;
        };
        std::vector<Path> frontier{{entering, {}, {entering->id}}};
        std::set<std::string> reached;
        while (!frontier.empty()) {
            std::vector<Path> next;
            for (const auto& path : frontier) {
                std::set<std::string> seen_to;
                for (const net::Connection* c : net.connections_from(path.edge->id)) {
                    if (!seen_to.insert(c->to).second) continue;
                    const net::Edge* to = net.find_edge(c->to);
                    if (!to || to->function != net::EdgeFunction::normal || !to->allows_passenger()) continue;
                    if (path.visited.count(to->id)) continue;
                    std::vector<char> dirs = path.dirs;
                    dirs.push_back(c->dir);
                    if (!group.count(to->to)) {
                        if (!reached.insert(to->id).second) continue;
                        MappedMovement m;
                        m.intersection = site.intersection;
                        m.junction = site.junction;
                        m.approach = leg.bound;
                        m.from_edge = entering->id;
                        m.to_edge = to->id;
                        m.bearing = leg.bearing;
                        if (dirs.size() == 1) {
                            auto turn = net::turn_from_dir(dirs.front());
                            if (!turn) continue;  // dir "invalid": not a usable movement
                            m.movement = net::turn_letter(*turn);
                            m.dir = dirs.front();
                        } else {
                            auto turn = turn_from_angle(signed_turn(leg.bearing, net.departure_bearing(*to)));
                            m.movement = net::turn_letter(turn);
                            m.dir = dir_of_turn(turn);
                        }
                        out.push_back(std::move(m));
                    } else if (dirs.size() < max_path_connections) {
                        Path longer{to, std::move(dirs), path.visited};
                        longer.visited.insert(to->id);
                        next.push_back(std::move(longer));
                    }
                }
            }
            frontier = std::move(next);
        }
    }
    return out;
}

std::set<std::string> bounds_of(const std::vector<MappedMovement>& movements) {
    std::set<std::string> out;
    for (const auto& m : movements) out.insert(m.approach);
    return out;
}

}  // namespace

std::vector<MappedMovement> classify_site(const net::Network& net, const sites::SiteJunction& site) {
    std::set<std::string> group{site.junction};
    group.insert(site.extra_junctions.begin(), site.extra_junctions.end());
    for (const auto& id : group) {
        if (!net.find_junction(id)) {
            throw InputError(net.path().string(), 0, "",
                             "junction '" + id + "' of site '" + site.intersection + "' is not in the network");
        }
    }
    auto single = classify_group(net, site, {site.junction});
    if (group.size() == 1) return single;
    // Extra junctions are needed where the site's junction alone lacks an approach the group has
    // (a divided road: each carriageway crosses at its own node). Where the junction alone has
    // every approach, the nodes around it are driveways and parking-lot links (Lifestyle Way in
    // Chattanooga): paths through them would start counts on side roads instead of at the stop
    // line, so the junction alone is used.
    auto whole = classify_group(net, site, group);
    auto own = bounds_of(single);
    for (const auto& bound : bounds_of(whole))
        if (!own.count(bound)) return whole;
    return single;
}

namespace {

// Whether the leg arriving on `bearing` is nearer one of the site's counted diagonal approaches
// than the cardinal approach `approach`: at a five-leg junction the diagonal road shares a bound
// with a cardinal one, and the counts that name it as a diagonal say which leg is which.
bool claimed_by_a_diagonal(double bearing, const std::string& approach, const std::set<std::string>& counted) {
    double own = net::angle_difference(bearing, approach_bearing(approach).value_or(0));
    return std::any_of(counted.begin(), counted.end(), [&](const std::string& other) {
        return is_diagonal(other) && net::angle_difference(bearing, approach_bearing(other).value_or(0)) < own;
    });
}

// The movements of an approach: by bound, or for a diagonal approach those of the leg whose
// bearing is nearest the diagonal (within 45 degrees). A cardinal approach with several legs
// leaves out those a counted diagonal approach (in `counted`) names; with one leg it keeps it, and
// a second count on that leg is refused by map_count.
std::vector<const MappedMovement*> movements_of_approach(const std::vector<MappedMovement>& network,
                                                         const std::string& approach,
                                                         const std::set<std::string>& counted) {
    std::vector<const MappedMovement*> out;
    if (is_diagonal(approach)) {
        double target = approach_bearing(approach).value_or(0);
        double best = 45.0;
        for (const auto& m : network) best = std::min(best, net::angle_difference(m.bearing, target));
        for (const auto& m : network)
            if (net::angle_difference(m.bearing, target) <= best + 1e-9 && best < 45.0) out.push_back(&m);
        return out;
    }
    std::vector<const MappedMovement*> unclaimed;
    for (const auto& m : network) {
        if (m.approach != approach) continue;
        out.push_back(&m);
        if (!claimed_by_a_diagonal(m.bearing, approach, counted)) unclaimed.push_back(&m);
    }
    return unclaimed.empty() ? out : unclaimed;
}

// The approach's movements that make `movement`, the main one first: the highest-priority road
// (from, then to), the most lanes, then the turn closest to its ideal angle.
std::vector<Candidate> ranked_candidates(const net::Network& net, const std::vector<const MappedMovement*>& of_approach,
                                         char movement) {
    std::vector<Candidate> candidates;
    for (const MappedMovement* m : of_approach) {
        if (m->movement != movement) continue;
        const net::Edge* from = net.find_edge(m->from_edge);
        const net::Edge* to = net.find_edge(m->to_edge);
        double angle = signed_turn(m->bearing, net.departure_bearing(*to));
        double deviation = net::angle_difference(angle, ideal_angle(movement));
        candidates.push_back({m, from->priority, to->priority, to->lanes.size(), deviation});
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        if (a.from_priority != b.from_priority) return a.from_priority > b.from_priority;
        if (a.to_priority != b.to_priority) return a.to_priority > b.to_priority;
        if (a.to_lanes != b.to_lanes) return a.to_lanes > b.to_lanes;
        return a.deviation < b.deviation;
    });
    return candidates;
}

// Why a count matches no network movement: no road on that side (or one that only leaves: a
// one-way ramp), or no such turn on the approach.
std::string unmatched_reason(const net::Network& net, const sites::SiteJunction& site, const std::string& approach,
                             char movement, const std::vector<const MappedMovement*>& of_approach) {
    if (!of_approach.empty()) {
        std::set<char> has;
        for (const auto* m : of_approach) has.insert(m->movement);
        std::string list;
        for (char c : has) list += std::string(list.empty() ? "" : " ") + c;
        return "the network has no " + turn_word(movement) + " on approach " + approach + " (it has " + list + ")";
    }
    double side = approach_bearing(approach).value_or(0) + 180.0;
    std::string leaving;
    std::vector<std::string> group{site.junction};
    group.insert(group.end(), site.extra_junctions.begin(), site.extra_junctions.end());
    for (const auto& id : group) {
        const net::Junction* j = net.find_junction(id);
        for (const auto& out_id : j->outgoing_edges) {
            const net::Edge* out = net.find_edge(out_id);
            if (!out || !out->allows_passenger() || std::find(group.begin(), group.end(), out->to) != group.end())
                continue;
            if (net::angle_difference(net.departure_bearing(*out), side) < 45.0 && leaving.empty()) leaving = out->id;
        }
    }
    return "no edge enters junction " + site.junction + " travelling " + approach +
           (leaving.empty()
                ? " (no road on that side)"
                : " (the road on that side is one-way away from the junction: edge " + leaving + " only leaves)");
}

// A site whose junction alone has every approach: its extra junctions were left out (a note).
void note_junction_alone(const net::Network& net, const sites::SiteJunction& site,
                         const std::vector<MappedMovement>& network, MovementTable& table) {
    if (site.extra_junctions.empty() || !std::all_of(network.begin(), network.end(), [&](const MappedMovement& m) {
            const net::Edge* from = net.find_edge(m.from_edge);
            return from && from->to == site.junction;
        }))
        return;
    std::string extra;
    for (const auto& j : site.extra_junctions) extra += " " + j;
    table.notes.push_back(site.intersection + ": junction " + site.junction +
                          " alone has every approach, so the nearby junctions" + extra +
                          " were left out of its movements");
}

// Ties one count (approach, movement, total) of a site to the best candidate still free: one
// network movement carries one count (a second count on it, e.g. NB and NE both naming the same
// leg, would be fitted twice). Returns whether it was mapped; otherwise it is unmatched.
bool map_count(std::vector<Candidate> candidates, const std::string& intersection, const std::string& approach,
               char movement, double total, std::set<std::pair<std::string, std::string>>& used, MovementTable& table) {
    auto free = std::find_if(candidates.begin(), candidates.end(), [&](const Candidate& c) {
        return !used.count({c.movement->from_edge, c.movement->to_edge});
    });
    if (free == candidates.end()) {
        const MappedMovement& taken = *candidates.front().movement;
        std::string owner;
        for (const auto& r : table.rows)
            if (r.intersection == intersection && r.from_edge == taken.from_edge && r.to_edge == taken.to_edge)
                owner = r.approach + r.movement;
        table.unmatched.push_back({intersection, approach, movement, total,
                                   "its network movement " + taken.from_edge + " -> " + taken.to_edge +
                                       " already carries the count " + owner});
        return false;
    }
    std::rotate(candidates.begin(), free, free + 1);
    MappedMovement row = *candidates.front().movement;
    row.approach = approach;
    row.observed_total = total;
    if (candidates.size() > 1) {
        std::ostringstream note;
        note << intersection << " " << approach << movement << ": " << candidates.size()
             << " network movements fit; counted on " << row.from_edge << " -> " << row.to_edge
             << " (highest priority, then most lanes, then clearest angle), not";
        for (size_t i = 1; i < candidates.size(); ++i)
            note << " " << candidates[i].movement->from_edge << " -> " << candidates[i].movement->to_edge;
        table.notes.push_back(note.str());
    }
    used.insert({row.from_edge, row.to_edge});
    table.rows.push_back(std::move(row));
    return true;
}

// The counts of one resolved site (totals by approach and movement) mapped into `table`.
void map_site(const net::Network& net, const sites::SiteJunction& site,
              const std::map<std::pair<std::string, char>, double>& by_movement, IntersectionSummary& summary,
              MovementTable& table) {
    const std::string& intersection = site.intersection;
    std::vector<MappedMovement> network = classify_site(net, site);
    note_junction_alone(net, site, network, table);
    std::set<std::pair<std::string, std::string>> used;
    std::set<std::string> counted;
    for (const auto& [key, total] : by_movement) counted.insert(key.first);
    for (const auto& [key, total] : by_movement) {
        const auto& [approach, movement] = key;
        auto of_approach = movements_of_approach(network, approach, counted);
        auto candidates = ranked_candidates(net, of_approach, movement);
        if (candidates.empty()) {
            table.unmatched.push_back({intersection, approach, movement, total,
                                       unmatched_reason(net, site, approach, movement, of_approach)});
            continue;
        }
        if (map_count(std::move(candidates), intersection, approach, movement, total, used, table))
            summary.mapped += total;
    }
    for (const auto& m : network)
        if (!used.count({m.from_edge, m.to_edge}))
            table.uncovered.push_back({intersection, site.junction, m.from_edge, m.to_edge, m.dir});
}

}  // namespace

MovementTable map_movements(const net::Network& net, const counts::Table& counts,
                            const std::vector<sites::SiteJunction>& sites) {
    MovementTable table;
    // Totals per (intersection, approach, movement) over all intervals, in a stable order.
    std::map<std::string, std::map<std::pair<std::string, char>, double>> totals;
    for (const auto& row : counts.rows) totals[row.intersection][{row.approach, row.movement}] += row.count;

    std::map<std::string, const sites::SiteJunction*> site_of;
    for (const auto& site : sites) site_of[site.intersection] = &site;

    for (const auto& [intersection, by_movement] : totals) {
        IntersectionSummary summary;
        summary.intersection = intersection;
        for (const auto& [key, total] : by_movement) summary.counted += total;
        auto found = site_of.find(intersection);
        if (found == site_of.end()) {
            for (const auto& [key, total] : by_movement)
                table.unmatched.push_back(
                    {intersection, key.first, key.second, total, "the count site was not resolved to a junction"});
        } else {
            summary.junction = found->second->junction;
            map_site(net, *found->second, by_movement, summary, table);
        }
        table.summary.push_back(summary);
    }
    return table;
}

std::string to_csv(const MovementTable& table) {
    format::CsvWriter csv(
        {"intersection", "junction", "approach", "movement", "from_edge", "to_edge", "dir", "observed_total"});
    for (const auto& r : table.rows) {
        csv.row({r.intersection, r.junction, r.approach, std::string(1, r.movement), r.from_edge, r.to_edge,
                 std::string(1, r.dir), format::csv_number(r.observed_total, 3)});
    }
    return csv.str();
}

namespace {
// movements.csv's columns (to_csv), in that order; extra columns are ignored.
const std::vector<csv::ColumnSpec>& movement_columns() {
    static const std::vector<csv::ColumnSpec> specs = [] {
        std::vector<csv::ColumnSpec> out;
        for (const char* name :
             {"intersection", "junction", "approach", "movement", "from_edge", "to_edge", "dir", "observed_total"})
            out.push_back({name, {name}});
        return out;
    }();
    return specs;
}

MappedMovement movement_row(const std::vector<std::string>& field, const std::string& file, long line) {
    MappedMovement m;
    m.intersection = field[0];
    m.junction = field[1];
    m.approach = field[2];
    if (!approach_bearing(m.approach))
        throw InputError(file, line, "approach", "expected NB EB SB WB NE NW SE SW, got '" + m.approach + "'");
    const std::string& movement = field[3];
    if (movement.size() != 1 || std::string("LTRU").find(movement[0]) == std::string::npos)
        throw InputError(file, line, "movement", "expected L, T, R or U, got '" + movement + "'");
    m.movement = movement[0];
    m.from_edge = field[4];
    m.to_edge = field[5];
    if (field[6].size() != 1)
        throw InputError(file, line, "dir", "expected one SUMO dir letter, got '" + field[6] + "'");
    m.dir = field[6][0];
    auto value = parse_double(field[7]);
    if (!value || *value < 0)
        throw InputError(file, line, "observed_total", "expected a non-negative number, got '" + field[7] + "'");
    m.observed_total = *value;
    return m;
}
}  // namespace

MovementTable read_csv(const fs::path& path) {
    csv::File csv(path);
    const auto& specs = movement_columns();
    csv::HeaderColumns columns = csv::match_header(csv, specs);
    for (size_t c = 0; c < specs.size(); ++c)
        if (!columns.has(c))
            throw InputError(csv.file(), csv.header_line(), specs[c].canonical,
                             "missing column '" + specs[c].canonical + "' (movements.csv: docs/formats.md section 2)");
    MovementTable table;
    std::vector<std::string> fields, row(specs.size());
    while (csv.next(fields)) {
        for (size_t c = 0; c < specs.size(); ++c) {
            auto at = static_cast<size_t>(columns.index[c]);
            row[c] = at < fields.size() ? fields[at] : "";
        }
        table.rows.push_back(movement_row(row, csv.file(), csv.line()));
    }
    return table;
}

}  // namespace crossroads::movements
