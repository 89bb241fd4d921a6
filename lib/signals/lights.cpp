#include "signals/lights.hpp"

#include "signals/lanes.hpp"
#include "signals/programs.hpp"

#include "core/text.hpp"
#include "sumo/xml.hpp"

#include <algorithm>
#include <set>

namespace crossroads::signals {
namespace fs = std::filesystem;

bool has_light(const net::Network& net, const std::string& junction) {
    const net::Junction* j = net.find_junction(junction);
    if (!j) return false;
    for (const auto& e : j->incoming_edges)
        for (const net::Connection* c : net.connections_from(e))
            if (!c->tl.empty()) return true;
    return false;
}

std::vector<std::string> untimed_lights(const net::Network& net, const std::vector<sites::SiteJunction>& sites,
                                        const Timing& timing) {
    std::vector<std::string> out;
    for (const auto& site : sites)
        if (!site.junction.empty() && timing.find(timing_id(site)) && net.find_junction(site.junction) &&
            !has_light(net, site.junction))
            out.push_back(site.junction);
    return out;
}

std::vector<ForeignProgram> foreign_programs(const net::Network& net) {
    std::vector<ForeignProgram> out;
    for (const auto& logic : net.tl_logics()) {
        if (logic.type != "NEMA") continue;
        ForeignProgram p{logic.id, logic.type, logic.program_id, {}};
        std::set<std::string> junctions;
        for (const auto& c : net.connections())
            if (c.tl == logic.id)
                if (const net::Edge* from = net.find_edge(c.from)) junctions.insert(from->to);
        p.junctions.assign(junctions.begin(), junctions.end());
        out.push_back(std::move(p));
    }
    return out;
}

std::vector<std::string> right_on_red_junctions(const net::Network& net, const std::vector<sites::SiteJunction>& sites,
                                                const Timing* timing) {
    std::vector<std::string> out;
    for (const auto& site : sites) {
        if (site.junction.empty() || !has_light(net, site.junction)) continue;
        if (timing) {
            const Intersection* in = timing->find(timing_id(site));
            if (!in) continue;
            bool rtor =
                std::any_of(in->allow_rtor.begin(), in->allow_rtor.end(), [](const auto& e) { return e.second; }) ||
                std::any_of(in->lane_groups.begin(), in->lane_groups.end(),
                            [](const LaneGroup& g) { return g.allow_rtor; });
            if (!rtor) continue;
        }
        out.push_back(site.junction);
    }
    return out;
}

namespace {
// A netconvert node patch that gives each of `junctions` the junction type `type`.
NetworkPatch node_type_patch(const std::string& name, const std::vector<std::string>& junctions, const char* type) {
    sumo::XmlWriter nodes("nodes");
    for (const auto& id : junctions) nodes.add("node", {{"id", id}, {"type", type}});
    return {name, "--node-files", nodes.text()};
}
}  // namespace

void relight(const net::Network& net, const std::vector<std::string>& signalise, bool reguess,
             const std::filesystem::path& out_net, const std::vector<std::string>& right_on_red) {
    std::set<std::string> lights(signalise.begin(), signalise.end());
    if (reguess)
        for (const auto& c : net.connections())
            if (!c.tl.empty())
                if (const net::Edge* from = net.find_edge(c.from)) lights.insert(from->to);
    // The node patch makes those lights itself (netconvert crashes when --tls.set names them too).
    for (const auto& id : right_on_red) lights.erase(id);
    std::vector<std::string> options;
    if (reguess) options = {"--tls.discard-loaded", "true"};
    if (!lights.empty()) options.insert(options.end(), {"--tls.set", join({lights.begin(), lights.end()}, ",")});
    if (!lights.empty() || !right_on_red.empty()) options.insert(options.end(), {"--tls.default-type", "actuated"});
    std::vector<NetworkPatch> patches;
    if (!right_on_red.empty())
        patches.push_back(node_type_patch("right-on-red", right_on_red, "traffic_light_right_on_red"));
    rewrite_network(net.path(), options, out_net, patches);
}

std::vector<std::string> unregulated_lights(const net::Network& net, const std::vector<sites::SiteJunction>& sites) {
    std::set<std::string> out;
    for (const auto& site : sites)
        if (const net::Junction* j = net.find_junction(site.junction); j && j->type == "traffic_light_unregulated")
            out.insert(j->id);
    return {out.begin(), out.end()};
}

void regulate(const net::Network& net, const std::vector<std::string>& junctions, const fs::path& out_net) {
    rewrite_network(net.path(), {}, out_net, {node_type_patch("regulated", junctions, "traffic_light")});
}

}  // namespace crossroads::signals
