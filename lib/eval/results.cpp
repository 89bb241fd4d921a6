#include "eval/results.hpp"
#include "core/xml.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"
#include "csv/reader.hpp"
#include "eval/options.hpp"
#include "format/csv.hpp"
#include "format/svg.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace crossroads::eval {

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
double spread(const std::vector<double>& v) {
    if (v.size() < 2) return 0.0;
    double m = mean(v), s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}
namespace fs = std::filesystem;
using nlohmann::json;

void Results::append(const Results& o) {
    rows.insert(rows.end(), o.rows.begin(), o.rows.end());
    series.insert(series.end(), o.series.begin(), o.series.end());
    runs.insert(runs.end(), o.runs.begin(), o.runs.end());
    collisions.insert(collisions.end(), o.collisions.begin(), o.collisions.end());
}

namespace {

const std::vector<std::string> kResultColumns{"policy",
                                              "rv_rate",
                                              "seed",
                                              "intersection",
                                              "stream",
                                              "vehicles",
                                              "avg_waiting_time",
                                              "throughput_vph",
                                              "mean_speed",
                                              "conflict_rate",
                                              "collisions",
                                              "teleports",
                                              "collisions_foe_links",
                                              "collisions_junction_other",
                                              "collisions_lane"};
const std::vector<std::string> kCollisionColumns{
    "policy",       "rv_rate",       "seed",        "step",          "collider",    "victim",
    "type",         "lane",          "junction",    "collider_lane", "victim_lane", "collider_speed",
    "victim_speed", "collider_link", "victim_link", "foes",          "class"};
const std::vector<std::string> kSeriesColumns{
    "policy",           "rv_rate",         "seed",     "step",        "vehicles",
    "avg_waiting_time", "mean_speed_zone", "rv_share", "queue_error", "waiting_error"};

std::string num(double v, int decimals = 3) {
    return format::csv_number(v, decimals);
}

// Reads a CSV with exactly `columns` as header and calls `row` with a field getter per line.
template <typename F>
void read_csv(const fs::path& path, const std::vector<std::string>& columns, F&& row) {
    csv::File file(path);
    if (file.header() != columns)
        throw InputError(path.string(), file.header_line(), "", "expected the header '" + join(columns, ",") + "'");
    for (std::vector<std::string> fields; file.next(fields);) {
        long number = file.line();
        if (fields.size() != columns.size())
            throw InputError(
                path.string(), number, "",
                "expected " + std::to_string(columns.size()) + " fields, found " + std::to_string(fields.size()));
        auto get = [&](size_t k) -> const std::string& { return fields[k]; };
        auto real = [&](size_t k) {
            auto v = parse_double(fields[k]);
            if (!v) throw InputError(path.string(), number, columns[k], "not a number: '" + fields[k] + "'");
            return *v;
        };
        auto integer = [&](size_t k) {
            auto v = parse_integer(fields[k]);
            if (!v) throw InputError(path.string(), number, columns[k], "not a whole number: '" + fields[k] + "'");
            return static_cast<long>(*v);
        };
        row(get, real, integer);
    }
}

json run_json(const RunInfo& r) {
    json j{{"policy", r.policy},
           {"rv_rate", r.rv_rate},
           {"seed", r.seed},
           {"steps", r.steps},
           {"warmup", r.warmup},
           {"event", r.event},
           {"mean_speed_zone", r.mean_speed_zone},
           {"congested", r.congested},
           {"avg_waiting_time", r.avg_waiting_time},
           {"vehicles_inserted", r.vehicles_inserted},
           {"wall_seconds", r.wall_seconds},
           {"loop_seconds", r.loop_seconds},
           {"sumo_seconds", r.sumo_seconds},
           {"vehicle_steps", r.vehicle_steps}};
    j["event_step"] = r.event_step ? json(*r.event_step) : json(nullptr);
    j["mean_speed_zone_after"] = r.mean_speed_zone_after ? json(*r.mean_speed_zone_after) : json(nullptr);
    return j;
}

// The scenario-wide row of a run (intersection "all", stream "all").
const ResultRow* overall_row(const std::vector<ResultRow>& rows, const std::string& policy, double rate, long seed) {
    for (const auto& r : rows)
        if (r.policy == policy && r.rv_rate == rate && r.seed == seed && r.intersection == "all" && r.stream == "all")
            return &r;
    return nullptr;
}

}  // namespace

std::string results_csv(const std::vector<ResultRow>& rows) {
    format::CsvWriter w(kResultColumns);
    for (const auto& r : rows)
        w.row({r.policy, num(r.rv_rate, 4), std::to_string(r.seed), r.intersection, r.stream,
               std::to_string(r.vehicles), num(r.avg_waiting_time), num(r.throughput_vph, 1), num(r.mean_speed),
               r.conflict_rate ? num(*r.conflict_rate, 5) : "", std::to_string(r.collisions),
               std::to_string(r.teleports), std::to_string(r.collisions_foe_links),
               std::to_string(r.collisions_junction_other), std::to_string(r.collisions_lane)});
    return w.str();
}

std::string series_csv(const std::vector<SeriesRow>& rows) {
    format::CsvWriter w(kSeriesColumns);
    for (const auto& r : rows)
        w.row({r.policy, num(r.rv_rate, 4), std::to_string(r.seed), std::to_string(r.step), std::to_string(r.vehicles),
               num(r.avg_waiting_time), num(r.mean_speed_zone), num(r.rv_share, 4),
               r.queue_error ? num(*r.queue_error, 2) : "", r.waiting_error ? num(*r.waiting_error, 2) : ""});
    return w.str();
}

std::vector<ResultRow> read_results_csv(const fs::path& path) {
    std::vector<ResultRow> rows;
    read_csv(path, kResultColumns, [&](auto get, auto real, auto integer) {
        ResultRow r;
        r.policy = get(0);
        r.rv_rate = real(1);
        r.seed = integer(2);
        r.intersection = get(3);
        r.stream = get(4);
        r.vehicles = integer(5);
        r.avg_waiting_time = real(6);
        r.throughput_vph = real(7);
        r.mean_speed = real(8);
        if (!get(9).empty()) r.conflict_rate = real(9);
        r.collisions = integer(10);
        r.teleports = integer(11);
        r.collisions_foe_links = integer(12);
        r.collisions_junction_other = integer(13);
        r.collisions_lane = integer(14);
        rows.push_back(std::move(r));
    });
    return rows;
}

std::string collisions_csv(const std::vector<CollisionRow>& rows) {
    format::CsvWriter w(kCollisionColumns);
    for (const auto& r : rows)
        w.row({r.policy, num(r.rv_rate, 4), std::to_string(r.seed), std::to_string(r.step), r.collider, r.victim,
               r.type, r.lane, r.junction, r.collider_lane, r.victim_lane, num(r.collider_speed, 2),
               num(r.victim_speed, 2), std::to_string(r.collider_link), std::to_string(r.victim_link),
               r.foes ? "1" : "0", collision_class_name(r.cls)});
    return w.str();
}

std::vector<CollisionRow> read_collisions_csv(const fs::path& path) {
    std::vector<CollisionRow> rows;
    long line = 1;
    read_csv(path, kCollisionColumns, [&](auto get, auto real, auto integer) {
        ++line;
        CollisionRow r;
        r.policy = get(0);
        r.rv_rate = real(1);
        r.seed = integer(2);
        r.step = integer(3);
        r.collider = get(4);
        r.victim = get(5);
        r.type = get(6);
        r.lane = get(7);
        r.junction = get(8);
        r.collider_lane = get(9);
        r.victim_lane = get(10);
        r.collider_speed = real(11);
        r.victim_speed = real(12);
        r.collider_link = static_cast<int>(integer(13));
        r.victim_link = static_cast<int>(integer(14));
        r.foes = integer(15) != 0;
        auto cls = parse_collision_class(get(16));
        if (!cls) throw InputError(path.string(), line, "class", "unknown collision class '" + get(16) + "'");
        r.cls = *cls;
        rows.push_back(std::move(r));
    });
    return rows;
}

std::vector<SeriesRow> read_series_csv(const fs::path& path) {
    std::vector<SeriesRow> rows;
    read_csv(path, kSeriesColumns, [&](auto get, auto real, auto integer) {
        SeriesRow r;
        r.policy = get(0);
        r.rv_rate = real(1);
        r.seed = integer(2);
        r.step = integer(3);
        r.vehicles = integer(4);
        r.avg_waiting_time = real(5);
        r.mean_speed_zone = real(6);
        r.rv_share = real(7);
        if (!get(8).empty()) r.queue_error = real(8);
        if (!get(9).empty()) r.waiting_error = real(9);
        rows.push_back(std::move(r));
    });
    return rows;
}

std::string summary_json(const Results& results, const std::string& meta_json) {
    json out;
    out["format"] = "crossroads-eval-summary";
    out["version"] = 1;
    out["config"] = json::parse(meta_json);
    json runs = json::array();
    for (const auto& r : results.runs) runs.push_back(run_json(r));
    out["runs"] = runs;
    // Mean and spread over seeds, per policy, rate and event, of the scenario-wide row.
    std::map<std::tuple<std::string, double, std::string>, std::vector<const RunInfo*>> groups;
    for (const auto& r : results.runs) groups[{r.policy, r.rv_rate, r.event}].push_back(&r);
    json agg = json::array();
    for (const auto& [key, members] : groups) {
        std::vector<double> awt, thr, speed, conflict, zone_speed;
        long collisions = 0, teleports = 0, congested = 0, foe_links = 0;
        for (const RunInfo* r : members) {
            const ResultRow* row = overall_row(results.rows, r->policy, r->rv_rate, r->seed);
            if (!row) continue;
            awt.push_back(row->avg_waiting_time);
            thr.push_back(row->throughput_vph);
            speed.push_back(row->mean_speed);
            if (row->conflict_rate) conflict.push_back(*row->conflict_rate);
            zone_speed.push_back(r->mean_speed_zone_after ? *r->mean_speed_zone_after : r->mean_speed_zone);
            collisions += row->collisions;
            foe_links += row->collisions_foe_links;
            teleports += row->teleports;
            congested += r->congested ? 1 : 0;
        }
        json g{{"policy", std::get<0>(key)},
               {"rv_rate", std::get<1>(key)},
               {"event", std::get<2>(key)},
               {"seeds", awt.size()},
               {"avg_waiting_time", {{"mean", mean(awt)}, {"spread", spread(awt)}}},
               {"throughput_vph", {{"mean", mean(thr)}, {"spread", spread(thr)}}},
               {"mean_speed", {{"mean", mean(speed)}, {"spread", spread(speed)}}},
               {"mean_speed_zone", {{"mean", mean(zone_speed)}, {"spread", spread(zone_speed)}}},
               {"congested_runs", congested},
               {"collisions", collisions},
               {"collisions_foe_links", foe_links},
               {"teleports", teleports}};
        g["conflict_rate"] =
            conflict.empty() ? json(nullptr) : json{{"mean", mean(conflict)}, {"spread", spread(conflict)}};
        agg.push_back(g);
    }
    out["aggregates"] = agg;
    return out.dump(2) + "\n";
}

std::vector<RunInfo> read_runs(const fs::path& path) {
    json j;
    try {
        j = json::parse(read_file(path));
    } catch (const json::exception& e) {
        throw InputError(path.string(), std::string("not valid JSON: ") + e.what());
    }
    if (j.value("format", "") != "crossroads-eval-summary")
        throw InputError(path.string(), 0, "format", "not an eval summary (expected \"crossroads-eval-summary\")");
    std::vector<RunInfo> runs;
    try {
        for (const auto& r : j.at("runs")) {
            RunInfo info;
            info.policy = r.at("policy").get<std::string>();
            info.rv_rate = r.at("rv_rate").get<double>();
            info.seed = r.at("seed").get<long>();
            info.steps = r.at("steps").get<int>();
            info.warmup = r.at("warmup").get<int>();
            info.event = r.at("event").get<std::string>();
            if (!r.at("event_step").is_null()) info.event_step = r.at("event_step").get<int>();
            info.mean_speed_zone = r.at("mean_speed_zone").get<double>();
            if (!r.at("mean_speed_zone_after").is_null())
                info.mean_speed_zone_after = r.at("mean_speed_zone_after").get<double>();
            info.congested = r.at("congested").get<bool>();
            info.avg_waiting_time = r.at("avg_waiting_time").get<double>();
            info.vehicles_inserted = r.at("vehicles_inserted").get<long>();
            info.wall_seconds = r.at("wall_seconds").get<double>();
            info.loop_seconds = r.value("loop_seconds", 0.0);
            info.sumo_seconds = r.value("sumo_seconds", 0.0);
            info.vehicle_steps = r.at("vehicle_steps").get<double>();
            runs.push_back(info);
        }
    } catch (const json::exception& e) {
        throw InputError(path.string(), 0, "runs", e.what());
    }
    return runs;
}

Plots plots(const Results& results) {
    Plots out;
    // Waiting time against RV rate per policy (mean over seeds), runs without an event.
    std::map<std::string, std::map<double, std::vector<double>>> by_policy;
    for (const auto& run : results.runs) {
        if (!run.event.empty()) continue;
        if (const ResultRow* row = overall_row(results.rows, run.policy, run.rv_rate, run.seed))
            by_policy[run.policy][run.rv_rate].push_back(row->avg_waiting_time);
    }
    if (!by_policy.empty()) {
        std::vector<format::Series> series;
        for (const auto& [policy, rates] : by_policy) {
            format::Series s{policy, {}, {}};
            for (const auto& [rate, values] : rates) {
                s.x.push_back(rate * 100);
                s.y.push_back(mean(values));
            }
            series.push_back(std::move(s));
        }
        out.waiting_vs_rate = format::svg_lines(series, {"Average waiting time per vehicle (all intersections)",
                                                         "RV rate (%)", "average waiting time (s)", true, 640, 420});
    }
    // Waiting time (and zone speed) over time for blackout and drop runs.
    std::vector<format::Series> waiting, speed;
    for (const auto& run : results.runs) {
        if (run.event.empty()) continue;
        if (out.event.empty() && run.event_step) out.event = run.event + " at step " + std::to_string(*run.event_step);
        std::string name =
            run.policy + " " + std::to_string(rate_percent(run.rv_rate)) + "% RV s" + std::to_string(run.seed);
        format::Series w{name, {}, {}}, v{name, {}, {}};
        for (const auto& s : results.series)
            if (s.policy == run.policy && s.rv_rate == run.rv_rate && s.seed == run.seed) {
                w.x.push_back(static_cast<double>(s.step));
                w.y.push_back(s.avg_waiting_time);
                v.x.push_back(static_cast<double>(s.step));
                v.y.push_back(s.mean_speed_zone);
            }
        waiting.push_back(std::move(w));
        speed.push_back(std::move(v));
    }
    if (!waiting.empty()) {
        out.waiting_over_time =
            format::svg_lines(waiting, {"Mean waiting time of the vehicles in the control zones (" + out.event + ")",
                                        "step (s)", "waiting time (s)", false, 640, 420});
        out.speed_over_time = format::svg_lines(speed, {"Mean speed in the control zones (congested below 1 m/s)",
                                                        "step (s)", "speed (m/s)", false, 640, 420});
    }
    return out;
}

std::string report_html(const Results& results, const std::string& title) {
    std::ostringstream body;
    Plots p = plots(results);
    if (!p.waiting_vs_rate.empty()) body << "<h2>Average waiting time against RV rate</h2>\n" << p.waiting_vs_rate;
    if (!p.waiting_over_time.empty())
        body << "<h2>Waiting time over time (" << xml_escape(p.event) << ")</h2>\n"
             << p.waiting_over_time << p.speed_over_time;
    // The table of runs.
    body << "<h2>Runs</h2>\n<table>\n<tr><th>policy</th><th>RV rate</th><th>seed</th><th>event</th><th>vehicles</th>"
            "<th>avg waiting (s)</th><th>throughput (veh/h)</th><th>mean zone speed (m/s)</th><th>conflict rate</th>"
            "<th>collisions</th><th>teleports</th><th>congested</th></tr>\n";
    for (const auto& run : results.runs) {
        const ResultRow* row = overall_row(results.rows, run.policy, run.rv_rate, run.seed);
        if (!row) continue;
        double zone = run.mean_speed_zone_after ? *run.mean_speed_zone_after : run.mean_speed_zone;
        body << "<tr><td>" << xml_escape(run.policy) << "</td><td>" << num(run.rv_rate, 2) << "</td><td>" << run.seed
             << "</td><td>" << xml_escape(run.event.empty() ? "-" : run.event + "@" + std::to_string(*run.event_step))
             << "</td><td>" << row->vehicles << "</td><td>" << num(row->avg_waiting_time, 2) << "</td><td>"
             << num(row->throughput_vph, 0) << "</td><td>" << num(zone, 2) << "</td><td>"
             << (row->conflict_rate ? num(*row->conflict_rate, 4) : "-") << "</td><td>" << row->collisions
             << "</td><td>" << row->teleports << "</td><td class=\"" << (run.congested ? "fail\">yes" : "pass\">no")
             << "</td></tr>\n";
    }
    body << "</table>\n";
    return format::html_page(title, body.str());
}

void write_outputs(StagingDir& staging, const Results& results, const std::string& meta_json,
                   const std::string& title) {
    write_file_atomic(staging / "results.csv", results_csv(results.rows));
    write_file_atomic(staging / "series.csv", series_csv(results.series));
    write_file_atomic(staging / "collisions.csv", collisions_csv(results.collisions));
    write_file_atomic(staging / "summary.json", summary_json(results, meta_json));
    write_file_atomic(staging / "report.html", report_html(results, title));
    // The plots also as files of their own, for papers and slides.
    Plots p = plots(results);
    if (!p.waiting_vs_rate.empty()) write_file_atomic(staging / "waiting_vs_rv_rate.svg", p.waiting_vs_rate);
    if (!p.waiting_over_time.empty()) write_file_atomic(staging / "waiting_over_time.svg", p.waiting_over_time);
    if (!p.speed_over_time.empty()) write_file_atomic(staging / "zone_speed_over_time.svg", p.speed_over_time);
    staging.commit();
}

Results read_outputs(const fs::path& dir) {
    Results r;
    for (const char* name : {"results.csv", "series.csv", "summary.json"})
        if (!fs::exists(dir / name))
            throw InputError((dir / name).string(),
                             "missing: not an eval output directory (results.csv, series.csv, summary.json)");
    r.rows = read_results_csv(dir / "results.csv");
    r.series = read_series_csv(dir / "series.csv");
    r.runs = read_runs(dir / "summary.json");
    if (fs::exists(dir / "collisions.csv")) r.collisions = read_collisions_csv(dir / "collisions.csv");
    return r;
}

}  // namespace crossroads::eval
