#pragma once
// Reading signal timing in Synchro's UTDF (Universal Traffic Data Format) CSV layout: the
// combined file with [Lanes], [Timeplans] and [Phases] sections, or a directory holding the
// separate Lanes.csv, Phases.csv and Timing.csv (or Timeplans.csv) files.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace crossroads::signals {

// Where a value came from, so later stages can point at the file line too.
struct Origin {
    std::string file;
    long line = 0;
};

// One lane group column of [Lanes] (NBL, EBT, ...): the phases that serve the movement.
struct LaneGroup {
    std::string approach;               // NB EB SB WB (NE NW SE SW kept as written)
    char turn = 'T';                    // L T R U
    std::vector<int> protected_phases;  // Phase1..Phase4 rows: the movement goes (G)
    std::vector<int> permitted_phases;  // PermPhase1..4 rows: the movement yields (g)
    bool allow_rtor = false;            // "Allow RTOR" = 1 (right turns only matter)
    Origin origin;                      // the Phase1 row (or the first phase row that names it)
    std::string name() const { return approach + turn; }
};

// The lane geometry of one [Lanes] column (NBL, NBT, ...) at the stop bar. A lane shared by
// two movements is counted once, in the through column, whose `shared` code says with which
// turn it is shared (UTDF: 0 none, 1 left, 2 right, 3 both); a turn that only uses a shared
// lane has 0 lanes of its own.
struct LaneCount {
    int lanes = 0;
    int shared = 0;
    double storage_ft = 0;  // length of a turn pocket (Storage), 0 when the lanes run through
    int storage_lanes = 0;  // how many of the lanes are pocket lanes (StLanes)
    double ideal_flow = 0;  // IdealFlow: saturation flow per lane under ideal conditions (veh/h), 0 when not given
    Origin origin;          // the Lanes row
};

// One NEMA phase D1..D8 of [Phases].
struct PhaseTiming {
    int number = 0;   // 1..8 (D1..D8)
    int barrier = 0;  // BRP digits: barrier, ring, position in ring
    int ring = 0;
    int position = 0;
    double min_green = 0;
    double max_green = 0;
    double vehicle_extension = 0;  // VehExt: the passage time a vehicle extends the green by
    double yellow = 0;
    double all_red = 0;
    int recall = 0;  // 0 none, 1 minimum, 2 maximum, 3 pedestrian (UTDF codes)
    double walk = 0;
    double dont_walk = 0;
    Origin origin;  // the BRP row
    // The phase's share of the cycle in Synchro: green plus its clearance.
    double split() const { return max_green + yellow + all_red; }
};

struct TimingPlan {
    int control_type = 3;               // 0 pretimed, 1 actuated-uncoordinated, 2 semi-actuated, 3 actuated-coordinated
    double cycle = 0;                   // s
    double offset = 0;                  // s
    int referenced_to = 0;              // what the offset refers to (UTDF code, kept for the record)
    std::vector<int> reference_phases;  // "206" = phases 2 and 6, the coordinated phases
    Origin origin;                      // the Cycle Length row
};

struct Intersection {
    std::string id;                      // INTID
    std::vector<LaneGroup> lane_groups;  // only the groups that some phase serves
    // Allow RTOR of every right-turn column, also of those without a phase of their own (a
    // right turn sharing the through lane group, which Synchro writes with empty phases).
    std::map<std::string, bool> allow_rtor;  // "EBR" -> 1/0
    // The Lanes, Shared, Storage and StLanes rows by column ("WBT"), for every column that has a
    // Lanes value.
    std::map<std::string, LaneCount> lane_counts;
    std::map<int, PhaseTiming> phases;  // by phase number, only phases with a BRP
    TimingPlan plan;
    const LaneGroup* find_group(const std::string& approach, char turn) const;
    // The phases some lane group refers to, in number order.
    std::vector<int> used_phases() const;
};

struct Timing {
    std::vector<std::filesystem::path> files;           // what was read
    std::map<std::string, Intersection> intersections;  // by INTID
    std::vector<std::string> warnings;
    const Intersection* find(const std::string& id) const;
    // The median IdealFlow over every lane group that gives one (veh/h per lane), 0 when none does.
    double ideal_flow() const;
};

// Reads a combined UTDF CSV file, or a directory with the separate files. Throws InputError
// (file, line, column) for anything that cannot be read as timing: a missing section or
// column, a non-numeric value, a malformed BRP, a lane group that names a phase [Phases] does
// not define, an intersection without a cycle length.
Timing read_utdf(const std::filesystem::path& path);

}  // namespace crossroads::signals
