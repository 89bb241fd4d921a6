#include "geh/report.hpp"
#include "core/xml.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/progress.hpp"
#include "core/ranges.hpp"
#include "core/scenario.hpp"
#include "core/text.hpp"
#include "demand/vehicles.hpp"
#include "format/csv.hpp"
#include "format/svg.hpp"
#include "net/network.hpp"
#include "sumo/tools.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace crossroads::geh {
namespace fs = std::filesystem;

Verdict judge(const Statistics& s, const Acceptance& a) {
    Verdict v;
    char line[256];
    if (s.movement_intervals == 0) {
        v.failures.push_back("no movement-interval was compared (no counts inside the period?)");
    } else {
        if (s.share_geh5 < a.min_share_geh5) {
            std::snprintf(line, sizeof line, "GEH < 5 for %.1f%% of movement-intervals; at least %.1f%% required",
                          100 * s.share_geh5, 100 * a.min_share_geh5);
            v.failures.push_back(line);
        }
        if (!(s.total_geh < a.max_total_geh)) {
            std::snprintf(line, sizeof line, "GEH of the total flow is %.2f; below %.2f required", s.total_geh,
                          a.max_total_geh);
            v.failures.push_back(line);
        }
    }
    v.passed = v.failures.empty();
    return v;
}

namespace {

std::string pct(double share) {
    return format_percent(share, 1);
}
std::string fixed(double v, int decimals = 2) {
    return format_fixed(v, decimals);
}

nlohmann::json stats_json(const Statistics& s) {
    return {{"movement_intervals", s.movement_intervals},
            {"share_geh_below_3", s.share_geh3},
            {"share_geh_below_5", s.share_geh5},
            {"share_geh_below_10", s.share_geh10},
            {"mean_geh", s.mean_geh},
            {"max_geh", s.max_geh},
            {"total_observed_hourly", s.total_observed_hourly},
            {"total_simulated_hourly", s.total_simulated_hourly},
            {"total_geh", s.total_geh},
            {"r_squared", s.r_squared},
            {"slope", s.slope},
            {"intercept", s.intercept},
            {"rmse", s.rmse},
            {"observed_vehicles", s.observed_vehicles},
            {"simulated_vehicles", s.simulated_vehicles}};
}

nlohmann::json run_json(const RunStats& r) {
    return {{"seed", r.seed},
            {"loaded", r.loaded},
            {"inserted", r.inserted},
            {"running_at_end", r.running},
            {"backlog", r.backlog},
            {"teleports", r.teleports},
            {"arrived", r.arrived},
            {"mean_route_length_m", r.mean_route_length},
            {"mean_time_loss_s", r.mean_time_loss},
            {"mean_duration_s", r.mean_duration},
            {"wall_seconds", r.wall_seconds},
            {"steps_per_second", r.steps_per_second}};
}

struct Spread {
    double mean = 0, sd = 0, min = 0, max = 0;
};
template <class F>
Spread spread(const std::vector<Statistics>& v, F f) {
    Spread s;
    if (v.empty()) return s;
    s.min = s.max = f(v.front());
    for (const auto& x : v) {
        double y = f(x);
        s.mean += y;
        s.min = std::min(s.min, y);
        s.max = std::max(s.max, y);
    }
    s.mean /= static_cast<double>(v.size());
    if (v.size() > 1) {
        double ss = 0;
        for (const auto& x : v) ss += (f(x) - s.mean) * (f(x) - s.mean);
        s.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
    }
    return s;
}

double mean_of(const std::vector<RunStats>& runs, double RunStats::*field) {
    double s = 0;
    for (const auto& r : runs) s += r.*field;
    return runs.empty() ? 0 : s / static_cast<double>(runs.size());
}
double mean_of(const std::vector<RunStats>& runs, long RunStats::*field) {
    double s = 0;
    for (const auto& r : runs) s += static_cast<double>(r.*field);
    return runs.empty() ? 0 : s / static_cast<double>(runs.size());
}

// Whole-period rows of one intersection, worst GEH first.
std::vector<const ComparisonRow*> worst_first(const Report& r, const std::string& intersection) {
    std::vector<const ComparisonRow*> out;
    for (const auto& row : r.rows)
        if (row.whole_period && row.intersection == intersection) out.push_back(&row);
    std::stable_sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->geh() > b->geh(); });
    return out;
}

// Per movement: how many of its intervals pass, and its worst interval's GEH.
std::pair<std::string, double> interval_summary(const Report& r, const ComparisonRow& whole) {
    int n = 0, pass = 0;
    double worst = 0;
    for (const auto& row : r.rows)
        if (!row.whole_period && row.intersection == whole.intersection && row.approach == whole.approach &&
            row.movement == whole.movement) {
            ++n;
            pass += row.geh() < 5;
            worst = std::max(worst, row.geh());
        }
    return {std::to_string(pass) + "/" + std::to_string(n), worst};
}

double uncompared_total(const Report& r) {
    double total = 0;
    for (const auto& [movement, vehicles] : r.uncompared) total += vehicles;
    return total;
}

// "48 counted vehicles in 1 movement (J2 NBU 48)".
std::string uncompared_text(const Report& r) {
    std::string list;
    for (const auto& [movement, vehicles] : r.uncompared)
        list += (list.empty() ? "" : ", ") + movement + " " + format::csv_number(vehicles, 0);
    return format::csv_number(uncompared_total(r), 0) + " counted vehicles in " + std::to_string(r.uncompared.size()) +
           " movement(s) (" + list + ")";
}

std::string plausibility_lines(const Report& r, const char* row_start, const char* sep, const char* row_end) {
    std::ostringstream s;
    auto row = [&](const std::string& a, const std::string& b) { s << row_start << a << sep << b << row_end; };
    double inserted = mean_of(r.runs, &RunStats::inserted);
    row("vehicles in the route file (departing in the period)", fixed(r.route_vehicles, 0));
    if (r.warmup_vehicles > 0) row("vehicles departing in the warm-up before the period", fixed(r.warmup_vehicles, 0));
    row("vehicles inserted (mean over seeds; the warm-up's included)", fixed(inserted, 1));
    row("sum of the compared counts (a vehicle is counted at every site it passes)", fixed(r.counts_total, 0));
    row("inserted per counted vehicle", r.counts_total > 0 ? fixed(inserted / r.counts_total, 3) : "-");
    if (!r.uncompared.empty()) row("counted but not compared (the scenario has no such movement)", uncompared_text(r));
    row("insertion backlog (never inserted, " + fixed(r.drain, 0) + " s after the period)",
        fixed(mean_of(r.runs, &RunStats::backlog), 1));
    row("teleports", fixed(mean_of(r.runs, &RunStats::teleports), 1));
    row("mean route length of completed trips (m)", fixed(mean_of(r.runs, &RunStats::mean_route_length), 1));
    row("mean time loss of completed trips (s)", fixed(mean_of(r.runs, &RunStats::mean_time_loss), 1));
    return s.str();
}

const IntersectionDiagnosis* site_diagnosis(const Report& r, const std::string& site) {
    if (!r.diagnosis) return nullptr;
    for (const auto& d : r.diagnosis->intersections)
        if (d.site == site) return &d;
    return nullptr;
}

std::string scatter_of(const Report& r, const std::string& intersection) {
    std::vector<format::ScatterPoint> points;
    for (const auto& row : r.rows) {
        if (intersection.empty() ? row.whole_period : (!row.whole_period || row.intersection != intersection)) continue;
        std::string label = row.label();
        if (intersection.empty()) label += " " + format_time_of_day(row.begin);
        label += ": observed " + fixed(row.observed_hourly(), 0) + ", simulated " + fixed(row.simulated_hourly(), 0) +
                 " veh/h, GEH " + fixed(row.geh());
        points.push_back({row.observed_hourly(), row.simulated_hourly(), label});
    }
    format::ScatterOptions o;
    o.title = intersection.empty() ? "All movement-intervals" : "Intersection " + intersection + " (whole period)";
    o.x_label = "observed (veh/h)";
    o.y_label = "simulated (veh/h)";
    return format::svg_scatter(points, o);
}

}  // namespace

void validate(const GehReportConfig& config) {
    check_range("--seeds", static_cast<long long>(config.seeds), 1, 100);
    check_range("--seed", static_cast<long long>(config.seed), 0, kMaxSeed - config.seeds + 1);
    check_range("--time-to-teleport", config.time_to_teleport, -1, 86400);
    check_range("--drain", config.drain, 0, 86400);
    check_range("--min-share-geh5", config.acceptance.min_share_geh5, 0, 1);
    check_range("--max-total-geh", config.acceptance.max_total_geh, 0, 1000);
}

Report evaluate(const GehReportConfig& config) {
    validate(config);
    return evaluate(config, load_scenario(config.scenario));
}

Report evaluate(const GehReportConfig& config, const Scenario& scenario) {
    validate(config);
    const ScenarioPaths& paths = scenario.paths;
    const auto& net = scenario.net;
    const auto& table = scenario.movements;
    const auto& counts = scenario.counts;
    const auto& routes = scenario.routes;

    Report report;
    report.scenario = paths.dir.string();
    report.sumo_version = sumo::version();
    double first = counts.rows.front().begin, last = counts.rows.front().end;
    for (const auto& c : counts.rows) {
        first = std::min(first, c.begin);
        last = std::max(last, c.end);
    }
    report.begin = config.begin.value_or(first);
    report.end = config.end.value_or(last);
    if (report.end <= report.begin) throw UsageError("the period is empty: --end must be after --begin");

    // The compared period, selected once.
    const counts::Table period = counts::select_period(counts, {report.begin, report.end});
    std::vector<counts::Interval> intervals = period.intervals();
    if (intervals.empty())
        throw InputError(paths.counts().string(), "no count interval inside " + format_time_of_day(report.begin) + "-" +
                                                      format_time_of_day(report.end));
    auto counted = counted_movements(net, table, paths.movements().string());

    sumo::SimulationConfig sim;
    sim.net_file = paths.net();
    sim.route_files = {paths.routes()};
    if (fs::is_regular_file(paths.tls())) sim.additional_files = {paths.tls()};
    // A warm-up (vehicles departing before the period, reconstruct --warmup) is simulated too.
    sim.begin = report.begin;
    for (const auto& v : routes.vehicles) sim.begin = std::min(sim.begin, std::floor(v.depart));
    report.drain = std::max(0.0, config.drain);
    sim.end = report.end + report.drain;
    sim.seed = config.seed;
    sim.time_to_teleport = config.time_to_teleport;
    if (config.write_scenario_config) sumo::write_sumocfg(sim, paths.dir / ScenarioPaths::config_file());

    auto plan = plan_diagnosis(net, counted);
    report.map = map_geometry(net, table, plan);
    std::optional<RunDiagnosis> measured;
    DiagnosisOptions diagnosis_options = config.diagnosis_options;
    diagnosis_options.measure_from = report.begin;
    diagnosis_options.measure_until = report.end;
    std::vector<SimulatedCounts> per_seed;
    TempDir scratch("geh");  // SUMO's statistic output and warnings, read back after each run
    fs::path stats_file = scratch / "stats.xml";
    for (int k = 0; k < config.seeds; ++k) {
        sim.seed = config.seed + k;
        const bool measure = config.diagnose && k == 0;
        auto run = simulate(sim, counted, intervals, stats_file, measure ? &plan : nullptr, diagnosis_options);
        if (run.diagnosis) measured = std::move(run.diagnosis);
        fs::remove(stats_file);
        report.seeds.push_back(sim.seed);
        report.runs.push_back(run.stats);
        if (k == 0) report.inserted = std::move(run.inserted);
        per_seed.push_back(std::move(run.counts));
    }
    report.rows = compare(table, period, per_seed);
    report.overall = statistics(report.rows);
    std::set<std::string> sites;
    for (const auto& row : report.rows) sites.insert(row.intersection);
    for (const auto& s : sites) report.per_intersection.emplace_back(s, statistics(report.rows, s));
    if (config.seeds > 1)
        for (const auto& one : per_seed) report.per_seed.push_back(statistics(compare(table, period, {one})));
    report.route_vehicles =
        static_cast<double>(routes.vehicles_between(report.begin, report.end)) + routes.flow_vehicles;
    report.warmup_vehicles = static_cast<double>(routes.vehicles_between(0, report.begin));
    report.counts_total = report.overall.observed_vehicles;
    for (const auto& r : period.rows)
        if (r.count > 0 && !table.find(r.key()))
            report.uncompared[r.intersection + " " + r.approach + r.movement] += r.count;
    report.verdict = judge(report.overall, config.acceptance);
    if (measured) report.diagnosis = diagnose(plan, *measured, report.rows, diagnosis_options);
    return report;
}

std::string geh_csv(const Report& r) {
    format::CsvWriter csv({"intersection", "junction", "approach", "movement", "from_edge", "to_edge", "begin", "end",
                           "observed", "simulated", "observed_hourly", "simulated_hourly", "geh"});
    for (const auto& row : r.rows)
        csv.row({row.intersection, row.junction, row.approach, std::string(1, row.movement), row.from_edge, row.to_edge,
                 format_time_of_day(row.begin), format_time_of_day(row.end), format::csv_number(row.observed),
                 format::csv_number(row.simulated), format::csv_number(row.observed_hourly()),
                 format::csv_number(row.simulated_hourly()), format::csv_number(row.geh())});
    return csv.str();
}

std::string summary_json(const Report& r) {
    nlohmann::json j = stats_json(r.overall);
    j["scenario"] = r.scenario;
    j["begin"] = format_time_of_day(r.begin);
    j["end"] = format_time_of_day(r.end);
    j["sumo_version"] = r.sumo_version;
    j["seeds"] = r.seeds;
    j["seed"] = r.seeds.empty() ? 0 : r.seeds.front();
    j["vehicles"] = {
        {"route_file", r.route_vehicles},
        {"warmup", r.warmup_vehicles},
        {"inserted", mean_of(r.runs, &RunStats::inserted)},
        {"counts_total", r.counts_total},
        {"counted_not_compared", uncompared_total(r)},
        {"inserted_per_counted", r.counts_total > 0 ? mean_of(r.runs, &RunStats::inserted) / r.counts_total : 0},
        {"backlog", mean_of(r.runs, &RunStats::backlog)},
        {"drain_seconds", r.drain},
        {"running_at_end", mean_of(r.runs, &RunStats::running)}};
    j["teleports"] = mean_of(r.runs, &RunStats::teleports);
    j["mean_route_length_m"] = mean_of(r.runs, &RunStats::mean_route_length);
    j["mean_time_loss_s"] = mean_of(r.runs, &RunStats::mean_time_loss);
    j["runs"] = nlohmann::json::array();
    for (const auto& run : r.runs) j["runs"].push_back(run_json(run));
    if (!r.per_seed.empty()) {
        auto sp = [&](auto f) {
            Spread s = spread(r.per_seed, f);
            return nlohmann::json{{"mean", s.mean}, {"sd", s.sd}, {"min", s.min}, {"max", s.max}};
        };
        j["spread_over_seeds"] = {{"share_geh_below_5", sp([](const Statistics& s) { return s.share_geh5; })},
                                  {"mean_geh", sp([](const Statistics& s) { return s.mean_geh; })},
                                  {"total_geh", sp([](const Statistics& s) { return s.total_geh; })},
                                  {"r_squared", sp([](const Statistics& s) { return s.r_squared; })}};
    }
    j["per_intersection"] = nlohmann::json::object();
    for (const auto& [site, s] : r.per_intersection) j["per_intersection"][site] = stats_json(s);
    j["acceptance"] = {{"passed", r.verdict.passed}, {"failures", r.verdict.failures}};
    return j.dump(2) + "\n";
}

std::string report_markdown(const Report& r) {
    std::ostringstream m;
    m << "# Calibration report: " << r.scenario << "\n\n";
    m << "Period " << format_time_of_day(r.begin) << "-" << format_time_of_day(r.end) << ", SUMO " << r.sumo_version
      << ", seeds";
    for (long s : r.seeds) m << " " << s;
    m << ".\n\n**" << (r.verdict.passed ? "PASS" : "FAIL") << "**";
    for (const auto& f : r.verdict.failures) m << "\n- failed: " << f;
    if (r.diagnosis) m << "\n\n" << diagnosis_summary_markdown(*r.diagnosis);
    m << "\n\n## Overall\n\n| figure | value |\n|---|---|\n";
    const auto& s = r.overall;
    m << "| movement-intervals | " << s.movement_intervals << " |\n| GEH < 5 | " << pct(s.share_geh5)
      << " |\n| GEH < 3 | " << pct(s.share_geh3) << " |\n| GEH < 10 | " << pct(s.share_geh10) << " |\n| mean GEH | "
      << fixed(s.mean_geh) << " |\n| max GEH | " << fixed(s.max_geh) << " |\n| GEH of the total | "
      << fixed(s.total_geh) << " (observed " << fixed(s.total_observed_hourly, 0) << " veh/h, simulated "
      << fixed(s.total_simulated_hourly, 0) << ") |\n| R squared | " << fixed(s.r_squared, 3) << " |\n| slope | "
      << fixed(s.slope, 3) << " |\n| RMSE (veh/h) | " << fixed(s.rmse, 1) << " |\n";
    if (!r.per_seed.empty()) {
        Spread sp = spread(r.per_seed, [](const Statistics& x) { return x.share_geh5; });
        m << "| GEH < 5 over seeds | mean " << pct(sp.mean) << ", sd " << pct(sp.sd) << ", " << pct(sp.min) << "-"
          << pct(sp.max) << " |\n";
    }
    m << "\n## Is the demand plausible?\n\n| figure | value |\n|---|---|\n"
      << plausibility_lines(r, "| ", " | ", " |\n");
    for (const auto& [site, st] : r.per_intersection) {
        m << "\n## Intersection " << site << "\n\nGEH < 5: " << pct(st.share_geh5) << " of " << st.movement_intervals
          << " movement-intervals, mean GEH " << fixed(st.mean_geh) << ", GEH of the total " << fixed(st.total_geh)
          << ", R squared " << fixed(st.r_squared, 3) << ", slope " << fixed(st.slope, 3) << ", RMSE "
          << fixed(st.rmse, 1) << " veh/h.\n\n";
        m << "| approach | movement | from | to | observed (veh/h) | simulated (veh/h) | GEH | intervals GEH < 5 | "
             "worst "
             "interval GEH |\n|---|---|---|---|---|---|---|---|---|\n";
        for (const auto* row : worst_first(r, site)) {
            auto [passing, worst] = interval_summary(r, *row);
            m << "| " << row->approach << " | " << row->movement << " | " << row->from_edge << " | " << row->to_edge
              << " | " << fixed(row->observed_hourly(), 0) << " | " << fixed(row->simulated_hourly(), 0);
            if (row->simulated_sd > 0) m << " ± " << fixed(row->simulated_sd / row->hours(), 0);
            m << " | " << fixed(row->geh()) << " | " << passing << " | " << fixed(worst) << " |\n";
        }
        if (const auto* d = site_diagnosis(r, site)) m << "\n" << diagnosis_markdown(*d);
    }
    return m.str();
}

std::string report_html(const Report& r) {
    std::ostringstream h;
    h << "<p>Period " << format_time_of_day(r.begin) << "-" << format_time_of_day(r.end) << ", SUMO "
      << xml_escape(r.sumo_version) << ", " << r.seeds.size() << " seed(s).</p>\n";
    h << "<p><strong>" << (r.verdict.passed ? "PASS" : "FAIL") << "</strong></p>\n";
    if (!r.verdict.failures.empty()) {
        h << "<ul>\n";
        for (const auto& f : r.verdict.failures) h << "<li>failed: " << xml_escape(f) << "</li>\n";
        h << "</ul>\n";
    }
    if (!r.map.empty()) {
        h << "<h2>Corridor map</h2>\n<p>Each counted approach is coloured by the worst whole-period GEH of its "
             "movements; "
          << "hover for the figures.";
        if (r.diagnosis)
            h << " Shaded: links where a queue reached back to the upstream junction (seed " << r.diagnosis->seed
              << ").";
        h << "</p>\n"
          << corridor_map_svg(r.map, r.rows, r.diagnosis ? r.diagnosis->spillback_edges : std::vector<std::string>{});
    }
    if (r.diagnosis) h << diagnosis_summary_html(*r.diagnosis);
    const auto& s = r.overall;
    h << "<h2>Overall</h2>\n<table>\n<tr><th>figure</th><th>value</th></tr>\n";
    auto tr = [&](const std::string& a, const std::string& b) {
        h << "<tr><td>" << xml_escape(a) << "</td><td>" << xml_escape(b) << "</td></tr>\n";
    };
    tr("movement-intervals", std::to_string(s.movement_intervals));
    tr("GEH < 5", pct(s.share_geh5));
    tr("GEH < 3", pct(s.share_geh3));
    tr("GEH < 10", pct(s.share_geh10));
    tr("mean GEH", fixed(s.mean_geh));
    tr("max GEH", fixed(s.max_geh));
    tr("GEH of the total", fixed(s.total_geh));
    tr("R squared", fixed(s.r_squared, 3));
    tr("slope", fixed(s.slope, 3));
    tr("RMSE (veh/h)", fixed(s.rmse, 1));
    h << "</table>\n<h2>Is the demand plausible?</h2>\n<table>\n"
      << plausibility_lines(r, "<tr><td>", "</td><td>", "</td></tr>\n") << "</table>\n";
    h << "<h2>All movement-intervals</h2>\n" << scatter_of(r, "") << "\n";
    for (const auto& [site, st] : r.per_intersection) {
        h << "<h2>Intersection " << xml_escape(site) << "</h2>\n<p>GEH &lt; 5: " << pct(st.share_geh5) << " of "
          << st.movement_intervals << " movement-intervals, mean GEH " << fixed(st.mean_geh) << ", GEH of the total "
          << fixed(st.total_geh) << ", R squared " << fixed(st.r_squared, 3) << ", slope " << fixed(st.slope, 3)
          << ", RMSE " << fixed(st.rmse, 1) << " veh/h.</p>\n";
        h << scatter_of(r, site) << "\n<table>\n<tr><th>approach</th><th>movement</th><th>from</th><th>to</th>"
          << "<th>observed (veh/h)</th><th>simulated (veh/h)</th><th>GEH</th><th>intervals GEH &lt; 5</th>"
          << "<th>worst interval GEH</th></tr>\n";
        for (const auto* row : worst_first(r, site)) {
            auto [passing, worst] = interval_summary(r, *row);
            h << "<tr><td>" << xml_escape(row->approach) << "</td><td>" << row->movement << "</td><td>"
              << xml_escape(row->from_edge) << "</td><td>" << xml_escape(row->to_edge) << "</td><td>"
              << fixed(row->observed_hourly(), 0) << "</td><td>" << fixed(row->simulated_hourly(), 0) << "</td><td>"
              << fixed(row->geh()) << "</td><td>" << passing << "</td><td>" << fixed(worst) << "</td></tr>\n";
        }
        h << "</table>\n";
        if (const auto* d = site_diagnosis(r, site)) h << diagnosis_html(*d);
    }
    return format::html_page("Calibration report: " + r.scenario, h.str());
}

void write_report(const Report& r, const OutputClaim& out) {
    StagingDir dir(out);
    write_file_atomic(dir / "geh.csv", geh_csv(r));
    write_file_atomic(dir / "summary.json", summary_json(r));
    write_file_atomic(dir / "report.md", report_markdown(r));
    write_file_atomic(dir / "report.html", report_html(r));
    if (r.diagnosis) write_file_atomic(dir / "diagnosis.json", diagnosis_json(*r.diagnosis));
    dir.commit();
}

int run_geh_report(const GehReportConfig& config) {
    validate(config);  // options first: nothing is read or written when they are wrong
    fs::path out = config.out;
    if (out.empty()) {
        fs::path name = fs::absolute(config.scenario).lexically_normal();
        if (name.filename().empty()) name = name.parent_path();  // "DIR/" names DIR
        out = fs::path("reports") / name.filename();
    }
    // Claimed before the simulations, so a refused --out costs nothing.
    OutputClaim claim(out, "geh-report", {config.scenario});
    auto report = evaluate(config);
    write_report(report, claim);
    const auto& s = report.overall;
    // With several seeds the vehicle figures are means per run: one teleport in three runs is
    // 0.3, not 0.
    const bool seeds = report.runs.size() > 1;
    std::fprintf(stderr,
                 "geh-report: %s: GEH < 5 for %.1f%% of %zu movement-intervals, mean GEH %.2f, total GEH %.2f, "
                 "%.*f inserted, %.*f never inserted, %.*f teleports%s -> %s\n",
                 config.scenario.c_str(), 100 * s.share_geh5, s.movement_intervals, s.mean_geh, s.total_geh,
                 seeds ? 1 : 0, mean_of(report.runs, &RunStats::inserted), seeds ? 1 : 0,
                 mean_of(report.runs, &RunStats::backlog), seeds ? 1 : 0, mean_of(report.runs, &RunStats::teleports),
                 seeds ? (" per run (" + std::to_string(report.runs.size()) + " seeds)").c_str() : "", out.c_str());
    if (!report.uncompared.empty())
        warn("geh-report", "not compared, since the scenario has no such movement (reconstruct.json \"unmatched\"): " +
                               uncompared_text(report));
    for (const auto& f : report.verdict.failures)
        std::fprintf(stderr, "geh-report: acceptance failed: %s\n", f.c_str());
    return static_cast<int>(report.verdict.passed ? ExitCode::ok : ExitCode::acceptance);
}

}  // namespace crossroads::geh
