#include "sites/sites.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"
#include "counts/fields.hpp"
#include "csv/reader.hpp"
#include "format/csv.hpp"
#include "geom/projection.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace crossroads::sites {
namespace fs = std::filesystem;

namespace {

enum Column { c_intersection, c_junction, c_osm_node, c_lat, c_lon, c_signal, c_name, c_columns };

const std::vector<csv::ColumnSpec>& column_specs() {
    static const std::vector<csv::ColumnSpec> specs{
        {"intersection", {"intersection", "intersection_id", "site", "site_id"}},
        {"junction", {"junction", "junction_id", "sumo_junction", "sumo_junction_id"}},
        {"osm_node", {"osm_node", "osm_node_id", "node", "node_id"}},
        {"lat", {"lat", "latitude"}},
        {"lon", {"lon", "lng", "longitude"}},
        {"signal_id", {"signal_id", "intid", "synchro_intid"}},
        {"name", {"name", "intersection_name"}},
    };
    return specs;
}

std::string fmt(double value, int decimals) {
    return format::csv_number(value, decimals);
}

std::string place(const net::Network& net) {
    return "the network " + net.path().string();
}

}  // namespace

const Site* SitesFile::find(const std::string& intersection) const {
    for (const auto& s : sites)
        if (s.intersection == intersection) return &s;
    return nullptr;
}

namespace {

// The header must name an intersection column and a way to locate it; a misspelt column name is
// an error when the column it resembles is absent (else the file's locator or signal id would be
// silently ignored); other extra columns are ignored.
void check_sites_header(const csv::File& csv, const csv::HeaderColumns& columns) {
    const std::string& file = csv.file();
    const std::vector<int>& index = columns.index;
    std::vector<std::string> unknown;
    for (size_t i : columns.unknown) unknown.push_back(csv.header()[i]);
    auto has = [&](Column c) { return index[c] >= 0; };
    // Where the file still locates its sites, only near-certain misspellings count (one edit, two
    // for long names), so that e.g. a "notes" column is not taken for "node".
    bool locates = has(c_intersection) && (has(c_junction) || has(c_osm_node) || (has(c_lat) && has(c_lon)));
    for (const auto& u : unknown)
        for (int c = 0; c < c_columns; ++c) {
            if (has(static_cast<Column>(c))) continue;
            const auto& spec = column_specs()[static_cast<size_t>(c)];
            std::string near = counts::closest_name(u, spec.names);
            if (near.empty() || (locates && counts::edit_distance(u, near) > (near.size() > 8 ? 2u : 1u))) continue;
            throw InputError(file, csv.header_line(), spec.canonical,
                             "unknown column '" + u + "': did you mean '" + near +
                                 "'? (a sites file has "
                                 "intersection and junction, or osm_node, or lat and lon; optional signal_id, name)");
        }
    if (!has(c_intersection))
        throw InputError(
            file, csv.header_line(), "intersection",
            "missing column 'intersection' (accepted names: intersection, intersection_id, site, site_id)");
    if (has(c_lat) != has(c_lon))
        throw InputError(file, csv.header_line(), has(c_lat) ? "lon" : "lat",
                         "positions need both a lat and a lon column");
    if (!has(c_junction) && !has(c_osm_node) && !has(c_lat))
        throw InputError(file, csv.header_line(), "junction",
                         "missing a locating column: give junction (a SUMO junction id), osm_node (an OSM node id) or "
                         "lat and lon (WGS 84)");
}

}  // namespace

SitesFile read_sites(const fs::path& path) {
    csv::File csv(path);
    const std::string& file = csv.file();
    csv::HeaderColumns columns = csv::match_header(csv, column_specs());
    const std::vector<int>& index = columns.index;
    auto has = [&](Column c) { return index[c] >= 0; };
    check_sites_header(csv, columns);

    SitesFile out;
    out.source = file;
    std::map<std::string, long> seen;
    std::vector<std::string> fields;
    auto get = [&](Column c) -> std::string {
        int i = index[c];
        return i >= 0 && static_cast<size_t>(i) < fields.size() ? fields[static_cast<size_t>(i)] : std::string();
    };
    auto name_of = [&](Column c) { return csv.header()[static_cast<size_t>(index[c])]; };
    while (csv.next(fields)) {
        long line = csv.line();
        if (fields.size() != csv.header().size())
            throw InputError(file, line, "",
                             "the row has " + std::to_string(fields.size()) + " fields, the header " +
                                 std::to_string(csv.header().size()));
        Site site;
        site.line = line;
        site.intersection = get(c_intersection);
        if (site.intersection.empty()) throw InputError(file, line, name_of(c_intersection), "empty intersection id");
        auto [it, inserted] = seen.emplace(site.intersection, line);
        if (!inserted)
            throw InputError(file, line, name_of(c_intersection),
                             "intersection '" + site.intersection + "' is listed twice (also on line " +
                                 std::to_string(it->second) + ")");
        site.signal_id = get(c_signal);
        site.name = get(c_name);
        if (!get(c_junction).empty()) {
            site.junction = get(c_junction);
            site.field = name_of(c_junction);
        } else if (!get(c_osm_node).empty()) {
            site.osm_node = get(c_osm_node);
            site.field = name_of(c_osm_node);
        } else if (has(c_lat) && (!get(c_lat).empty() || !get(c_lon).empty())) {
            double lat = counts::parse_degrees(file, line, name_of(c_lat), get(c_lat), 90);
            double lon = counts::parse_degrees(file, line, name_of(c_lon), get(c_lon), 180);
            site.lat = lat;
            site.lon = lon;
            site.field = name_of(c_lat);
        } else {
            Column first = has(c_junction) ? c_junction : has(c_osm_node) ? c_osm_node : c_lat;
            throw InputError(file, line, name_of(first),
                             "intersection '" + site.intersection + "' has no junction, osm_node or lat/lon");
        }
        out.sites.push_back(std::move(site));
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// Resolution

namespace {

double distance(const net::Point& a, const net::Point& b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

bool can_be_site(const net::Junction& j) {
    return !j.is_internal();
}

// Where an error about a site goes: its sites row, or the counts file.
struct Origin {
    std::string file;
    long line = 0;
    std::string field;
};

const net::Junction* by_id(const net::Network& net, const std::string& id) {
    const net::Junction* j = net.find_junction(id);
    if (j && can_be_site(*j)) return j;
    return net.find_junction_by_original_id(id);
}

// The first counts line of a site, so that errors about it point into the counts file.
long first_line(const counts::Table& counts, const std::string& id) {
    long line = 0;
    for (const auto& r : counts.rows)
        if (r.intersection == id && (line == 0 || r.line < line)) line = r.line;
    return line;
}

size_t incoming_count(const net::Junction& j) {
    return j.incoming_edges.size();
}

std::string snap(const net::Network& net, const geom::Projector& projector, double lat, double lon,
                 const Origin& origin, const ResolveOptions& options) {
    net::Point p = projector.to_network(lat, lon);
    std::vector<std::pair<double, const net::Junction*>> near;
    const net::Junction* nearest = nullptr;
    double nearest_distance = 1e300;
    for (const auto& j : net.junctions()) {
        if (!can_be_site(j)) continue;
        double d = distance(p, j.position);
        // Equal distances (to a millimetre) name the smaller id, so messages do not depend on file order.
        if (d < nearest_distance - 1e-3 || (d < nearest_distance + 1e-3 && nearest && j.id < nearest->id)) {
            nearest_distance = d;
            nearest = &j;
        }
        if (d <= options.snap_radius) near.push_back({d, &j});
    }
    std::string where =
        "lat " + fmt(lat, 7) + ", lon " + fmt(lon, 7) + " (network x " + fmt(p.x, 1) + ", y " + fmt(p.y, 1) + ")";
    if (near.empty())
        throw InputError(
            origin.file, origin.line, origin.field,
            "no junction within " + fmt(options.snap_radius, 1) + " m of " + where +
                (nearest ? "; the nearest is '" + nearest->id + "' at " + fmt(nearest_distance, 1) + " m" : "") +
                " in " + place(net));
    std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) {
        return a.first < b.first || (a.first == b.first && a.second->id < b.second->id);
    });
    std::vector<const net::Junction*> tied;
    for (const auto& [d, j] : near)
        if (d - near.front().first < options.tie_tolerance) tied.push_back(j);
    if (tied.size() == 1) return tied.front()->id;
    // Ties inside one intersection (the nodes of a divided road crossing) are no ambiguity.
    std::vector<std::string> group = extra_junctions(net, tied.front()->id, options.snap_radius);
    group.push_back(tied.front()->id);
    for (const auto* j : tied) {
        if (std::find(group.begin(), group.end(), j->id) == group.end()) {
            double d0 = distance(p, tied.front()->position), d1 = distance(p, j->position);
            throw InputError(origin.file, origin.line, origin.field,
                             "ambiguous: " + where + " is equally near junctions '" + tied.front()->id + "' (" +
                                 fmt(d0, 1) + " m) and '" + j->id + "' (" + fmt(d1, 1) + " m) in " + place(net) +
                                 "; name the junction or the OSM node instead");
        }
    }
    const net::Junction* best = tied.front();
    for (const auto* j : tied)
        if (incoming_count(*j) > incoming_count(*best) ||
            (incoming_count(*j) == incoming_count(*best) && j->id < best->id))
            best = j;
    return best->id;
}

}  // namespace

std::vector<std::string> extra_junctions(const net::Network& net, const std::string& junction, double radius) {
    std::vector<std::string> out;
    const net::Junction* root = net.find_junction(junction);
    if (!root) return out;
    std::set<std::string> visited{root->id};
    std::vector<const net::Junction*> frontier{root};
    while (!frontier.empty()) {
        const net::Junction* x = frontier.back();
        frontier.pop_back();
        std::vector<std::string> edges = x->incoming_edges;
        edges.insert(edges.end(), x->outgoing_edges.begin(), x->outgoing_edges.end());
        for (const auto& id : edges) {
            const net::Edge* e = net.find_edge(id);
            if (!e || e->function != net::EdgeFunction::normal || e->length() >= radius) continue;
            const std::string& other_id = e->from == x->id ? e->to : e->from;
            const net::Junction* k = net.find_junction(other_id);
            if (!k || k->is_internal() || k->type == "dead_end" || visited.count(k->id)) continue;
            if (distance(k->position, root->position) > radius) continue;
            visited.insert(k->id);
            out.push_back(k->id);
            frontier.push_back(k);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<SiteJunction> resolve(const net::Network& net, const SitesFile& sites, const counts::Table& counts,
                                  const ResolveOptions& options) {
    std::unique_ptr<geom::Projector> projector;
    auto projector_for = [&](const Origin& origin) -> const geom::Projector& {
        if (!projector) {
            if (!net.location().georeferenced())
                throw InputError(origin.file, origin.line, origin.field,
                                 place(net) + " has no projection (<location projParameter=\"" +
                                     net.location().proj_parameter +
                                     "\">), so a lat/lon position cannot be placed in it; name the junction "
                                     "(column junction) or the OSM node (column osm_node) instead");
            projector = std::make_unique<geom::Projector>(net);
        }
        return *projector;
    };

    std::vector<SiteJunction> out;
    std::map<std::string, std::string> taken;  // junction -> intersection
    for (const auto& id : counts.intersections()) {
        SiteJunction sj;
        sj.intersection = id;
        const Site* site = sites.find(id);
        if (site) {
            Origin origin{sites.source, site->line, site->field};
            sj.signal_id = site->signal_id;
            if (!site->junction.empty() || !site->osm_node.empty()) {
                const std::string& key = site->junction.empty() ? site->osm_node : site->junction;
                const net::Junction* j =
                    site->junction.empty() ? net.find_junction_by_original_id(key) : by_id(net, key);
                if (!j)
                    throw InputError(
                        origin.file, origin.line, origin.field,
                        std::string(site->junction.empty() ? "OSM node '" : "junction '") + key +
                            "' is not a junction of " + place(net) +
                            (site->junction.empty() ? " (netconvert keeps only the nodes where roads meet or end)"
                                                    : ""));
                sj.junction = j->id;
            } else {
                sj.junction = snap(net, projector_for(origin), *site->lat, *site->lon, origin, options);
            }
        } else if (const net::Junction* j = by_id(net, id)) {
            sj.junction = j->id;
        } else if (auto pos = counts.positions.find(id); pos != counts.positions.end()) {
            Origin origin{counts.file_of(id), first_line(counts, id), "lat"};
            sj.junction = snap(net, projector_for(origin), pos->second.first, pos->second.second, origin, options);
        } else if (!sites.source.empty()) {
            std::vector<std::string> listed;
            for (const auto& s : sites.sites) listed.push_back(s.intersection);
            std::string near = counts::closest_name(id, listed);
            throw InputError(sites.source, 0, "intersection",
                             "no row for the counted intersection '" + id +
                                 "', and it is neither a junction nor an "
                                 "OSM node id of " +
                                 place(net) + (near.empty() ? "" : " (the file has '" + near + "')"));
        } else {
            throw InputError(counts.file_of(id), first_line(counts, id), "intersection",
                             "count site '" + id + "' is neither a junction id nor an OSM node id of " + place(net) +
                                 " and the counts have no lat/lon columns; pass --sites FILE to say where it is "
                                 "(intersection,junction or intersection,osm_node or intersection,lat,lon)");
        }
        auto [it, inserted] = taken.emplace(sj.junction, id);
        if (!inserted) {
            const Site* other = sites.find(it->second);
            throw InputError(
                site ? sites.source : counts.file_of(id), site ? site->line : 0, site ? site->field : "intersection",
                "intersections '" + it->second + "'" + (other ? " (line " + std::to_string(other->line) + ")" : "") +
                    " and '" + id + "' both resolve to junction '" + sj.junction + "'");
        }
        sj.extra_junctions = extra_junctions(net, sj.junction, options.snap_radius);
        out.push_back(std::move(sj));
    }
    return out;
}

}  // namespace crossroads::sites
