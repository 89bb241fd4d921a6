#pragma once
// Cropping a network to the counted corridor, a stage reconstruct can run before the demand
// (LESSONS.md of the Chattanooga data: on the full OSM build routes start on short links and
// parking aisles, vehicles cannot be inserted into the queues and the net gridlocks).
//
// Kept: every counted movement's edges; the shortest path between each ordered pair of counted
// junctions that passes no other counted junction and is at most `max_link_length` long (the
// main road between consecutive sites, both directions); each side street and ramp followed
// from its counted edge to its first junction (through nodes that only continue the road, at
// most `max_side_length`); and at every uncounted junction on those links the first edge of each
// other leg, as an entry/exit stub (a driveway where the field has one, so the demand can absorb
// counts that disagree between neighbouring sites). An entry or exit shorter than
// `min_entry_length` is followed on straight through further junctions, so vehicles have room
// to be inserted behind a queue. Only edges passenger cars may use are kept.
// netconvert keeps edge and junction ids, so movements.csv stays valid on the cropped net.
#include "movements/movements.hpp"
#include "net/network.hpp"

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace crossroads::crop {

struct CropOptions {
    double max_link_length = 800;  // m, between two counted junctions
    double max_side_length = 400;  // m, a side street followed upstream/downstream
    // m: an entry or exit shorter than this is followed on, straight through further junctions.
    // Measured on Chattanooga: a 14 m entry edge west of the first signal could insert only
    // about half of its 890 veh/h, because the signal's queue covers the insertion point.
    double min_entry_length = 250;
    bool stubs = true;  // entry/exit stubs at uncounted junctions on the links
};

struct CropResult {
    std::set<std::string> kept;   // edge ids
    std::set<std::string> stubs;  // of which entry/exit stubs
    size_t links = 0;             // site-to-site paths found
};

// Which edges to keep (no files written).
CropResult corridor_edges(const net::Network& net, const movements::MovementTable& movements,
                          const CropOptions& options = {});

// Writes the cropped network to `out_net` with netconvert (--keep-edges.input-file).
CropResult crop_to_corridor(const net::Network& net, const movements::MovementTable& movements,
                            const std::filesystem::path& out_net, const CropOptions& options = {});

}  // namespace crossroads::crop
