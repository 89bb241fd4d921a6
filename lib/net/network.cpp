#include "net/network.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace crossroads::net {
namespace fs = std::filesystem;

namespace {

std::vector<Point> parse_shape(const char* text) {
    std::vector<Point> points;
    for (const auto& pair : split(trim(text), ' ')) {
        if (pair.empty()) continue;
        auto xy = split(pair, ',');
        if (xy.size() < 2) continue;
        auto x = parse_double(xy[0]);
        auto y = parse_double(xy[1]);
        if (x && y) points.push_back({*x, *y});
    }
    return points;
}

std::vector<std::string> words(const char* text) {
    std::vector<std::string> out;
    for (auto& w : split(trim(text), ' '))
        if (!w.empty()) out.push_back(w);
    return out;
}

std::array<double, 4> parse_boundary(const char* text) {
    std::array<double, 4> box{};
    auto parts = split(text, ',');
    for (size_t i = 0; i < 4 && i < parts.size(); ++i) box[i] = parse_double(parts[i]).value_or(0.0);
    return box;
}

EdgeFunction parse_function(const std::string& f) {
    if (f == "internal") return EdgeFunction::internal;
    if (f == "connector") return EdgeFunction::connector;
    if (f == "crossing") return EdgeFunction::crossing;
    if (f == "walkingarea") return EdgeFunction::walkingarea;
    return EdgeFunction::normal;
}

bool permits_passenger(const std::string& allow, const std::string& disallow) {
    auto has = [](const std::string& list, const char* cls) {
        for (const auto& w : split(list, ' '))
            if (w == cls || w == "all") return true;
        return false;
    };
    if (!allow.empty()) return has(allow, "passenger");
    return !has(disallow, "passenger");
}

// Cumulative walk along a polyline, returning the point `span` metres from its start.
Point point_along(const std::vector<Point>& shape, double span) {
    double left = span;
    for (size_t i = 1; i < shape.size(); ++i) {
        double dx = shape[i].x - shape[i - 1].x, dy = shape[i].y - shape[i - 1].y;
        double len = std::hypot(dx, dy);
        if (len >= left && len > 0) return {shape[i - 1].x + dx * left / len, shape[i - 1].y + dy * left / len};
        left -= len;
    }
    return shape.back();
}

}  // namespace

bool Lane::allows_passenger() const {
    return permits_passenger(allow, disallow);
}

bool Edge::allows_passenger() const {
    return std::any_of(lanes.begin(), lanes.end(), [](const Lane& l) { return l.allows_passenger(); });
}

int Edge::kerb_lanes_without_cars() const {
    int kerb = 0;
    while (kerb < static_cast<int>(lanes.size()) && !lanes[static_cast<size_t>(kerb)].allows_passenger()) ++kerb;
    return kerb == static_cast<int>(lanes.size()) ? 0 : kerb;
}

char turn_letter(Turn turn) {
    return static_cast<char>(turn);
}

std::optional<Turn> turn_from_dir(char dir) {
    switch (dir) {
        case 's':
            return Turn::through;
        case 'l':
        case 'L':
            return Turn::left;
        case 'r':
        case 'R':
            return Turn::right;
        case 't':
            return Turn::uturn;
        default:
            return std::nullopt;
    }
}

bool Request::responds_to(int other) const {
    int pos = static_cast<int>(response.size()) - 1 - other;
    return pos >= 0 && pos < static_cast<int>(response.size()) && response[static_cast<size_t>(pos)] == '1';
}

bool Request::is_foe_of(int other) const {
    int pos = static_cast<int>(foes.size()) - 1 - other;
    return pos >= 0 && pos < static_cast<int>(foes.size()) && foes[static_cast<size_t>(pos)] == '1';
}

bool Junction::foes(int a, int b) const {
    for (const auto& r : requests)
        if ((r.index == a && r.is_foe_of(b)) || (r.index == b && r.is_foe_of(a))) return true;
    return false;
}

bool Junction::yields(int a, int b) const {
    for (const auto& r : requests)
        if (r.index == a) return r.responds_to(b);
    return false;
}

Network Network::load(const fs::path& path) {
    std::string text;
    try {
        text = read_file(path);
    } catch (const InputError&) {
        throw InputError(path.string(), "cannot open the network file");
    }
    return parse(text, path);
}

namespace {

Location parse_location(const pugi::xml_node& loc) {
    Location location;
    location.proj_parameter = loc.attribute("projParameter").as_string();
    auto offset = split(loc.attribute("netOffset").as_string("0,0"), ',');
    location.offset_x = offset.size() > 0 ? parse_double(offset[0]).value_or(0) : 0;
    location.offset_y = offset.size() > 1 ? parse_double(offset[1]).value_or(0) : 0;
    location.conv_boundary = parse_boundary(loc.attribute("convBoundary").as_string());
    location.orig_boundary = parse_boundary(loc.attribute("origBoundary").as_string());
    return location;
}

// An <edge> with its lanes (the edge's shape: its own, else its first lane's). The id is checked
// by the caller.
// SUMO separates ids by spaces (a route's edges, a junction's incLanes), so no tool can refer to
// an id that holds one: netconvert and duarouter fail later on names they cannot find.
void check_id(const std::string& id, const char* element, const fs::path& path, long line) {
    if (id.find_first_of(" \t\r\n") != std::string::npos)
        throw InputError(path.string(), line, "id",
                         std::string("<") + element + "> id '" + id +
                             "' contains white space; SUMO separates ids by spaces (routes, incLanes), so no tool "
                             "can refer to it: rename it");
}

Edge parse_edge(const pugi::xml_node& e) {
    Edge edge;
    edge.id = e.attribute("id").as_string();
    edge.from = e.attribute("from").as_string();
    edge.to = e.attribute("to").as_string();
    edge.function = parse_function(e.attribute("function").as_string());
    edge.type = e.attribute("type").as_string();
    edge.name = e.attribute("name").as_string();
    edge.priority = e.attribute("priority").as_int();
    for (pugi::xml_node l : e.children("lane")) {
        Lane lane;
        lane.id = l.attribute("id").as_string();
        lane.index = l.attribute("index").as_int();
        lane.speed = l.attribute("speed").as_double();
        lane.length = l.attribute("length").as_double();
        lane.allow = l.attribute("allow").as_string();
        lane.disallow = l.attribute("disallow").as_string();
        lane.shape = parse_shape(l.attribute("shape").as_string());
        edge.lanes.push_back(std::move(lane));
    }
    edge.shape = parse_shape(e.attribute("shape").as_string());
    if (edge.shape.size() < 2 && !edge.lanes.empty()) edge.shape = edge.lanes.front().shape;
    return edge;
}

TlLogic parse_tl_logic(const pugi::xml_node& t) {
    TlLogic logic;
    logic.id = t.attribute("id").as_string();
    logic.type = t.attribute("type").as_string();
    logic.program_id = t.attribute("programID").as_string();
    logic.offset = t.attribute("offset").as_double();
    for (pugi::xml_node p : t.children("phase"))
        logic.phases.push_back({p.attribute("duration").as_double(), p.attribute("state").as_string(),
                                p.attribute("minDur").as_double(-1), p.attribute("maxDur").as_double(-1)});
    return logic;
}

// A <junction> with its requests and the ids it stands for: its own, a cluster's members, and
// the OSM nodes of its origId parameter.
Junction parse_junction(const pugi::xml_node& j) {
    Junction junction;
    junction.id = j.attribute("id").as_string();
    junction.type = j.attribute("type").as_string();
    junction.position = {j.attribute("x").as_double(), j.attribute("y").as_double()};
    junction.incoming_lanes = words(j.attribute("incLanes").as_string());
    junction.internal_lanes = words(j.attribute("intLanes").as_string());
    for (pugi::xml_node r : j.children("request"))
        junction.requests.push_back({r.attribute("index").as_int(), r.attribute("response").as_string(),
                                     r.attribute("foes").as_string(), r.attribute("cont").as_bool()});
    std::set<std::string> ids{junction.id};
    if (junction.id.rfind("cluster_", 0) == 0) {
        for (auto& part : split(junction.id.substr(8), '_'))
            if (!part.empty() && part[0] != '#') ids.insert(part);
    }
    for (pugi::xml_node p : j.children("param")) {
        if (std::string(p.attribute("key").as_string()) == "origId")
            for (auto& w : words(p.attribute("value").as_string())) ids.insert(w);
    }
    junction.original_ids.assign(ids.begin(), ids.end());
    return junction;
}

Connection parse_connection(const pugi::xml_node& c) {
    Connection conn;
    conn.from = c.attribute("from").as_string();
    conn.to = c.attribute("to").as_string();
    conn.from_lane = c.attribute("fromLane").as_int();
    conn.to_lane = c.attribute("toLane").as_int();
    std::string dir = c.attribute("dir").as_string("s");
    conn.dir = dir.empty() ? 's' : dir[0];
    std::string state = c.attribute("state").as_string("M");
    conn.state = state.empty() ? 'M' : state[0];
    conn.via = c.attribute("via").as_string();
    conn.tl = c.attribute("tl").as_string();
    conn.link_index = c.attribute("linkIndex").as_int(-1);
    return conn;
}

}  // namespace

Network Network::parse(const std::string& text, const fs::path& path) {
    pugi::xml_document doc;
    pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
    if (!parsed) {
        throw InputError(path.string(), line_at(text, parsed.offset), "",
                         std::string("not well-formed XML: ") + parsed.description());
    }
    pugi::xml_node root = doc.child("net");
    if (!root) throw InputError(path.string(), 1, "", "not a SUMO network: the root element is not <net>");

    Network net;
    net.m_path = path;
    net.m_version = root.attribute("version").as_string();
    net.m_lefthand = root.attribute("lefthand").as_bool();
    auto line_of = [&](const pugi::xml_node& node) { return line_at(text, node.offset_debug()); };
    if (auto loc = root.child("location")) net.m_location = parse_location(loc);

    for (pugi::xml_node e : root.children("edge")) {
        Edge edge = parse_edge(e);
        if (edge.id.empty()) throw InputError(path.string(), line_of(e), "id", "<edge> without an id");
        check_id(edge.id, "edge", path, line_of(e));
        net.m_edge_index[edge.id] = net.m_edges.size();
        for (size_t i = 0; i < edge.lanes.size(); ++i) net.m_lane_index[edge.lanes[i].id] = {net.m_edges.size(), i};
        net.m_edges.push_back(std::move(edge));
    }
    if (net.m_edges.empty()) throw InputError(path.string(), line_of(root), "", "the network has no edges");
    for (pugi::xml_node t : root.children("tlLogic")) net.m_tl_logics.push_back(parse_tl_logic(t));

    for (pugi::xml_node j : root.children("junction")) {
        Junction junction = parse_junction(j);
        check_id(junction.id, "junction", path, line_of(j));
        net.m_junction_index[junction.id] = net.m_junctions.size();
        if (!junction.is_internal())
            for (const auto& id : junction.original_ids) net.m_original_id_index.emplace(id, net.m_junctions.size());
        net.m_junctions.push_back(std::move(junction));
    }
    // A junction's own id wins over a cluster member of the same name.
    for (size_t i = 0; i < net.m_junctions.size(); ++i)
        if (!net.m_junctions[i].is_internal()) net.m_original_id_index[net.m_junctions[i].id] = i;

    for (const auto& edge : net.m_edges) {
        if (edge.function != EdgeFunction::normal) continue;
        auto to = net.m_junction_index.find(edge.to);
        if (to != net.m_junction_index.end()) net.m_junctions[to->second].incoming_edges.push_back(edge.id);
        auto from = net.m_junction_index.find(edge.from);
        if (from != net.m_junction_index.end()) net.m_junctions[from->second].outgoing_edges.push_back(edge.id);
    }

    for (pugi::xml_node c : root.children("connection")) {
        Connection conn = parse_connection(c);
        const Edge* from = net.find_edge(conn.from);
        if (!from)
            throw InputError(path.string(), line_of(c), "from", "connection from unknown edge '" + conn.from + "'");
        if (!from->is_internal())
            net.m_connections_from[conn.from].push_back(net.m_connections.size());
        else if (!conn.via.empty())
            net.m_next_internal.emplace(conn.from + "_" + std::to_string(conn.from_lane), conn.via);
        net.m_connections.push_back(std::move(conn));
    }
    return net;
}

const Edge* Network::find_edge(const std::string& id) const {
    auto it = m_edge_index.find(id);
    return it == m_edge_index.end() ? nullptr : &m_edges[it->second];
}

const Junction* Network::find_junction(const std::string& id) const {
    auto it = m_junction_index.find(id);
    return it == m_junction_index.end() ? nullptr : &m_junctions[it->second];
}

const Lane* Network::find_lane(const std::string& lane_id) const {
    auto it = m_lane_index.find(lane_id);
    return it == m_lane_index.end() ? nullptr : &m_edges[it->second.first].lanes[it->second.second];
}

const Edge* Network::edge_of_lane(const std::string& lane_id) const {
    auto it = m_lane_index.find(lane_id);
    return it == m_lane_index.end() ? nullptr : &m_edges[it->second.first];
}

const Junction* Network::find_junction_by_original_id(const std::string& node_id) const {
    auto it = m_original_id_index.find(node_id);
    return it == m_original_id_index.end() ? nullptr : &m_junctions[it->second];
}

std::vector<const Connection*> Network::connections_from(const std::string& from_edge) const {
    std::vector<const Connection*> out;
    auto it = m_connections_from.find(from_edge);
    if (it == m_connections_from.end()) return out;
    for (size_t i : it->second) out.push_back(&m_connections[i]);
    return out;
}

std::vector<JunctionLink> Network::junction_links(const std::string& junction_id) const {
    std::vector<JunctionLink> out;
    const Junction* junction = find_junction(junction_id);
    if (!junction) return out;
    // SUMO lists the junction's internal lanes in request order, so the position of a link's
    // internal lane in intLanes is its request index. A link split by an internal junction is
    // listed by a later lane of its chain (":C_3_0" -> ":C_20_0"), so look along the whole chain.
    // Nets built without internal links: the position in incLanes-then-file order.
    std::unordered_map<std::string, int> via_index;
    for (size_t i = 0; i < junction->internal_lanes.size(); ++i) via_index.emplace(junction->internal_lanes[i], int(i));
    for (const auto& lane_id : junction->incoming_lanes) {
        const Edge* edge = edge_of_lane(lane_id);
        const Lane* lane = find_lane(lane_id);
        if (!edge || !lane || edge->is_internal()) continue;
        for (const Connection* c : connections_from(edge->id)) {
            if (c->from_lane != lane->index) continue;
            JunctionLink link{c, static_cast<int>(out.size()), {}};
            for (std::string id = c->via; !id.empty() && link.internal_lanes.size() < 8;) {
                link.internal_lanes.push_back(id);
                auto next = m_next_internal.find(id);
                id = next == m_next_internal.end() ? std::string() : next->second;
            }
            for (const auto& id : link.internal_lanes)
                if (auto v = via_index.find(id); v != via_index.end()) {
                    link.request = v->second;
                    break;
                }
            out.push_back(std::move(link));
        }
    }
    return out;
}

double Network::arrival_bearing(const Edge& edge, double span) const {
    if (edge.shape.size() < 2) return 0;
    std::vector<Point> reversed(edge.shape.rbegin(), edge.shape.rend());
    Point back = point_along(reversed, span);
    return bearing(back, edge.shape.back());
}

double Network::departure_bearing(const Edge& edge, double span) const {
    if (edge.shape.size() < 2) return 0;
    return bearing(edge.shape.front(), point_along(edge.shape, span));
}

std::vector<Leg> Network::legs(const std::string& junction_id) const {
    std::vector<Leg> legs;
    const Junction* junction = find_junction(junction_id);
    if (!junction) return legs;
    std::vector<double> bearings;
    for (const auto& id : junction->incoming_edges) {
        const Edge* edge = find_edge(id);
        if (!edge || !edge->allows_passenger()) continue;
        legs.push_back({id, arrival_bearing(*edge), ""});
        bearings.push_back(legs.back().bearing);
    }
    auto axes = assign_axes(bearings);
    for (size_t i = 0; i < legs.size(); ++i) legs[i].bound = axis_bound(axes[i]);
    return legs;
}

std::vector<Movement> Network::movements(const std::string& junction_id) const {
    std::vector<Movement> out;
    const Junction* junction = find_junction(junction_id);
    if (!junction) return out;
    std::set<std::pair<std::string, std::string>> seen;
    for (const auto& from : junction->incoming_edges) {
        for (const Connection* c : connections_from(from)) {
            if (!seen.insert({c->from, c->to}).second) continue;
            auto turn = turn_from_dir(c->dir);
            if (!turn) continue;
            out.push_back({junction_id, c->from, c->to, *turn, c->dir});
        }
    }
    return out;
}

double bearing(const Point& a, const Point& b) {
    double deg = std::atan2(b.x - a.x, b.y - a.y) * 180.0 / M_PI;
    if (deg < 0) deg += 360.0;
    if (deg >= 360.0) deg -= 360.0;
    return deg;
}

double angle_difference(double a, double b) {
    double d = std::fmod(std::fabs(a - b), 360.0);
    return d > 180.0 ? 360.0 - d : d;
}

std::vector<int> assign_axes(const std::vector<double>& bearings) {
    std::vector<int> result(bearings.size(), 0);
    if (bearings.size() > 4) {
        for (size_t i = 0; i < bearings.size(); ++i) {
            int best = 0;
            for (int a = 1; a < 4; ++a)
                if (angle_difference(bearings[i], a * 90.0) < angle_difference(bearings[i], best * 90.0)) best = a;
            result[i] = best;
        }
        return result;
    }
    // Try every injective assignment (at most 4! = 24) and keep the one with the least
    // total deviation; ties keep the first found, which is deterministic.
    std::array<int, 4> axes{0, 1, 2, 3};
    double best_cost = 1e18;
    do {
        double cost = 0;
        for (size_t i = 0; i < bearings.size(); ++i) cost += angle_difference(bearings[i], axes[i] * 90.0);
        if (cost < best_cost - 1e-9) {
            best_cost = cost;
            for (size_t i = 0; i < bearings.size(); ++i) result[i] = axes[i];
        }
    } while (std::next_permutation(axes.begin(), axes.end()));
    return result;
}

const char* axis_bound(int axis) {
    static const char* names[] = {"NB", "EB", "SB", "WB"};
    return names[((axis % 4) + 4) % 4];
}

bool is_plain_node(const Network& net, const std::string& junction) {
    const auto* j = net.find_junction(junction);
    if (!j) return false;
    std::set<std::string> neighbours;
    for (const auto& e : j->incoming_edges)
        if (const auto* edge = net.find_edge(e)) neighbours.insert(edge->from);
    for (const auto& e : j->outgoing_edges)
        if (const auto* edge = net.find_edge(e)) neighbours.insert(edge->to);
    return neighbours.size() <= 2;
}

const Edge* continuation_through_plain_node(const Network& net, const Edge& edge, bool upstream) {
    const std::string& node = upstream ? edge.from : edge.to;
    if (!is_plain_node(net, node)) return nullptr;
    const auto* j = net.find_junction(node);
    const Edge* next = nullptr;
    for (const auto& id : upstream ? j->incoming_edges : j->outgoing_edges) {
        const auto* c = net.find_edge(id);
        if (c && c->allows_passenger() && (upstream ? c->from : c->to) != (upstream ? edge.to : edge.from)) next = c;
    }
    return next;
}

}  // namespace crossroads::net
