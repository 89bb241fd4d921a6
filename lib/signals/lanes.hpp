#pragma once
// Stop-bar lanes from the timing file's [Lanes] rows, applied to the network.
//
// OpenStreetMap often gives a signalised approach two lanes where the field has turn pockets
// and three to five lanes at the stop bar (Chattanooga: 0414 westbound 2 -> 4, 0415 westbound
// 2 -> 5), and a shared left lane that blocks the through traffic behind a waiting left turn.
// The capacity that costs is what keeps a simulation from carrying the counted volumes.
//
// For every approach of a timed site whose Lanes (left + through + right, a shared lane counted
// once) exceed the approach edge's lanes, the edge is given that many lanes over its whole
// length, laid out from the right as Synchro's lane groups: the right-turn lanes, the through
// lanes, the left-turn lanes. A turn without lanes of its own uses the through lane beside it
// (Shared), or the outermost lane when there is no through lane; a U-turn uses the leftmost.
// Through lanes spread evenly over the exit edge's lanes, each lane onto the exit lanes under its
// share of the width (2 onto 5: 0 -> 0-2, 1 -> 2-4; 3 onto 2: 0 -> 0, 1 -> 0 and 1, 2 -> 1); left turns go onto the
// exit's left lanes, right turns onto its right lanes. Through a signalised junction lanes fanning out onto at least as
// many exit lanes share none (split_lanes): both links would be 'G', and SUMO lets two 'G' streams meet on one lane.
// Onto a widened edge (the connections into it are rebuilt too) every movement spreads over all its lanes, because a
// vehicle has no room to change lanes on the short approach edges OSM leaves between junctions: it must reach the lane
// of its next turn at the junction before. An approach with as many lanes as the timing is laid out anew (its
// connections out, not its lanes) only where the timing gives a movement more lanes than the map's connections do
// (Chattanooga 0413 southbound: the off-ramp's left turn on the left lane and the shared
// through/left lane in the timing, on the left lane alone in the map); otherwise it is left as
// the map has it.
//
// The exit stub: where a widened approach's through lanes leave onto an exit edge with fewer
// lanes that is too short for a lane drop (kExitStubLength) and leads onto a road with room for
// them all (Chattanooga 0414 eastbound: three through lanes onto an 8 m stub of two lanes, then
// three lanes on), the stub is OSM's lane count ending a few metres late, not a bottleneck; it
// is given the through lanes (one exit lane per through lane), as if it were an approach with
// through lanes only. Left as it is, the lanes merge inside the junction.
//
// A real lane drop needs a taper (MUTCD: about 100 ft at 30 mph for one lane), so a shorter exit
// cannot be one.
constexpr double kExitStubLength = 25.0;  // m
#include "movements/movements.hpp"
#include "net/network.hpp"
#include "signals/programs.hpp"
#include "signals/utdf.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace crossroads::signals {

struct WidenedApproach {
    std::string intersection;  // site id
    std::string signal_id;     // INTID
    std::string approach;      // NB ...
    std::string edge;          // the approach edge
    int lanes_before = 0;
    int lanes_after = 0;
    int left = 0;  // the lane groups' own lanes (Synchro's Lanes)
    int through = 0;
    int right = 0;
    // Lanes at the kerb that cars may not use (a bus lane): kept as the map has them, with
    // their connections; the lane groups are laid out to their left.
    int kerb_lanes = 0;
    // The lanes (0 = rightmost) each movement of the approach may use: 'L', 'T', 'R', 'U'.
    std::map<char, std::vector<int>> lanes_of;
    Origin origin;           // the Lanes row
    bool exit_stub = false;  // the exit stub of the approach `approach` names (see above)
    bool relaid = false;     // as many lanes as before, laid out anew (see above)
    bool storage = false;    // the edge before a short approach, given its lanes (plan_pocket_storage)
};

struct LanePlan {
    std::vector<WidenedApproach> approaches;
    bool empty() const { return approaches.empty(); }
};

// The approach edge of one approach's movements: the edge of its through movement, else of its
// left, else of its right (a channelised right turn on an edge of its own is not the approach).
std::string approach_edge(const std::vector<const movements::MappedMovement*>& moves);
// The turn (L T R U) a connection makes, by its dir ('T' for anything else).
char movement_of(const net::Connection& c);
// The connections that leave an edge's car lanes: not those of a bus or bicycle lane at its kerb
// (net::Edge::kerb_lanes_without_cars), which carry none of the counted cars.
std::vector<const net::Connection*> car_connections_from(const net::Network& net, const std::string& edge);

// Which approaches of the timed sites get more lanes, and how they are laid out. Sites without
// timing (timing_id) are left out (build_programs warns about them).
LanePlan plan_stop_bar_lanes(const net::Network& net, const std::vector<sites::SiteJunction>& sites,
                             const Timing& timing, const Classifier& classify);

// `exit_lanes` exit lanes cut into `lanes` contiguous blocks, one per lane from the right: block
// i is [first[i], first[i + 1]) of the result (exit_lanes >= lanes). Of all the cuts, the one in
// which most lanes have an exit lane that goes straight on at the next junction (`goes_on`, per
// exit lane; empty: all do), and among those the one nearest equal shares (each exit lane to
// the lane whose share of the width holds its centre: 2 onto 5 gives 0 -> 0-1, 1 -> 2-4). So
// where the next junction's through lanes are exit lanes 2 and 3 of R R T T L (0415
// eastbound), 2 onto 5 gives 0 -> 0-2, 1 -> 3-4: both lanes keep a through lane, where equal
// shares would feed both through lanes from lane 1 alone. Lanes fanning out through a signalised
// junction are connected so (see lane_patch).
std::vector<int> split_lanes(int lanes, int exit_lanes, const std::vector<bool>& goes_on);

// Pocket storage. OpenStreetMap splits a way where its lanes change, so a signalised approach
// edge often holds its turn pockets for a few metres only (Chattanooga 0415 westbound: 13.7 m of
// three lanes, two cars of left-turn storage, after 153 m of two): the third waiting left turn
// stops in the through lane and the approach loses half its capacity. Where an approach edge (as
// `plan` leaves it) is shorter than the storage its movements need and is fed, straight on
// through an unsignalised node, by an edge with fewer lanes that is no counted approach itself,
// that edge (up to kMaxStorageFeeder long) is given the approach's lanes over its whole length,
// each lane straight on into the approach's, and the pockets begin at the node before it; the
// connections into it stay, so its new lanes are reached by changing lanes along it. Storage:
// twice the mean queue of one cycle of the movement with the most vehicles per lane (the usual
// design rule for turn bays, 1.5-2 times the average arrivals per cycle: AASHTO Green Book, sec.
// 9.7.3, at HCM's 25 ft a queued vehicle, kQueueSpacing). The through movement counts too: a
// through queue longer than the pocket edge keeps turning vehicles from reaching their lanes.
// Measured on Chattanooga's OSM map without timing (PM, one run): 93.9% -> 97.4% of
// movement-intervals at GEH < 5, never inserted 69 -> 0 (docs/corridor.md). Splitting the feeder
// to give the pocket just its storage was tried and not kept: two 15 m pockets left the corridor
// in gridlock (SUMO 1.15, 1,388 teleports), for reasons not found.
// `volumes`: counted veh/h by site and movement column ("WBL"); `cycles`: each site's cycle, s.
constexpr double kQueueSpacing = 7.5;        // m of queue per vehicle
constexpr double kMaxStorageFeeder = 500.0;  // m: a longer feeder is the road, not a pocket
std::vector<WidenedApproach> plan_pocket_storage(const net::Network& net, const std::vector<sites::SiteJunction>& sites,
                                                 const Classifier& classify, const LanePlan& plan,
                                                 const std::map<std::string, std::map<std::string, double>>& volumes,
                                                 const std::map<std::string, double>& cycles);

// The netconvert patch for `plan` on `net`: an edge file (the new lane counts) and a connection
// file (the old connections of and into each widened edge deleted, the new ones added).
struct LanePatch {
    std::string edges_xml;
    std::string connections_xml;
};
LanePatch lane_patch(const net::Network& net, const LanePlan& plan);

// A file netconvert loads beside the net: what it is for (its file is .NAME-PID.edg.xml, .nod.xml
// or .con.xml, a name the net's header records), the option that loads it (--edge-files,
// --node-files, --connection-files) and its contents.
struct NetworkPatch {
    std::string name;
    std::string option;
    std::string xml;
};

// netconvert from `in_net` with `options` and `patches` to `out_net` (a temporary name until
// complete; `out_net` may be `in_net`), keeping original and street names. The patch files are
// written beside `out_net` and removed afterwards, whatever happens.
void rewrite_network(const std::filesystem::path& in_net, const std::vector<std::string>& options,
                     const std::filesystem::path& out_net, const std::vector<NetworkPatch>& patches = {});

// Writes `net` with `plan` applied to `out_net` (netconvert; a temporary name until complete).
// `out_net` may be net.path() itself.
void apply_lane_plan(const net::Network& net, const LanePlan& plan, const std::filesystem::path& out_net);

}  // namespace crossroads::signals
