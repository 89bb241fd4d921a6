#include "support.hpp"

#include <stdexcept>

namespace crossroads::test {

movements::MovementTable all_movements(const net::Network& net, const std::vector<std::string>& junctions) {
    movements::MovementTable t;
    for (const auto& j : junctions) {
        auto legs = net.legs(j);
        for (const auto& m : net.movements(j)) {
            std::string bound;
            for (const auto& l : legs)
                if (l.edge == m.from) bound = l.bound;
            movements::MappedMovement row;
            row.intersection = j;
            row.junction = j;
            row.approach = bound;
            row.movement = net::turn_letter(m.turn);
            row.from_edge = m.from;
            row.to_edge = m.to;
            row.dir = m.dir;
            t.rows.push_back(row);
        }
    }
    return t;
}

std::vector<sites::SiteJunction> sites_of(const std::vector<std::string>& junctions) {
    std::vector<sites::SiteJunction> out;
    for (const auto& j : junctions) out.push_back({j, j, {}, ""});
    return out;
}

size_t row_index(const movements::MovementTable& t, const std::string& from, const std::string& to) {
    for (size_t i = 0; i < t.rows.size(); ++i)
        if (t.rows[i].from_edge == from && t.rows[i].to_edge == to) return i;
    throw std::runtime_error("no movement " + from + " -> " + to);
}

}  // namespace crossroads::test
