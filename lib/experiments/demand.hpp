#pragma once
// A pack as the experiments see it: its controlled junctions, their names and the demand each
// one carries (the axis of the congestion map, paper Figure 13).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace crossroads::experiments {

struct PackJunction {
    std::string id;                    // SUMO junction id (results.csv "intersection")
    std::string label;                 // the count site's name (movements.csv), else the id
    std::optional<double> demand_vph;  // vehicles counted entering it per hour, when the pack has counts
};

struct PackInfo {
    std::filesystem::path dir;
    std::string name;                     // the folder name
    std::vector<PackJunction> junctions;  // the controlled ones, in eval's order
    // The junction the congestion map is drawn for: the one with the largest counted demand
    // (the first controlled one without counts).
    size_t reference = 0;
    const PackJunction& reference_junction() const { return junctions[reference]; }
    // Demand at a demand scale, veh/h at the reference junction (nullopt without counts).
    std::optional<double> demand_at(double scale) const;
    const PackJunction* find(const std::string& id) const;
};

// Reads the pack: the controlled junctions eval would control (`junctions` as --junctions), and
// from its counts.csv and movements.csv (when present) each junction's counted entering flow
// over the first `window_seconds` of the pack's period (what a run of that length simulates).
PackInfo read_pack(const std::filesystem::path& dir, const std::string& junctions, double window_seconds);

// The counted flow of each intersection (site) over [begin, begin + window) where begin is the
// first interval of the table, veh/h; intervals that overlap the window in part count in part.
std::map<std::string, double> counted_flow_vph(const std::filesystem::path& counts_csv, double window_seconds);

}  // namespace crossroads::experiments
