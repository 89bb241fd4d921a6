#include "eval/case_run.hpp"

#include "core/scenario.hpp"
#include "eval/control.hpp"
#include "eval/lights_off.hpp"
#include "eval/runner.hpp"
#include "policy/allway.hpp"
#include "policy/metrics.hpp"
#include "policy/streams.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>

namespace crossroads::eval {
namespace fs = std::filesystem;

namespace {

// This step's V2V estimation error over every controlled junction, in percent (series.csv).
void add_estimation_error(const std::vector<policy::JunctionController>& controllers, SeriesRow& row) {
    policy::EstimationError e;
    for (const auto& controller : controllers) e += controller.estimation_error();
    if (e.queue_count > 0) row.queue_error = 100.0 * e.queue_sum / static_cast<double>(e.queue_count);
    if (e.waiting_count > 0) row.waiting_error = 100.0 * e.waiting_sum / static_cast<double>(e.waiting_count);
}

}  // namespace

// The collision events of each step, classified. With --collision.action warn the vehicles of a
// collision drive on, and SUMO reports the pair again every step they still overlap: a pair that
// was reported the step before is the same collision, not a new one.
class CaseRun::CollisionLog {
public:
    CollisionLog(const net::Network& net, const CaseSpec& spec) : m_classifier(net), m_spec(spec) {}
    void step(long k, bool measuring, std::vector<CollisionRow>& out) {
        m_now.clear();
        for (const auto& c : libsumo::Simulation::getCollisions()) {
            auto pair = std::minmax(c.collider, c.victim);
            m_now.emplace(pair.first, pair.second);
            if (!measuring || m_before.count({pair.first, pair.second})) continue;
            out.push_back(row(k, c));
        }
        std::swap(m_before, m_now);
    }

private:
    CollisionRow row(long k, const libsumo::TraCICollision& c) {
        CollisionRow row;
        row.policy = m_spec.policy;
        row.rv_rate = m_spec.rv_rate;
        row.seed = m_spec.seed;
        row.step = k;
        row.collider = c.collider;
        row.victim = c.victim;
        row.type = c.type;
        row.lane = c.lane;
        row.collider_lane = lane_of(c.collider);
        row.victim_lane = lane_of(c.victim);
        row.collider_speed = c.colliderSpeed;
        row.victim_speed = c.victimSpeed;
        m_classifier.classify(row);
        return row;
    }
    static std::string lane_of(const std::string& vehicle) {
        try {
            return libsumo::Vehicle::getLaneID(vehicle);
        } catch (const libsumo::TraCIException&) {
            return {};  // already removed (a person, or a vehicle that arrived this step)
        }
    }
    CollisionClassifier m_classifier;
    CaseSpec m_spec;
    std::set<std::pair<std::string, std::string>> m_before, m_now;
};

// Per vehicle in the network, by slot. Strings are only touched when a vehicle departs.
struct CaseRun::VehicleState {
    std::string id;
    long rank = 0;
    bool alive = false;
    bool is_rv = false;
    int cached_junction = -1;  // where `stream` was worked out
    int cached_lane = -1;
    int stream = -1;
    long commanded_step = -1;       // last step a speed was commanded (released with setSpeed(-1))
    long zone_step = -1;            // last step seen in a zone
    long inside_step = -1;          // last step found inside a controlled junction
    bool right_of_way_off = false;  // speed mode kGoSpeedMode set (a Go, until it has crossed)
    bool stopped_at_line = false;   // stood at the line of its current lane (--notl allway)
};

struct CaseRun::LaneInfo {
    std::string id;
    double length = 0;
    double speed_limit = 0;
};

struct CaseRun::JunctionRuntime {
    policy::ControlledJunction junction;
    std::vector<LaneInfo> lanes;  // same order as junction.lanes()
    policy::JunctionSnapshot snapshot;
    std::vector<policy::Action> actions;
    std::vector<uint8_t> controlled;
    // Who may be inside: every vehicle enters across the zone, so the vehicles that were in the
    // zone last step and those inside last step are the only ones to look at (a few getters a
    // step instead of a query per internal lane). A vehicle faster than zone/step (30 m/s) could
    // cross the zone between two steps unseen; urban traffic does not.
    std::vector<int> zone_now, zone_before, inside_now, inside_before;
    // The same junction with the net's conflicts over all 12 streams, for the all-way stop of
    // --notl allway (policy/allway.hpp), and which zone vehicles it holds this step.
    policy::ControlledJunction allway;
    std::vector<uint8_t> stopped, hold;
};

std::shared_ptr<const net::Network> pack_network(const fs::path& scenario) {
    struct Entry {
        std::uintmax_t size = 0;
        fs::file_time_type time;
        std::shared_ptr<const net::Network> net;
    };
    static std::mutex mutex;
    static std::map<std::string, Entry> cache;
    fs::path file = ScenarioPaths{scenario}.net();
    std::error_code ec;
    auto size = fs::file_size(file, ec);
    auto time = fs::last_write_time(file, ec);
    std::lock_guard<std::mutex> lock(mutex);
    Entry& entry = cache[fs::absolute(file).lexically_normal().string()];
    if (!entry.net || ec || entry.size != size || entry.time != time)
        entry = {size, time, std::make_shared<const net::Network>(net::Network::load(file))};
    return entry.net;
}

CaseRun::CaseRun(const EvalConfig& c, const CaseSpec& spec, const PolicyFactory& factory)
    : m_config(c),
      m_spec(spec),
      m_wall_start(std::chrono::steady_clock::now()),
      m_net(pack_network(c.scenario)),
      m_ids(controlled_ids(*m_net, c.junctions)),
      m_rv_control(is_rv_control(spec.policy)),
      m_tracker(static_cast<int>(m_ids.size()), policy::kStreams, m_dt),
      m_rng(static_cast<uint64_t>(spec.seed) * 0x9E3779B97F4A7C15ull + 1),
      m_control_on(m_rv_control && !c.blackout_at),
      m_progress("eval " + spec.label(), c.warmup + c.steps) {
    fs::path config = rate_config(c.scenario, spec.rv_rate);
    build_junctions(factory);
    m_sim = std::make_unique<sumo::Simulation>(config, with_pack_signals(c, config, sumo_options(c, spec)));
    m_slot_of.reserve(4096);
    if (c.blackout_at) m_event_step = *c.blackout_at, m_event = "blackout";
    if (c.rv_drop) m_event_step = c.rv_drop->at_step, m_event = "rv-drop";
    m_out.series.reserve(static_cast<size_t>(total_steps()));
    m_collisions = std::make_unique<CollisionLog>(*m_net, spec);
    m_counts_at_start.resize(m_controllers.size());
    m_loop_start = std::chrono::steady_clock::now();
}

CaseRun::~CaseRun() = default;

size_t CaseRun::junction_count() const {
    return m_junctions.size();
}

const policy::ControlledJunction& CaseRun::junction(size_t index) const {
    return m_junctions.at(index).junction;
}

const policy::JunctionController* CaseRun::controller(size_t index) const {
    return index < m_controllers.size() ? &m_controllers[index] : nullptr;
}

void CaseRun::build_junctions(const PolicyFactory& factory) {
    for (const auto& id : m_ids) {
        JunctionRuntime rt{policy::ControlledJunction::build(*m_net, id, stream_options(m_config)),
                           {},
                           {},
                           {},
                           {},
                           {},
                           {},
                           {},
                           {},
                           {},
                           {},
                           {}};
        if (m_config.notl == LightsOff::allway)
            rt.allway = policy::ControlledJunction::build(*m_net, id, {true, policy::ConflictSource::net});
        for (const auto& lane : rt.junction.lanes()) {
            const net::Lane* l = m_net->find_lane(lane.id);
            rt.lanes.push_back({lane.id, lane.length, l ? l->speed : net::kDefaultSpeed});
        }
        if (m_rv_control) {
            auto options = control_options(m_config, m_spec.seed);
            if (factory)
                m_controllers.emplace_back(rt.junction, factory(m_junctions.size(), rt.junction), options);
            else
                m_controllers.emplace_back(rt.junction, m_spec.policy, options);
        }
        m_junctions.push_back(std::move(rt));
    }
}

void CaseRun::release(VehicleState& v) {
    if (v.commanded_step >= 0) {
        libsumo::Vehicle::setSpeed(v.id, -1);
        v.commanded_step = -1;
    }
}

// A Go hands the right of way to the mechanism (control.hpp kGoSpeedMode); SUMO's own rules come
// back on Stop, on becoming an HV, and once the RV has crossed.
void CaseRun::set_right_of_way(VehicleState& v, bool off) {
    if (v.right_of_way_off == off) return;
    libsumo::Vehicle::setSpeedMode(v.id, off ? kGoSpeedMode : kDefaultSpeedMode);
    v.right_of_way_off = off;
}

void CaseRun::make_hv(VehicleState& v) {
    release(v);
    set_right_of_way(v, false);
    libsumo::Vehicle::setType(v.id, "hv");
    v.is_rv = false;
    --m_alive_rv;
}

void CaseRun::step(const StepHook& hook, const DecisionHook& decided) {
    const auto& c = m_config;
    m_measuring = m_k >= c.warmup;
    apply_events();
    advance();
    track_departures();
    track_arrivals();
    // Read the zones: only the vehicles on the controlled junctions' incoming lanes (and inside
    // them), with plain getters (cheaper in-process than subscriptions).
    m_tracker.begin_step(m_k, m_measuring);
    m_commanded_now.clear();
    m_go_now.clear();
    for (size_t j = 0; j < m_junctions.size(); ++j) {
        JunctionRuntime& rt = m_junctions[j];
        read_zone(j);
        look_inside(j);
        if (hook) hook(m_k, rt.junction, rt.snapshot);
        if (m_control_on) {
            command_policy(j);
            if (decided) decided(m_k, j, rt.snapshot, rt.controlled, rt.actions);
        }
        if (m_allway_on) hold_at_line(rt, m_control_on);
    }
    m_tracker.end_step();
    release_stale();
    keep_right_of_way();
    record_step();
    ++m_k;
}

void CaseRun::apply_events() {
    const auto& c = m_config;
    if (m_k == c.warmup)
        for (size_t j = 0; j < m_controllers.size(); ++j) m_counts_at_start[j] = m_controllers[j].counts();
    if (signals_off_at(c, m_spec, m_k)) {
        switch_lights_off(c.notl);  // lights_off.hpp: allway, priority or all-green
        m_allway_on = c.notl == LightsOff::allway;
        if (c.blackout_at) m_control_on = m_rv_control;
    }
    if (c.rv_drop && m_k == c.rv_drop->at_step && !m_dropped) drop_rvs();
}

// --rv-drop: enough RVs become HVs now to leave the new share, and from now on a share of the
// newly inserted RVs too (track_departures).
void CaseRun::drop_rvs() {
    const auto& drop = *m_config.rv_drop;
    m_dropped = true;
    long target = std::lround(drop.to * static_cast<double>(m_alive));
    std::vector<int> rvs;
    for (size_t s = 0; s < m_vehicles.size(); ++s)
        if (m_vehicles[s].alive && m_vehicles[s].is_rv) rvs.push_back(static_cast<int>(s));
    std::shuffle(rvs.begin(), rvs.end(), m_rng);
    for (long n = 0; n < static_cast<long>(rvs.size()) - target; ++n) make_hv(m_vehicles[rvs[n]]);
    m_convert_new = drop.from > 0 ? 1.0 - drop.to / drop.from : 0.0;
}

void CaseRun::advance() {
    auto step_start = std::chrono::steady_clock::now();
    m_sim->step();
    m_sumo_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
}

void CaseRun::track_departures() {
    for (const auto& id : libsumo::Simulation::getDepartedIDList()) {
        int slot;
        if (!m_free_slots.empty()) {
            slot = m_free_slots.back();
            m_free_slots.pop_back();
        } else {
            slot = static_cast<int>(m_vehicles.size());
            m_vehicles.emplace_back();
        }
        VehicleState& v = m_vehicles[slot];
        v = VehicleState{};
        v.id = id;
        v.rank = m_next_rank++;
        v.alive = true;
        v.is_rv = libsumo::Vehicle::getTypeID(id) == "rv";
        m_slot_of.emplace(id, slot);
        ++m_alive;
        ++m_inserted;
        if (v.is_rv) {
            ++m_alive_rv;
            if (m_dropped && m_convert_new > 0 && (m_convert_acc += m_convert_new) >= 1.0) {
                m_convert_acc -= 1.0;
                make_hv(v);
            }
        }
    }
}

void CaseRun::track_arrivals() {
    for (const auto& id : libsumo::Simulation::getArrivedIDList()) {
        auto it = m_slot_of.find(id);
        if (it == m_slot_of.end()) continue;
        int slot = it->second;
        VehicleState& v = m_vehicles[slot];
        m_tracker.drop(slot);
        v.alive = false;
        --m_alive;
        if (v.is_rv) --m_alive_rv;
        m_slot_of.erase(it);
        m_free_slots.push_back(slot);
    }
}

void CaseRun::read_zone(size_t j) {
    JunctionRuntime& rt = m_junctions[j];
    rt.snapshot.clear();
    rt.zone_now.clear();
    rt.snapshot.time = libsumo::Simulation::getTime();
    for (size_t li = 0; li < rt.lanes.size(); ++li) {
        const LaneInfo& lane = rt.lanes[li];
        auto on_lane = libsumo::Lane::getLastStepVehicleIDs(lane.id);
        // SUMO lists a lane's vehicles from the back to the front: walk from the leader and stop
        // at the first one beyond the zone.
        for (auto it = on_lane.rbegin(); it != on_lane.rend(); ++it) {
            double distance = lane.length - libsumo::Vehicle::getLanePosition(*it);
            if (distance > m_config.zone) break;
            place_vehicle(j, li, *it, distance);
        }
    }
}

// One vehicle in junction j's zone on incoming lane li: its stream (worked out once per lane), its
// waiting time, and its entry in the snapshot.
void CaseRun::place_vehicle(size_t j, size_t li, const std::string& id, double distance) {
    JunctionRuntime& rt = m_junctions[j];
    auto found = m_slot_of.find(id);
    if (found == m_slot_of.end()) return;
    int slot = found->second;
    VehicleState& v = m_vehicles[slot];
    if (v.cached_junction != static_cast<int>(j) || v.cached_lane != static_cast<int>(li)) {
        v.cached_junction = static_cast<int>(j);
        v.cached_lane = static_cast<int>(li);
        v.stopped_at_line = false;
        auto route = libsumo::Vehicle::getRoute(id);
        size_t index = static_cast<size_t>(libsumo::Vehicle::getRouteIndex(id));
        v.stream = -1;
        if (index + 1 < route.size()) {
            v.stream = rt.junction.stream_of(static_cast<int>(li), route[index + 1]);
            // On a lane that does not lead to its next edge (it has yet to change lanes): the
            // stream of its movement from another lane of the leg.
            for (size_t o = 0; v.stream < 0 && o < rt.lanes.size(); ++o)
                if (rt.junction.lanes()[o].leg == rt.junction.lanes()[li].leg)
                    v.stream = rt.junction.stream_of(static_cast<int>(o), route[index + 1]);
        }
    }
    if (v.stream < 0) return;  // no movement through this junction
    double speed = libsumo::Vehicle::getSpeed(id);
    if (distance <= policy::kAllwayLineReach && speed < 0.1) v.stopped_at_line = true;
    double waiting = m_tracker.observe(slot, static_cast<int>(j), v.stream, speed);
    v.zone_step = m_k;
    rt.zone_now.push_back(slot);
    policy::ZoneVehicle zv;
    zv.slot = slot;
    zv.id_rank = v.rank;
    zv.stream = v.stream;
    zv.lane = static_cast<int>(li);
    zv.is_rv = v.is_rv;
    zv.distance = distance;
    zv.speed = speed;
    zv.waiting = waiting;
    rt.snapshot.zone.push_back(zv);
}

// The vehicles inside junction j: those inside last step and those that left its zone since.
void CaseRun::look_inside(size_t j) {
    JunctionRuntime& rt = m_junctions[j];
    rt.inside_now.clear();
    auto look = [&](int slot) {
        VehicleState& v = m_vehicles[slot];
        if (!v.alive || v.inside_step == m_k) return;  // gone, or already placed this step
        int internal = rt.junction.internal_index(libsumo::Vehicle::getLaneID(v.id));
        if (internal < 0) return;  // still before the line, or past the junction
        v.inside_step = m_k;
        rt.junction.occupy(rt.snapshot, internal, libsumo::Vehicle::getLanePosition(v.id));
        rt.inside_now.push_back(slot);
    };
    for (int slot : rt.inside_before) look(slot);
    for (int slot : rt.zone_before)
        if (m_vehicles[slot].zone_step != m_k) look(slot);  // left the zone since last step
    std::swap(rt.inside_before, rt.inside_now);
    std::swap(rt.zone_before, rt.zone_now);
}

// The policy's decisions for junction j's zone, as speed commands (control.hpp).
void CaseRun::command_policy(size_t j) {
    JunctionRuntime& rt = m_junctions[j];
    const auto& snap = rt.snapshot;
    m_controllers[j].step(snap, rt.actions, rt.controlled);
    for (size_t i = 0; i < snap.zone.size(); ++i) {
        if (!rt.controlled[i]) continue;
        const auto& zv = snap.zone[i];
        VehicleState& v = m_vehicles[zv.slot];
        const bool go = rt.actions[i] == policy::Action::go;
        double target =
            go ? go_speed(zv.speed, rt.lanes[zv.lane].speed_limit, m_dt) : stop_speed(zv.speed, zv.distance, m_dt);
        set_right_of_way(v, go);
        libsumo::Vehicle::setSpeed(v.id, target);
        v.commanded_step = m_k;
        m_commanded_now.push_back(zv.slot);
        if (go) m_go_now.push_back(zv.slot);
    }
}

// --notl allway: the vehicles the all-way stop holds stand at the line this step.
void CaseRun::hold_at_line(JunctionRuntime& rt, bool policy_on) {
    static const std::vector<uint8_t> kNone;
    rt.stopped.clear();
    for (const auto& zv : rt.snapshot.zone) rt.stopped.push_back(m_vehicles[zv.slot].stopped_at_line);
    policy::allway_hold(rt.allway, rt.snapshot, rt.stopped, policy_on ? rt.controlled : kNone, rt.actions, rt.hold);
    for (size_t i = 0; i < rt.hold.size(); ++i) {
        if (!rt.hold[i]) continue;
        const auto& zv = rt.snapshot.zone[i];
        VehicleState& v = m_vehicles[zv.slot];
        libsumo::Vehicle::setSpeed(v.id, stop_speed(zv.speed, zv.distance, m_dt));
        v.commanded_step = m_k;
        m_commanded_now.push_back(rt.snapshot.zone[i].slot);
    }
}

// Releases the RVs that were commanded last step and are not now (they left the zone).
void CaseRun::release_stale() {
    for (int slot : m_commanded_before) {
        VehicleState& v = m_vehicles[slot];
        if (v.alive && v.commanded_step >= 0 && v.commanded_step < m_k) release(v);
    }
    std::swap(m_commanded_before, m_commanded_now);
}

// Keeps the right of way off while an RV that went crosses (inside a controlled junction this
// step): a left-turner would otherwise wait at SUMO's internal stop for traffic the mechanism
// holds. Gives it back once it is neither Go in a zone nor inside.
void CaseRun::keep_right_of_way() {
    for (int slot : m_go_before) {
        VehicleState& v = m_vehicles[slot];
        if (!v.alive || !v.right_of_way_off || v.commanded_step == m_k) continue;  // gone, or Go again (in go_now)
        if (v.inside_step == m_k)
            m_go_now.push_back(slot);
        else
            set_right_of_way(v, false);
    }
    std::swap(m_go_before, m_go_now);
}

void CaseRun::record_step() {
    int teleporting = libsumo::Simulation::getStartingTeleportNumber();
    m_vehicle_steps += static_cast<double>(m_alive);
    m_collisions->step(m_k, m_measuring, m_out.collisions);
    if (m_measuring) {
        m_teleports += teleporting;
        m_zone_speed_sum += m_tracker.zone_speed_mean() * m_tracker.zone_vehicles();
        m_zone_samples += m_tracker.zone_vehicles();
        if (m_event_step && m_k >= *m_event_step) {
            m_after_speed_sum += m_tracker.zone_speed_mean() * m_tracker.zone_vehicles();
            m_after_samples += m_tracker.zone_vehicles();
        }
    }
    m_out.series.push_back({m_spec.policy, m_spec.rv_rate, m_spec.seed, m_k, m_tracker.zone_vehicles(),
                            m_tracker.zone_waiting_mean(), m_tracker.zone_speed_mean(),
                            m_alive > 0 ? static_cast<double>(m_alive_rv) / m_alive : 0.0, std::nullopt, std::nullopt});
    if (m_control_on && m_config.obs == "v2v") add_estimation_error(m_controllers, m_out.series.back());
    if (m_k % 50 == 49) m_progress.update(m_k + 1, std::to_string(m_alive) + " vehicles");
}

Results CaseRun::finish() {
    m_loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_loop_start).count();
    m_tracker.finish();
    m_sim->close();
    add_result_rows(m_config.steps * m_dt);
    m_out.runs.push_back(run_info());
    return std::move(m_out);
}

// Rows: per junction and stream, per junction, and for the whole scenario.
void CaseRun::add_result_rows(double seconds) {
    std::array<long, 3> by_class{};
    for (const auto& collision : m_out.collisions) ++by_class[static_cast<size_t>(collision.cls)];
    auto row = [&](const std::string& intersection, const std::string& stream, const StreamTotals& t,
                   std::optional<double> conflict) {
        ResultRow r;
        r.policy = m_spec.policy;
        r.rv_rate = m_spec.rv_rate;
        r.seed = m_spec.seed;
        r.intersection = intersection;
        r.stream = stream;
        r.vehicles = t.passages;
        r.avg_waiting_time = t.avg_waiting();
        r.throughput_vph = policy::throughput_vph(t.entered, seconds);
        r.mean_speed = t.mean_speed();
        r.conflict_rate = conflict;
        r.collisions = static_cast<long>(m_out.collisions.size());
        r.collisions_foe_links = by_class[static_cast<size_t>(CollisionClass::foe_links)];
        r.collisions_junction_other = by_class[static_cast<size_t>(CollisionClass::junction_other)];
        r.collisions_lane = by_class[static_cast<size_t>(CollisionClass::lane)];
        r.teleports = m_teleports;
        return r;
    };
    StreamTotals everything;
    std::array<StreamTotals, policy::kStreams> per_stream{};
    std::array<bool, policy::kStreams> stream_present{};
    policy::DecisionCounts all_counts;
    for (size_t j = 0; j < m_junctions.size(); ++j) {
        StreamTotals junction_total;
        for (int s = 0; s < policy::kStreams; ++s) {
            if (!m_junctions[j].junction.stream(s).present) continue;
            const auto& t = m_tracker.totals(static_cast<int>(j), s);
            m_out.rows.push_back(row(m_junctions[j].junction.id(), policy::stream_name(s), t, std::nullopt));
            junction_total += t;
            per_stream[s] += t;
            stream_present[s] = true;
        }
        std::optional<double> conflict;
        if (m_rv_control) {
            policy::DecisionCounts d = m_controllers[j].counts();
            d.decisions -= m_counts_at_start[j].decisions;
            d.go -= m_counts_at_start[j].go;
            d.conflict_decisions -= m_counts_at_start[j].conflict_decisions;
            conflict = d.conflict_rate();
            all_counts.decisions += d.decisions;
            all_counts.go += d.go;
            all_counts.conflict_decisions += d.conflict_decisions;
        }
        m_out.rows.push_back(row(m_junctions[j].junction.id(), "all", junction_total, conflict));
        everything += junction_total;
    }
    for (int s = 0; s < policy::kStreams; ++s)
        if (stream_present[s]) m_out.rows.push_back(row("all", policy::stream_name(s), per_stream[s], std::nullopt));
    m_out.rows.push_back(
        row("all", "all", everything, m_rv_control ? std::optional<double>(all_counts.conflict_rate()) : std::nullopt));
}

RunInfo CaseRun::run_info() const {
    const auto& everything = m_out.rows.back();  // the "all, all" row add_result_rows ends with
    RunInfo info;
    info.policy = m_spec.policy;
    info.rv_rate = m_spec.rv_rate;
    info.seed = m_spec.seed;
    info.steps = m_config.steps;
    info.warmup = m_config.warmup;
    info.event = m_event;
    info.event_step = m_event_step;
    info.mean_speed_zone = m_zone_samples ? m_zone_speed_sum / m_zone_samples : 0.0;
    if (m_event_step) info.mean_speed_zone_after = m_after_samples ? m_after_speed_sum / m_after_samples : 0.0;
    info.congested = policy::congested(info.mean_speed_zone_after ? *info.mean_speed_zone_after : info.mean_speed_zone);
    info.avg_waiting_time = everything.avg_waiting_time;
    info.vehicles_inserted = m_inserted;
    info.vehicle_steps = m_vehicle_steps;
    info.loop_seconds = m_loop_seconds;
    info.sumo_seconds = m_sumo_seconds;
    info.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_wall_start).count();
    return info;
}

}  // namespace crossroads::eval
