#pragma once
// Why movements fail. The same simulation run that counts the movements (geh::simulate) also
// measures, through cheap libsumo getters (geh/probe.hpp): the insertion backlog per entry
// edge over time and the vehicles never inserted, queues that spill back to the upstream
// junction, lanes of a counted approach that no vehicle uses while their neighbours queue, and
// teleports with SUMO's cause (jam, yield, wrongLane, collision). diagnose() turns those
// measurements and the GEH rows into one finding per failing movement, so a user knows what to
// fix (the network, the signals, or the demand). Pure logic here: no SUMO, so it is unit-tested.
#include "geh/counter.hpp"
#include "geh/geh.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace crossroads::net {
class Network;
}

namespace crossroads::geh {

// A chain of normal edges between two real junctions: where roads meet, or the network's fringe.
// Nodes that only split a road (OSM splits roads into short edges near junctions) lie inside a
// link, not at its ends. A queue spills back when it fills every edge of a link: it then reaches
// the upstream junction and blocks it.
struct Link {
    std::vector<std::string> edges;  // upstream first; the last one ends at to_junction
    std::string from_junction;       // the upstream end
    std::string to_junction;
    bool from_fringe = false;  // nothing enters from_junction but this road's reverse: an entry
};

// What the probe watches in a run, derived from the net and the counted movements.
struct DiagnosisPlan {
    std::vector<Link> links;                  // every link holding a counted from_edge or to_edge
    std::vector<std::string> approach_lanes;  // the passenger lanes of the counted from_edges
    std::map<std::string, std::vector<std::pair<std::string, double>>> lanes;  // link edge -> (lane, length)
    std::vector<CountedMovement> movements;
};
DiagnosisPlan plan_diagnosis(const net::Network& net, const std::vector<CountedMovement>& movements);

// The link through `edge` (walking up and down through nodes that only split the road).
Link link_through(const net::Network& net, const std::string& edge);

// Indices of the movements a route makes (from_edge then, at most gap edges later, to_edge).
std::vector<size_t> movements_on_route(const std::vector<std::string>& route,
                                       const std::vector<CountedMovement>& movements);

struct DiagnosisOptions {
    double sample_period = 5;    // s between queue samples (spill-back, queued lanes)
    double backlog_period = 60;  // s between insertion backlog samples
    double jam_spacing = 7.5;    // m a halted passenger car takes (SUMO's 5 m car and 2.5 m gap)
    // A spill-back or a teleport count names a movement's cause only beyond these (a queue that
    // touches a short link's top for one red phase is normal).
    double min_spillback_seconds = 60;
    long min_queue_vehicles = 3;  // a neighbour lane "queues" with at least this many halted
    // Queues and lane use are measured in [measure_from, measure_until): geh-report sets the
    // compared period, so a warm-up's filling of the network and the drain are left out.
    double measure_from = -1e300;
    double measure_until = 1e300;
};

struct Episode {
    double begin = 0;
    double end = 0;  // the last sample it was seen, plus one sample period
};

struct Teleport {
    std::string vehicle;
    std::string cause;  // jam, yield, wrongLane, collision (SUMO's words)
    std::string lane;
    double time = 0;
};

struct LaneUse {
    std::string lane;
    std::string edge;
    bool used = false;        // a vehicle was on it at some step
    long queued_samples = 0;  // samples with at least min_queue_vehicles halted
    long max_halting = 0;
};

// The raw measurements of one run.
struct RunDiagnosis {
    long seed = 0;
    double sample_period = 5;
    std::vector<std::vector<Episode>> spillbacks;  // per plan link
    std::vector<double> backlog_times;
    std::map<std::string, std::vector<long>> backlog;  // entry edge -> pending vehicles at backlog_times
    std::map<std::string, long> never_inserted;        // entry edge -> vehicles still pending at the end
    // counted movement (from, to) -> entry edge -> its vehicles never inserted
    std::map<std::pair<std::string, std::string>, std::map<std::string, long>> never_inserted_by_movement;
    std::vector<LaneUse> lanes;
    std::vector<Teleport> teleports;
};

// Teleports in SUMO's warning log (--error-log): "Teleporting vehicle 'V'; waited too long
// (jam), lane='L', time=T." and "Teleporting vehicle 'V'; collision with vehicle 'W', lane='L',
// ...". Other lines are ignored.
std::vector<Teleport> parse_teleports(const std::string& log);

// Episodes from samples: consecutive true samples (period apart) make one episode.
class EpisodeTracker {
public:
    void sample(bool on, double time, double period);
    const std::vector<Episode>& episodes() const { return m_episodes; }

private:
    std::vector<Episode> m_episodes;
    bool m_on = false;
};

// --- the diagnosis --------------------------------------------------------------------------

struct SpillBack {
    std::string edge;  // the link's top edge (leaving the blocked junction)
    std::vector<std::string> edges;
    std::string blocked_junction;  // where the queue reached back to (the link's upstream end)
    std::string queue_junction;    // the junction whose queue it is (the link's downstream end)
    bool at_fringe = false;        // the queue reached the network's edge: insertion backs up
    double first = 0;
    double seconds = 0;
    double longest = 0;
    size_t episodes = 0;
};

struct MovementFinding {
    std::string approach;
    char movement = 'T';
    std::string from_edge;
    std::string to_edge;
    double observed_hourly = 0;
    double simulated_hourly = 0;
    double geh = 0;
    int failing_intervals = 0;  // intervals with GEH >= 5
    int intervals = 0;
    // Codes, most likely first: insertion-backlog, spill-back, exit-blocked, teleports,
    // unused-lane, too-few-routed, too-many-routed.
    std::vector<std::string> causes;
    std::vector<std::string> reasons;  // one sentence per cause, same order
};

struct IntersectionDiagnosis {
    std::string site;
    std::string junction;
    std::vector<SpillBack> spillbacks;           // approach queues that reached the upstream junction
    std::vector<SpillBack> exits_blocked;        // downstream queues that reached back into this junction
    std::vector<LaneUse> unused_lanes;           // never used while a neighbour queued
    std::map<std::string, long> teleports;       // cause -> teleports on its approach and exit links
    std::map<std::string, long> teleport_lanes;  // lane -> teleports there
    long never_inserted = 0;                     // vehicles of its counted movements never inserted
    std::vector<MovementFinding> failing;        // worst GEH first
};

struct Diagnosis {
    long seed = 0;
    std::vector<IntersectionDiagnosis> intersections;
    std::map<std::string, long> teleports;  // cause -> count, whole network
    std::vector<double> backlog_times;
    std::map<std::string, std::vector<long>> backlog;
    std::map<std::string, long> never_inserted;
    std::vector<std::string> spillback_edges;  // every edge of a link that spilled back (for the map)
};

Diagnosis diagnose(const DiagnosisPlan& plan, const RunDiagnosis& run, const std::vector<ComparisonRow>& rows,
                   const DiagnosisOptions& options = {});

// diagnosis.json and the report sections (markdown, HTML) of one intersection.
std::string diagnosis_json(const Diagnosis& diagnosis);
std::string diagnosis_markdown(const IntersectionDiagnosis& site);
std::string diagnosis_html(const IntersectionDiagnosis& site);
// One row per intersection: failing movements, spill-backs, blocked exits, never inserted,
// teleports, unused lanes (where to look first).
std::string diagnosis_summary_markdown(const Diagnosis& diagnosis);
std::string diagnosis_summary_html(const Diagnosis& diagnosis);

}  // namespace crossroads::geh
