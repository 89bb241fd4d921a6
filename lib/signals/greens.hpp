#pragma once
// The conflicting-green check (policy-runner.md "Collisions"): a program must never let two links
// go together that cross. Two links conflict in a state when both are green, the junction's
// <request> makes them foes, and neither yields at run time. SUMO lets a 'G' link go without
// looking at its foes; a 'g' or 's' link waits for the foes its response row names.
#include "net/network.hpp"
#include "signals/programs.hpp"

#include <string>
#include <vector>

namespace crossroads::signals {

struct ConflictingGreen {
    std::string tl;
    std::string program;  // programID
    size_t phase = 0;     // index in the program
    std::string state;
    std::string junction;
    int link_a = -1;  // tl link indices
    int link_b = -1;
    std::string describe() const;
};

// The conflicting pairs of every state of one program of light `tl` (link indices of that tl).
std::vector<ConflictingGreen> conflicting_greens(const net::Network& net, const std::string& tl,
                                                 const std::string& program, const std::vector<std::string>& states);

// Checks the programs we write (every phase of `set`) and netconvert's own programs that stay
// active (the net's tlLogics no program of `set` replaces). A conflict in ours is our bug: Error
// (exit 1). One in the net's own programs (netconvert's, or those of a given .net.xml such as a
// real-data twin, where 's' right turns meet 'G' foes) is returned as a warning per light, naming
// the phase and links: the map is the user's, and its collisions are counted and classified.
// Ours are those of a timing file and those timed from the counts (counted.hpp) alike.
std::vector<std::string> check_greens(const net::Network& net, const ProgramSet& set);

}  // namespace crossroads::signals
