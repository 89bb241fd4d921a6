#include "eval/collisions.hpp"

namespace crossroads::eval {

std::optional<CollisionClass> parse_collision_class(const std::string& text) {
    for (auto c : {CollisionClass::foe_links, CollisionClass::junction_other, CollisionClass::lane})
        if (text == collision_class_name(c)) return c;
    return std::nullopt;
}

const char* collision_class_name(CollisionClass c) {
    switch (c) {
        case CollisionClass::foe_links:
            return "foe-links";
        case CollisionClass::junction_other:
            return "junction-other";
        case CollisionClass::lane:
            return "lane";
    }
    return "?";
}

CollisionClassifier::CollisionClassifier(const net::Network& net) {
    for (const auto& junction : net.junctions()) {
        if (junction.is_internal()) continue;
        for (const auto& link : net.junction_links(junction.id))
            for (const auto& lane : link.internal_lanes) m_links.emplace(lane, LinkOf{&junction, link.request});
    }
}

const CollisionClassifier::LinkOf* CollisionClassifier::link_of(const std::string& lane) const {
    auto it = m_links.find(lane);
    return it == m_links.end() ? nullptr : &it->second;
}

void CollisionClassifier::classify(CollisionRow& row) const {
    const LinkOf* at = link_of(row.lane);
    const LinkOf* a = link_of(row.collider_lane);
    const LinkOf* b = link_of(row.victim_lane);
    const net::Junction* junction = at ? at->junction : a ? a->junction : b ? b->junction : nullptr;
    row.junction = junction ? junction->id : "";
    row.collider_link = a && a->junction == junction ? a->request : -1;
    row.victim_link = b && b->junction == junction ? b->request : -1;
    row.foes = junction && row.collider_link >= 0 && row.victim_link >= 0 && row.collider_link != row.victim_link &&
               junction->foes(row.collider_link, row.victim_link);
    row.cls = row.foes ? CollisionClass::foe_links : junction ? CollisionClass::junction_other : CollisionClass::lane;
}

}  // namespace crossroads::eval
