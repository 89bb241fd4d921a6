#pragma once
// `reconstruct`: from a map and turning-movement counts to a scenario directory (formats.md
// section 3). run() is a sequence of stages, each a function here so it can be tested alone and
// so later stages (demand, calibration, signals) slot in with small edits:
//   load inputs -> build net -> load net -> resolve sites -> map movements -> [demand] -> write.
#include "calib/drivers.hpp"
#include "core/scenario.hpp"
#include "counts/counts.hpp"
#include "demand/demand.hpp"
#include "mapbuild/mapbuild.hpp"
#include "movements/movements.hpp"
#include "net/network.hpp"
#include "signals/counted.hpp"
#include "signals/lanes.hpp"
#include "signals/resplit.hpp"
#include "signals/right_of_way.hpp"
#include "sites/sites.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace crossroads::reconstruct {

// Everything the command line says, and nothing else: a plain struct the later stages add
// their fields to.
struct ReconstructConfig {
    std::filesystem::path map;              // --map: .osm/.osm.xml, .geojson/.gpkg/.shp, or .net.xml
    std::filesystem::path net_file;         // -n/--net-file: an existing SUMO network (instead of --map)
    counts::Sources counts;                 // --counts: files and directories of counts, any layout (one path converts)
    std::optional<std::string> count_date;  // --date: the day to read from counts of several days
    std::optional<std::string> vehicle_class;  // --vehicle-class: the one class to read (counts::ReadOptions)
    std::filesystem::path sites;               // --sites (optional)
    std::filesystem::path out;                 // --out: the scenario directory
    std::optional<double> begin;               // -b/--begin, seconds since midnight
    std::optional<double> end;                 // -e/--end
    // --warmup S: demand is also fitted and written for the S seconds before --begin, so the
    // network is loaded when the compared period starts (counts.csv keeps only the period).
    double warmup = 0;
    double snap_radius = 30.0;                    // --snap-radius, metres
    std::vector<std::string> netconvert_options;  // --netconvert-option ... and after `--`
    // stage options: demand (lib/demand), calibration (lib/calib), signals (lib/signals)
    demand::DemandOptions
        demand;  // --router, --endpoints, --main-road, --departures, --seed, ... (begin/end from above)
    std::filesystem::path signals;  // --signals: UTDF signal timing (Synchro CSV, or a directory of its files)
    // --keep-map-lanes: do not widen approaches to the timing's stop-bar lanes (signals::plan_stop_bar_lanes),
    // nor add the turn lanes the counted flows warrant (signals::timing_from_counts) without --signals
    bool keep_map_lanes = false;
    // --keep-net-programs: without --signals, keep the net's programs (netconvert's, or a net's
    // NEMA ones as written) instead of programs timed for the counted flows (signals/counted.hpp)
    bool keep_net_programs = false;
    // --keep-map-control: keep the map's control. Without --signals, a counted junction the map
    // does not signalise stays so even when its counted flows exceed what a two-way stop carries
    // (signals/warrant.hpp); and the main road keeps the map's right of way at uncounted
    // junctions where it yields to a side street (signals/right_of_way.hpp).
    bool keep_map_control = false;
    // --resplit: re-time each timed site's splits for its counted flows in the period (signals::resplit)
    bool resplit = false;
    // --saturation-flow: calibrate the drivers' sigma to this queue discharge rate (veh/h per
    // lane, calib::calibrate_sigma). Not given: the timing file's IdealFlow when --signals gives
    // one, else SUMO's default drivers; 0: SUMO's default drivers.
    std::optional<double> saturation_flow;
    // calibration (lib/calib): --calibrate K rounds of simulate/compare/correct after the write
    // stage; --crop-corridor crops the net to the counted corridor before the demand.
    int calibrate_rounds = 0;
    bool crop_corridor = false;
};

// Checks the combination of options (exactly one of map and net_file, counts and out given) and
// the documented range of each number (docs/option-ranges.md). Throws UsageError.
void validate(const ReconstructConfig& config);

// The map as given: the net source (map or net_file).
std::filesystem::path map_source(const ReconstructConfig& config);

struct Inputs {
    counts::Table counts;
    sites::SitesFile sites;  // empty (no source) without --sites
};

// Stage: read the counts (for the period begin..end) and the sites file. Cheap, and run before
// the network is built so that a bad input fails in milliseconds, not after netconvert.
Inputs load_inputs(const ReconstructConfig& config);

// Stage: build (or copy) the network into `out_net`.
mapbuild::BuildResult prepare_network(const ReconstructConfig& config, const std::filesystem::path& out_net);

// Stage: tie every counted intersection to a junction.
std::vector<sites::SiteJunction> resolve_sites(const net::Network& net, const Inputs& inputs,
                                               const ReconstructConfig& config);

// What run() produced, for tests and for the later stages.
struct Result {
    ScenarioPaths paths;
    movements::MovementTable movements;
    std::vector<sites::SiteJunction> sites;
    std::vector<std::string> warnings;
    demand::DemandFigures demand;                     // the demand stage's figures (fit.json has the details)
    std::vector<signals::WidenedApproach> widened;    // approaches given the timing's stop-bar lanes
    std::optional<calib::DriverCalibration> drivers;  // when the drivers were calibrated
    std::vector<std::string> resplit_notes;           // --resplit: per intersection, old -> new greens
    // Without --signals: the timing made from the counted flows (signals::timing_from_counts),
    // and the lanes its warrants added.
    std::vector<signals::CountedSite> counted_timing;
    // Junctions made traffic lights (unsignalised in the map), with why: the timing file times
    // them, or their counted flows exceed a two-way stop's capacity.
    std::map<std::string, std::string> made_lights;
    // Uncounted junctions where the map made the main road yield to a side street, and the edge
    // priorities that gave it the right of way.
    signals::RightOfWayPlan right_of_way;
};

// What reconstruct.json adds per intersection beyond the mapping: by site id.
using SiteRecords = std::map<std::string, nlohmann::json>;
// The record of a counts-timed site: cycle (Webster's figures), phases, lanes added.
nlohmann::json counted_site_json(const signals::CountedSite& site);

// reconstruct.json: per intersection the junction, share mapped, unmatched counts with why,
// uncovered network movements, approaches widened to the timing's lanes; the uncounted
// junctions where the main road was given the right of way; plus the warnings.
nlohmann::json reconstruct_log(const movements::MovementTable& table, const std::vector<sites::SiteJunction>& sites,
                               const counts::Table& counts, const std::vector<std::string>& warnings,
                               const std::vector<signals::WidenedApproach>& widened = {},
                               const SiteRecords& records = {}, const signals::RightOfWayPlan& right_of_way = {});

// The counted flows of every site in the period, for the counts-timed programs.
signals::SiteVolumes site_volumes(const counts::Table& period, const std::vector<sites::SiteJunction>& sites);

// The counts of the compared period: without the warm-up's intervals.
counts::Table period_counts(const counts::Table& counts, const ReconstructConfig& config);

// The counted flow (veh/h over the intervals read) of each approach and movement of one site,
// keyed as the timing's lane group columns ("NBL").
signals::GroupVolumes counted_flows(const counts::Table& counts, const std::string& intersection);

// manifest.json: inputs with sha256 (the counts with the layout each file was read as), SUMO
// version, options.
nlohmann::json manifest(const ReconstructConfig& config, const mapbuild::BuildResult& build,
                        const counts::Table& counts);

// The mapping summary for stderr: one line per intersection (id, junction, mapped share,
// unmatched volume).
std::string summary_text(const movements::MovementTable& table);

// The whole command. Writes config.out through a staging directory renamed when complete, so a
// failure leaves no directory behind. Throws crossroads::Error (InputError, UsageError, ToolError).
Result run(const ReconstructConfig& config);

}  // namespace crossroads::reconstruct
