#include "demand/demand.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/progress.hpp"
#include "core/scenario.hpp"
#include "core/text.hpp"
#include "demand/graph.hpp"
#include "sumo/tools.hpp"
#include "sumo/xml.hpp"

#include <pugixml.hpp>

#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <unordered_map>

namespace crossroads::demand {
namespace fs = std::filesystem;
using nlohmann::json;

const char* router_name(Router r) {
    return r == Router::fit ? "fit" : "jtr";
}
const char* endpoints_name(Endpoints e) {
    return e == Endpoints::paper ? "paper" : "boundary";
}

double geh(double simulated, double observed, double interval_seconds) {
    double scale = interval_seconds > 0 ? 3600.0 / interval_seconds : 1.0;
    return counts::geh(simulated * scale, observed * scale);
}

Targets targets_from_counts(const movements::MovementTable& table, const counts::Table& counts,
                            std::optional<double> begin, std::optional<double> end) {
    Targets t;
    for (const auto& iv : counts.intervals())
        if (counts::Period{begin, end}.holds(iv)) t.intervals.push_back(iv);
    std::map<counts::MovementKey, size_t> row_of;
    for (size_t i = 0; i < table.rows.size(); ++i) row_of[table.rows[i].key()] = i;
    std::map<counts::Interval, size_t> col_of;
    for (size_t k = 0; k < t.intervals.size(); ++k) col_of[t.intervals[k]] = k;
    t.counts = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(table.rows.size()),
                                         static_cast<Eigen::Index>(t.intervals.size()), std::nan(""));
    for (const auto& c : counts.rows) {
        auto r = row_of.find(c.key());
        auto k = col_of.find({c.begin, c.end});
        if (r == row_of.end() || k == col_of.end()) continue;
        double& cell = t.counts(static_cast<Eigen::Index>(r->second), static_cast<Eigen::Index>(k->second));
        cell = (std::isnan(cell) ? 0.0 : cell) + c.count;
    }
    return t;
}

namespace {
double value(const Eigen::MatrixXd& m, size_t i, Eigen::Index k) {
    double v = m(static_cast<Eigen::Index>(i), k);
    return std::isnan(v) ? 0.0 : v;
}
}  // namespace

MinimumVehicles minimum_vehicles(const Corridor& corridor, const movements::MovementTable& table,
                                 const Targets& targets) {
    MinimumVehicles out;
    std::set<std::string> link_ends;
    for (const auto& l : corridor.links) link_ends.insert(l.edges.back());
    const auto n_iv = targets.counts.cols();
    for (size_t i = 0; i < table.rows.size(); ++i)
        if (!link_ends.count(table.rows[i].from_edge))
            for (Eigen::Index k = 0; k < n_iv; ++k) out.entering += value(targets.counts, i, k);
    for (const auto& l : corridor.links) {
        MinimumVehicles::LinkBalance b;
        b.from_site = l.from_site;
        b.to_site = l.to_site;
        b.length = l.length;
        b.uncounted_junctions = l.uncounted_junctions.size();
        for (Eigen::Index k = 0; k < n_iv; ++k) {
            double sent = 0, arrived = 0;
            for (size_t i = 0; i < table.rows.size(); ++i) {
                const auto& row = table.rows[i];
                if (row.intersection == l.from_site && row.to_edge == l.edges.front())
                    sent += value(targets.counts, i, k);
                if (row.intersection == l.to_site && row.from_edge == l.edges.back())
                    arrived += value(targets.counts, i, k);
            }
            b.sent += sent;
            b.arrived += arrived;
            b.excess_arriving += std::max(0.0, arrived - sent);
            b.excess_leaving += std::max(0.0, sent - arrived);
        }
        out.excess += b.excess_arriving;
        out.links.push_back(b);
    }
    return out;
}

namespace {

std::string fmt(double v) {
    return format_significant(v, 6);
}

// jtrrouter's turn ratios (edgeRelations), per interval: from the counts at every counted site,
// straight on along the main road and the side-street chains elsewhere.
void jtr_turns_xml(const net::Network& net, const CandidateSet& cand, const Targets& targets, pugi::xml_document& doc) {
    EdgeGraph graph(net);
    const auto& corridor = cand.corridor;
    const auto n_iv = static_cast<Eigen::Index>(targets.intervals.size());
    pugi::xml_node root = doc.append_child("edgeRelations");
    auto relation = [](pugi::xml_node interval, const std::string& from, const std::string& to,
                       const std::string& probability) {
        pugi::xml_node r = interval.append_child("edgeRelation");
        r.append_attribute("from") = from.c_str();
        r.append_attribute("to") = to.c_str();
        r.append_attribute("probability") = probability.c_str();
    };
    for (Eigen::Index k = 0; k < n_iv; ++k) {
        std::map<std::pair<std::string, std::string>, double> rel, period;
        for (const auto& p : cand.movement_paths) {
            if (p.edges.empty()) continue;
            double c = value(targets.counts, p.row, k), total = 0;
            for (Eigen::Index j = 0; j < n_iv; ++j) total += value(targets.counts, p.row, j);
            for (size_t i = 0; i + 1 < p.edges.size(); ++i) {
                rel[{p.edges[i], p.edges[i + 1]}] += c;
                period[{p.edges[i], p.edges[i + 1]}] += total;
            }
        }
        std::map<std::string, double> from_total;
        for (const auto& [key, c] : rel) from_total[key.first] += c;
        const auto& iv = targets.intervals[static_cast<size_t>(k)];
        pugi::xml_node interval = root.append_child("interval");
        interval.append_attribute("begin") = fmt(iv.begin).c_str();
        interval.append_attribute("end") = fmt(iv.end).c_str();
        std::set<std::string> decided;
        for (const auto& [key, c] : rel) {
            // An approach nobody used in this interval still passes on what arrives from
            // upstream, by the period's ratios.
            double p = from_total[key.first] > 0 ? c : period[key];
            decided.insert(key.first);
            if (p > 0) relation(interval, key.first, key.second, fmt(p));
        }
        for (const auto& id : corridor.edges) {
            if (decided.count(id)) continue;
            auto x = graph.index(id);
            if (!x) continue;
            std::optional<size_t> next;
            for (size_t n : graph.onward(*x)) {
                if (!corridor.edges.count(graph.id(n))) continue;
                bool main = corridor.main_road.count(id) > 0;
                if (main && !(corridor.main_road.count(graph.id(n)) && graph.dir(*x, n) == 's')) continue;
                next = n;
            }
            if (next) relation(interval, id, graph.id(*next), "1");
        }
    }
}

// jtrrouter's flows: at each counted entry of the corridor, per interval, the vehicles its
// movements count. Returns their number.
size_t jtr_flows_xml(const movements::MovementTable& table, const Corridor& corridor, const Targets& targets,
                     pugi::xml_document& doc) {
    pugi::xml_node root = doc.append_child("routes");
    size_t flow_count = 0;
    for (size_t k = 0; k < targets.intervals.size(); ++k) {
        const auto& iv = targets.intervals[k];
        for (const auto& ep : corridor.endpoints) {
            if (!ep.entry || ep.kind == EndpointKind::uncounted) continue;
            double volume = 0;
            for (size_t i = 0; i < table.rows.size(); ++i)
                if (table.rows[i].from_edge == ep.attach_edge)
                    volume += value(targets.counts, i, static_cast<Eigen::Index>(k));
            long n = std::lround(volume);
            if (n <= 0) continue;
            pugi::xml_node flow = root.append_child("flow");
            flow.append_attribute("id") = ("f" + std::to_string(flow_count++)).c_str();
            flow.append_attribute("from") = ep.edge.c_str();
            flow.append_attribute("begin") = fmt(iv.begin).c_str();
            flow.append_attribute("end") = fmt(iv.end).c_str();
            flow.append_attribute("number") = std::to_string(n).c_str();
        }
    }
    return flow_count;
}

// jtrrouter's vehicles as distinct routes and vehicles per route and interval.
std::pair<std::vector<Route>, Eigen::MatrixXi> read_jtr_routes(const fs::path& file, const Targets& targets) {
    const auto n_iv = static_cast<Eigen::Index>(targets.intervals.size());
    pugi::xml_document doc;
    if (!doc.load_file(file.c_str())) throw Error("jtrrouter wrote no readable route file: " + file.string());
    std::vector<Route> routes;
    std::map<std::vector<std::string>, size_t> route_of;
    std::vector<std::vector<int>> per_route;
    for (auto v : doc.child("routes").children("vehicle")) {
        auto edges = split(v.child("route").attribute("edges").as_string(), ' ');
        edges.erase(std::remove(edges.begin(), edges.end(), std::string()), edges.end());
        if (edges.empty()) continue;
        double depart = v.attribute("depart").as_double();
        Eigen::Index k = -1;
        for (Eigen::Index j = 0; j < n_iv; ++j)
            if (depart >= targets.intervals[static_cast<size_t>(j)].begin &&
                depart < targets.intervals[static_cast<size_t>(j)].end)
                k = j;
        if (k < 0) continue;
        auto [it, fresh] = route_of.emplace(edges, routes.size());
        if (fresh) {
            routes.push_back({"r" + std::to_string(routes.size()), edges});
            per_route.emplace_back(static_cast<size_t>(n_iv), 0);
        }
        per_route[it->second][static_cast<size_t>(k)] += 1;
    }
    Eigen::MatrixXi counts = Eigen::MatrixXi::Zero(static_cast<Eigen::Index>(routes.size()), n_iv);
    for (size_t r = 0; r < routes.size(); ++r)
        for (Eigen::Index k = 0; k < n_iv; ++k)
            counts(static_cast<Eigen::Index>(r), k) = per_route[r][static_cast<size_t>(k)];
    return {routes, counts};
}

// The jtrrouter baseline: flows at the corridor's counted entries, turn ratios from the
// counts at every counted site (per interval), straight on along the main road and the
// side-street chains elsewhere, sinks at the exits. Returns routes and vehicles per interval.
std::pair<std::vector<Route>, Eigen::MatrixXi> run_jtr(const net::Network& net, const movements::MovementTable& table,
                                                       const CandidateSet& cand, const Targets& targets,
                                                       const DemandOptions& options, const fs::path& work_dir) {
    const auto& corridor = cand.corridor;
    pugi::xml_document turns, flows;
    jtr_turns_xml(net, cand, targets, turns);
    const size_t flow_count = jtr_flows_xml(table, corridor, targets, flows);
    std::vector<std::string> sinks;
    for (const auto& ep : corridor.endpoints)
        if (!ep.entry) sinks.push_back(ep.edge);
    fs::create_directories(work_dir);
    sumo::write_xml(turns, work_dir / "jtr.turns.xml");
    sumo::write_xml(flows, work_dir / "jtr.flows.xml");
    fs::path out = work_dir / "jtr.rou.xml";
    if (flow_count == 0) return {{}, Eigen::MatrixXi::Zero(0, static_cast<Eigen::Index>(targets.intervals.size()))};
    std::vector<std::string> args{"-n",
                                  net.path().string(),
                                  "--route-files",
                                  (work_dir / "jtr.flows.xml").string(),
                                  "--turn-ratio-files",
                                  (work_dir / "jtr.turns.xml").string(),
                                  "-o",
                                  out.string(),
                                  "--seed",
                                  std::to_string(options.seed),
                                  "--ignore-errors",
                                  "true",
                                  "--no-step-log",
                                  "true",
                                  "--accept-all-destinations",
                                  "false"};
    if (!sinks.empty()) {
        args.push_back("--sink-edges");
        args.push_back(join(sinks, ","));
    }
    sumo::run_tool("jtrrouter", args);
    return read_jtr_routes(out, targets);
}

}  // namespace

json options_json(const DemandOptions& o) {
    json j;
    j["router"] = router_name(o.router);
    j["endpoints"] = endpoints_name(o.candidates.endpoints);
    j["main_road"] = o.candidates.main_road;
    j["max_extension"] = o.candidates.max_extension;
    j["driveway_left_turns"] = o.candidates.driveway_left_turns;
    j["departures"] = departures_name(o.departures);
    j["seed"] = o.seed;
    j["travel_time_shift"] = o.travel_time_shift;
    j["fit_penalty"] = o.fit.penalty;
    if (o.begin) j["begin"] = *o.begin;
    if (o.end) j["end"] = *o.end;
    return j;
}

PreparedFit prepare_fit(const DemandInputs& in, const DemandOptions& options, const fs::path& work_dir) {
    PreparedFit p;
    p.targets = targets_from_counts(in.movements, in.counts, options.begin, options.end);
    if (p.targets.intervals.empty()) throw InputError(in.counts.source, "no count interval inside the selected period");
    p.candidates = build_candidates(in.net, in.movements, in.sites, options.candidates, work_dir);
    p.problem = make_problem(in.net, p.candidates, p.targets.intervals, options.travel_time_shift);
    return p;
}

RouteFile route_file(const FitProblem& problem, const Eigen::MatrixXd& flows, const DemandOptions& options) {
    RouteFile file;
    file.routes = problem.routes;
    file.vehicles =
        make_vehicles(problem.routes, round_flows(flows), problem.intervals, options.departures, options.seed);
    return file;
}

namespace {

// The routes and their whole vehicles per interval: the fit (NNLS, rounded) or jtrrouter.
std::pair<std::vector<Route>, Eigen::MatrixXi> fit_flows(const DemandInputs& in, const DemandOptions& options,
                                                         PreparedFit& prepared, DemandResult& result,
                                                         const fs::path& work_dir) {
    if (options.router != Router::fit)
        return run_jtr(in.net, in.movements, result.candidates, result.targets, options, work_dir);
    result.problem = std::move(prepared.problem);
    Eigen::MatrixXd weights = geh_weights(result.targets.counts);
    result.solution = solve(result.problem, result.targets.counts, weights, options.fit);
    return {result.problem.routes, round_flows(result.solution.flows)};
}

// Per movement and interval: observed, fitted (the whole vehicles' flows), GEH (fit.json
// "movements"; those with GEH >= 5 also in `unmet`), and the GEH figures.
void movement_fit_json(const movements::MovementTable& table, const Targets& targets, const Eigen::MatrixXd& delivered,
                       const std::set<size_t>& unserved, DemandFigures& f, json& movements, json& unmet) {
    size_t below5 = 0;
    double geh_sum = 0;
    const auto n_iv = static_cast<Eigen::Index>(targets.intervals.size());
    for (size_t i = 0; i < table.rows.size(); ++i) {
        const auto& row = table.rows[i];
        for (Eigen::Index k = 0; k < n_iv; ++k) {
            double c = targets.counts(static_cast<Eigen::Index>(i), k);
            if (std::isnan(c)) continue;
            const auto& iv = targets.intervals[static_cast<size_t>(k)];
            double m = delivered(static_cast<Eigen::Index>(i), k);
            double g = geh(m, c, iv.end - iv.begin);
            ++f.movement_intervals;
            geh_sum += g;
            f.geh_max = std::max(f.geh_max, g);
            if (g < 5) ++below5;
            json e{{"intersection", row.intersection},
                   {"approach", row.approach},
                   {"movement", std::string(1, row.movement)},
                   {"from_edge", row.from_edge},
                   {"to_edge", row.to_edge},
                   {"begin", format_time_of_day(iv.begin)},
                   {"end", format_time_of_day(iv.end)},
                   {"observed", c},
                   {"fitted", m},
                   {"geh", g}};
            movements.push_back(e);
            if (g >= 5) {
                e["residual"] = m - c;
                e["carried_by_a_route"] = !unserved.count(i);
                unmet.push_back(e);
            }
        }
    }
    if (f.movement_intervals > 0) {
        f.geh_share_below_5 = static_cast<double>(below5) / static_cast<double>(f.movement_intervals);
        f.geh_mean = geh_sum / static_cast<double>(f.movement_intervals);
    }
}

// The corridor's endpoints with the vehicles entering or leaving at each (uncounted junctions:
// the fit's way to absorb counts that contradict each other); `uncounted_vehicles` sums those.
json endpoints_json(const Corridor& corridor, const std::vector<Route>& routes, const std::vector<Vehicle>& vehicles,
                    long& uncounted_vehicles) {
    std::map<std::string, long> start_at, end_at;
    std::unordered_map<std::string, long> per_route;
    for (const auto& v : vehicles) ++per_route[v.route];
    for (const auto& r : routes) {
        auto it = per_route.find(r.id);
        if (it == per_route.end()) continue;
        start_at[r.edges.front()] += it->second;
        end_at[r.edges.back()] += it->second;
    }
    json endpoints = json::array();
    uncounted_vehicles = 0;
    for (const auto& ep : corridor.endpoints) {
        long n = ep.entry ? start_at[ep.edge] : end_at[ep.edge];
        if (ep.kind == EndpointKind::uncounted) uncounted_vehicles += n;
        endpoints.push_back({{"edge", ep.edge},
                             {"entry", ep.entry},
                             {"kind", endpoint_kind_name(ep.kind)},
                             {"junction", ep.junction},
                             {"intersection", ep.intersection},
                             {"vehicles", n}});
    }
    return endpoints;
}

// The links between counted sites with their vehicle balance (fit.json "links").
json links_json(const Corridor& corridor, const MinimumVehicles& minimum) {
    json links = json::array();
    for (size_t i = 0; i < minimum.links.size(); ++i) {
        const auto& b = minimum.links[i];
        links.push_back({{"from", b.from_site},
                         {"to", b.to_site},
                         {"length_m", b.length},
                         {"edges", corridor.links[i].edges},
                         {"uncounted_junction_ids", corridor.links[i].uncounted_junctions},
                         {"uncounted_junctions", b.uncounted_junctions},
                         {"sent", b.sent},
                         {"arrived", b.arrived},
                         {"excess_arriving", b.excess_arriving},
                         {"excess_leaving", b.excess_leaving}});
    }
    return links;
}

// The rows no route carries (fit.json "errors") and the movements given routes of their own
// ("fallbacks").
void candidate_notes_json(const movements::MovementTable& table, const CandidateSet& cand, json& summary) {
    json errors = json::array();
    for (const auto& u : cand.unserved) errors.push_back({{"row", u.row}, {"reason", u.reason}});
    json fallbacks = json::array();
    for (const auto& fb : cand.fallbacks) {
        const auto& row = table.rows[fb.row];
        fallbacks.push_back({{"row", fb.row},
                             {"intersection", row.intersection},
                             {"approach", row.approach},
                             {"movement", std::string(1, row.movement)},
                             {"route", fb.route},
                             {"entry", fb.entry},
                             {"exit", fb.exit},
                             {"entry_at_fringe", fb.entry_at_fringe},
                             {"exit_at_fringe", fb.exit_at_fringe},
                             {"through_uncounted_movement", fb.through_uncounted}});
    }
    summary["errors"] = errors;
    summary["fallbacks"] = fallbacks;
}

// fit.json's headline entries: options, main road, period, routes, vehicles and their ratios,
// GEH, solver.
void headline_json(const DemandResult& result, const DemandOptions& options, const MinimumVehicles& minimum, json& s) {
    const auto& cand = result.candidates;
    const auto& targets = result.targets;
    const DemandFigures& f = result.figures;
    s["options"] = options_json(options);
    s["main_road"] = {{"name", cand.corridor.main_road_name}, {"chain", cand.corridor.chain}};
    s["period"] = {{"begin", format_time_of_day(targets.intervals.front().begin)},
                   {"end", format_time_of_day(targets.intervals.back().end)},
                   {"intervals", static_cast<Eigen::Index>(targets.intervals.size())}};
    std::set<std::string> used;
    for (const auto& v : result.routes.vehicles) used.insert(v.route);
    s["routes"] = {{"candidates", cand.routes.size()}, {"used", used.size()}, {"rejected", cand.rejected}};
    s["vehicles"] = f.vehicles;
    s["sum_counts"] = f.sum_counts;
    s["sum_entry_counts"] = f.sum_entry_counts;
    s["minimum_vehicles"] = f.minimum_vehicles;
    s["minimum_parts"] = {{"entering", minimum.entering}, {"excess_on_links", minimum.excess}};
    auto ratio = [](double a, double b) { return b > 0 ? json(a / b) : json(nullptr); };
    s["vehicles_per_count"] = ratio(static_cast<double>(f.vehicles), f.sum_counts);
    s["vehicles_per_entry_count"] = ratio(static_cast<double>(f.vehicles), f.sum_entry_counts);
    s["vehicles_per_minimum"] = ratio(static_cast<double>(f.vehicles), f.minimum_vehicles);
    s["geh"] = {{"movement_intervals", f.movement_intervals},
                {"share_below_5", f.geh_share_below_5},
                {"mean", f.geh_mean},
                {"max", f.geh_max}};
    if (options.router == Router::fit)
        s["solver"] = {{"method", "Lawson-Hanson NNLS with L1 penalty"},
                       {"iterations", result.solution.iterations},
                       {"converged", result.solution.converged}};
}

// Nothing silent: what could not be met or carried goes to stderr as well, then one summary line.
void report_fit(const movements::MovementTable& table, const DemandResult& result, const DemandOptions& options,
                const MinimumVehicles& minimum, const json& unmet) {
    const auto& cand = result.candidates;
    const DemandFigures& f = result.figures;
    for (const auto& u : cand.unserved) std::cerr << "demand: error: " << u.reason << "\n";
    for (const auto& fb : cand.fallbacks) {
        const auto& row = table.rows[fb.row];
        std::cerr << "demand: " << row.intersection << " " << row.approach << " " << row.movement
                  << ": no route of the endpoint rule makes this movement; it gets a route of its own from " << fb.entry
                  << (fb.entry_at_fringe ? " (the network's fringe)" : " (the nearest corridor entry)") << " to "
                  << fb.exit << (fb.exit_at_fringe ? " (the network's fringe)" : " (the nearest corridor exit)")
                  << (fb.through_uncounted ? ", across a counted intersection by a movement nobody counted" : "")
                  << "\n";
    }
    for (const auto& b : minimum.links)
        if (b.excess_leaving > 0.05 * std::max(b.sent, 1.0) || b.excess_arriving > 0.05 * std::max(b.arrived, 1.0))
            std::cerr << "demand: counts disagree on " << b.from_site << " -> " << b.to_site << " ("
                      << std::lround(b.length) << " m, " << b.uncounted_junctions << " uncounted junctions): sent "
                      << std::lround(b.sent) << ", arrived " << std::lround(b.arrived) << "\n";
    if (!unmet.empty()) {
        std::cerr << "demand: " << unmet.size() << " of " << f.movement_intervals
                  << " movement-intervals have GEH >= 5 (best possible fit; residuals in fit.json):\n";
        size_t shown = 0;
        for (const auto& e : unmet) {
            if (++shown > 10) break;
            std::cerr << "  " << e["intersection"].get<std::string>() << " " << e["approach"].get<std::string>() << " "
                      << e["movement"].get<std::string>() << " " << e["begin"].get<std::string>() << ": observed "
                      << e["observed"].get<double>() << ", fitted " << e["fitted"].get<double>() << ", GEH "
                      << fmt(e["geh"].get<double>()) << "\n";
        }
    }
    std::cerr << "demand (" << router_name(options.router) << "): " << f.vehicles << " vehicles on "
              << result.summary["routes"]["used"].get<size_t>() << " routes; counts " << std::lround(f.sum_counts)
              << ", entering " << std::lround(f.sum_entry_counts) << ", minimum " << std::lround(f.minimum_vehicles)
              << "; GEH < 5 for " << fmt(100 * f.geh_share_below_5) << "% of " << f.movement_intervals
              << " movement-intervals\n";
}

}  // namespace

DemandResult run_demand(const DemandInputs& in, const DemandOptions& options, const fs::path& out_dir,
                        const fs::path& work_dir) {
    DemandResult result;
    const auto& table = in.movements;
    Progress progress("demand");
    PreparedFit prepared = prepare_fit(in, options, work_dir);
    result.candidates = std::move(prepared.candidates);
    result.targets = std::move(prepared.targets);
    const auto& cand = result.candidates;
    progress.update(1, std::to_string(cand.routes.size()) + " candidate routes");
    const Targets& targets = result.targets;

    // Rows no route can carry are not equations of the fit; they are reported below.
    std::set<size_t> unserved;
    for (const auto& u : cand.unserved) unserved.insert(u.row);
    auto [routes, whole] = fit_flows(in, options, prepared, result, work_dir);
    progress.update(2, "flows fitted");

    // Movement flows of the whole vehicles, on the same incidence rule for both routers.
    CandidateSet for_incidence;
    for_incidence.routes = routes;
    for_incidence.movement_paths = cand.movement_paths;
    FitProblem counted = make_problem(in.net, for_incidence, targets.intervals, options.travel_time_shift);
    Eigen::MatrixXd delivered = movement_flows(counted, whole.cast<double>());

    result.routes.routes = routes;
    result.routes.vehicles = make_vehicles(routes, whole, targets.intervals, options.departures, options.seed);

    DemandFigures& f = result.figures;
    f.vehicles = static_cast<long>(result.routes.vehicles.size());
    for (size_t i = 0; i < table.rows.size(); ++i)
        for (Eigen::Index k = 0; k < targets.counts.cols(); ++k) f.sum_counts += value(targets.counts, i, k);
    MinimumVehicles minimum = minimum_vehicles(cand.corridor, table, targets);
    f.sum_entry_counts = minimum.entering;
    f.minimum_vehicles = minimum.total();

    json movements = json::array(), unmet = json::array();
    movement_fit_json(table, targets, delivered, unserved, f, movements, unmet);
    json& s = result.summary;
    headline_json(result, options, minimum, s);
    long uncounted_vehicles = 0;
    json endpoints = endpoints_json(cand.corridor, routes, result.routes.vehicles, uncounted_vehicles);
    s["uncounted_endpoint_vehicles"] = uncounted_vehicles;
    s["endpoints"] = endpoints;
    s["links"] = links_json(cand.corridor, minimum);
    s["unmet"] = unmet;
    candidate_notes_json(table, cand, s);
    s["movements"] = movements;
    report_fit(table, result, options, minimum, unmet);

    fs::create_directories(out_dir);
    ScenarioPaths paths{out_dir};
    result.routes.other_elements.prepend(options.vtypes);
    write_routes(paths.routes(), result.routes,
                 std::string("crossroads demand: router ") + router_name(options.router) + ", endpoints " +
                     endpoints_name(options.candidates.endpoints) + ", seed " + std::to_string(options.seed));
    write_file_atomic(paths.fit_summary(), s.dump(2) + "\n");
    progress.finish();
    return result;
}

}  // namespace crossroads::demand
