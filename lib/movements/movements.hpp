#pragma once
// Ties every counted (intersection, approach, movement) to a movement (from edge, to edge) of
// the network (formats.md section 2).
#include "counts/counts.hpp"
#include "net/network.hpp"
#include "sites/sites.hpp"

#include <map>
#include <string>
#include <vector>

namespace crossroads::movements {

struct MappedMovement {
    std::string intersection;
    std::string junction;
    std::string approach;  // NB ...
    char movement = 'T';   // L T R U
    std::string from_edge;
    std::string to_edge;
    char dir = 's';  // the SUMO connection dir it matched
    double observed_total = 0;
    // Travel bearing of from_edge as it arrives (degrees from north); how diagonal approaches
    // (NE ...) are matched. Not written to movements.csv (read_csv leaves it 0).
    double bearing = 0;
    counts::MovementKey key() const { return {intersection, approach, movement}; }
};

struct UnmatchedCount {
    std::string intersection;
    std::string approach;
    char movement = 'T';
    double total = 0;
    std::string reason;
};

struct UncoveredMovement {
    std::string intersection;
    std::string junction;
    std::string from_edge;
    std::string to_edge;
    char dir = 's';
};

struct IntersectionSummary {
    std::string intersection;
    std::string junction;
    double counted = 0;  // vehicles in the counts
    double mapped = 0;   // of which tied to a network movement
    double share() const { return counted > 0 ? mapped / counted : 1.0; }
};

struct MovementTable {
    std::vector<MappedMovement> rows;
    std::vector<UnmatchedCount> unmatched;
    std::vector<UncoveredMovement> uncovered;
    std::vector<IntersectionSummary> summary;
    // Choices the mapping made that a user should know about (e.g. which of several network
    // movements with the same approach and turn a count was tied to).
    std::vector<std::string> notes;
    // The first row of a key (site, bound, turn), or null.
    const MappedMovement* find(const counts::MovementKey& key) const;
};

// Every movement of a site as the counts and signal plans name it: for each passenger path from
// an edge entering the site's junction group (junction + extra_junctions) to an edge leaving it,
// (the junction alone when its own legs already have every approach bound the group has: the
// extra junctions are then driveways, not the other half of a divided road),
// the approach bound of the entering edge (NB/EB/SB/WB, by net::assign_axes over the group's
// legs) and the turn. A path through one junction takes its turn from the connection's dir; a
// path through several (divided roads) from the angle between arrival and departure bearings
// (|a| < 45 deg T, 45..150 R or L, >= 150 U), and then `dir` is the lower-case letter of that
// turn. observed_total is 0. Several movements may share (approach, turn); map_movements picks
// one. Throws InputError when a junction of the site is not in the network.
std::vector<MappedMovement> classify_site(const net::Network& net, const sites::SiteJunction& site);

// Maps the counts of every site to network movements (classify_site) by approach bound and
// turn: a diagonal approach (NE ...) takes the leg whose bearing is nearest its direction, within
// 45 degrees. Of several fitting movements the highest-priority road wins (from edge, then to
// edge), then the most lanes, then the turn nearest its ideal angle; a note says so. One network
// movement carries one count. A count that matches nothing goes to `unmatched` with the reason
// (no road on that side, a one-way leg that only leaves, no such turn, a site not resolved);
// network movements no count uses go to `uncovered`; `summary` has one entry per counted site.
MovementTable map_movements(const net::Network& net, const counts::Table& counts,
                            const std::vector<sites::SiteJunction>& sites);

// movements.csv: intersection,junction,approach,movement,from_edge,to_edge,dir,observed_total
std::string to_csv(const MovementTable& table);
// Reads a movements.csv written by to_csv (used by geh-report, mix and eval on a scenario).
MovementTable read_csv(const std::filesystem::path& path);

}  // namespace crossroads::movements
