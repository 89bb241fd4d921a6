#pragma once
// The runner's metrics (policy-runner.md "Metrics"), kept apart from libsumo so that they can be
// checked against a hand count: the runner reports, every step, which vehicle (slot) is in the
// control zone of which junction on which stream and how fast it goes; this class turns that into
// passages, waiting times, throughput and mean speeds. Standing time itself is policy::PassageWaiting
// (one definition for the runner and the policy tests).
#include "policy/metrics.hpp"

#include <vector>

namespace crossroads::eval {

struct StreamTotals {
    long passages = 0;     // passages counted (ended in the measured period or open at its end)
    double waiting = 0;    // their summed waiting time, s
    long entered = 0;      // passages that ended by entering the junction in the measured period
    long samples = 0;      // vehicle-steps in the zone during the measured period
    double speed_sum = 0;  // summed speed of those samples, m/s
    StreamTotals& operator+=(const StreamTotals& o);
    double avg_waiting() const { return passages > 0 ? waiting / passages : 0.0; }
    double mean_speed() const { return samples > 0 ? speed_sum / samples : 0.0; }
};

class PassageTracker {
public:
    PassageTracker(int junctions, int streams_per_junction = 12, double step_length = 1.0);

    // Starts step `step`; `measuring` says whether it is in the measured period (after warm-up).
    void begin_step(long step, bool measuring);
    // Vehicle `slot` is in the zone of `junction` on `stream` at `speed` during this step.
    // Returns its waiting time in this passage so far (this step's standing included).
    double observe(int slot, int junction, int stream, double speed);
    // Closes the passages of vehicles that were not observed this step (they entered the junction).
    void end_step();
    // The vehicle left the simulation (arrived, teleported away): its passage ends without entering.
    void drop(int slot);
    // Ends the run: passages still open count with the waiting they have so far.
    void finish();

    const StreamTotals& totals(int junction, int stream) const { return m_totals[junction][stream]; }
    int junctions() const { return static_cast<int>(m_totals.size()); }
    int streams() const { return m_streams; }
    // Zone vehicles observed in this step and their mean waiting so far (for the time series).
    int zone_vehicles() const { return m_step_vehicles; }
    double zone_waiting_mean() const { return m_step_vehicles ? m_step_waiting / m_step_vehicles : 0.0; }
    double zone_speed_mean() const { return m_step_vehicles ? m_step_speed / m_step_vehicles : 0.0; }

private:
    struct Passage {
        int junction = -1;
        int stream = -1;
        long last_seen = -1;
        bool active = false;
        bool listed = false;  // in m_active (a dropped slot stays listed until end_step)
    };
    void close(int slot, bool entered);

    int m_streams;
    double m_dt;
    long m_step = -1;
    bool m_measuring = false;
    std::vector<Passage> m_passages;   // by slot
    policy::PassageWaiting m_waiting;  // standing time of the open passage, by slot (the policy's definition)
    std::vector<int> m_active;         // slots with an open passage
    std::vector<std::vector<StreamTotals>> m_totals;
    int m_step_vehicles = 0;
    double m_step_waiting = 0;
    double m_step_speed = 0;
};

}  // namespace crossroads::eval
