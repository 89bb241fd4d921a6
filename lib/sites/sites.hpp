#pragma once
// Where the count sites are in the network (formats.md section 1, "Sites"): the optional
// `--sites FILE` and the resolver that turns every counted intersection into a junction.
#include "counts/counts.hpp"
#include "net/network.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace crossroads::sites {

// Where a count site is in the network: what resolve() makes of it.
struct SiteJunction {
    std::string intersection;
    std::string junction;  // SUMO junction id (possibly a cluster)
    // Further junctions that belong to the same intersection (e.g. the two nodes of a divided
    // road crossing that netconvert did not join); empty for a plain junction.
    std::vector<std::string> extra_junctions;
    // The intersection's id in a signal timing file (e.g. Synchro INTID), from the sites file's
    // optional `signal_id` column; empty when not given.
    std::string signal_id;
};

// One row of a sites file. Exactly one way of locating it is used, in this order: `junction`,
// `osm_node`, `lat`+`lon`.
struct Site {
    std::string intersection;
    std::string junction;       // a SUMO junction id
    std::string osm_node;       // an OSM node id (may sit inside a joined cluster)
    std::optional<double> lat;  // WGS 84 degrees
    std::optional<double> lon;
    std::string signal_id;  // optional: the intersection's id in a signal timing file (Synchro INTID)
    std::string name;       // optional, for messages
    long line = 0;
    std::string field;  // the column that locates it as written in the header, for messages
};

struct SitesFile {
    std::string source;  // the file read; empty when there is no sites file
    std::vector<Site> sites;
    const Site* find(const std::string& intersection) const;
};

// Reads `intersection,junction` or `intersection,osm_node` or `intersection,lat,lon` (columns may
// be mixed per row; optional `signal_id` and `name`). Accepted header aliases: intersection_id,
// site, site_id; junction_id, sumo_junction; osm_node_id, node; latitude; lng, longitude; intid,
// synchro_intid; intersection_name. Throws InputError (file, line, column) for a missing or
// misspelt column, a row that locates nothing, half a position, bad coordinates, a repeated site.
SitesFile read_sites(const std::filesystem::path& path);

struct ResolveOptions {
    double snap_radius = 30.0;   // metres: a lat/lon site snaps to a junction at most this far
    double tie_tolerance = 0.5;  // metres: two junctions closer in distance than this are a tie
};

// Every intersection of the counts, in the counts' order (sorted ids), tied to a junction:
// - with a sites row: by its junction id (a cluster member's id also finds the cluster), OSM node
//   id (Network::find_junction_by_original_id) or lat/lon (project_to_network, then the nearest
//   non-internal junction within snap_radius);
// - without one: the intersection id itself when it is a junction id or an OSM node id, else the
//   counts' own lat/lon columns, else an InputError that says to pass --sites.
// A lat/lon with no junction within the radius, or with two junctions at the same distance (within
// tie_tolerance) that are not one intersection (see extra_junctions), is an InputError naming the
// sites file (or the counts file), line and field.
//
// extra_junctions (the rule): OSM often draws one intersection as several nodes, e.g. a divided
// road crossing, that netconvert did not join. The site's junction J gets as extra junctions every
// other junction K that is not internal and not a dead end, lies within snap_radius of J, and is
// linked to J by a normal edge (J->K or K->J) shorter than snap_radius, and so on transitively
// from K (each one within snap_radius of J). A tie between J and such a K is no ambiguity: the
// junction with more incoming edges is the site's junction (then the smaller id), the others extra.
std::vector<SiteJunction> resolve(const net::Network& net, const SitesFile& sites, const counts::Table& counts,
                                  const ResolveOptions& options = {});

// The extra_junctions rule above on its own.
std::vector<std::string> extra_junctions(const net::Network& net, const std::string& junction, double radius);

}  // namespace crossroads::sites
