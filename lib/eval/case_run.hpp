#pragma once
// One case of the runner as named steps (policy-runner.md): the pack's scenario in libsumo, every
// step the zones read into snapshots, the policy's actions applied, the metrics collected. `eval`
// steps it to the end (runner.cpp run_case); a training rollout (lib/learn) steps the same object
// with its own policy and reads the decisions through DecisionHook, so both observe, decide and
// command the RVs with one piece of code.
#include "core/progress.hpp"
#include "eval/collisions.hpp"
#include "eval/metrics.hpp"
#include "eval/options.hpp"
#include "eval/results.hpp"
#include "net/network.hpp"
#include "policy/controller.hpp"
#include "policy/policies.hpp"
#include "sumo/simulation.hpp"

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace crossroads::eval {

// Called every step after a junction's snapshot is filled and before the policy decides (the
// simulation is live: a test can compare the snapshot with libsumo's own getters).
using StepHook =
    std::function<void(int step, const policy::ControlledJunction& junction, const policy::JunctionSnapshot& snapshot)>;
// Called after the controller of junction `index` decided and its commands were sent: actions[i]
// is the final action (after the mechanism) of snapshot.zone[i], controlled[i] whether it was a
// controlled RV.
using DecisionHook =
    std::function<void(int step, size_t index, const policy::JunctionSnapshot& snapshot,
                       const std::vector<uint8_t>& controlled, const std::vector<policy::Action>& actions)>;
// Makes the policy of controlled junction `index` instead of the one CaseSpec::policy names
// (a learner's exploring policy); CaseSpec::policy then only labels the rows.
using PolicyFactory = std::function<std::unique_ptr<policy::Policy>(size_t index, const policy::ControlledJunction&)>;

// Helpers shared by the runner's entry points (runner.cpp).
policy::StreamOptions stream_options(const EvalConfig& config);
policy::ControlOptions control_options(const EvalConfig& config, long seed);
bool is_rv_control(const std::string& policy);
// notl and the RV policies run without signals; with a blackout the signals run until then.
bool signals_off_at(const EvalConfig& config, const CaseSpec& spec, int step);
std::vector<std::string> controlled_ids(const net::Network& net, const std::string& which);

// The pack's network (`scenario`/net.net.xml), parsed once per process and file: the cases of a
// sweep run in one process, and a training worker's episodes, all read the same one. Reparsed
// when the file changes (size or time). Throws InputError as net::Network::load.
std::shared_ptr<const net::Network> pack_network(const std::filesystem::path& scenario);
std::vector<std::string> with_pack_signals(const EvalConfig& config, const std::filesystem::path& sumocfg,
                                           std::vector<std::string> args);

class CaseRun {
public:
    // Loads the pack's net, builds the controlled junctions and their controllers, starts SUMO.
    CaseRun(const EvalConfig& config, const CaseSpec& spec, const PolicyFactory& factory = {});
    ~CaseRun();
    CaseRun(const CaseRun&) = delete;
    CaseRun& operator=(const CaseRun&) = delete;

    int total_steps() const { return m_config.warmup + m_config.steps; }
    int step_index() const { return m_k; }
    bool done() const { return m_k >= total_steps(); }
    // One simulation step with everything around it (events, zones, control, metrics).
    void step(const StepHook& hook = {}, const DecisionHook& decided = {});
    // Closes SUMO and returns the rows, series and run record of the steps done.
    Results finish();

    size_t junction_count() const;
    const policy::ControlledJunction& junction(size_t index) const;
    const policy::JunctionController* controller(size_t index) const;

private:
    struct VehicleState;
    struct LaneInfo;
    struct JunctionRuntime;
    class CollisionLog;

    void build_junctions(const PolicyFactory& factory);
    void apply_events();
    void advance();
    void track_departures();
    void track_arrivals();
    void read_zone(size_t j);
    void place_vehicle(size_t j, size_t li, const std::string& id, double distance);
    void look_inside(size_t j);
    void command_policy(size_t j);
    void hold_at_line(JunctionRuntime& rt, bool policy_on);
    void release_stale();
    void keep_right_of_way();
    void record_step();
    void drop_rvs();
    void release(VehicleState& v);
    void set_right_of_way(VehicleState& v, bool off);
    void make_hv(VehicleState& v);
    void add_result_rows(double seconds);
    RunInfo run_info() const;

    const EvalConfig& m_config;
    CaseSpec m_spec;
    std::chrono::steady_clock::time_point m_wall_start;
    std::shared_ptr<const net::Network> m_net;  // pack_network
    std::vector<std::string> m_ids;
    bool m_rv_control;
    std::vector<JunctionRuntime> m_junctions;
    std::vector<policy::JunctionController> m_controllers;
    std::unique_ptr<sumo::Simulation> m_sim;
    const double m_dt = 1.0;
    std::vector<VehicleState> m_vehicles;
    std::vector<int> m_free_slots;
    std::unordered_map<std::string, int> m_slot_of;
    long m_next_rank = 0;
    long m_alive = 0, m_alive_rv = 0, m_inserted = 0;
    PassageTracker m_tracker;
    std::mt19937_64 m_rng;
    bool m_control_on;
    std::optional<int> m_event_step;
    std::string m_event;
    // After an RV drop, this share of newly inserted RVs becomes HVs (error diffusion keeps it exact).
    double m_convert_new = 0, m_convert_acc = 0;
    bool m_dropped = false;
    Results m_out;
    long m_teleports = 0;
    std::unique_ptr<CollisionLog> m_collisions;
    double m_vehicle_steps = 0, m_zone_speed_sum = 0, m_after_speed_sum = 0;
    long m_zone_samples = 0, m_after_samples = 0;
    std::vector<policy::DecisionCounts> m_counts_at_start;
    std::vector<int> m_commanded_now, m_commanded_before;
    std::vector<int> m_go_now, m_go_before;  // RVs with the right of way off (Go, or crossing after one)
    bool m_allway_on = false;
    int m_k = 0;
    bool m_measuring = false;
    Progress m_progress;
    std::chrono::steady_clock::time_point m_loop_start;
    double m_sumo_seconds = 0;
    double m_loop_seconds = 0;
};

}  // namespace crossroads::eval
