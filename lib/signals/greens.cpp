#include "signals/greens.hpp"

#include "core/errors.hpp"

#include <map>
#include <set>
#include <unordered_map>

namespace crossroads::signals {
namespace {

struct RequestLink {
    const net::Junction* junction = nullptr;
    int request = -1;
};

// tl link index -> the junction links it switches (several connections may share an index).
std::map<int, std::vector<RequestLink>> tl_links(const net::Network& net, const std::string& tl) {
    std::unordered_map<const net::Connection*, RequestLink> request_of;
    std::set<std::string> junctions;
    for (const auto& c : net.connections())
        if (c.tl == tl && c.link_index >= 0)
            if (const net::Edge* from = net.find_edge(c.from); from && !from->is_internal()) junctions.insert(from->to);
    for (const auto& id : junctions) {
        const net::Junction* j = net.find_junction(id);
        for (const auto& link : net.junction_links(id)) request_of[link.connection] = {j, link.request};
    }
    std::map<int, std::vector<RequestLink>> out;
    for (const auto& c : net.connections())
        if (c.tl == tl && c.link_index >= 0)
            if (auto it = request_of.find(&c); it != request_of.end()) out[c.link_index].push_back(it->second);
    return out;
}

bool is_green(char c) {
    return c == 'G' || c == 'g' || c == 's';
}
// At run time a lower-case green waits for the foes its response names; 'G' does not.
bool waits_for(char state, const RequestLink& a, const RequestLink& b) {
    return state != 'G' && a.junction->yields(a.request, b.request);
}

}  // namespace

std::string ConflictingGreen::describe() const {
    return "traffic light " + tl + " program " + program + " phase " + std::to_string(phase) + " (" + state +
           ") gives links " + std::to_string(link_a) + " and " + std::to_string(link_b) +
           " green together, but at junction " + junction +
           " they are foes and neither yields: vehicles on them would drive into each other";
}

std::vector<ConflictingGreen> conflicting_greens(const net::Network& net, const std::string& tl,
                                                 const std::string& program, const std::vector<std::string>& states) {
    std::vector<ConflictingGreen> out;
    auto links = tl_links(net, tl);
    for (size_t p = 0; p < states.size(); ++p) {
        const std::string& st = states[p];
        for (auto a = links.begin(); a != links.end(); ++a) {
            if (a->first >= static_cast<int>(st.size()) || !is_green(st[static_cast<size_t>(a->first)])) continue;
            for (auto b = std::next(a); b != links.end(); ++b) {
                if (b->first >= static_cast<int>(st.size()) || !is_green(st[static_cast<size_t>(b->first)])) continue;
                const char sa = st[static_cast<size_t>(a->first)], sb = st[static_cast<size_t>(b->first)];
                for (const auto& la : a->second)
                    for (const auto& lb : b->second)
                        if (la.junction == lb.junction && la.junction->foes(la.request, lb.request) &&
                            !waits_for(sa, la, lb) && !waits_for(sb, lb, la))
                            out.push_back({tl, program, p, st, la.junction->id, a->first, b->first});
            }
        }
    }
    return out;
}

std::vector<std::string> check_greens(const net::Network& net, const ProgramSet& set) {
    std::vector<std::string> warnings;
    std::set<std::string> replaced;
    for (const auto& program : set.programs) {
        replaced.insert(program.tl_id);
        std::vector<std::string> states;
        for (const auto& phase : program.phases) states.push_back(phase.state);
        auto found = conflicting_greens(net, program.tl_id, program.program_id, states);
        if (found.empty()) continue;
        // Exit 1: the program writer broke its own rule (programs.hpp "Link states").
        throw Error("signals: the program written for intersection " + program.intersection +
                    " is wrong (a bug in lib/signals): " + found.front().describe() + " (" +
                    std::to_string(found.size()) + " such pairs in all)");
    }
    for (const auto& logic : net.tl_logics()) {
        if (replaced.count(logic.id)) continue;
        std::vector<std::string> states;
        for (const auto& phase : logic.phases) states.push_back(phase.state);
        auto found = conflicting_greens(net, logic.id, logic.program_id, states);
        if (!found.empty())
            warnings.push_back("signals: the net's own program of " + found.front().describe() + " (" +
                               std::to_string(found.size()) + " such pairs in all)");
    }
    return warnings;
}

}  // namespace crossroads::signals
