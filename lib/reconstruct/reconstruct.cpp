#include "reconstruct/reconstruct.hpp"

#include "calib/calibrate.hpp"
#include "calib/crop.hpp"
#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/progress.hpp"
#include "core/ranges.hpp"
#include "core/text.hpp"
#include "report/csv.hpp"
#include "signals/greens.hpp"
#include "signals/lights.hpp"
#include "signals/programs.hpp"
#include "sumo/tools.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace crossroads::reconstruct {
namespace fs = std::filesystem;

namespace {

// Stage messages on stderr, silent with CROSSROADS_QUIET like Progress (warnings are not: warn()).
void stage(const std::string& text) {
    if (quiet()) return;
    std::cerr << "reconstruct: " << text << std::endl;
}

std::string percent(double share) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f%%", share * 100.0);
    return buffer;
}

std::string utc_now() {
    std::time_t t = std::time(nullptr);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return buffer;
}

nlohmann::json input_entry(const fs::path& path) {
    return {{"path", fs::absolute(path).lexically_normal().string()}, {"sha256", sha256_file(path.string())}};
}

// The counts entry: the file with its layout; for several files (or a directory), each of them
// under "files" and their common layout (or "mixed").
nlohmann::json counts_entry(const counts::Table& counts) {
    auto entry = [](const counts::SourceFile& f) {
        nlohmann::json e = input_entry(f.path);
        e["layout"] = f.layout;
        return e;
    };
    if (counts.files.size() == 1) return entry(counts.files.front());
    nlohmann::json files = nlohmann::json::array();
    std::string layout = counts.files.empty() ? "" : counts.files.front().layout;
    for (const auto& f : counts.files) {
        files.push_back(entry(f));
        if (f.layout != layout) layout = "mixed";
    }
    return {{"layout", layout}, {"files", std::move(files)}};
}

// A net's programs SUMO 1.15 does not run as written (NEMA): re-guessed by netconvert (every
// light: it cannot discard one alone), unless --keep-net-programs.
void relight_foreign_programs(const ReconstructConfig& config, net::Network& net, const fs::path& out_net,
                              std::vector<std::string>& warnings) {
    auto foreign = signals::foreign_programs(net);
    if (foreign.empty()) return;
    std::string list;
    for (const auto& p : foreign) list += (list.empty() ? "" : ", ") + p.tl + " (" + p.type + ", programID " + p.program_id + ")";
    if (config.keep_net_programs) {
        warnings.push_back("signals: the net's programs " + list +
                           " are kept as written (--keep-net-programs); SUMO 1.15 does not run them as they were made to run");
        return;
    }
    signals::relight(net, {}, true, out_net);
    net = net::Network::load(out_net);
    warnings.push_back("signals: the net's programs " + list +
                       " are not run by SUMO 1.15 as written; every light is re-guessed by netconvert (actuated) and " +
                       (config.signals.empty() ? "the counted sites get programs timed for the counted flows"
                                               : "the timed sites get the timing file's programs"));
    stage(warnings.back());
}

// Stage: programs timed for the counted flows at every signalised counted site (no timing file);
// the lanes the warrants added before are kept in the record.
void write_counted_programs(const net::Network& net, const counts::Table& period,
                            signals::CountedTimingOptions options, const fs::path& tls, Result& result) {
    options.add_lanes = false;  // added already (or --keep-map-lanes)
    auto counted = signals::timing_from_counts(net, result.sites, site_volumes(period, result.sites),
                                               movements::classify_site, options);
    for (auto& site : counted.sites)
        for (const auto& before : result.counted_timing)
            if (before.intersection == site.intersection) site.lanes = before.lanes;
    signals::BuildOptions build;
    build.program_id = "counts";
    std::vector<movements::SiteJunction> timed;  // unsignalised sites need no program
    for (const auto& site : result.sites)
        if (counted.timing.find(signals::timing_id(site))) timed.push_back(site);
    signals::ProgramSet programs = signals::build_programs(net, timed, counted.timing, movements::classify_site, build);
    programs.made_from = "the counted flows (docs/signals.md)";
    // no two crossing links green together: ours (an error), netconvert's that stay (a warning)
    for (auto& w : signals::check_greens(net, programs)) result.warnings.push_back(std::move(w));
    signals::write_tls(programs, tls);
    result.warnings.insert(result.warnings.end(), counted.notes.begin(), counted.notes.end());
    result.warnings.insert(result.warnings.end(), programs.warnings.begin(), programs.warnings.end());
    for (const auto& site : counted.sites)
        stage("signals: " + site.intersection + " timed for the counted flows: Y " +
              report::csv_number(site.webster.flow_ratio, 2) + ", L " + report::csv_number(site.webster.lost_time, 1) +
              " s, cycle " + report::csv_number(site.webster.cycle, 0) + " s (" +
              report::csv_number(site.cycle, 0) + " s at the maximum greens)");
    stage(std::to_string(programs.programs.size()) + " signal programs timed for the counted flows, " +
          std::to_string(programs.kept.size()) + " sites keep the net's");
    result.counted_timing = std::move(counted.sites);
}

} // namespace

void validate(const ReconstructConfig& config) {
    if (config.map.empty() == config.net_file.empty())
        throw UsageError("give exactly one of --map FILE (OSM, GeoJSON, GeoPackage, Shapefile, .net.xml) and -n/--net-file FILE");
    if (config.counts.empty()) throw UsageError("--counts FILE is required");
    if (config.out.empty()) throw UsageError("--out DIR is required");
    check_range("--snap-radius", config.snap_radius, 0.1, 1000);
    check_range("--warmup", config.warmup, 0, 86400);
    check_range("--seed", static_cast<long long>(config.demand.seed), 0, kMaxSeed);
    check_range("--fit-penalty", config.demand.fit.penalty, 0, 100);
    check_range("--calibrate", static_cast<long long>(config.calibrate_rounds), 0, 20);
    if (config.saturation_flow && *config.saturation_flow != 0 &&
        !(*config.saturation_flow >= 300 && *config.saturation_flow <= 3600))
        throw UsageError("--saturation-flow: expected 0 (SUMO's default drivers) or a number from 300 to 3600 veh/h "
                         "per lane, got " + report::csv_number(*config.saturation_flow, 6));
    if (config.begin && config.end && *config.end <= *config.begin)
        throw UsageError("-e/--end must be after -b/--begin");
    if (!config.net_file.empty() && mapbuild::detect_format(config.net_file) != mapbuild::MapFormat::sumo_net)
        throw UsageError("-n/--net-file expects a SUMO .net.xml; use --map for " + config.net_file.string());
    if (!fs::exists(map_source(config))) throw UsageError("map not found: " + map_source(config).string());
    for (const auto& p : config.counts.paths)
        if (!fs::exists(p)) throw UsageError("counts not found: " + p.string());
    if (config.warmup > 0 && !config.begin) throw UsageError("--warmup needs -b/--begin (the warm-up comes before it)");
    if (!config.sites.empty() && !fs::exists(config.sites)) throw UsageError("sites not found: " + config.sites.string());
}

fs::path map_source(const ReconstructConfig& config) { return config.map.empty() ? config.net_file : config.map; }

Inputs load_inputs(const ReconstructConfig& config) {
    Inputs inputs;
    counts::ReadOptions options;
    options.begin = config.begin;
    if (options.begin) *options.begin -= config.warmup;  // the warm-up's counts drive its demand
    options.end = config.end;
    inputs.counts = counts::read_counts(config.counts, options);
    if (!config.sites.empty()) inputs.sites = sites::read_sites(config.sites);
    return inputs;
}

mapbuild::BuildResult prepare_network(const ReconstructConfig& config, const fs::path& out_net) {
    mapbuild::MapBuildOptions options;
    options.map = map_source(config);
    options.netconvert_options = config.netconvert_options;
    return mapbuild::build_network(options, out_net);
}

std::vector<movements::SiteJunction> resolve_sites(const net::Network& net, const Inputs& inputs,
                                                   const ReconstructConfig& config) {
    sites::ResolveOptions options;
    options.snap_radius = config.snap_radius;
    return sites::resolve(net, inputs.sites, inputs.counts, options);
}

counts::Table period_counts(const counts::Table& counts, const ReconstructConfig& config) {
    if (config.warmup <= 0 || !config.begin) return counts;
    counts::Table period = counts;
    period.rows.clear();
    for (const auto& r : counts.rows)
        if (r.begin >= *config.begin) period.rows.push_back(r);
    return period;
}

signals::GroupVolumes counted_flows(const counts::Table& counts, const std::string& intersection) {
    signals::GroupVolumes flows;
    std::set<counts::Interval> intervals;
    for (const auto& r : counts.rows)
        if (r.intersection == intersection) {
            flows[r.approach + r.movement] += r.count;
            intervals.insert({r.begin, r.end});
        }
    double hours = 0;
    for (const auto& i : intervals) hours += (i.end - i.begin) / 3600.0;
    for (auto& [column, vehicles] : flows) vehicles = hours > 0 ? vehicles / hours : 0;
    return flows;
}

nlohmann::json reconstruct_log(const movements::MovementTable& table, const std::vector<movements::SiteJunction>& sites,
                               const counts::Table& counts, const std::vector<std::string>& warnings,
                               const std::vector<signals::WidenedApproach>& widened, const SiteRecords& records) {
    nlohmann::json intersections = nlohmann::json::array();
    for (const auto& s : table.summary) {
        nlohmann::json entry{{"intersection", s.intersection},
                             {"junction", s.junction},
                             {"counted", s.counted},
                             {"mapped", s.mapped},
                             {"share_mapped", s.share()}};
        if (auto name = counts.names.find(s.intersection); name != counts.names.end()) entry["name"] = name->second;
        for (const auto& site : sites)
            if (site.intersection == s.intersection) {
                entry["extra_junctions"] = site.extra_junctions;
                if (!site.signal_id.empty()) entry["signal_id"] = site.signal_id;
            }
        nlohmann::json unmatched = nlohmann::json::array();
        for (const auto& u : table.unmatched)
            if (u.intersection == s.intersection)
                unmatched.push_back({{"approach", u.approach},
                                     {"movement", std::string(1, u.movement)},
                                     {"total", u.total},
                                     {"reason", u.reason}});
        nlohmann::json uncovered = nlohmann::json::array();
        for (const auto& u : table.uncovered)
            if (u.intersection == s.intersection)
                uncovered.push_back({{"from_edge", u.from_edge}, {"to_edge", u.to_edge}, {"dir", std::string(1, u.dir)}});
        nlohmann::json lanes = nlohmann::json::array();
        for (const auto& w : widened)
            if (w.intersection == s.intersection)
                lanes.push_back({{"approach", w.approach},
                                 {"edge", w.edge},
                                 {"lanes_before", w.lanes_before},
                                 {"lanes_after", w.lanes_after},
                                 {"left", w.left},
                                 {"through", w.through},
                                 {"right", w.right},
                                 {"exit_stub", w.exit_stub},
                                 {"relaid", w.relaid}});
        entry["unmatched"] = std::move(unmatched);
        entry["uncovered"] = std::move(uncovered);
        entry["widened_approaches"] = std::move(lanes);
        if (auto r = records.find(s.intersection); r != records.end())
            for (const auto& [key, value] : r->second.items()) entry[key] = value;
        intersections.push_back(std::move(entry));
    }
    std::vector<std::string> all = warnings;
    all.insert(all.end(), table.notes.begin(), table.notes.end());
    return {{"intersections", std::move(intersections)}, {"warnings", all}};
}

signals::SiteVolumes site_volumes(const counts::Table& period, const std::vector<movements::SiteJunction>& sites) {
    signals::SiteVolumes volumes;
    for (const auto& site : sites) volumes[site.intersection] = counted_flows(period, site.intersection);
    return volumes;
}

nlohmann::json counted_site_json(const signals::CountedSite& site) {
    nlohmann::json phases = nlohmann::json::array();
    for (const auto& [n, t] : site.plan.phases) {
        nlohmann::json groups = nlohmann::json::array();
        for (const auto& g : site.plan.lane_groups) {
            bool prot = std::count(g.protected_phases.begin(), g.protected_phases.end(), n) > 0;
            bool perm = std::count(g.permitted_phases.begin(), g.permitted_phases.end(), n) > 0;
            if (prot || perm) groups.push_back(g.name() + (prot ? "" : " (permitted)"));
        }
        phases.push_back({{"phase", n},
                          {"barrier", t.barrier},
                          {"ring", t.ring},
                          {"movements", groups},
                          {"min_green", t.min_green},
                          {"max_green", t.max_green},
                          {"yellow", t.yellow},
                          {"all_red", t.all_red}});
    }
    nlohmann::json lanes = nlohmann::json::array();
    for (const auto& c : site.lanes)
        lanes.push_back({{"approach", c.approach},
                         {"edge", c.edge},
                         {"turn", std::string(1, c.turn)},
                         {"own_lanes_before", c.lanes_before},
                         {"own_lanes_after", c.lanes_after},
                         {"flow", c.flow},
                         {"warrant", c.reason}});
    const auto& w = site.webster;
    return {{"source", "counted flows (Webster cycle, docs/signals.md)"},
            {"flow_ratio_sum", w.flow_ratio},
            {"lost_time", w.lost_time},
            {"webster_cycle", std::isfinite(w.optimum) ? nlohmann::json(w.optimum) : nlohmann::json(nullptr)},
            {"cycle", w.cycle},
            {"cycle_clamped", w.clamped},
            {"over_capacity", w.over_capacity},
            {"cycle_at_max_green", site.cycle},
            {"phases", phases},
            {"notes", site.notes},
            {"lanes_added", lanes}};
}

nlohmann::json manifest(const ReconstructConfig& config, const mapbuild::BuildResult& build,
                        const counts::Table& counts) {
    nlohmann::json inputs{{config.map.empty() ? "net_file" : "map", input_entry(map_source(config))},
                          {"counts", counts_entry(counts)}};
    if (!config.sites.empty()) inputs["sites"] = input_entry(config.sites);
    if (!config.signals.empty() && !std::filesystem::is_directory(config.signals))
        inputs["signals"] = input_entry(config.signals);
    nlohmann::json options{{"snap_radius", config.snap_radius},
                           {"netconvert_options", config.netconvert_options},
                           {"netconvert_command", build.netconvert_args}};
    options["begin"] = config.begin ? nlohmann::json(format_time_of_day(*config.begin)) : nlohmann::json(nullptr);
    options["end"] = config.end ? nlohmann::json(format_time_of_day(*config.end)) : nlohmann::json(nullptr);
    options["warmup"] = config.warmup;
    options["crop_corridor"] = config.crop_corridor;
    options["keep_map_lanes"] = config.keep_map_lanes;
    options["keep_net_programs"] = config.keep_net_programs;
    options["resplit"] = config.resplit;
    options["saturation_flow"] = config.saturation_flow.value_or(-1);  // -1: not given
    return {{"tool", "crossroads reconstruct"},
            {"created", utc_now()},
            {"sumo_version", sumo::version()},
            {"inputs", std::move(inputs)},
            {"options", std::move(options)}};
}

std::string summary_text(const movements::MovementTable& table) {
    std::ostringstream out;
    for (const auto& s : table.summary) {
        double unmatched = 0;
        for (const auto& u : table.unmatched)
            if (u.intersection == s.intersection) unmatched += u.total;
        out << "reconstruct: " << s.intersection << " junction " << (s.junction.empty() ? "-" : s.junction) << ": "
            << percent(s.share()) << " of " << report::csv_number(s.counted, 0) << " counted vehicles mapped, "
            << report::csv_number(unmatched, 0) << " unmatched\n";
    }
    return out.str();
}

Result run(const ReconstructConfig& config) {
    validate(config);
    // The output is claimed before any work, so a refused --out costs nothing.
    std::vector<fs::path> claimed_inputs{config.map, config.net_file, config.sites, config.signals};
    claimed_inputs.insert(claimed_inputs.end(), config.counts.paths.begin(), config.counts.paths.end());
    OutputClaim claim(config.out, "reconstruct", claimed_inputs);
    Result result;
    result.paths.dir = config.out;

    // stage: inputs (counts, sites) — before the network, so bad input fails fast
    Inputs inputs = load_inputs(config);
    result.warnings = inputs.counts.warnings;
    // signals (lib/signals): the timing is read with the inputs, so a bad file fails fast
    std::optional<signals::Timing> timing;
    if (!config.signals.empty()) timing = signals::read_utdf(config.signals);

    StagingDir staging(claim);
    ScenarioPaths staged{staging.path()};

    // stage: build the network
    stage("building the network from " + map_source(config).string());
    mapbuild::BuildResult build = prepare_network(config, staged.net());
    result.warnings.insert(result.warnings.end(), build.warnings.begin(), build.warnings.end());

    // stage: load the network. A given .net.xml that needed no change is read where the user has
    // it, so that errors name the user's file; a cleaned copy (SUMO 1.20+ vClasses removed) is read
    // from DIR, because the SUMO tools of later stages load net.path() and need the clean one.
    bool as_given = build.format == mapbuild::MapFormat::sumo_net && build.vclass_lists_stripped == 0;
    net::Network net = net::Network::load(as_given ? map_source(config) : staged.net());
    relight_foreign_programs(config, net, staged.net(), result.warnings);

    // stage: resolve sites
    result.sites = resolve_sites(net, inputs, config);

    // stage: lights (lib/signals): a site the timing times but the map leaves unsignalised
    // becomes a traffic light, so that its program can be written
    if (timing) {
        result.signalised = signals::untimed_lights(net, result.sites, *timing);
        if (!result.signalised.empty()) {
            signals::relight(net, result.signalised, false, staged.net());
            net = net::Network::load(staged.net());
            result.sites = resolve_sites(net, inputs, config);
            for (const auto& site : result.sites)
                if (std::count(result.signalised.begin(), result.signalised.end(), site.junction))
                    result.warnings.push_back("signals: intersection " + site.intersection + " (junction " + site.junction +
                                              "): the timing file times it but the map does not signalise it; "
                                              "made a traffic light (netconvert --tls.set " + site.junction + ")");
        }
    }

    // stage: map movements
    result.movements = movements::map_movements(net, inputs.counts, result.sites);

    // stage: crop to the corridor (lib/calib), opt-in. netconvert keeps edge and junction ids;
    // sites are resolved again (a site's extra junctions may be cropped away) and the movements
    // mapped again on the cropped net.
    if (config.crop_corridor) {
        auto crop = calib::crop_to_corridor(net, result.movements, staged.net());
        net = net::Network::load(staged.net());
        result.sites = resolve_sites(net, inputs, config);
        result.movements = movements::map_movements(net, inputs.counts, result.sites);
        stage("cropped to the corridor: " + std::to_string(crop.kept.size()) + " edges kept (" +
              std::to_string(crop.stubs.size()) + " entry/exit stubs)");
    }

    // stage: stop-bar lanes (lib/signals) from the timing's [Lanes]: approaches with fewer lanes
    // than the field are widened; sites and movements are resolved again on the widened net
    // (edge ids are kept).
    if (timing && !config.keep_map_lanes) {
        signals::LanePlan lanes = signals::plan_stop_bar_lanes(net, result.sites, *timing, movements::classify_site);
        if (!lanes.empty()) {
            signals::apply_lane_plan(net, lanes, staged.net());
            net = net::Network::load(staged.net());
            result.sites = resolve_sites(net, inputs, config);
            result.movements = movements::map_movements(net, inputs.counts, result.sites);
        }
        stage("stop-bar lanes from " + config.signals.string() + ": " + std::to_string(lanes.approaches.size()) +
              " approaches widened");
        result.widened = std::move(lanes.approaches);
    }
    // Without a timing file: the turn lanes the counted flows warrant (signals/counted.hpp), by
    // the same patch.
    const counts::Table period = period_counts(inputs.counts, config);
    const bool counted_programs = !timing && !config.keep_net_programs;
    signals::CountedTimingOptions counted_options;
    if (config.saturation_flow.value_or(0) > 0) counted_options.saturation_per_lane = *config.saturation_flow;
    if (counted_programs && !config.keep_map_lanes) {
        auto counted = signals::timing_from_counts(net, result.sites, site_volumes(period, result.sites),
                                                   movements::classify_site, counted_options);
        signals::LanePlan lanes = signals::plan_stop_bar_lanes(net, result.sites, counted.lane_timing, movements::classify_site);
        if (!lanes.empty()) {
            signals::apply_lane_plan(net, lanes, staged.net());
            net = net::Network::load(staged.net());
            result.sites = resolve_sites(net, inputs, config);
            result.movements = movements::map_movements(net, inputs.counts, result.sites);
        }
        size_t added = 0;
        for (const auto& site : counted.sites) added += site.lanes.size();
        stage("turn lanes for the counted flows: " + std::to_string(added) + " added, " +
              std::to_string(lanes.approaches.size()) + " approaches widened");
        result.widened = std::move(lanes.approaches);
        result.counted_timing = std::move(counted.sites);
    }
    // stage: right turn on red (lib/signals/lights.hpp): where our programs let right turns go on
    // red, netconvert's right-on-red junction logic makes them yield to every foe (every light
    // re-guessed: netconvert honours the type only for programs it guesses). Not on a given
    // .net.xml: its junction logic and its other lights' programs are the user's (there a right
    // turn whose row lacks a green foe waits for its phase, programs.hpp).
    if ((timing || counted_programs) && config.net_file.empty()) {
        auto rtor = signals::right_on_red_junctions(net, result.sites, timing ? &*timing : nullptr);
        if (!rtor.empty()) {
            signals::relight(net, {}, true, staged.net(), rtor);
            net = net::Network::load(staged.net());
            result.sites = resolve_sites(net, inputs, config);
            result.movements = movements::map_movements(net, inputs.counts, result.sites);
        }
        stage("right turn on red: " + std::to_string(rtor.size()) + " junctions get netconvert's right-on-red logic");
    }

    // stage: drivers (lib/calib): SUMO's default car calibrated to the saturation flow; the
    // demand stage writes it as the default vType of routes.rou.xml (read before any vehicle,
    // kept by calibration rounds)
    double saturation = config.saturation_flow ? *config.saturation_flow : (timing ? timing->ideal_flow() : 0.0);
    if (saturation > 0) {
        fs::path work = staging.path() / ".drivers";
        result.drivers = calib::calibrate_sigma(saturation, work);
        fs::remove_all(work);
        stage("drivers: sigma " + report::csv_number(result.drivers->sigma, 3) + " for a saturation flow of " +
              report::csv_number(saturation, 0) + " veh/h per lane (measured " +
              report::csv_number(result.drivers->measured, 0) + ")" +
              (result.drivers->clamped ? "; the target is beyond what sigma 0-1 reaches" : ""));
    }

    // stage: demand (lib/demand): candidate routes, the fit (or jtrrouter), routes.rou.xml, fit.json
    demand::DemandOptions demand_options = config.demand;
    demand_options.begin = config.begin;
    if (demand_options.begin) *demand_options.begin -= config.warmup;
    if (result.drivers) demand_options.vtypes = {calib::default_vtype_xml(*result.drivers)};
    demand_options.end = config.end;
    stage(std::string("demand: ") + demand::router_name(demand_options.router) + ", endpoints " +
          demand::endpoints_name(demand_options.candidates.endpoints));
    {
        std::filesystem::path work = staging.path() / ".demand";
        result.demand = demand::run_demand({net, result.movements, inputs.counts, result.sites}, demand_options,
                                           staging.path(), work)
                            .figures;
        std::filesystem::remove_all(work);
    }

    // stage: signals (lib/signals): programs from the timing as tls.add.xml; a site whose timing
    // cannot be mapped keeps netconvert's program, with a warning that says why
    if (timing) {
        if (config.resplit) {
            std::vector<std::string> notes;
            const counts::Table period = period_counts(inputs.counts, config);
            for (const auto& site : result.sites) {
                auto it = timing->intersections.find(signals::timing_id(site));
                if (it == timing->intersections.end()) continue;
                it->second = signals::resplit(it->second, counted_flows(period, site.intersection), {}, notes);
            }
            for (const auto& n : notes) stage("signals: " + n);
            result.resplit_notes = std::move(notes);
        }
        stage("signal programs from " + config.signals.string());
        signals::ProgramSet programs = signals::build_programs(net, result.sites, *timing, movements::classify_site);
        // no two crossing links green together: ours (an error), netconvert's (a warning)
        for (auto& w : signals::check_greens(net, programs)) result.warnings.push_back(std::move(w));
        signals::write_tls(programs, staged.tls());
        result.warnings.insert(result.warnings.end(), timing->warnings.begin(), timing->warnings.end());
        result.warnings.insert(result.warnings.end(), programs.warnings.begin(), programs.warnings.end());
        stage(std::to_string(programs.programs.size()) + " signal programs written, " +
              std::to_string(programs.kept.size()) + " sites keep netconvert's");
    } else if (counted_programs) {
        write_counted_programs(net, period, counted_options, staged.tls(), result);
    } else {
        // netconvert's programs are the pack's tl baseline
        for (auto& w : signals::check_greens(net, {})) result.warnings.push_back(std::move(w));
    }

    // stage: write
    write_file_atomic(staged.movements(), movements::to_csv(result.movements));
    write_file_atomic(staged.counts(), counts::to_long_csv(period_counts(inputs.counts, config)));
    SiteRecords records;
    for (const auto& site : result.counted_timing) records[site.intersection]["signal_timing"] = counted_site_json(site);
    for (const auto& site : result.sites)
        if (std::count(result.signalised.begin(), result.signalised.end(), site.junction))
            records[site.intersection]["made_traffic_light"] = "timed by the timing file, not signalised in the map";
    write_file_atomic(staged.reconstruct_log(),
                      reconstruct_log(result.movements, result.sites, inputs.counts, result.warnings, result.widened, records)
                              .dump(2) +
                          "\n");
    nlohmann::json manifest_json = manifest(config, build, inputs.counts);
    // demand (lib/demand): its options and seed, and the fit's headline figures
    manifest_json["options"]["demand"] = demand::options_json(config.demand);
    if (config.resplit) manifest_json["resplit"] = result.resplit_notes;
    if (result.drivers)
        manifest_json["drivers"] = {{"saturation_flow_target", result.drivers->target},
                                    {"sigma", result.drivers->sigma},
                                    {"saturation_flow_measured", result.drivers->measured},
                                    {"clamped", result.drivers->clamped}};
    manifest_json["seed"] = config.demand.seed;
    manifest_json["fit_summary"] = {{"file", "fit.json"},
                                    {"vehicles", result.demand.vehicles},
                                    {"sum_counts", result.demand.sum_counts},
                                    {"minimum_vehicles", result.demand.minimum_vehicles},
                                    {"geh_share_below_5", result.demand.geh_share_below_5}};
    write_file_atomic(staged.manifest(), manifest_json.dump(2) + "\n");

    // stage: calibration (lib/calib): up to K rounds of simulate, compare, correct routes.rou.xml
    // in DIR (the best round is kept; manifest.json gets every round's figures).
    if (config.calibrate_rounds > 0) {
        calib::CalibrateOptions calibration;
        calibration.rounds = config.calibrate_rounds;
        calibration.report.scenario = staged.dir;
        calibration.report.begin = config.begin;
        calibration.report.end = config.end;
        calibration.report.seed = config.demand.seed;
        auto calibrated = calib::calibrate(calibration);
        const auto& best = calibrated.rounds[calibrated.best_round].overall;
        stage("calibration: best round " + std::to_string(calibrated.best_round) + " of " +
              std::to_string(calibrated.rounds.size() - 1) + ", GEH < 5 for " + report::csv_number(100 * best.share_geh5, 1) +
              "% of movement-intervals" + (calibrated.passed ? " (passes)" : " (acceptance not met)"));
    }
    staging.commit();

    for (const auto& w : result.warnings) warn("reconstruct", w);
    for (const auto& n : result.movements.notes) stage("note: " + n);
    std::cerr << summary_text(result.movements);
    return result;
}

} // namespace crossroads::reconstruct
