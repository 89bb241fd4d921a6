// reconstruct: a map and turning-movement counts in, a scenario directory out (README
// "### reconstruct"). Only option parsing and exit codes here; the work is reconstruct::run.
#include "reconstruct/reconstruct.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <map>

using namespace crossroads;

namespace {

// -b/--begin and -e/--end: a time of day (HH:MM, HH:MM:SS, 24:00) or seconds.
double time_option(const std::string& name, const std::string& text) {
    auto seconds = parse_time_of_day(text);
    if (!seconds) throw UsageError(name + ": expected a time of day (HH:MM, HH:MM:SS) or seconds, got '" + text + "'");
    return *seconds;
}

}  // namespace

int main(int argc, char** argv) {
    crossroads::handle_interrupts();  // first, before any thread exists
    CLI::App app{"Builds a SUMO scenario from a map and turning-movement counts."};
    reconstruct::ReconstructConfig config;
    std::string begin, end;
    std::vector<std::string> extra_netconvert;

    auto* input = app.add_option_group("Input");
    input->add_option("--map", config.map,
                      "map: OpenStreetMap .osm/.osm.xml, road centre lines .geojson/.gpkg/.shp, or a .net.xml");
    input->add_option("-n,--net-file,--net", config.net_file, "an existing SUMO network, used as it is");
    std::vector<std::string> counts_paths;
    input
        ->add_option("--counts", counts_paths,
                     "turning-movement counts: files or directories (repeatable; each file's layout from its "
                     "contents: long or wide CSV, GRIDSMART .xls, Miovision TMC CSV)")
        ->required();
    input->add_option("--date", config.count_date,
                      "the day to read from counts that cover several (as written in the file's date column)");
    input->add_option("--vehicle-class", config.vehicle_class,
                      "read only this vehicle class from counts that give one (e.g. Car); default: every vehicle "
                      "class, without totals and road users that are not vehicles");
    input->add_option("--sites", config.sites, "where the count sites are: intersection,junction | osm_node | lat,lon");
    input->add_option("--signals", config.signals,
                      "signal timing (Synchro UTDF CSV, or a directory with Lanes.csv, Phases.csv, Timing.csv): "
                      "writes tls.add.xml and widens approaches to its stop-bar lanes ([Lanes])");
    input->add_flag("--resplit", config.resplit,
                    "with --signals: re-time each site's splits for its counted flows in the period (cycle, phase "
                    "order, minimum greens and clearances kept)");
    input->add_option("--saturation-flow", config.saturation_flow,
                      "calibrate the drivers (SUMO's sigma) to this queue discharge rate, veh/h per lane; 0 keeps "
                      "SUMO's default drivers (default: the timing file's IdealFlow with --signals, else 0)");
    input->add_flag("--keep-map-lanes", config.keep_map_lanes,
                    "keep the map's lanes (do not widen approaches to the timing's stop-bar lanes, nor add the "
                    "turn lanes the counted flows warrant without --signals)");
    input->add_flag("--keep-map-control", config.keep_map_control,
                    "without --signals: leave a counted junction the map does not signalise as it is, even when "
                    "its counted flows exceed what a two-way stop carries (HCM capacity; default: make it a light)");
    input->add_flag("--keep-net-programs", config.keep_net_programs,
                    "without --signals: keep the network's own signal programs (netconvert's guesses, or a net's "
                    "NEMA programs as written) instead of programs timed for the counted flows");
    auto* output = app.add_option_group("Output");
    output->add_option("--out", config.out, "the scenario directory to write")->required();
    auto* time = app.add_option_group("Time");
    time->add_option("-b,--begin", begin, "first time of day to use (HH:MM)");
    time->add_option("-e,--end", end, "end of the period to use (HH:MM, 24:00)");
    time->add_option("--warmup", config.warmup,
                     "seconds before --begin whose counts drive a warm-up demand, so the network is loaded when the "
                     "period starts (counts.csv and the GEH report keep the period)")
        ->capture_default_str();
    auto* processing = app.add_option_group("Processing");
    processing->add_option("--snap-radius", config.snap_radius, "metres: a lat/lon site snaps to a junction this near")
        ->capture_default_str();
    processing
        ->add_option("--netconvert-option", config.netconvert_options,
                     "an extra netconvert argument (repeatable; also everything after --)")
        ->allow_extra_args(false);
    app.add_option("netconvert", extra_netconvert, "after --: extra netconvert arguments");
    // demand (lib/demand)
    auto* demand_group = app.add_option_group("Demand");
    std::map<std::string, demand::Router> routers{{"fit", demand::Router::fit}, {"jtr", demand::Router::jtr}};
    std::map<std::string, demand::Endpoints> endpoints{{"paper", demand::Endpoints::paper},
                                                       {"boundary", demand::Endpoints::boundary}};
    std::map<std::string, demand::Departures> departures{{"uniform", demand::Departures::uniform},
                                                         {"poisson", demand::Departures::poisson}};
    demand_group
        ->add_option("--router", config.demand.router, "fit (the de-duplicated route fit) or jtr (jtrrouter baseline)")
        ->transform(CLI::CheckedTransformer(routers, CLI::ignore_case))
        ->default_str("fit");
    demand_group
        ->add_option("--endpoints", config.demand.candidates.endpoints,
                     "paper (main road from end to end, side streets from the upstream to the downstream "
                     "intersection) or boundary (every route to the network's fringe)")
        ->transform(CLI::CheckedTransformer(endpoints, CLI::ignore_case))
        ->default_str("paper");
    demand_group->add_option("--main-road", config.demand.candidates.main_road,
                             "name of the main road (part of the edge names); default: found from the counted chain");
    demand_group
        ->add_option("--departures", config.demand.departures, "uniform or poisson departures inside each interval")
        ->transform(CLI::CheckedTransformer(departures, CLI::ignore_case))
        ->default_str("uniform");
    demand_group->add_option("--seed", config.demand.seed, "random seed (departures, jtrrouter)")
        ->capture_default_str();
    demand_group->add_flag("--driveway-left-turns", config.demand.candidates.driveway_left_turns,
                           "let routes turn left out of and into uncounted junctions (driveways); by default they "
                           "enter and leave there by right turns only");
    demand_group->add_flag("--travel-time-shift", config.demand.travel_time_shift,
                           "match a downstream count with vehicles that entered earlier by the free-flow travel time");
    demand_group
        ->add_option("--fit-penalty", config.demand.fit.penalty,
                     "price per vehicle in the fit (breaks ties towards fewer, longer trips)")
        ->capture_default_str();
    // calibration (lib/calib)
    auto* calibration_group = app.add_option_group("Calibration");
    calibration_group->add_option("--calibrate", config.calibrate_rounds,
                                  "up to K rounds of simulate, compare with the counts (GEH), correct the route flows");
    calibration_group->add_flag(
        "--crop-corridor", config.crop_corridor,
        "crop the net to the counted corridor (main road, side streets to their first junction, "
        "driveway stubs) before the demand");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? 0 : static_cast<int>(ExitCode::usage);
    }
    try {
        config.counts.paths.assign(counts_paths.begin(), counts_paths.end());
        config.netconvert_options.insert(config.netconvert_options.end(), extra_netconvert.begin(),
                                         extra_netconvert.end());
        if (!begin.empty()) config.begin = time_option("-b/--begin", begin);
        if (!end.empty()) config.end = time_option("-e/--end", end);
        reconstruct::run(config);
        return 0;
    } catch (const std::exception& e) {
        return crossroads::report_failure("reconstruct", e);
    }
}
