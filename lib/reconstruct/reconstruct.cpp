#include "reconstruct/reconstruct.hpp"

#include "calib/calibrate.hpp"
#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/progress.hpp"
#include "core/ranges.hpp"
#include "core/text.hpp"
#include "crop/crop.hpp"
#include "format/csv.hpp"
#include "signals/greens.hpp"
#include "signals/lights.hpp"
#include "signals/programs.hpp"
#include "signals/warrant.hpp"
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
    for (const auto& p : foreign)
        list += (list.empty() ? "" : ", ") + p.tl + " (" + p.type + ", programID " + p.program_id + ")";
    if (config.keep_net_programs) {
        warnings.push_back(
            "signals: the net's programs " + list +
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
void write_counted_programs(const net::Network& net, const counts::Table& period, signals::CountedTimingOptions options,
                            const fs::path& tls, Result& result) {
    options.add_lanes = false;  // added already (or --keep-map-lanes)
    auto counted = signals::timing_from_counts(net, result.sites, site_volumes(period, result.sites),
                                               movements::classify_site, options);
    for (auto& site : counted.sites)
        for (const auto& before : result.counted_timing)
            if (before.intersection == site.intersection) site.lanes = before.lanes;
    signals::BuildOptions build;
    build.program_id = "counts";
    std::vector<sites::SiteJunction> timed;  // unsignalised sites need no program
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
              format::csv_number(site.webster.flow_ratio, 2) + ", L " + format::csv_number(site.webster.lost_time, 1) +
              " s, cycle " + format::csv_number(site.webster.cycle, 0) + " s (" + format::csv_number(site.cycle, 0) +
              " s at the maximum greens)");
    stage(std::to_string(programs.programs.size()) + " signal programs timed for the counted flows, " +
          std::to_string(programs.kept.size()) + " sites keep the net's");
    result.counted_timing = std::move(counted.sites);
}

}  // namespace

void validate(const ReconstructConfig& config) {
    if (config.map.empty() == config.net_file.empty())
        throw UsageError(
            "give exactly one of --map FILE (OSM, GeoJSON, GeoPackage, Shapefile, .net.xml) and -n/--net-file FILE");
    if (config.counts.empty()) throw UsageError("--counts FILE is required");
    if (config.out.empty()) throw UsageError("--out DIR is required");
    check_range("--snap-radius", config.snap_radius, 0.1, 1000);
    check_range("--warmup", config.warmup, 0, 86400);
    check_range("--seed", static_cast<long long>(config.demand.seed), 0, kMaxSeed);
    check_range("--fit-penalty", config.demand.fit.penalty, 0, 100);
    check_range("--calibrate", static_cast<long long>(config.calibrate_rounds), 0, 20);
    if (config.saturation_flow && *config.saturation_flow != 0 &&
        !(*config.saturation_flow >= 300 && *config.saturation_flow <= 3600))
        throw UsageError(
            "--saturation-flow: expected 0 (SUMO's default drivers) or a number from 300 to 3600 veh/h "
            "per lane, got " +
            format::csv_number(*config.saturation_flow, 6));
    if (config.begin && config.end && *config.end <= *config.begin)
        throw UsageError("-e/--end must be after -b/--begin");
    if (!config.net_file.empty() && mapbuild::detect_format(config.net_file) != mapbuild::MapFormat::sumo_net)
        throw UsageError("-n/--net-file expects a SUMO .net.xml; use --map for " + config.net_file.string());
    if (!fs::exists(map_source(config))) throw UsageError("map not found: " + map_source(config).string());
    for (const auto& p : config.counts.paths)
        if (!fs::exists(p)) throw UsageError("counts not found: " + p.string());
    if (config.warmup > 0 && !config.begin) throw UsageError("--warmup needs -b/--begin (the warm-up comes before it)");
    if (!config.sites.empty() && !fs::exists(config.sites))
        throw UsageError("sites not found: " + config.sites.string());
}

fs::path map_source(const ReconstructConfig& config) {
    return config.map.empty() ? config.net_file : config.map;
}

Inputs load_inputs(const ReconstructConfig& config) {
    Inputs inputs;
    counts::ReadOptions options;
    options.begin = config.begin;
    if (options.begin) *options.begin -= config.warmup;  // the warm-up's counts drive its demand
    options.end = config.end;
    options.date = config.count_date;
    options.vehicle_class = config.vehicle_class;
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

std::vector<sites::SiteJunction> resolve_sites(const net::Network& net, const Inputs& inputs,
                                               const ReconstructConfig& config) {
    sites::ResolveOptions options;
    options.snap_radius = config.snap_radius;
    return sites::resolve(net, inputs.sites, inputs.counts, options);
}

counts::Table period_counts(const counts::Table& counts, const ReconstructConfig& config) {
    if (config.warmup <= 0 || !config.begin) return counts;
    return counts::select_period(counts, {config.begin, config.end});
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

// Each uncounted junction where the main road was given the right of way: the map's junction
// type, the side streets it yielded to, and its edges' priorities before and after.
nlohmann::json right_of_way_json(const signals::RightOfWayPlan& plan) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& y : plan.yields) {
        nlohmann::json edges = nlohmann::json::array();
        for (const auto& id : y.main_edges) {
            auto raised = plan.edge_priority.find(id);
            if (raised == plan.edge_priority.end()) continue;
            edges.push_back(
                {{"edge", id}, {"priority_before", raised->second.before}, {"priority_after", raised->second.after}});
        }
        out.push_back({{"junction", y.junction},
                       {"map_type", y.type},
                       {"yielded_to", y.yields_to},
                       {"made_priority_junction",
                        std::count(plan.priority_junctions.begin(), plan.priority_junctions.end(), y.junction) > 0},
                       {"main_road_edges", edges}});
    }
    return out;
}

nlohmann::json reconstruct_log(const movements::MovementTable& table, const std::vector<sites::SiteJunction>& sites,
                               const counts::Table& counts, const std::vector<std::string>& warnings,
                               const std::vector<signals::WidenedApproach>& widened, const SiteRecords& records,
                               const signals::RightOfWayPlan& right_of_way) {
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
                uncovered.push_back(
                    {{"from_edge", u.from_edge}, {"to_edge", u.to_edge}, {"dir", std::string(1, u.dir)}});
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
                                 {"relaid", w.relaid},
                                 {"storage", w.storage}});
        entry["unmatched"] = std::move(unmatched);
        entry["uncovered"] = std::move(uncovered);
        entry["widened_approaches"] = std::move(lanes);
        if (auto r = records.find(s.intersection); r != records.end())
            for (const auto& [key, value] : r->second.items()) entry[key] = value;
        intersections.push_back(std::move(entry));
    }
    std::vector<std::string> all = warnings;
    all.insert(all.end(), table.notes.begin(), table.notes.end());
    return {{"intersections", std::move(intersections)},
            {"main_road_right_of_way", right_of_way_json(right_of_way)},
            {"warnings", all}};
}

signals::SiteVolumes site_volumes(const counts::Table& period, const std::vector<sites::SiteJunction>& sites) {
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
    if (config.count_date) options["date"] = *config.count_date;
    if (config.vehicle_class) options["vehicle_class"] = *config.vehicle_class;
    options["crop_corridor"] = config.crop_corridor;
    options["keep_map_lanes"] = config.keep_map_lanes;
    options["keep_net_programs"] = config.keep_net_programs;
    options["keep_map_control"] = config.keep_map_control;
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
            << format_percent(s.share(), 2) << " of " << format::csv_number(s.counted, 0)
            << " counted vehicles mapped, " << format::csv_number(unmatched, 0) << " unmatched\n";
    }
    return out.str();
}

namespace {

// What the stages of run() share: the inputs, the staging directory, the network as it stands
// (reloaded whenever a stage has rewritten net.net.xml) and what the run has found so far.
struct Work {
    const ReconstructConfig& config;
    const Inputs& inputs;
    std::optional<signals::Timing>& timing;
    StagingDir& staging;
    ScenarioPaths staged;
    Result& result;
    net::Network net;
    counts::Table period;  // the compared period's counts (period_counts): read once
};

// The stages that rewrite net.net.xml keep edge ids; the network is read again and the sites
// (a site's extra junctions may change) and, once mapped, the movements with it.
void reload_network(Work& w, bool remap) {
    w.net = net::Network::load(w.staged.net());
    w.result.sites = resolve_sites(w.net, w.inputs, w.config);
    if (remap) w.result.movements = movements::map_movements(w.net, w.inputs.counts, w.result.sites);
}

// Stage: load the network. A given .net.xml that needed no change is read where the user has
// it, so that errors name the user's file; a cleaned copy (SUMO 1.20+ vClasses removed) is read
// from DIR, because the SUMO tools of later stages load net.path() and need the clean one.
void load_network(Work& w, const mapbuild::BuildResult& build) {
    bool as_given = build.format == mapbuild::MapFormat::sumo_net && build.vclass_lists_stripped == 0;
    w.net = net::Network::load(as_given ? map_source(w.config) : w.staged.net());
    relight_foreign_programs(w.config, w.net, w.staged.net(), w.result.warnings);
    w.result.sites = resolve_sites(w.net, w.inputs, w.config);
}

// A junction a lights stage makes a traffic light: its site, what reconstruct.json records and
// what the warning says after "signals: intersection I (junction J): ".
struct NewLight {
    std::string intersection, junction, record, warning;
};

// Makes the junctions traffic lights (netconvert --tls.set), records and warns of each, and
// reads the net again (the sites with it).
void make_lights(Work& w, const std::vector<NewLight>& lights) {
    if (lights.empty()) return;
    std::vector<std::string> junctions;
    for (const auto& light : lights) {
        junctions.push_back(light.junction);
        w.result.made_lights[light.junction] = light.record;
        w.result.warnings.push_back("signals: intersection " + light.intersection + " (junction " + light.junction +
                                    "): " + light.warning);
    }
    signals::relight(w.net, junctions, false, w.staged.net());
    reload_network(w, false);
}

// Stage: lights (lib/signals): a site the timing times but the map leaves unsignalised becomes a
// traffic light, so that its program can be written.
void light_timed_sites(Work& w) {
    if (!w.timing) return;
    auto untimed = signals::untimed_lights(w.net, w.result.sites, *w.timing);
    std::vector<NewLight> lights;
    for (const auto& site : w.result.sites)
        if (std::count(untimed.begin(), untimed.end(), site.junction))
            lights.push_back({site.intersection, site.junction, "timed by the timing file, not signalised in the map",
                              "the timing file times it but the map does not signalise it; made a traffic light "
                              "(netconvert --tls.set " +
                                  site.junction + ")"});
    make_lights(w, lights);
}

// Stage, without a timing file: a counted junction the map leaves without a light, whose counted
// flows a two-way stop cannot carry (signals/warrant.hpp), becomes a light timed for the counts
// like the others. The counts show those flows were served; the map most likely lacks the tag.
void light_overloaded_sites(Work& w) {
    if (w.timing || w.config.keep_map_control) return;
    std::vector<NewLight> lights;
    for (const auto& site : w.result.sites) {
        if (site.junction.empty() || !w.net.find_junction(site.junction) || signals::has_light(w.net, site.junction))
            continue;
        auto overload = signals::stop_control_overload(counted_flows(w.period, site.intersection));
        if (!overload) continue;
        auto vph = [](double v) { return format_fixed(v, 0) + " veh/h"; };
        std::string why = "its counted " + overload->movement + " (" + vph(overload->volume) + ") is above the " +
                          vph(overload->capacity) + " a stop-controlled approach takes against " +
                          vph(overload->conflicting) + " of conflicting flow (HCM two-way stop capacity)";
        lights.push_back({site.intersection, site.junction, "not signalised in the map; " + why,
                          "the map gives it no traffic light, but " + why +
                              "; made a traffic light (netconvert --tls.set " + site.junction +
                              "; --keep-map-control keeps the map's control)"});
    }
    make_lights(w, lights);
}

// Stage, when reconstruct writes the counted sites' programs (a timing file's, or timed for the
// counted flows): a counted light SUMO runs without right of way (traffic_light_unregulated)
// becomes an ordinary traffic light, or its permitted turns would drive through their foes.
void regulate_counted_lights(Work& w, bool counted_programs) {
    if (!(w.timing || counted_programs)) return;
    std::vector<std::string> unregulated = signals::unregulated_lights(w.net, w.result.sites);
    if (unregulated.empty()) return;
    signals::regulate(w.net, unregulated, w.staged.net());
    reload_network(w, false);
    w.result.warnings.push_back("signals: junction(s) " + join(unregulated, ", ") +
                                " of type traffic_light_unregulated (SUMO gives their links no right of way) are "
                                "made traffic_light for the programs reconstruct writes");
}

// Stage: the main road's right of way (signals/right_of_way.hpp) at the corridor's uncounted
// junctions, where the map makes it yield to a side street. The main road is the demand's
// (demand::find_corridor: the path that links the counted intersections, found from topology).
void give_main_road_right_of_way(Work& w) {
    if (w.config.keep_map_control) return;
    std::unordered_set<std::string> main_road =
        demand::find_corridor(w.net, w.result.movements, w.result.sites, w.config.demand.candidates).main_road;
    std::unordered_set<std::string> counted;
    for (const auto& group : demand::site_groups(w.result.sites)) counted.insert(group.begin(), group.end());
    signals::RightOfWayPlan plan = signals::plan_main_road_priority(w.net, main_road, counted);
    if (plan.empty()) return;
    signals::apply_right_of_way(w.net, plan, w.staged.net());
    reload_network(w, true);
    std::vector<std::string> junctions;
    for (const auto& y : plan.yields) junctions.push_back(y.junction);
    w.result.warnings.push_back(
        "right of way: the map makes the main road yield to a side street at " + std::to_string(junctions.size()) +
        " uncounted junction(s) (" + join(junctions, ", ") +
        "); its edges there get a priority above the side streets' (netconvert; --keep-map-control keeps the "
        "map's right of way)");
    for (const auto& y : signals::plan_main_road_priority(w.net, main_road, counted).yields)
        w.result.warnings.push_back("right of way: junction " + y.junction + ": the main road still yields to " +
                                    join(y.yields_to, ", "));
    w.result.right_of_way = std::move(plan);
}

// Stage: crop to the corridor (lib/crop), opt-in. netconvert keeps edge and junction ids.
void crop_corridor(Work& w) {
    if (!w.config.crop_corridor) return;
    auto crop = crop::crop_to_corridor(w.net, w.result.movements, w.staged.net());
    reload_network(w, true);
    stage("cropped to the corridor: " + std::to_string(crop.kept.size()) + " edges kept (" +
          std::to_string(crop.stubs.size()) + " entry/exit stubs)");
}

// The lane plan of either lanes stage with the pocket storage its short approaches need
// (signals::plan_pocket_storage, on each site's cycle), applied to the net; the plan is kept in
// the result. Returns what was done, for the stage line.
std::string apply_lanes_with_storage(Work& w, signals::LanePlan& lanes, const signals::SiteVolumes& volumes,
                                     const std::map<std::string, double>& cycles) {
    auto storage =
        signals::plan_pocket_storage(w.net, w.result.sites, movements::classify_site, lanes, volumes, cycles);
    lanes.approaches.insert(lanes.approaches.end(), storage.begin(), storage.end());
    if (!lanes.empty()) {
        signals::apply_lane_plan(w.net, lanes, w.staged.net());
        reload_network(w, true);
    }
    std::string done = std::to_string(lanes.approaches.size() - storage.size()) + " approaches widened, " +
                       std::to_string(storage.size()) + " pockets lengthened";
    w.result.widened = std::move(lanes.approaches);
    return done;
}

// Stage: stop-bar lanes (lib/signals) from the timing's [Lanes]: approaches with fewer lanes
// than the field are widened (edge ids are kept).
void widen_to_timing_lanes(Work& w) {
    if (!w.timing || w.config.keep_map_lanes) return;
    if (w.net.lefthand()) {
        w.result.warnings.push_back(
            "signals: the net drives on the left (lefthand=\"true\"); the stop-bar lanes of the timing file are not "
            "added, since the lane layout (signals/lanes.hpp) puts right turns at the kerb (as --keep-map-lanes)");
        return;
    }
    signals::LanePlan lanes = signals::plan_stop_bar_lanes(w.net, w.result.sites, *w.timing, movements::classify_site);
    std::map<std::string, double> cycles;
    for (const auto& site : w.result.sites)
        if (const signals::Intersection* in = w.timing->find(signals::timing_id(site)))
            cycles[site.intersection] = in->plan.cycle;
    std::string done = apply_lanes_with_storage(w, lanes, site_volumes(w.period, w.result.sites), cycles);
    stage("stop-bar lanes from " + w.config.signals.string() + ": " + done);
}

// Stage, without a timing file: the turn lanes the counted flows warrant (signals/counted.hpp),
// by the same patch.
void add_counted_turn_lanes(Work& w, const signals::CountedTimingOptions& options) {
    Result& result = w.result;
    const signals::SiteVolumes volumes = site_volumes(w.period, result.sites);
    auto counted = signals::timing_from_counts(w.net, result.sites, volumes, movements::classify_site, options);
    signals::LanePlan lanes =
        signals::plan_stop_bar_lanes(w.net, result.sites, counted.lane_timing, movements::classify_site);
    std::map<std::string, double> cycles;
    for (const auto& site : counted.sites) cycles[site.intersection] = site.cycle;
    std::string done = apply_lanes_with_storage(w, lanes, volumes, cycles);
    int added = 0;
    for (const auto& site : counted.sites)
        for (const auto& change : site.lanes) added += change.lanes_after - change.lanes_before;
    stage("lanes for the counted flows: " + std::to_string(added) + " added, " + done);
    result.counted_timing = std::move(counted.sites);
}

// Stage: right turn on red (lib/signals/lights.hpp): where our programs let right turns go on
// red, netconvert's right-on-red junction logic makes them yield to every foe (every light
// re-guessed: netconvert honours the type only for programs it guesses). Not on a given
// .net.xml: its junction logic and its other lights' programs are the user's (there a right
// turn whose row lacks a green foe waits for its phase, programs.hpp).
void right_turn_on_red(Work& w, bool counted_programs) {
    if (!(w.timing || counted_programs) || !w.config.net_file.empty() || w.net.lefthand()) return;
    auto rtor = signals::right_on_red_junctions(w.net, w.result.sites, w.timing ? &*w.timing : nullptr);
    if (!rtor.empty()) {
        signals::relight(w.net, {}, true, w.staged.net(), rtor);
        reload_network(w, true);
    }
    stage("right turn on red: " + std::to_string(rtor.size()) + " junctions get netconvert's right-on-red logic");
}

// Stage: drivers (lib/calib): SUMO's default car calibrated to the saturation flow; the demand
// stage writes it as the default vType of routes.rou.xml (read before any vehicle, kept by
// calibration rounds).
void calibrate_drivers(Work& w) {
    double saturation =
        w.config.saturation_flow ? *w.config.saturation_flow : (w.timing ? w.timing->ideal_flow() : 0.0);
    if (saturation <= 0) return;
    fs::path work = w.staging.path() / ".drivers";
    const auto& drivers = w.result.drivers = calib::calibrate_sigma(saturation, work);
    fs::remove_all(work);
    stage("drivers: sigma " + format::csv_number(drivers->sigma, 3) + " for a saturation flow of " +
          format::csv_number(saturation, 0) + " veh/h per lane (measured " + format::csv_number(drivers->measured, 0) +
          ")" + (drivers->clamped ? "; the target is beyond what sigma 0-1 reaches" : ""));
}

// Stage: demand (lib/demand): candidate routes, the fit (or jtrrouter), routes.rou.xml, fit.json.
void fit_demand(Work& w) {
    demand::DemandOptions options = w.config.demand;
    options.begin = w.config.begin;
    if (options.begin) *options.begin -= w.config.warmup;
    if (w.result.drivers) options.vtypes = calib::default_vtype(*w.result.drivers);
    options.end = w.config.end;
    stage(std::string("demand: ") + demand::router_name(options.router) + ", endpoints " +
          demand::endpoints_name(options.candidates.endpoints));
    fs::path work = w.staging.path() / ".demand";
    w.result.demand = demand::run_demand({w.net, w.result.movements, w.inputs.counts, w.result.sites}, options,
                                         w.staging.path(), work)
                          .figures;
    fs::remove_all(work);
}

// Stage: signals (lib/signals): programs from the timing as tls.add.xml (re-timed for the
// counted flows with --resplit); a site whose timing cannot be mapped keeps netconvert's
// program, with a warning that says why.
void write_timed_programs(Work& w) {
    Result& result = w.result;
    signals::Timing& timing = *w.timing;
    if (w.config.resplit) {
        std::vector<std::string> notes;
        for (const auto& site : result.sites) {
            auto it = timing.intersections.find(signals::timing_id(site));
            if (it == timing.intersections.end()) continue;
            it->second = signals::resplit(it->second, counted_flows(w.period, site.intersection), {}, notes);
        }
        for (const auto& n : notes) stage("signals: " + n);
        result.resplit_notes = std::move(notes);
    }
    stage("signal programs from " + w.config.signals.string());
    signals::ProgramSet programs = signals::build_programs(w.net, result.sites, timing, movements::classify_site);
    // no two crossing links green together: ours (an error), netconvert's (a warning)
    for (auto& warning : signals::check_greens(w.net, programs)) result.warnings.push_back(std::move(warning));
    signals::write_tls(programs, w.staged.tls());
    result.warnings.insert(result.warnings.end(), timing.warnings.begin(), timing.warnings.end());
    result.warnings.insert(result.warnings.end(), programs.warnings.begin(), programs.warnings.end());
    stage(std::to_string(programs.programs.size()) + " signal programs written, " +
          std::to_string(programs.kept.size()) + " sites keep netconvert's");
}

// Stage: write movements.csv, counts.csv, reconstruct.json; returns manifest.json's contents,
// written too.
nlohmann::json write_scenario(const Work& w, const mapbuild::BuildResult& build) {
    const Result& result = w.result;
    write_file_atomic(w.staged.movements(), movements::to_csv(result.movements));
    write_file_atomic(w.staged.counts(), counts::to_long_csv(w.period));
    SiteRecords records;
    for (const auto& site : result.counted_timing)
        records[site.intersection]["signal_timing"] = counted_site_json(site);
    for (const auto& site : result.sites)
        if (auto it = result.made_lights.find(site.junction); it != result.made_lights.end())
            records[site.intersection]["made_traffic_light"] = it->second;
    write_file_atomic(w.staged.reconstruct_log(),
                      reconstruct_log(result.movements, result.sites, w.inputs.counts, result.warnings, result.widened,
                                      records, result.right_of_way)
                              .dump(2) +
                          "\n");
    const ReconstructConfig& config = w.config;
    nlohmann::json manifest_json = manifest(config, build, w.inputs.counts);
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
    write_file_atomic(w.staged.manifest(), manifest_json.dump(2) + "\n");
    return manifest_json;
}

// Stage: calibration (lib/calib): up to K rounds of simulate, compare, correct routes.rou.xml in
// DIR (the best round is kept; manifest.json gets every round's figures). The scenario just
// written is handed over in memory: the loop reads back none of it but the route file, once
// (the demand's routes as SUMO reads them).
void calibrate_routes(Work& w, nlohmann::json manifest_json) {
    if (w.config.calibrate_rounds <= 0) return;
    calib::CalibrateOptions calibration;
    calibration.rounds = w.config.calibrate_rounds;
    calibration.report.scenario = w.staged.dir;
    calibration.report.begin = w.config.begin;
    calibration.report.end = w.config.end;
    calibration.report.seed = w.config.demand.seed;
    geh::Scenario scenario{w.staged,
                           std::move(w.net),
                           w.result.movements,
                           w.period,
                           demand::read_routes(w.staged.routes()),
                           std::move(manifest_json)};
    auto calibrated = calib::calibrate(calibration, scenario);
    const auto& best = calibrated.rounds[calibrated.best_round].overall;
    stage("calibration: best round " + std::to_string(calibrated.best_round) + " of " +
          std::to_string(calibrated.rounds.size() - 1) + ", GEH < 5 for " +
          format::csv_number(100 * best.share_geh5, 1) + "% of movement-intervals" +
          (calibrated.passed ? " (passes)" : " (acceptance not met)"));
}

// Whether the counted sites get programs timed for the counted flows (signals/counted.hpp): not
// with a timing file or --keep-net-programs, and not on a left-hand net, since those programs,
// the turn lanes they warrant and their lane layout take the left turn for the one that crosses
// oncoming traffic and the right turn for the kerb's.
bool use_counted_programs(Work& w) {
    if (w.timing || w.config.keep_net_programs) return false;
    if (!w.net.lefthand()) return true;
    w.result.warnings.push_back(
        "signals: the net drives on the left (lefthand=\"true\"); programs and turn lanes timed for the counted "
        "flows assume right-hand traffic, so the net's own programs and lanes are kept (as --keep-net-programs "
        "--keep-map-lanes)");
    return false;
}

// A site whose counts mostly find no movement at its junction is most likely placed on the wrong
// junction (a dead-end stub beside a crossing, a map cut short): the scenario would leave its
// traffic out and still pass, so it is said.
void warn_poorly_mapped_sites(Work& w) {
    for (const auto& s : w.result.movements.summary)
        if (s.counted > 0 && s.share() < 0.5)
            w.result.warnings.push_back("intersection " + s.intersection + " (junction " + s.junction + "): only " +
                                        format::csv_number(100 * s.share(), 1) + "% of its " +
                                        format::csv_number(s.counted, 0) +
                                        " counted vehicles map to a movement of that junction; is the site on "
                                        "the right junction? (reconstruct.json \"unmatched\" says why)");
}

// The network stages: load, lights, sites, movements, crop, right of way, lanes (each may rewrite
// the net). Returns whether the counted sites get programs timed for the counted flows.
bool build_network_stages(Work& w, const mapbuild::BuildResult& build, const signals::CountedTimingOptions& counted) {
    load_network(w, build);
    const bool counted_programs = use_counted_programs(w);
    light_timed_sites(w);
    if (counted_programs) light_overloaded_sites(w);
    regulate_counted_lights(w, counted_programs);
    w.result.movements = movements::map_movements(w.net, w.inputs.counts, w.result.sites);
    crop_corridor(w);
    give_main_road_right_of_way(w);
    widen_to_timing_lanes(w);
    if (counted_programs && !w.config.keep_map_lanes) add_counted_turn_lanes(w, counted);
    right_turn_on_red(w, counted_programs);
    return counted_programs;
}

}  // namespace

Result run(const ReconstructConfig& config) {
    validate(config);
    // The output is claimed before any work, so a refused --out costs nothing.
    std::vector<fs::path> claimed_inputs{config.map, config.net_file, config.sites, config.signals};
    claimed_inputs.insert(claimed_inputs.end(), config.counts.paths.begin(), config.counts.paths.end());
    OutputClaim claim(config.out, "reconstruct", claimed_inputs);
    Result result;
    result.paths.dir = config.out;

    // inputs (counts, sites, and the timing of lib/signals) before the network: bad input fails fast
    Inputs inputs = load_inputs(config);
    result.warnings = inputs.counts.warnings;
    std::optional<signals::Timing> timing;
    if (!config.signals.empty()) timing = signals::read_utdf(config.signals);

    StagingDir staging(claim);
    Work w{config,
           inputs,
           timing,
           staging,
           ScenarioPaths{staging.path()},
           result,
           {},
           period_counts(inputs.counts, config)};
    stage("building the network from " + map_source(config).string());
    mapbuild::BuildResult build = prepare_network(config, w.staged.net());
    result.warnings.insert(result.warnings.end(), build.warnings.begin(), build.warnings.end());

    signals::CountedTimingOptions counted_options;
    if (config.saturation_flow.value_or(0) > 0) counted_options.saturation_per_lane = *config.saturation_flow;
    const bool counted_programs = build_network_stages(w, build, counted_options);
    warn_poorly_mapped_sites(w);
    calibrate_drivers(w);
    fit_demand(w);
    if (timing) {
        write_timed_programs(w);
    } else if (counted_programs) {
        write_counted_programs(w.net, w.period, counted_options, w.staged.tls(), result);
    } else {
        // netconvert's programs are the pack's tl baseline
        for (auto& warning : signals::check_greens(w.net, {})) result.warnings.push_back(std::move(warning));
    }
    calibrate_routes(w, write_scenario(w, build));
    staging.commit();

    for (const auto& warning : result.warnings) warn("reconstruct", warning);
    for (const auto& n : result.movements.notes) stage("note: " + n);
    std::cerr << summary_text(result.movements);
    return result;
}

}  // namespace crossroads::reconstruct
