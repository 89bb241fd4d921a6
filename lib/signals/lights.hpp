#pragma once
// Which junctions have a traffic light before the programs are written: a site that the timing
// file times but whose junction the map leaves unsignalised (OSM often lacks the
// highway=traffic_signals tag) is made a light; a net's own programs that SUMO 1.15 does not
// run as written (type="NEMA", made by SUMO 1.20+ tools with that version's parameters) are
// re-guessed by netconvert as actuated programs, for the counts or the timing to re-time.
#include "movements/movements.hpp"
#include "net/network.hpp"
#include "signals/utdf.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace crossroads::signals {

// Whether a traffic light controls some link into `junction`.
bool has_light(const net::Network& net, const std::string& junction);

// The junctions (site.junction) of the sites that `timing` times but no light controls.
std::vector<std::string> untimed_lights(const net::Network& net, const std::vector<sites::SiteJunction>& sites,
                                        const Timing& timing);

// A program of the net SUMO 1.15 cannot run as written.
struct ForeignProgram {
    std::string tl;
    std::string type;
    std::string program_id;
    std::vector<std::string> junctions;  // the junctions its links cross
};
std::vector<ForeignProgram> foreign_programs(const net::Network& net);

// Writes `net` to `out_net` (netconvert) with `signalise` made traffic lights and, when
// `reguess`, every loaded program discarded and every light (the old ones and `signalise`)
// guessed anew as actuated (netconvert cannot discard one light's program alone).
// `right_on_red` junctions become netconvert's traffic_light_right_on_red (with `reguess`: the
// type is only honoured for programs netconvert guesses itself).
void relight(const net::Network& net, const std::vector<std::string>& signalise, bool reguess,
             const std::filesystem::path& out_net, const std::vector<std::string>& right_on_red = {});

// Right turn on red ('s') yields only to the foes its response row names, and netconvert names
// there only the links that are green together with it in netconvert's own program: never the
// cross street's through that merges into its exit while the right turn has red. So our programs
// turn such an 's' into 'r' (programs.hpp), and a right turn at a busy light waits for its own
// phase (Chattanooga 0414 westbound: 680 veh/h on one lane, red for the off-ramp's 29 s; its
// queue filled the 87 m to 0415, whose side streets then found no room in their short greens
// and were teleported). netconvert's junction type traffic_light_right_on_red puts every
// conflict of a right turn on red into its response row (the right turn yields), so the 's' of
// our programs is safe there and stays. The junctions of the sites whose timing lets a right
// turn go on red (`timing`; null: timed from the counts, where every right turn may), that a
// light controls.
std::vector<std::string> right_on_red_junctions(const net::Network& net, const std::vector<sites::SiteJunction>& sites,
                                                const Timing* timing);

// The sites' junctions of type traffic_light_unregulated: SUMO runs their lights without any
// right of way, so under programs with permitted turns ('g') their vehicles drive through each
// other (netedit makes them; a hand-made net may count one).
std::vector<std::string> unregulated_lights(const net::Network& net, const std::vector<sites::SiteJunction>& sites);

// Writes `net` to `out_net` (netconvert) with `junctions` given the type traffic_light, so that
// their links keep the junction's right of way under any program; their programs are kept.
void regulate(const net::Network& net, const std::vector<std::string>& junctions, const std::filesystem::path& out_net);

}  // namespace crossroads::signals
