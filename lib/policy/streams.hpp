#pragma once
// One controlled junction as the policy sees it, built once from the network: its legs by
// compass side, its 12 streams (leg x {C, L, R}), per stream the incoming lanes, SUMO link indices
// and internal lane chains (for the occupancy map), and the conflict matrix between streams.
#include "net/network.hpp"
#include "policy/snapshot.hpp"

#include <array>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace crossroads::policy {

// "N-C", "E-L", ... for stream 0..11; "N", "E", "S", "W" for legs.
const char* stream_name(int stream);
const char* leg_name(int leg);
// Inverse of stream_name ("S-C" -> 6); -1 when it names no stream.
int stream_from_name(std::string_view name);
// SUMO connection dir -> turn: s -> C; l, L, t -> L; r, R -> R; -1 for anything else. The turns
// are roles: L the one across oncoming traffic (with the U-turn), R the kerb's. So on a left-hand
// net (`lefthand`) r, R and t are L, and l, L are R.
int turn_from_dir(char dir, bool lefthand = false);
// Leg of an incoming edge from its approach bound (net::Leg::bound): NB arrives on S, EB on W,
// SB on N, WB on E. -1 for an unknown bound.
int leg_from_bound(std::string_view bound);

enum class ConflictSource { paper, net };

struct StreamOptions {
    bool control_right = false;  // control all 12 streams (paper 4.11), else 8
    ConflictSource conflicts = ConflictSource::paper;
};

struct IncomingLane {
    std::string id;
    int leg = -1;
    double length = 0;
    net::Point stop_line;         // lane end
    double dir_x = 0, dir_y = 1;  // unit travel direction over the lane's last metres
    // Where a vehicle `distance` metres before the stop line is (straight back along dir).
    net::Point point_at(double distance) const {
        return {stop_line.x - dir_x * distance, stop_line.y - dir_y * distance};
    }
};

// An internal lane of the junction that belongs to one stream's chain.
struct InternalLane {
    std::string id;
    int stream = -1;
    double offset = 0;  // chain length before this lane, m
    double length = 0;
    double chain_length = 0;  // the whole chain (connection via ... to the outgoing edge), m
    // Per other stream s: chain position (m) past which the front of a vehicle on this chain has
    // cleared every point where the chain crosses an internal lane of s (last crossing + vehicle
    // length + margin); infinity where the shapes do not cross (merging: it blocks to the end).
    std::array<double, kStreams> clear_at{};
};

struct Stream {
    bool present = false;           // the junction has at least one connection of this stream
    bool controlled = false;        // present and controlled (8 streams, or 12 with control_right)
    std::vector<int> lanes;         // indices into ControlledJunction::lanes()
    std::vector<int> link_indices;  // the junction's request indices of its connections
    std::vector<std::string> to_edges;
};

class ControlledJunction {
public:
    // Throws InputError naming the net file and the junction when the junction is unknown or
    // not controllable (reason as from controllability()).
    static ControlledJunction build(const net::Network& net, const std::string& junction_id,
                                    const StreamOptions& options = {});

    const std::string& id() const { return m_id; }
    const StreamOptions& options() const { return m_options; }
    // Incoming edge per leg, empty where the junction lacks that leg.
    const std::array<std::string, kLegs>& leg_edges() const { return m_leg_edges; }
    bool has_leg(int leg) const { return !m_leg_edges[leg].empty(); }
    const std::array<Stream, kStreams>& streams() const { return m_streams; }
    const Stream& stream(int s) const { return m_streams[s]; }
    bool controlled(int s) const { return s >= 0 && s < kStreams && m_streams[s].controlled; }
    const std::vector<IncomingLane>& lanes() const { return m_lanes; }
    const std::vector<InternalLane>& internal_lanes() const { return m_internal; }

    // -1 when the lane is not an incoming lane (internal lane) of this junction.
    int lane_index(std::string_view lane_id) const;
    int internal_index(std::string_view lane_id) const;
    // The stream of a vehicle on incoming lane `lane` whose next edge is `to_edge`; -1 when that
    // lane has no connection to it. Cache the result per vehicle: it hashes a string.
    int stream_of(int lane, std::string_view to_edge) const;
    // Marks the occupancy segment of a vehicle at `pos` metres along internal lane `internal`
    // (internal_index) and its stream as inside the junction, and narrows the stream's cleared
    // mask to the streams this vehicle has passed (InternalLane::clear_at).
    void occupy(JunctionSnapshot& snapshot, int internal, double pos) const;

    // Whether two streams conflict (a stream never conflicts with itself; absent streams never
    // conflict). Paper: paper_conflicts(); net: some link of a is a foe of some link of b in the
    // junction's <request foes> rows.
    bool conflicts(int a, int b) const { return m_conflicts[a][b]; }

private:
    std::string m_id;
    StreamOptions m_options;
    std::array<std::string, kLegs> m_leg_edges;
    std::array<Stream, kStreams> m_streams;
    std::vector<IncomingLane> m_lanes;
    std::vector<InternalLane> m_internal;
    std::unordered_map<std::string, int> m_lane_index;
    std::unordered_map<std::string, int> m_internal_index;
    // per incoming lane: to_edge -> stream
    std::vector<std::unordered_map<std::string, int>> m_lane_streams;
    std::array<std::array<bool, kStreams>, kStreams> m_conflicts{};
};

// The paper's conflict-free set C (policy-runner.md): true when (a, b) is in C or a == b.
bool paper_conflict_free(int a, int b);
// `--conflicts paper`: among the 8 streams, every pair outside C conflicts. Right turns are outside
// the paper's set: uncontrolled (default) they conflict with nothing; with control_right a right
// turn conflicts with the two streams that exit into the same road (from the right-turner's leg k:
// leg k+1's crossing and leg k+2's left turn, e.g. N-R with E-C and S-L; on a left-hand net,
// where the kerb's turn goes the other way, leg k+3's crossing and leg k+2's L).
bool paper_conflicts(int a, int b, bool control_right, bool lefthand = false);

// Whether a junction can be controlled, and why not.
struct Controllability {
    std::string junction;
    bool controllable = false;
    std::string reason;  // empty when controllable
};
// The rule: a junction is controllable when it is not internal/dead_end/rail, has 3 or 4 legs
// (incoming normal edges open to passenger cars), and at least one crossing or left-turn
// connection on each of two different legs (a real crossing of roads, not a merge or a bend).
// Five or more legs: not controllable ("N legs; at most 4 can be labelled N/E/S/W").
Controllability controllability(const net::Network& net, const std::string& junction_id);
// Every junction of the net with its verdict, in file order (internal junctions left out).
std::vector<Controllability> find_controllable(const net::Network& net);
// The junctions to control in a pack whose counted junctions are known (the `junction` column of
// its movements.csv): the verdicts of those junctions only, in the order given, duplicates
// dropped; an id the net lacks gets "no such junction". A real corridor net has many small
// three-leg junctions (driveways, side streets) that pass the shape rule but were never counted;
// with `counted` empty this is find_controllable(net).
std::vector<Controllability> find_controllable(const net::Network& net, const std::vector<std::string>& counted);

}  // namespace crossroads::policy
