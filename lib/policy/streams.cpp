#include "policy/streams.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace crossroads::policy {

namespace {

const char* const kStreamNames[kStreams] = {"N-C", "N-L", "N-R", "E-C", "E-L", "E-R",
                                            "S-C", "S-L", "S-R", "W-C", "W-L", "W-R"};
const char* const kLegNames[kLegs] = {"N", "E", "S", "W"};

std::string lane_id(const std::string& edge, int index) {
    return edge + "_" + std::to_string(index);
}

bool excluded_type(const std::string& type) {
    return type == "internal" || type == "dead_end" || type == "rail_signal" || type == "rail_crossing" ||
           type == "district";
}

// Positions (m along `a`, scaled to `a_length`) where polyline a crosses polyline b.
void crossings(const std::vector<net::Point>& a, double a_length, const std::vector<net::Point>& b,
               std::vector<double>& out) {
    double shape_length = 0;
    for (size_t i = 1; i < a.size(); ++i) shape_length += std::hypot(a[i].x - a[i - 1].x, a[i].y - a[i - 1].y);
    double scale = shape_length > 0 ? a_length / shape_length : 1.0;
    double along = 0;
    for (size_t i = 1; i < a.size(); ++i) {
        double rx = a[i].x - a[i - 1].x, ry = a[i].y - a[i - 1].y, seg = std::hypot(rx, ry);
        for (size_t j = 1; j < b.size(); ++j) {
            double sx = b[j].x - b[j - 1].x, sy = b[j].y - b[j - 1].y;
            double den = rx * sy - ry * sx;
            if (std::abs(den) < 1e-9) continue;  // parallel
            double qx = b[j - 1].x - a[i - 1].x, qy = b[j - 1].y - a[i - 1].y;
            double t = (qx * sy - qy * sx) / den, u = (qx * ry - qy * rx) / den;
            if (t >= 0 && t <= 1 && u >= 0 && u <= 1) out.push_back((along + t * seg) * scale);
        }
        along += seg;
    }
}

// How long a vehicle blocks a stream it crosses: its own length past the last crossing plus a
// lane's width of slack for the crossing angle (the packs' vTypes are 5 m long).
constexpr double kClearance = 5.0 + 3.5;

// InternalLane::clear_at for every chain: the last point where any lane of the chain crosses a
// lane of stream s, in chain metres, plus kClearance; infinity where nothing crosses (streams
// that only merge, or lanes without shapes: the whole chain blocks, as before).
void set_clearances(const net::Network& net, std::vector<InternalLane>& internal,
                    const std::vector<std::vector<int>>& chains) {
    std::vector<double> found;
    for (const auto& chain : chains) {
        if (chain.empty()) continue;
        std::array<double, kStreams> last;
        last.fill(-1);
        int own = internal[size_t(chain.front())].stream;
        for (int li : chain) {
            const InternalLane& lane = internal[size_t(li)];
            const net::Lane* a = net.find_lane(lane.id);
            if (!a || a->shape.size() < 2) continue;
            for (const auto& other : internal) {
                if (other.stream == own) continue;
                const net::Lane* b = net.find_lane(other.id);
                if (!b || b->shape.size() < 2) continue;
                found.clear();
                crossings(a->shape, lane.length, b->shape, found);
                for (double t : found)
                    last[size_t(other.stream)] = std::max(last[size_t(other.stream)], lane.offset + t);
            }
        }
        for (int li : chain)
            for (int s = 0; s < kStreams; ++s)
                internal[size_t(li)].clear_at[size_t(s)] =
                    last[size_t(s)] < 0 ? std::numeric_limits<double>::infinity() : last[size_t(s)] + kClearance;
    }
}

// An incoming lane of a controlled stream: its length, stop line and heading at the line.
IncomingLane incoming_lane(const net::Network& net, const std::string& id, int leg) {
    IncomingLane lane;
    lane.id = id;
    lane.leg = leg;
    const net::Lane* nl = net.find_lane(id);
    if (!nl) return lane;
    lane.length = nl->length;
    if (!nl->shape.empty()) lane.stop_line = nl->shape.back();
    if (nl->shape.size() >= 2) {
        const net::Point& a = nl->shape[nl->shape.size() - 2];
        const net::Point& b = nl->shape.back();
        double len = std::hypot(b.x - a.x, b.y - a.y);
        if (len > 1e-9) {
            lane.dir_x = (b.x - a.x) / len;
            lane.dir_y = (b.y - a.y) / len;
        }
    }
    return lane;
}

struct LegLink {
    const net::Connection* connection;
    int leg;
    int turn;
    int lane_order;
};

// The junction's connections from its N/E/S/W legs in incLanes order, then file order within a
// lane (the fallback request numbering); `leg_edges` gets each leg's incoming edge.
std::vector<LegLink> links_by_lane(const net::Network& net, const net::Junction& junction,
                                   std::array<std::string, kLegs>& leg_edges) {
    std::unordered_map<std::string, int> lane_order;  // incoming lane -> position in incLanes
    for (size_t i = 0; i < junction.incoming_lanes.size(); ++i) lane_order.emplace(junction.incoming_lanes[i], int(i));
    std::vector<LegLink> links;
    for (const auto& leg : net.legs(junction.id)) {
        int l = leg_from_bound(leg.bound);
        if (l < 0) continue;
        leg_edges[size_t(l)] = leg.edge;
        for (const net::Connection* c : net.connections_from(leg.edge)) {
            int turn = turn_from_dir(c->dir, net.lefthand());
            if (turn < 0) continue;
            auto order = lane_order.find(lane_id(c->from, c->from_lane));
            links.push_back({c, l, turn, order == lane_order.end() ? 1 << 20 : order->second});
        }
    }
    std::stable_sort(links.begin(), links.end(),
                     [](const LegLink& a, const LegLink& b) { return a.lane_order < b.lane_order; });
    return links;
}

// Appends the internal lanes of one link of stream `s` (each once) with their offsets along the
// link; returns their positions in `internal`, in order (the occupancy map's chain).
std::vector<int> append_chain(const net::Network& net, const std::vector<std::string>& chain, int s,
                              std::vector<InternalLane>& internal, std::unordered_map<std::string, int>& index) {
    double total = 0;
    for (const auto& id : chain)
        if (const net::Lane* nl = net.find_lane(id)) total += nl->length;
    double offset = 0;
    std::vector<int> positions;
    for (const auto& id : chain) {
        const net::Lane* nl = net.find_lane(id);
        double len = nl ? nl->length : 0;
        if (index.emplace(id, int(internal.size())).second) {
            internal.push_back({id, s, offset, len, total, {}});
            positions.push_back(int(internal.size()) - 1);
        }
        offset += len;
    }
    return positions;
}

// Streams a and b conflict: by the paper's table, or where any of their links are foes in the net.
bool streams_conflict(const net::Junction& junction, const Stream& a, const Stream& b, int sa, int sb,
                      const StreamOptions& options, bool lefthand) {
    if (sa == sb || !a.present || !b.present) return false;
    if (options.conflicts == ConflictSource::paper) return paper_conflicts(sa, sb, options.control_right, lefthand);
    for (int la : a.link_indices)
        for (int lb : b.link_indices)
            if (junction.foes(la, lb)) return true;
    return false;
}

}  // namespace

const char* stream_name(int stream) {
    return stream >= 0 && stream < kStreams ? kStreamNames[stream] : "?";
}
const char* leg_name(int leg) {
    return leg >= 0 && leg < kLegs ? kLegNames[leg] : "?";
}

int stream_from_name(std::string_view name) {
    for (int s = 0; s < kStreams; ++s)
        if (name == kStreamNames[s]) return s;
    return -1;
}

int turn_from_dir(char dir, bool lefthand) {
    const int across = static_cast<int>(TurnId::L), kerb = static_cast<int>(TurnId::R);
    switch (dir) {
        case 's':
            return static_cast<int>(TurnId::C);
        case 'l':
        case 'L':
            return lefthand ? kerb : across;
        case 't':
            return across;
        case 'r':
        case 'R':
            return lefthand ? across : kerb;
        default:
            return -1;
    }
}

int leg_from_bound(std::string_view bound) {
    // The leg is where the vehicle comes from: travelling north means arriving from the south.
    if (bound == "NB") return static_cast<int>(LegId::S);
    if (bound == "EB") return static_cast<int>(LegId::W);
    if (bound == "SB") return static_cast<int>(LegId::N);
    if (bound == "WB") return static_cast<int>(LegId::E);
    return -1;
}

bool paper_conflict_free(int a, int b) {
    if (a == b) return true;
    auto s = [](LegId leg, TurnId turn) { return stream_index(static_cast<int>(leg), static_cast<int>(turn)); };
    using L = LegId;
    using T = TurnId;
    static const std::pair<int, int> kFree[] = {{s(L::S, T::C), s(L::N, T::C)}, {s(L::W, T::C), s(L::E, T::C)},
                                                {s(L::S, T::L), s(L::N, T::L)}, {s(L::E, T::L), s(L::W, T::L)},
                                                {s(L::S, T::C), s(L::S, T::L)}, {s(L::E, T::C), s(L::E, T::L)},
                                                {s(L::N, T::C), s(L::N, T::L)}, {s(L::W, T::C), s(L::W, T::L)}};
    for (auto [x, y] : kFree)
        if ((a == x && b == y) || (a == y && b == x)) return true;
    return false;
}

bool paper_conflicts(int a, int b, bool control_right, bool lefthand) {
    const int right = static_cast<int>(TurnId::R);
    bool ra = stream_turn(a) == right, rb = stream_turn(b) == right;
    if (ra || rb) {
        // The paper's set covers the 8 streams only. Uncontrolled right turns are SUMO's and
        // conflict with none (else every right-turner inside would block the whole junction).
        if (!control_right || a == b) return false;
        if (ra && rb) return false;  // right turns never meet each other
        int r = ra ? a : b, o = ra ? b : a;
        // A right turn from leg k exits where leg k+1's crossing and leg k+2's left turn exit
        // (mirrored on a left-hand net: the kerb's turn from k exits where k+3's crossing does).
        int k = stream_leg(r);
        return o == stream_index((k + (lefthand ? 3 : 1)) % kLegs, static_cast<int>(TurnId::C)) ||
               o == stream_index((k + 2) % kLegs, static_cast<int>(TurnId::L));
    }
    return !paper_conflict_free(a, b);
}

Controllability controllability(const net::Network& net, const std::string& junction_id) {
    Controllability out{junction_id, false, ""};
    const net::Junction* junction = net.find_junction(junction_id);
    if (!junction) {
        out.reason = "no such junction";
        return out;
    }
    if (excluded_type(junction->type)) {
        out.reason = "junction type '" + junction->type + "'";
        return out;
    }
    auto legs = net.legs(junction_id);
    if (legs.size() > 4) {
        out.reason = std::to_string(legs.size()) + " legs; at most 4 can be labelled N/E/S/W";
        return out;
    }
    if (legs.size() < 3) {
        out.reason = std::to_string(legs.size()) + " legs; a controlled junction needs 3 or 4";
        return out;
    }
    int crossing_legs = 0;
    for (const auto& leg : legs) {
        bool any = false;
        for (const net::Connection* c : net.connections_from(leg.edge)) {
            int turn = turn_from_dir(c->dir, net.lefthand());
            if (turn == static_cast<int>(TurnId::C) || turn == static_cast<int>(TurnId::L)) any = true;
        }
        if (any) ++crossing_legs;
    }
    if (crossing_legs < 2) {
        out.reason = "fewer than two legs with a crossing or left-turn connection";
        return out;
    }
    out.controllable = true;
    return out;
}

std::vector<Controllability> find_controllable(const net::Network& net) {
    std::vector<Controllability> out;
    for (const auto& junction : net.junctions()) {
        if (junction.is_internal()) continue;
        out.push_back(controllability(net, junction.id));
    }
    return out;
}

std::vector<Controllability> find_controllable(const net::Network& net, const std::vector<std::string>& counted) {
    if (counted.empty()) return find_controllable(net);
    std::vector<Controllability> out;
    std::set<std::string> seen;
    for (const auto& id : counted)
        if (seen.insert(id).second) out.push_back(controllability(net, id));
    return out;
}

ControlledJunction ControlledJunction::build(const net::Network& net, const std::string& junction_id,
                                             const StreamOptions& options) {
    Controllability verdict = controllability(net, junction_id);
    if (!verdict.controllable)
        throw InputError(net.path().string(), 0, "junction",
                         "junction '" + junction_id + "' is not controllable: " + verdict.reason);
    const net::Junction& junction = *net.find_junction(junction_id);

    ControlledJunction cj;
    cj.m_id = junction_id;
    cj.m_options = options;

    // Each link's request index and internal lanes (net::Network::junction_links).
    std::unordered_map<const net::Connection*, net::JunctionLink> link_of;
    for (auto& link : net.junction_links(junction_id)) link_of.emplace(link.connection, std::move(link));
    std::vector<std::vector<int>> chains;  // per connection: its lanes in m_internal, in order

    for (const LegLink& link : links_by_lane(net, junction, cj.m_leg_edges)) {
        const net::Connection& c = *link.connection;
        int s = stream_index(link.leg, link.turn);
        Stream& stream = cj.m_streams[s];
        stream.present = true;
        std::string lid = lane_id(c.from, c.from_lane);
        auto [it, inserted] = cj.m_lane_index.emplace(lid, int(cj.m_lanes.size()));
        if (inserted) {
            cj.m_lanes.push_back(incoming_lane(net, lid, link.leg));
            cj.m_lane_streams.emplace_back();
        }
        int lane = it->second;
        if (std::find(stream.lanes.begin(), stream.lanes.end(), lane) == stream.lanes.end())
            stream.lanes.push_back(lane);
        cj.m_lane_streams[lane].emplace(c.to, s);
        if (std::find(stream.to_edges.begin(), stream.to_edges.end(), c.to) == stream.to_edges.end())
            stream.to_edges.push_back(c.to);

        // The internal chain of this link, for the occupancy map.
        auto found = link_of.find(&c);
        static const std::vector<std::string> kNoChain;
        if (found != link_of.end()) stream.link_indices.push_back(found->second.request);
        chains.push_back(append_chain(net, found == link_of.end() ? kNoChain : found->second.internal_lanes, s,
                                      cj.m_internal, cj.m_internal_index));
    }
    for (int s = 0; s < kStreams; ++s) {
        Stream& stream = cj.m_streams[s];
        bool right = stream_turn(s) == static_cast<int>(TurnId::R);
        stream.controlled = stream.present && (!right || options.control_right);
    }

    set_clearances(net, cj.m_internal, chains);

    for (int a = 0; a < kStreams; ++a)
        for (int b = 0; b < kStreams; ++b)
            cj.m_conflicts[a][b] =
                streams_conflict(junction, cj.m_streams[a], cj.m_streams[b], a, b, options, net.lefthand());
    return cj;
}

int ControlledJunction::lane_index(std::string_view lane_id) const {
    auto it = m_lane_index.find(std::string(lane_id));
    return it == m_lane_index.end() ? -1 : it->second;
}

int ControlledJunction::internal_index(std::string_view lane_id) const {
    auto it = m_internal_index.find(std::string(lane_id));
    return it == m_internal_index.end() ? -1 : it->second;
}

int ControlledJunction::stream_of(int lane, std::string_view to_edge) const {
    if (lane < 0 || lane >= int(m_lane_streams.size())) return -1;
    auto it = m_lane_streams[size_t(lane)].find(std::string(to_edge));
    return it == m_lane_streams[size_t(lane)].end() ? -1 : it->second;
}

void ControlledJunction::occupy(JunctionSnapshot& snapshot, int internal, double pos) const {
    if (internal < 0 || internal >= int(m_internal.size())) return;
    const InternalLane& lane = m_internal[size_t(internal)];
    double along = lane.offset + std::clamp(pos, 0.0, lane.length);
    int segment = lane.chain_length > 0 ? int(along / lane.chain_length * kSegments) : 0;
    segment = std::clamp(segment, 0, kSegments - 1);
    snapshot.occupancy[size_t(lane.stream)][size_t(segment)] = 1;
    uint16_t cleared = 0;
    for (int s = 0; s < kStreams; ++s)
        if (along >= lane.clear_at[size_t(s)]) cleared = uint16_t(cleared | (1u << s));
    auto& mask = snapshot.cleared[size_t(lane.stream)];
    mask = snapshot.inside[size_t(lane.stream)] ? uint16_t(mask & cleared) : cleared;
    snapshot.inside[size_t(lane.stream)] = true;
}

}  // namespace crossroads::policy
