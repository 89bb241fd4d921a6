#include "geh/probe.hpp"

#include "core/output.hpp"

#include <libsumo/libsumo.h>

#include <limits>

namespace crossroads::geh {

DiagnosisProbe::DiagnosisProbe(const DiagnosisPlan& plan, const DiagnosisOptions& options, RouteOf route_of)
    : m_plan(plan), m_options(options), m_route_of(std::move(route_of)), m_trackers(plan.links.size()) {
    for (const auto& link : plan.links) {
        auto& edges = m_link_lanes.emplace_back();
        for (const auto& edge : link.edges) {
            auto& lanes = edges.emplace_back();
            if (auto it = plan.lanes.find(edge); it != plan.lanes.end())
                for (const auto& [id, length] : it->second) lanes.push_back({id, length});
        }
    }
    for (const auto& lane : plan.approach_lanes) {
        LaneUse use;
        use.lane = lane;
        use.edge = lane.substr(0, lane.rfind('_'));
        m_run.lanes.push_back(use);
    }
    m_run.spillbacks.resize(plan.links.size());
    m_run.sample_period = options.sample_period;
}

std::vector<std::string> DiagnosisProbe::sumo_arguments(const std::filesystem::path& log) const {
    // With --no-warnings the warnings still reach --error-log but not the terminal (checked on 1.15).
    return {"--error-log", log.string()};
}

// The queue reaches the lane's start: the vehicle nearest the start is (almost) standing within
// one car of it. The halting count rules out most lanes first, at the cost of one getter.
bool DiagnosisProbe::lane_full(const WatchedLane& lane) const {
    long halting = libsumo::Lane::getLastStepHaltingNumber(lane.id);
    if (halting == 0) return false;
    const double spacing = m_options.jam_spacing;
    if (2 * static_cast<double>(halting) * spacing < lane.length - spacing) return false;  // cannot fill it
    double back = std::numeric_limits<double>::infinity(), speed = 0;
    for (const auto& v : libsumo::Lane::getLastStepVehicleIDs(lane.id)) {
        double b = libsumo::Vehicle::getLanePosition(v) - libsumo::Vehicle::getLength(v);
        if (b < back) {
            back = b;
            speed = libsumo::Vehicle::getSpeed(v);
        }
    }
    return back <= spacing && speed < 1.0;
}

// Every edge of the link has a full lane; the top edge (least often full) is tried first.
bool DiagnosisProbe::link_full(size_t link) const {
    for (const auto& lanes : m_link_lanes[link]) {
        bool any = false;
        for (const auto& lane : lanes)
            if ((any = lane_full(lane))) break;
        if (!any) return false;
    }
    return !m_link_lanes[link].empty();
}

void DiagnosisProbe::sample_queues(double time) {
    for (size_t k = 0; k < m_trackers.size(); ++k) m_trackers[k].sample(link_full(k), time, m_options.sample_period);
    for (auto& use : m_run.lanes) {
        long halting = libsumo::Lane::getLastStepHaltingNumber(use.lane);
        use.max_halting = std::max(use.max_halting, halting);
        use.queued_samples += halting >= m_options.min_queue_vehicles;
    }
}

std::string DiagnosisProbe::entry_of(const std::string& vehicle) {
    auto route = m_route_of(vehicle);
    return route && !route->empty() ? route->front() : "";
}

void DiagnosisProbe::sample_backlog(double time) {
    size_t k = m_run.backlog_times.size();
    m_run.backlog_times.push_back(time);
    for (const auto& id : libsumo::Simulation::getPendingVehicles()) {
        auto& series = m_run.backlog[entry_of(id)];
        series.resize(k + 1, 0);
        ++series[k];
    }
    for (auto& [entry, series] : m_run.backlog) series.resize(k + 1, 0);
}

void DiagnosisProbe::step(double time) {
    if (time >= m_next_backlog) {
        sample_backlog(time);
        m_next_backlog = time + m_options.backlog_period;
    }
    if (time < m_options.measure_from || time >= m_options.measure_until) return;
    // A lane seen used once is not read again: only "never used" matters.
    for (auto& use : m_run.lanes)
        if (!use.used) use.used = libsumo::Lane::getLastStepVehicleNumber(use.lane) > 0;
    if (time >= m_next_sample) {
        sample_queues(time);
        m_next_sample = time + m_options.sample_period;
    }
}

void DiagnosisProbe::finish() {
    std::unordered_map<std::string, std::vector<size_t>> moves_of;  // route id -> counted movements
    for (const auto& id : libsumo::Simulation::getPendingVehicles()) {
        auto route = m_route_of(id);
        if (!route || route->empty()) continue;
        ++m_run.never_inserted[route->front()];
        auto [it, fresh] = moves_of.try_emplace(libsumo::Vehicle::getRouteID(id));
        if (fresh) it->second = movements_on_route(*route, m_plan.movements);
        for (size_t m : it->second)
            ++m_run.never_inserted_by_movement[{m_plan.movements[m].from_edge, m_plan.movements[m].to_edge}]
                                              [route->front()];
    }
}

RunDiagnosis DiagnosisProbe::result(const std::filesystem::path& log, long seed) {
    for (size_t k = 0; k < m_trackers.size(); ++k) m_run.spillbacks[k] = m_trackers[k].episodes();
    if (std::filesystem::exists(log)) m_run.teleports = parse_teleports(read_file(log));
    m_run.seed = seed;
    return std::move(m_run);
}

}  // namespace crossroads::geh
