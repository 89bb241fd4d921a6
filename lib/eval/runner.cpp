#include "eval/runner.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/progress.hpp"
#include "core/scenario.hpp"
#include "core/text.hpp"
#include "eval/collisions.hpp"
#include "eval/control.hpp"
#include "eval/lights_off.hpp"
#include "eval/metrics.hpp"
#include "net/network.hpp"
#include "policy/allway.hpp"
#include "policy/controller.hpp"
#include "policy/metrics.hpp"
#include "policy/policies.hpp"
#include "policy/streams.hpp"
#include "report/csv.hpp"
#include "sumo/config.hpp"
#include "sumo/simulation.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <set>
#include <unordered_map>

namespace crossroads::eval {
namespace fs = std::filesystem;

std::vector<double> pack_rates(const fs::path& pack) {
    std::vector<double> rates;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(pack, ec)) {
        auto name = entry.path().filename().string();
        if (name.size() == 6 && name.rfind("rv-", 0) == 0 && fs::exists(entry.path() / ScenarioPaths::config_file())) {
            auto p = parse_integer(name.substr(3));
            if (p && *p >= 0 && *p <= 100) rates.push_back(static_cast<double>(*p) / 100.0);
        }
    }
    std::sort(rates.begin(), rates.end());
    return rates;
}

fs::path rate_config(const fs::path& pack, double rate) {
    ScenarioPaths paths{pack};
    fs::path dir = paths.rate_dir(rate);
    fs::path config = dir / ScenarioPaths::config_file();
    // 0.201 is no rate of any pack: it must not run rv-020 as if it were.
    bool whole_percent = std::fabs(rate * 100 - rate_percent(rate)) < 1e-6;
    if (whole_percent && fs::exists(config)) return config;
    auto rates = pack_rates(pack);
    std::string have;
    for (double r : rates) have += (have.empty() ? "" : ", ") + report::csv_number(r, 2);
    std::string why = whole_percent ? "no rate folder for --rv-rate " + report::csv_number(rate, 4) + " (" +
                                          dir.filename().string() + "/" + ScenarioPaths::config_file() + ")"
                                    : "--rv-rate " + report::csv_number(rate, 6) +
                                          " is not a whole percent, so not a rate of the pack (its folders are rv-000 ... rv-100)";
    throw InputError(whole_percent ? dir.string() : pack.string(),
                     why + "; the pack has " + (have.empty() ? std::string("no rv-XXX folders") : "the rates " + have));
}

namespace {

policy::StreamOptions stream_options(const EvalConfig& c) {
    policy::StreamOptions o;
    o.control_right = c.control_right;
    o.conflicts = c.conflicts == "net" ? policy::ConflictSource::net : policy::ConflictSource::paper;
    return o;
}

policy::ControlOptions control_options(const EvalConfig& c, long seed) {
    policy::ControlOptions o;
    o.zone = c.zone;
    o.mechanism = c.mechanism;
    o.obs = c.obs == "v2v" ? policy::ObservationSource::v2v : policy::ObservationSource::truth;
    o.v2v = c.v2v == "short" ? policy::V2VMode::short_range : policy::V2VMode::long_range;
    o.per = c.per;
    o.seed = static_cast<uint64_t>(seed);
    return o;
}

bool is_rv_control(const std::string& policy) { return policy != "tl" && policy != "notl"; }

// notl and the RV policies run without signals; with a blackout the signals run until then.
bool signals_off_at(const EvalConfig& c, const CaseSpec& spec, int step) {
    if (c.blackout_at) return step == *c.blackout_at;
    return step == 0 && spec.policy != "tl";
}

std::vector<std::string> controlled_ids(const net::Network& net, const std::string& which) {
    std::vector<std::string> controllable;
    std::string reasons;
    for (const auto& verdict : policy::find_controllable(net)) {
        if (verdict.controllable)
            controllable.push_back(verdict.junction);
        else if (reasons.size() < 400)
            reasons += "; " + verdict.junction + ": " + verdict.reason;
    }
    if (controllable.empty())
        throw InputError(net.path().string(), "no controllable junction in the pack's network (a junction with 3 or 4 legs "
                                              "where roads cross)" + reasons);
    if (which == "all") return controllable;
    if (which == "signals") {
        // The intersections whose signals tl runs and notl/blackout switch off; a net without
        // signals has its controllable junctions controlled instead.
        std::vector<std::string> signalised;
        for (const auto& id : controllable)
            if (const net::Junction* j = net.find_junction(id); j && j->type.find("traffic_light") != std::string::npos)
                signalised.push_back(id);
        return signalised.empty() ? controllable : signalised;
    }
    std::vector<std::string> ids;
    for (const auto& part : split(which, ',')) {
        std::string id = trim(part);
        auto verdict = policy::controllability(net, id);
        if (!verdict.controllable)
            throw InputError(net.path().string(), 0, "junction", "--junctions: '" + id + "' cannot be controlled: " + verdict.reason);
        ids.push_back(id);
    }
    return ids;
}

// The collision events of each step, classified. With --collision.action warn the vehicles of a
// collision drive on, and SUMO reports the pair again every step they still overlap: a pair that
// was reported the step before is the same collision, not a new one.
class CollisionLog {
public:
    CollisionLog(const net::Network& net, const CaseSpec& spec) : m_classifier(net), m_spec(spec) {}
    void step(long k, bool measuring, std::vector<CollisionRow>& out) {
        m_now.clear();
        for (const auto& c : libsumo::Simulation::getCollisions()) {
            auto pair = std::minmax(c.collider, c.victim);
            m_now.emplace(pair.first, pair.second);
            if (!measuring || m_before.count({pair.first, pair.second})) continue;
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
            out.push_back(std::move(row));
        }
        std::swap(m_before, m_now);
    }

private:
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
struct VehicleState {
    std::string id;
    long rank = 0;
    bool alive = false;
    bool is_rv = false;
    int cached_junction = -1;  // where `stream` was worked out
    int cached_lane = -1;
    int stream = -1;
    long commanded_step = -1;  // last step a speed was commanded (released with setSpeed(-1))
    long zone_step = -1;       // last step seen in a zone
    long inside_step = -1;     // last step found inside a controlled junction
    bool right_of_way_off = false;  // speed mode kGoSpeedMode set (a Go, until it has crossed)
    bool stopped_at_line = false;   // stood at the line of its current lane (--notl allway)
};

struct LaneInfo {
    std::string id;
    double length = 0;
    double speed_limit = 0;
};

struct JunctionRuntime {
    policy::ControlledJunction junction;
    std::vector<LaneInfo> lanes;     // same order as junction.lanes()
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

} // namespace

std::vector<std::string> check_inputs(const EvalConfig& c) {
    ScenarioPaths paths{c.scenario};
    if (!fs::is_directory(c.scenario)) throw InputError(c.scenario.string(), "the scenario pack does not exist");
    if (!fs::exists(paths.net())) throw InputError(paths.net().string(), "the pack has no network (net.net.xml)");
    for (double rate : c.rv_rates) sumo::check_config_inputs(rate_config(c.scenario, rate));
    auto net = net::Network::load(paths.net());
    auto ids = controlled_ids(net, c.junctions);
    auto junction = policy::ControlledJunction::build(net, ids.front(), stream_options(c));
    for (const auto& p : c.policies)
        if (is_rv_control(p)) policy::JunctionController(junction, p, control_options(c, c.seed));
    return ids;
}

namespace {

// tl runs the pack's signal programs: tls.add.xml where the pack has one, else the net's. mix
// lists tls.add.xml in every scenario.sumocfg; a configuration without additional files gets it
// here (one that names other additional files is left as it is: the command line would replace them).
std::vector<std::string> with_pack_signals(const EvalConfig& c, const fs::path& config, std::vector<std::string> args) {
    fs::path tls = ScenarioPaths{c.scenario}.tls();
    if (!fs::exists(tls)) return args;
    std::string text = read_file(config);
    if (text.find("additional-files") == std::string::npos) {
        args.push_back("--additional-files");
        args.push_back(fs::absolute(tls).string());
    }
    return args;
}

} // namespace

std::vector<std::string> sumo_options(const EvalConfig& c, const CaseSpec& spec) {
    // Junction collisions are only detected with the check on; the collision metric needs them.
    // They are counted, not acted on ("warn"): SUMO's default teleports colliding vehicles away,
    // which would clear a jam by removing its cause and flatter exactly the runs that collide.
    std::vector<std::string> args{"--seed", std::to_string(spec.seed), "--no-warnings", "true",
                                  "--collision.check-junctions", "true", "--collision.action", "warn"};
    if (c.demand_scale != 1) {
        args.push_back("--scale");
        args.push_back(report::csv_number(c.demand_scale, 6));
    }
    return args;
}

PlainRun run_plain(const EvalConfig& c, const CaseSpec& spec) {
    fs::path config = rate_config(c.scenario, spec.rv_rate);
    sumo::Simulation sim(config, with_pack_signals(c, config, sumo_options(c, spec)));
    PlainRun out;
    auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < c.warmup + c.steps; ++k) {
        // The signals as the runner would have them for this policy, so that the two compare the
        // same junction logic and differ only in what the runner reads and commands.
        if (signals_off_at(c, spec, k)) switch_lights_off(c.notl);
        sim.step();
        out.vehicle_steps += libsumo::Vehicle::getIDCount();
    }
    out.loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

namespace {

// This step's V2V estimation error over every controlled junction, in percent (series.csv).
void add_estimation_error(const std::vector<policy::JunctionController>& controllers, SeriesRow& row) {
    policy::EstimationError e;
    for (const auto& controller : controllers) e += controller.estimation_error();
    if (e.queue_count > 0) row.queue_error = 100.0 * e.queue_sum / static_cast<double>(e.queue_count);
    if (e.waiting_count > 0) row.waiting_error = 100.0 * e.waiting_sum / static_cast<double>(e.waiting_count);
}

Results run_case_in_sumo(const EvalConfig& c, const CaseSpec& spec, const StepHook& hook) {
    auto wall_start = std::chrono::steady_clock::now();
    ScenarioPaths paths{c.scenario};
    fs::path config = rate_config(c.scenario, spec.rv_rate);
    auto net = net::Network::load(paths.net());
    auto ids = controlled_ids(net, c.junctions);
    const bool rv_control = is_rv_control(spec.policy);

    std::vector<JunctionRuntime> junctions;
    std::vector<policy::JunctionController> controllers;
    for (const auto& id : ids) {
        JunctionRuntime rt{policy::ControlledJunction::build(net, id, stream_options(c)), {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}};
        if (c.notl == LightsOff::allway)
            rt.allway = policy::ControlledJunction::build(net, id, {true, policy::ConflictSource::net});
        for (const auto& lane : rt.junction.lanes()) {
            const net::Lane* l = net.find_lane(lane.id);
            rt.lanes.push_back({lane.id, lane.length, l ? l->speed : 13.89});
        }
        if (rv_control) controllers.emplace_back(rt.junction, spec.policy, control_options(c, spec.seed));
        junctions.push_back(std::move(rt));
    }

    sumo::Simulation sim(config, with_pack_signals(c, config, sumo_options(c, spec)));

    const int total = c.warmup + c.steps;
    const double dt = 1.0;
    std::vector<VehicleState> vehicles;
    std::vector<int> free_slots;
    std::unordered_map<std::string, int> slot_of;
    slot_of.reserve(4096);
    long next_rank = 0;
    long alive = 0, alive_rv = 0, inserted = 0;
    PassageTracker tracker(static_cast<int>(junctions.size()), policy::kStreams, dt);
    std::mt19937_64 rng(static_cast<uint64_t>(spec.seed) * 0x9E3779B97F4A7C15ull + 1);

    bool control_on = rv_control && !c.blackout_at;
    std::optional<int> event_step;
    std::string event;
    if (c.blackout_at) event_step = *c.blackout_at, event = "blackout";
    if (c.rv_drop) event_step = c.rv_drop->at_step, event = "rv-drop";
    // After an RV drop, this share of newly inserted RVs becomes HVs (error diffusion keeps it exact).
    double convert_new = 0, convert_acc = 0;
    bool dropped = false;

    auto release = [&](VehicleState& v) {
        if (v.commanded_step >= 0) {
            libsumo::Vehicle::setSpeed(v.id, -1);
            v.commanded_step = -1;
        }
    };
    // A Go hands the right of way to the mechanism (control.hpp kGoSpeedMode); SUMO's own
    // rules come back on Stop, on becoming an HV, and once the RV has crossed.
    auto set_right_of_way = [&](VehicleState& v, bool off) {
        if (v.right_of_way_off == off) return;
        libsumo::Vehicle::setSpeedMode(v.id, off ? kGoSpeedMode : kDefaultSpeedMode);
        v.right_of_way_off = off;
    };
    auto make_hv = [&](VehicleState& v) {
        release(v);
        set_right_of_way(v, false);
        libsumo::Vehicle::setType(v.id, "hv");
        v.is_rv = false;
        --alive_rv;
    };

    Results out;
    out.series.reserve(static_cast<size_t>(total));
    long teleports = 0;
    CollisionLog collisions(net, spec);
    double vehicle_steps = 0, zone_speed_sum = 0, after_speed_sum = 0;
    long zone_samples = 0, after_samples = 0;
    std::vector<policy::DecisionCounts> counts_at_start(controllers.size());
    std::vector<int> commanded_now, commanded_before;
    std::vector<int> go_now, go_before;  // RVs with the right of way off (Go, or crossing after one)

    int k = 0;  // the step, for the commands below
    // The policy's decisions for junction j's zone, as speed commands (control.hpp).
    auto command_policy = [&](size_t j) {
        JunctionRuntime& rt = junctions[j];
        const auto& snap = rt.snapshot;
        controllers[j].step(snap, rt.actions, rt.controlled);
        for (size_t i = 0; i < snap.zone.size(); ++i) {
            if (!rt.controlled[i]) continue;
            const auto& zv = snap.zone[i];
            VehicleState& v = vehicles[zv.slot];
            const bool go = rt.actions[i] == policy::Action::go;
            double target = go ? go_speed(zv.speed, rt.lanes[zv.lane].speed_limit, dt) : stop_speed(zv.speed, zv.distance, dt);
            set_right_of_way(v, go);
            libsumo::Vehicle::setSpeed(v.id, target);
            v.commanded_step = k;
            commanded_now.push_back(zv.slot);
            if (go) go_now.push_back(zv.slot);
        }
    };
    // --notl allway: the vehicles the all-way stop holds stand at the line this step.
    bool allway_on = false;
    auto hold_at_line = [&](JunctionRuntime& rt, bool policy_on) {
        static const std::vector<uint8_t> kNone;
        rt.stopped.clear();
        for (const auto& zv : rt.snapshot.zone) rt.stopped.push_back(vehicles[zv.slot].stopped_at_line);
        policy::allway_hold(rt.allway, rt.snapshot, rt.stopped, policy_on ? rt.controlled : kNone, rt.actions, rt.hold);
        for (size_t i = 0; i < rt.hold.size(); ++i) {
            if (!rt.hold[i]) continue;
            const auto& zv = rt.snapshot.zone[i];
            VehicleState& v = vehicles[zv.slot];
            libsumo::Vehicle::setSpeed(v.id, stop_speed(zv.speed, zv.distance, dt));
            v.commanded_step = k;
            commanded_now.push_back(rt.snapshot.zone[i].slot);
        }
    };

    Progress progress("eval " + spec.label(), total);
    auto loop_start = std::chrono::steady_clock::now();
    double sumo_seconds = 0;
    for (k = 0; k < total; ++k) {
        const bool measuring = k >= c.warmup;
        if (k == c.warmup)
            for (size_t j = 0; j < controllers.size(); ++j) counts_at_start[j] = controllers[j].counts();
        if (signals_off_at(c, spec, k)) {
            switch_lights_off(c.notl);  // lights_off.hpp: allway, priority or all-green
            allway_on = c.notl == LightsOff::allway;
            if (c.blackout_at) control_on = rv_control;
        }
        if (c.rv_drop && k == c.rv_drop->at_step && !dropped) {
            dropped = true;
            long target = std::lround(c.rv_drop->to * static_cast<double>(alive));
            std::vector<int> rvs;
            for (size_t s = 0; s < vehicles.size(); ++s)
                if (vehicles[s].alive && vehicles[s].is_rv) rvs.push_back(static_cast<int>(s));
            std::shuffle(rvs.begin(), rvs.end(), rng);
            for (long n = 0; n < static_cast<long>(rvs.size()) - target; ++n) make_hv(vehicles[rvs[n]]);
            convert_new = c.rv_drop->from > 0 ? 1.0 - c.rv_drop->to / c.rv_drop->from : 0.0;
        }

        auto step_start = std::chrono::steady_clock::now();
        sim.step();
        sumo_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();

        for (const auto& id : libsumo::Simulation::getDepartedIDList()) {
            int slot;
            if (!free_slots.empty()) {
                slot = free_slots.back();
                free_slots.pop_back();
            } else {
                slot = static_cast<int>(vehicles.size());
                vehicles.emplace_back();
            }
            VehicleState& v = vehicles[slot];
            v = VehicleState{};
            v.id = id;
            v.rank = next_rank++;
            v.alive = true;
            v.is_rv = libsumo::Vehicle::getTypeID(id) == "rv";
            slot_of.emplace(id, slot);
            ++alive;
            ++inserted;
            if (v.is_rv) {
                ++alive_rv;
                if (dropped && convert_new > 0 && (convert_acc += convert_new) >= 1.0) {
                    convert_acc -= 1.0;
                    make_hv(v);
                }
            }
        }
        for (const auto& id : libsumo::Simulation::getArrivedIDList()) {
            auto it = slot_of.find(id);
            if (it == slot_of.end()) continue;
            int slot = it->second;
            VehicleState& v = vehicles[slot];
            tracker.drop(slot);
            v.alive = false;
            --alive;
            if (v.is_rv) --alive_rv;
            slot_of.erase(it);
            free_slots.push_back(slot);
        }

        // Read the zones: only the vehicles on the controlled junctions' incoming lanes (and
        // inside them), with plain getters (cheaper in-process than subscriptions).
        tracker.begin_step(k, measuring);
        commanded_now.clear();
        go_now.clear();
        for (size_t j = 0; j < junctions.size(); ++j) {
            JunctionRuntime& rt = junctions[j];
            auto& snap = rt.snapshot;
            snap.clear();
            rt.zone_now.clear();
            snap.time = libsumo::Simulation::getTime();
            for (size_t li = 0; li < rt.lanes.size(); ++li) {
                const LaneInfo& lane = rt.lanes[li];
                auto on_lane = libsumo::Lane::getLastStepVehicleIDs(lane.id);
                // SUMO lists a lane's vehicles from the back to the front: walk from the leader
                // and stop at the first one beyond the zone.
                for (auto it = on_lane.rbegin(); it != on_lane.rend(); ++it) {
                    double distance = lane.length - libsumo::Vehicle::getLanePosition(*it);
                    if (distance > c.zone) break;
                    auto found = slot_of.find(*it);
                    if (found == slot_of.end()) continue;
                    int slot = found->second;
                    VehicleState& v = vehicles[slot];
                    if (v.cached_junction != static_cast<int>(j) || v.cached_lane != static_cast<int>(li)) {
                        v.cached_junction = static_cast<int>(j);
                        v.cached_lane = static_cast<int>(li);
                        v.stopped_at_line = false;
                        auto route = libsumo::Vehicle::getRoute(*it);
                        size_t index = static_cast<size_t>(libsumo::Vehicle::getRouteIndex(*it));
                        v.stream = -1;
                        if (index + 1 < route.size()) {
                            v.stream = rt.junction.stream_of(static_cast<int>(li), route[index + 1]);
                            // On a lane that does not lead to its next edge (it has yet to change
                            // lanes): the stream of its movement from another lane of the leg.
                            for (size_t o = 0; v.stream < 0 && o < rt.lanes.size(); ++o)
                                if (rt.junction.lanes()[o].leg == rt.junction.lanes()[li].leg)
                                    v.stream = rt.junction.stream_of(static_cast<int>(o), route[index + 1]);
                        }
                    }
                    if (v.stream < 0) continue;  // no movement through this junction
                    double speed = libsumo::Vehicle::getSpeed(*it);
                    if (distance <= policy::kAllwayLineReach && speed < 0.1) v.stopped_at_line = true;
                    double waiting = tracker.observe(slot, static_cast<int>(j), v.stream, speed);
                    v.zone_step = k;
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
                    snap.zone.push_back(zv);
                }
            }
            rt.inside_now.clear();
            auto look_inside = [&](int slot) {
                VehicleState& v = vehicles[slot];
                if (!v.alive || v.inside_step == k) return;  // gone, or already placed this step
                int internal = rt.junction.internal_index(libsumo::Vehicle::getLaneID(v.id));
                if (internal < 0) return;                     // still before the line, or past the junction
                v.inside_step = k;
                rt.junction.occupy(snap, internal, libsumo::Vehicle::getLanePosition(v.id));
                rt.inside_now.push_back(slot);
            };
            for (int slot : rt.inside_before) look_inside(slot);
            for (int slot : rt.zone_before)
                if (vehicles[slot].zone_step != k) look_inside(slot);  // left the zone since last step
            std::swap(rt.inside_before, rt.inside_now);
            std::swap(rt.zone_before, rt.zone_now);
            if (hook) hook(k, rt.junction, snap);
            if (control_on) command_policy(j);
            if (allway_on) hold_at_line(rt, control_on);
        }
        tracker.end_step();
        // Release the RVs that were commanded last step and are not now (they left the zone).
        for (int slot : commanded_before) {
            VehicleState& v = vehicles[slot];
            if (v.alive && v.commanded_step >= 0 && v.commanded_step < k) release(v);
        }
        std::swap(commanded_before, commanded_now);
        // Keep the right of way off while an RV that went crosses (inside a controlled junction
        // this step): a left-turner would otherwise wait at SUMO's internal stop for traffic the
        // mechanism holds. Give it back once it is neither Go in a zone nor inside.
        for (int slot : go_before) {
            VehicleState& v = vehicles[slot];
            if (!v.alive || !v.right_of_way_off || v.commanded_step == k) continue;  // gone, or Go again (in go_now)
            if (v.inside_step == k)
                go_now.push_back(slot);
            else
                set_right_of_way(v, false);
        }
        std::swap(go_before, go_now);

        int teleporting = libsumo::Simulation::getStartingTeleportNumber();
        vehicle_steps += static_cast<double>(alive);
        collisions.step(k, measuring, out.collisions);
        if (measuring) {
            teleports += teleporting;
            zone_speed_sum += tracker.zone_speed_mean() * tracker.zone_vehicles();
            zone_samples += tracker.zone_vehicles();
            if (event_step && k >= *event_step) {
                after_speed_sum += tracker.zone_speed_mean() * tracker.zone_vehicles();
                after_samples += tracker.zone_vehicles();
            }
        }
        out.series.push_back({spec.policy, spec.rv_rate, spec.seed, k, tracker.zone_vehicles(), tracker.zone_waiting_mean(),
                              tracker.zone_speed_mean(), alive > 0 ? static_cast<double>(alive_rv) / alive : 0.0,
                              std::nullopt, std::nullopt});
        if (control_on && c.obs == "v2v") add_estimation_error(controllers, out.series.back());
        if (k % 50 == 49) progress.update(k + 1, std::to_string(alive) + " vehicles");
    }
    double loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
    tracker.finish();
    sim.close();

    // Rows: per junction and stream, per junction, and for the whole scenario.
    const double seconds = c.steps * dt;
    std::array<long, 3> by_class{};
    for (const auto& collision : out.collisions) ++by_class[static_cast<size_t>(collision.cls)];
    auto row = [&](const std::string& intersection, const std::string& stream, const StreamTotals& t,
                   std::optional<double> conflict) {
        ResultRow r;
        r.policy = spec.policy;
        r.rv_rate = spec.rv_rate;
        r.seed = spec.seed;
        r.intersection = intersection;
        r.stream = stream;
        r.vehicles = t.passages;
        r.avg_waiting_time = t.avg_waiting();
        r.throughput_vph = policy::throughput_vph(t.entered, seconds);
        r.mean_speed = t.mean_speed();
        r.conflict_rate = conflict;
        r.collisions = static_cast<long>(out.collisions.size());
        r.collisions_foe_links = by_class[static_cast<size_t>(CollisionClass::foe_links)];
        r.collisions_junction_other = by_class[static_cast<size_t>(CollisionClass::junction_other)];
        r.collisions_lane = by_class[static_cast<size_t>(CollisionClass::lane)];
        r.teleports = teleports;
        return r;
    };
    StreamTotals everything;
    std::array<StreamTotals, policy::kStreams> per_stream{};
    std::array<bool, policy::kStreams> stream_present{};
    policy::DecisionCounts all_counts;
    for (size_t j = 0; j < junctions.size(); ++j) {
        StreamTotals junction_total;
        for (int s = 0; s < policy::kStreams; ++s) {
            if (!junctions[j].junction.stream(s).present) continue;
            const auto& t = tracker.totals(static_cast<int>(j), s);
            out.rows.push_back(row(junctions[j].junction.id(), policy::stream_name(s), t, std::nullopt));
            junction_total += t;
            per_stream[s] += t;
            stream_present[s] = true;
        }
        std::optional<double> conflict;
        if (rv_control) {
            policy::DecisionCounts d = controllers[j].counts();
            d.decisions -= counts_at_start[j].decisions;
            d.go -= counts_at_start[j].go;
            d.conflict_decisions -= counts_at_start[j].conflict_decisions;
            conflict = d.conflict_rate();
            all_counts.decisions += d.decisions;
            all_counts.go += d.go;
            all_counts.conflict_decisions += d.conflict_decisions;
        }
        out.rows.push_back(row(junctions[j].junction.id(), "all", junction_total, conflict));
        everything += junction_total;
    }
    for (int s = 0; s < policy::kStreams; ++s)
        if (stream_present[s]) out.rows.push_back(row("all", policy::stream_name(s), per_stream[s], std::nullopt));
    out.rows.push_back(row("all", "all", everything,
                           rv_control ? std::optional<double>(all_counts.conflict_rate()) : std::nullopt));

    RunInfo info;
    info.policy = spec.policy;
    info.rv_rate = spec.rv_rate;
    info.seed = spec.seed;
    info.steps = c.steps;
    info.warmup = c.warmup;
    info.event = event;
    info.event_step = event_step;
    info.mean_speed_zone = zone_samples ? zone_speed_sum / zone_samples : 0.0;
    if (event_step) info.mean_speed_zone_after = after_samples ? after_speed_sum / after_samples : 0.0;
    info.congested = policy::congested(info.mean_speed_zone_after ? *info.mean_speed_zone_after : info.mean_speed_zone);
    info.avg_waiting_time = everything.avg_waiting();
    info.vehicles_inserted = inserted;
    info.vehicle_steps = vehicle_steps;
    info.loop_seconds = loop_seconds;
    info.sumo_seconds = sumo_seconds;
    info.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    out.runs.push_back(info);
    return out;
}

} // namespace

Results run_case(const EvalConfig& c, const CaseSpec& spec, const StepHook& hook) {
    try {
        return run_case_in_sumo(c, spec, hook);
    } catch (const libsumo::TraCIException& e) {
        // A command SUMO refused mid-run (for instance a pack without the vType "hv" for an RV
        // drop): SUMO's message, as a tool failure.
        throw ToolError("sumo (libsumo)", 1, {e.what()});
    }
}

} // namespace crossroads::eval
