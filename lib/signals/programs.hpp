#pragma once
// SUMO traffic-light programs from UTDF timing: one type="actuated" tlLogic per site whose
// timing maps onto its junction, written as an additional file (tls.add.xml).
//
// How the dual-ring NEMA structure becomes SUMO's single phase sequence:
// - Within a barrier, ring r's phases run in BRP position order. The barrier is cut into
//   stages: stage i runs, in every ring, that ring's i-th phase (or its last one when the ring
//   has fewer), so leading lefts 1+5 are followed by throughs 2+6, and a ring with one phase
//   keeps it green across the stages (e.g. 1+6 then 2+6).
// - A stage's green time is the longest MaxGreen of the phases that end with it; between two
//   stages a yellow step (the longest Yellow of the phases that end) and an all-red step (their
//   longest AllRed, left out when 0) follow. Links that stay green keep going through them.
// - The last stage of a barrier takes what is left of the barrier (the longest ring's sum of
//   splits, split = MaxGreen + Yellow + AllRed), so the phase durations add up to Synchro's
//   cycle exactly. Any difference between that sum and Cycle Length goes to the coordinated
//   stage, with a warning.
// - Actuation: a green stage gets minDur = the longest MinGreen of the phases that start in
//   it and maxDur = its MaxGreen; SUMO's per-lane `max-gap:LANE` params take the phase's VehExt
//   plus the time a vehicle occupies the detector (BuildOptions::gap_occupancy).
//   Phases on maximum recall and pretimed plans (control type 0) run fixed (minDur = maxDur =
//   duration). A stage holding a coordinated (reference) phase of an actuated-coordinated plan
//   gets at least its split (minDur = duration) and may extend by the time the actuated stages
//   can give back (maxDur = duration + the sum of their duration - minDur), as the controller
//   hands unused side-street time to the coordinated phases; so the nominal cycle is kept when
//   the side streets use their maxima, and the main road keeps the green when they gap out
//   while it still has traffic. (Held fixed, the coordinated green was about 0.19 of the cycle
//   at Gunbarrel Rd, under its PM through volume; the change raised the PM simulated GEH < 5
//   share from 81.8% to 83.9%.) The sequence starts with the first stage in which a coordinated
//   phase turns green, and the tlLogic offset is Synchro's offset, so in SUMO (where phase 0
//   of a program begins at time = offset) that green starts at the offset while the cycle
//   keeps its nominal length; actuation changes the cycle and the coordination drifts (SUMO
//   1.15's `coordinated` actuated mode is not used).
// - Link states: a link whose movement is protected in a running phase is 'G', permitted is
//   'g'; a green turn that conflicts (net foes) with a 'G' through link, and any green link
//   that the junction's <request> makes yield to a 'G' link (lanes merging onto one exit lane),
//   is lowered to 'g', so that no two foes are 'G' together (the check of greens.hpp).
//   Right turns on red are 's' (stop, then go when clear) where Allow RTOR = 1, 'r' otherwise.
//   Links of no timed movement follow a movement of the same approach: a U-turn follows the
//   left, anything else the through, as 'g' (a right turn that Synchro folds into the through
//   lane group takes the through's 'G' too); with neither they stay red (a warning says so).
#include "movements/movements.hpp"
#include "net/network.hpp"
#include "signals/utdf.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace crossroads::signals {

// The movement mapping shared with the counts (movements::classify_site): every movement of a
// site with its approach bound, turn and from/to edges.
using Classifier =
    std::function<std::vector<movements::MappedMovement>(const net::Network&, const sites::SiteJunction&)>;

// The id a site's timing is filed under in the timing file: its signal_id (the sites file's
// column), or else its intersection id.
std::string timing_id(const sites::SiteJunction& site);

struct BuildOptions {
    std::string program_id = "utdf";  // the programID of the new programs (loaded last, so active)
    bool right_turn_on_red = true;    // 's' for right turns on red where the timing allows RTOR
    // Added to VehExt for SUMO's max-gap. A controller's VehExt (passage time) is the time its
    // detector may stay empty; SUMO's max-gap is a time gap between successive vehicles, which
    // also holds the time a car occupies the detector. A discharging queue has about 2 s between
    // vehicles, so a 1 s VehExt taken as it is ends the green after its minimum under a full
    // queue (0413's off-ramp left: 233 of 425 veh/h served).
    double gap_occupancy = 2.0;  // s
};

struct ProgramPhase {
    double duration = 0;
    double min_duration = 0;
    double max_duration = 0;
    std::string state;
    std::string name;       // "1+5", "1+5 yellow", "1+5 all-red"
    std::vector<int> nema;  // the Synchro phases that are green (empty for clearance steps)
    bool green() const { return !nema.empty(); }
};

struct LinkRole {
    int link_index = -1;
    std::string movement;  // "NBL": the timed movement the link belongs to or follows
    bool follows = false;  // true when the link has no timed movement of its own (rule above)
};

struct TlProgram {
    std::string tl_id;
    std::string intersection;  // site id
    std::string signal_id;     // INTID
    std::string junction;
    std::string program_id;
    double offset = 0;
    double cycle = 0;  // Cycle Length of the plan
    std::vector<ProgramPhase> phases;
    std::vector<std::pair<std::string, std::string>> params;  // key, value
    // Per Synchro phase: the link indices its movements open (the links it turns green).
    std::map<int, std::set<int>> phase_links;
    std::vector<LinkRole> links;  // one per link index of the tl
    double total_duration() const;
};

// A site whose timing was not used: its junction keeps netconvert's program.
struct KeptProgram {
    std::string intersection;
    std::string junction;
    std::string signal_id;
    std::string reason;
};

struct ProgramSet {
    std::vector<TlProgram> programs;
    std::vector<KeptProgram> kept;
    std::vector<std::string> warnings;
    std::string source;                     // the timing file, for the header comment
    std::string made_from = "UTDF timing";  // what the programs were made from, for the header comment
};

// For each site (its signal id, or its intersection id when none is given, names the UTDF
// INTID), builds the program of the traffic light that controls the site's junction(s).
// A site that cannot be mapped (no timing, no traffic light, several lights, a light that also
// controls other junctions, no timed movement in the network) is listed in `kept` with why.
ProgramSet build_programs(const net::Network& net, const std::vector<sites::SiteJunction>& sites, const Timing& timing,
                          const Classifier& classify, const BuildOptions& options = {});

// The additional file: one <tlLogic> per program.
std::string to_xml(const ProgramSet& set);
// Writes it atomically (ScenarioPaths::tls() in a scenario).
void write_tls(const ProgramSet& set, const std::filesystem::path& path);

}  // namespace crossroads::signals
