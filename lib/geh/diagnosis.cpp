#include "geh/diagnosis.hpp"

#include "core/text.hpp"
#include "net/network.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>

namespace crossroads::geh {

namespace {

std::vector<const net::Edge*> passenger_edges(const net::Network& net, const std::vector<std::string>& ids) {
    std::vector<const net::Edge*> out;
    for (const auto& id : ids)
        if (const auto* e = net.find_edge(id); e && e->allows_passenger()) out.push_back(e);
    return out;
}

// A link continues through plain nodes (net::continuation_through_plain_node) but stops at a
// signal even when it only joins two roads: a signal is where a queue stands.
const net::Edge* continuation(const net::Network& net, const net::Edge& cur, bool upstream) {
    const auto* j = net.find_junction(upstream ? cur.from : cur.to);
    if (!j || j->type == "traffic_light") return nullptr;
    return net::continuation_through_plain_node(net, cur, upstream);
}

constexpr size_t max_link_edges = 64;  // a guard against rings of split nodes

bool has_entry_only(const net::Network& net, const net::Edge& top) {
    const auto* j = net.find_junction(top.from);
    if (!j) return true;
    for (const auto* e : passenger_edges(net, j->incoming_edges))
        if (e->from != top.to) return false;
    return true;
}

std::string edge_of_lane(const std::string& lane) {
    auto at = lane.rfind('_');
    return at == std::string::npos ? lane : lane.substr(0, at);
}

std::string between(const std::string& text, const std::string& open, char close, size_t from = 0) {
    auto at = text.find(open, from);
    if (at == std::string::npos) return "";
    at += open.size();
    auto end = text.find(close, at);
    return end == std::string::npos ? "" : text.substr(at, end - at);
}

std::string minutes(double seconds) {
    return format_fixed(seconds / 60, 1) + " min";
}

}  // namespace

Link link_through(const net::Network& net, const std::string& edge) {
    Link link;
    const auto* start = net.find_edge(edge);
    if (!start) return link;
    std::vector<const net::Edge*> chain{start};
    std::set<const net::Edge*> seen{start};
    for (const auto* up = continuation(net, *start, true);
         up && seen.insert(up).second && chain.size() < max_link_edges; up = continuation(net, *up, true))
        chain.insert(chain.begin(), up);
    for (const auto* down = continuation(net, *start, false);
         down && seen.insert(down).second && chain.size() < max_link_edges; down = continuation(net, *down, false))
        chain.push_back(down);
    for (const auto* e : chain) link.edges.push_back(e->id);
    link.from_junction = chain.front()->from;
    link.to_junction = chain.back()->to;
    link.from_fringe = has_entry_only(net, *chain.front());
    return link;
}

DiagnosisPlan plan_diagnosis(const net::Network& net, const std::vector<CountedMovement>& movements) {
    DiagnosisPlan plan;
    plan.movements = movements;
    std::set<std::string> linked, approaches;
    auto add_link = [&](const std::string& edge) {
        if (linked.count(edge)) return;
        Link link = link_through(net, edge);
        if (link.edges.empty()) return;
        linked.insert(link.edges.begin(), link.edges.end());
        for (const auto& id : link.edges)
            for (const auto& lane : net.find_edge(id)->lanes)
                if (lane.allows_passenger()) plan.lanes[id].push_back({lane.id, lane.length});
        plan.links.push_back(std::move(link));
    };
    for (const auto& m : movements) {
        add_link(m.from_edge);
        add_link(m.to_edge);
        if (approaches.insert(m.from_edge).second)
            for (const auto& lane : net.find_edge(m.from_edge)->lanes)
                if (lane.allows_passenger()) plan.approach_lanes.push_back(lane.id);
    }
    return plan;
}

std::vector<size_t> movements_on_route(const std::vector<std::string>& route,
                                       const std::vector<CountedMovement>& movements) {
    std::vector<size_t> out;
    for (size_t m = 0; m < movements.size(); ++m)
        for (size_t k = 0; k < route.size(); ++k) {
            if (route[k] != movements[m].from_edge) continue;
            size_t last = std::min(route.size() - 1, k + 1 + static_cast<size_t>(movements[m].max_edges_between));
            bool found = false;
            for (size_t n = k + 1; n <= last && !found; ++n) found = route[n] == movements[m].to_edge;
            if (found) {
                out.push_back(m);
                break;
            }
        }
    return out;
}

std::vector<Teleport> parse_teleports(const std::string& log) {
    std::vector<Teleport> out;
    size_t at = 0;
    while ((at = log.find("Teleporting vehicle '", at)) != std::string::npos) {
        size_t end = log.find('\n', at);
        std::string line = log.substr(at, end == std::string::npos ? std::string::npos : end - at);
        at = end == std::string::npos ? log.size() : end;
        Teleport t;
        t.vehicle = between(line, "vehicle '", '\'');
        t.cause = line.find("collision") != std::string::npos ? "collision" : between(line, "waited too long (", ')');
        if (t.cause.empty()) t.cause = "other";
        t.lane = between(line, "lane='", '\'');
        auto time_at = line.find("time=");
        if (time_at != std::string::npos) t.time = std::strtod(line.c_str() + time_at + 5, nullptr);
        out.push_back(std::move(t));
    }
    return out;
}

void EpisodeTracker::sample(bool on, double time, double period) {
    if (on && m_on)
        m_episodes.back().end = time + period;
    else if (on)
        m_episodes.push_back({time, time + period});
    m_on = on;
}

namespace {

SpillBack spillback_of(const Link& link, const std::vector<Episode>& episodes) {
    SpillBack s;
    s.edge = link.edges.front();
    s.edges = link.edges;
    s.blocked_junction = link.from_junction;
    s.queue_junction = link.to_junction;
    s.at_fringe = link.from_fringe;
    s.episodes = episodes.size();
    if (!episodes.empty()) s.first = episodes.front().begin;
    for (const auto& e : episodes) {
        s.seconds += e.end - e.begin;
        s.longest = std::max(s.longest, e.end - e.begin);
    }
    return s;
}

size_t link_of(const DiagnosisPlan& plan, const std::string& edge) {
    for (size_t k = 0; k < plan.links.size(); ++k)
        if (std::find(plan.links[k].edges.begin(), plan.links[k].edges.end(), edge) != plan.links[k].edges.end())
            return k;
    return plan.links.size();
}

// What one site's approaches and exits saw; the links are plan indices.
struct SiteEvidence {
    std::set<size_t> approach_links, exit_links;
    std::set<std::string> edges;  // every edge of those links
};

SiteEvidence evidence_of(const DiagnosisPlan& plan, const std::vector<const ComparisonRow*>& rows) {
    SiteEvidence ev;
    for (const auto* r : rows) {
        ev.approach_links.insert(link_of(plan, r->from_edge));
        ev.exit_links.insert(link_of(plan, r->to_edge));
    }
    for (auto* set : {&ev.approach_links, &ev.exit_links})
        for (size_t k : *set)
            if (k < plan.links.size()) ev.edges.insert(plan.links[k].edges.begin(), plan.links[k].edges.end());
    return ev;
}

void add_site_findings(IntersectionDiagnosis& site, const DiagnosisPlan& plan, const RunDiagnosis& run,
                       const SiteEvidence& ev, const std::vector<const ComparisonRow*>& rows) {
    for (size_t k : ev.approach_links)
        if (k < plan.links.size() && !run.spillbacks[k].empty())
            site.spillbacks.push_back(spillback_of(plan.links[k], run.spillbacks[k]));
    for (size_t k : ev.exit_links)
        if (k < plan.links.size() && !run.spillbacks[k].empty())
            site.exits_blocked.push_back(spillback_of(plan.links[k], run.spillbacks[k]));
    std::set<std::string> from_edges;
    for (const auto* r : rows) from_edges.insert(r->from_edge);
    for (const auto& lane : run.lanes) {
        if (!from_edges.count(lane.edge) || lane.used) continue;
        bool neighbour_queued = std::any_of(run.lanes.begin(), run.lanes.end(), [&](const LaneUse& o) {
            return o.edge == lane.edge && o.lane != lane.lane && o.queued_samples > 0;
        });
        if (neighbour_queued) site.unused_lanes.push_back(lane);
    }
    std::string internal = ":" + site.junction + "_";
    for (const auto& t : run.teleports)
        if (ev.edges.count(edge_of_lane(t.lane)) || t.lane.rfind(internal, 0) == 0) {
            ++site.teleports[t.cause];
            ++site.teleport_lanes[t.lane];
        }
    std::set<std::pair<std::string, std::string>> done;
    for (const auto* r : rows) {
        auto it = run.never_inserted_by_movement.find({r->from_edge, r->to_edge});
        if (it == run.never_inserted_by_movement.end() || !done.insert(it->first).second) continue;
        for (const auto& [entry, n] : it->second) site.never_inserted += n;
    }
}

std::string entries_text(const std::map<std::string, long>& by_entry) {
    std::string s;
    for (const auto& [entry, n] : by_entry) s += (s.empty() ? "" : ", ") + entry + " (" + std::to_string(n) + ")";
    return s;
}

// The causes of one failing movement, most likely first.
void explain(MovementFinding& f, const DiagnosisPlan& plan, const RunDiagnosis& run, const IntersectionDiagnosis& site,
             const DiagnosisOptions& o) {
    auto add = [&](const char* code, const std::string& why) {
        f.causes.push_back(code);
        f.reasons.push_back(why);
    };
    if (f.simulated_hourly > f.observed_hourly) {
        add("too-many-routed",
            "more vehicles simulated than counted: the demand routes too many through this movement");
        return;
    }
    if (auto it = run.never_inserted_by_movement.find({f.from_edge, f.to_edge});
        it != run.never_inserted_by_movement.end()) {
        long n = 0;
        for (const auto& [entry, k] : it->second) n += k;
        add("insertion-backlog", std::to_string(n) + " of its vehicles were never inserted, waiting at entry " +
                                     entries_text(it->second) + ": the entry cannot take the demand");
    }
    const Link* approach = nullptr;
    if (size_t k = link_of(plan, f.from_edge); k < plan.links.size()) approach = &plan.links[k];
    for (const auto& s : site.spillbacks)
        if (approach && s.edge == approach->edges.front() && s.seconds >= o.min_spillback_seconds)
            add("spill-back", "the queue on " + f.from_edge + " reached back to " +
                                  (s.at_fringe ? "the network's edge at " + s.edge
                                               : "junction " + s.blocked_junction + " (edge " + s.edge + ")") +
                                  " for " + minutes(s.seconds) + " from " + format_time_of_day(s.first) + " (longest " +
                                  minutes(s.longest) + ")" +
                                  ": this approach cannot discharge its demand (green time or lanes)");
    size_t exit_link = link_of(plan, f.to_edge);
    for (const auto& s : site.exits_blocked)
        if (exit_link < plan.links.size() && s.edge == plan.links[exit_link].edges.front() &&
            s.seconds >= o.min_spillback_seconds)
            add("exit-blocked", "exit " + f.to_edge + " was full for " + minutes(s.seconds) + " from " +
                                    format_time_of_day(s.first) + " (longest " + minutes(s.longest) +
                                    "): the queue of junction " + s.queue_junction + " reached back into this one");
    long teleports = 0;
    for (const auto& [lane, n] : site.teleport_lanes)
        if (edge_of_lane(lane) == f.from_edge || edge_of_lane(lane) == f.to_edge) teleports += n;
    if (teleports > 0)
        add("teleports", std::to_string(teleports) +
                             " vehicles teleported on its approach or exit lanes (vehicles stuck " +
                             "for the time-to-teleport: gridlock or a missing connection)");
    for (const auto& lane : site.unused_lanes)
        if (lane.edge == f.from_edge)
            add("unused-lane", "lane " + lane.lane +
                                   " was never used while its neighbours queued: its connections do " +
                                   "not serve the movements that queue (lane arrows or lane count)");
    if (f.causes.empty())
        add("too-few-routed",
            "no backlog, spill-back or teleport on its approach or exit: fewer vehicles were routed "
            "through this movement than counted (the demand fit)");
}

}  // namespace

Diagnosis diagnose(const DiagnosisPlan& plan, const RunDiagnosis& run, const std::vector<ComparisonRow>& rows,
                   const DiagnosisOptions& options) {
    Diagnosis d;
    d.seed = run.seed;
    d.backlog_times = run.backlog_times;
    d.backlog = run.backlog;
    d.never_inserted = run.never_inserted;
    for (const auto& t : run.teleports) ++d.teleports[t.cause];
    std::set<std::string> marked;
    for (size_t k = 0; k < plan.links.size() && k < run.spillbacks.size(); ++k)
        if (!run.spillbacks[k].empty()) marked.insert(plan.links[k].edges.begin(), plan.links[k].edges.end());
    d.spillback_edges.assign(marked.begin(), marked.end());

    std::map<std::string, std::vector<const ComparisonRow*>> by_site;
    for (const auto& r : rows)
        if (r.whole_period) by_site[r.intersection].push_back(&r);
    for (const auto& [name, site_rows] : by_site) {
        IntersectionDiagnosis site;
        site.site = name;
        site.junction = site_rows.front()->junction;
        add_site_findings(site, plan, run, evidence_of(plan, site_rows), site_rows);
        for (const auto* w : site_rows) {
            MovementFinding f;
            f.approach = w->approach;
            f.movement = w->movement;
            f.from_edge = w->from_edge;
            f.to_edge = w->to_edge;
            f.observed_hourly = w->observed_hourly();
            f.simulated_hourly = w->simulated_hourly();
            f.geh = w->geh();
            for (const auto& r : rows)
                if (!r.whole_period && r.intersection == name && r.from_edge == w->from_edge &&
                    r.to_edge == w->to_edge && r.approach == w->approach && r.movement == w->movement) {
                    ++f.intervals;
                    f.failing_intervals += r.geh() >= 5;
                }
            if (f.failing_intervals == 0 && f.geh < 5) continue;
            explain(f, plan, run, site, options);
            site.failing.push_back(std::move(f));
        }
        std::stable_sort(site.failing.begin(), site.failing.end(),
                         [](const auto& a, const auto& b) { return a.geh > b.geh; });
        d.intersections.push_back(std::move(site));
    }
    return d;
}

}  // namespace crossroads::geh
