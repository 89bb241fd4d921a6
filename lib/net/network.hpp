#pragma once
// The network model every later step reads. Nothing else in Crossroads parses .net.xml.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace crossroads::net {

struct Point {
    double x = 0;
    double y = 0;
};

// <location>: network x/y = projected x/y + offset.
struct Location {
    std::string proj_parameter;  // "!" or empty when the net is not georeferenced
    double offset_x = 0;
    double offset_y = 0;
    std::array<double, 4> conv_boundary{};  // xmin, ymin, xmax, ymax (network coordinates)
    std::array<double, 4> orig_boundary{};  // in the original (often geographic) coordinates
    bool georeferenced() const { return !proj_parameter.empty() && proj_parameter != "!"; }
};

struct Lane {
    std::string id;
    int index = 0;
    double speed = 0;
    double length = 0;
    std::string allow;
    std::string disallow;
    std::vector<Point> shape;
    bool allows_passenger() const;
};

enum class EdgeFunction { normal, internal, connector, crossing, walkingarea };

struct Edge {
    std::string id;
    std::string from;  // junction ids (empty for internal edges)
    std::string to;
    EdgeFunction function = EdgeFunction::normal;
    std::string type;
    std::string name;
    int priority = 0;
    std::vector<Lane> lanes;
    std::vector<Point> shape;  // the edge shape, or the first lane's when the edge has none
    double length() const { return lanes.empty() ? 0.0 : lanes.front().length; }
    double speed() const { return lanes.empty() ? 0.0 : lanes.front().speed; }
    bool is_internal() const { return function == EdgeFunction::internal; }
    bool allows_passenger() const;
    // The lanes at the kerb (from lane 0) that cars may not use, a bus or bicycle lane; 0 where
    // lane 0 is a car lane or no lane is.
    int kerb_lanes_without_cars() const;
    // The lanes cars may use: all but those kerb lanes.
    int car_lanes() const { return static_cast<int>(lanes.size()) - kerb_lanes_without_cars(); }
};

// The speed of a road that states none: netconvert's default (--default.speed, 13.89 m/s =
// 50 km/h, SUMO's netconvert documentation), used wherever a speed is assumed.
inline constexpr double kDefaultSpeed = 13.89;  // m/s

// The turn of a path from the angle between its arrival and departure bearings (a path through
// several junctions, where no one connection's dir says it): through below 45 degrees, a U-turn
// from 150, left or right between (movements::classify_site, docs/formats.md section 2).
inline constexpr double kThroughBelowDegrees = 45.0;
inline constexpr double kUturnFromDegrees = 150.0;

// SUMO's turn direction of a connection.
enum class Turn : char { left = 'L', through = 'T', right = 'R', uturn = 'U' };
char turn_letter(Turn turn);
// dir attribute: s -> T, l/L -> L, r/R -> R, t -> U. Returns nothing for "invalid".
std::optional<Turn> turn_from_dir(char dir);

struct Connection {
    std::string from;  // edge ids
    std::string to;
    int from_lane = 0;
    int to_lane = 0;
    char dir = 's';
    char state = 'M';
    std::string via;  // first internal lane, empty when the net has no internal links
    std::string tl;   // traffic light id, empty when unsignalized
    int link_index = -1;
};

struct Request {
    int index = 0;
    std::string response;  // as in the file: the last character is link 0
    std::string foes;
    bool cont = false;
    // True when link `index` must yield to / is a foe of link `other`.
    bool responds_to(int other) const;
    bool is_foe_of(int other) const;
};

struct Junction {
    std::string id;
    std::string type;  // priority, traffic_light, internal, dead_end, ...
    Point position;
    std::vector<std::string> incoming_lanes;
    std::vector<std::string> internal_lanes;
    std::vector<Request> requests;
    // Ids of the source nodes this junction stands for: the junction's own id, or for a
    // joined cluster the ids inside "cluster_A_B_..." plus any origId parameter.
    std::vector<std::string> original_ids;
    std::vector<std::string> incoming_edges;  // normal edges only, in file order
    std::vector<std::string> outgoing_edges;
    bool is_internal() const { return type == "internal"; }
    // Links by their request index: a and b are foes when either's <request> row says so (SUMO
    // writes the relation both ways, but a hand-made net may not); a yields to b when a's
    // response row has b.
    bool foes(int a, int b) const;
    bool yields(int a, int b) const;
};

struct Phase {
    double duration = 0;
    std::string state;
    double min_duration = -1;
    double max_duration = -1;
};

struct TlLogic {
    std::string id;
    std::string type;
    std::string program_id;
    double offset = 0;
    std::vector<Phase> phases;
};

// A leg of a junction: one incoming edge with the compass bearing of travel as it arrives
// and its approach bound ("NB" = travelling north, arriving from the south leg).
struct Leg {
    std::string edge;
    double bearing = 0;  // degrees clockwise from north, direction of travel at the junction
    std::string bound;   // NB, EB, SB, WB (see assign_axes)
};

// A link through a junction: a connection between normal edges, its index in the junction's
// <request> rows, and the internal lanes it runs along (entry first; empty when the net was
// built without internal links).
struct JunctionLink {
    const Connection* connection = nullptr;
    int request = -1;
    std::vector<std::string> internal_lanes;
};

// A movement: entering a junction on `from`, leaving on `to`.
struct Movement {
    std::string junction;
    std::string from;
    std::string to;
    Turn turn = Turn::through;
    char dir = 's';
};

class Network {
public:
    // Parses a .net.xml. Throws InputError (file, line) when it is not a readable SUMO network.
    static Network load(const std::filesystem::path& path);
    // The same from the file's text; `path` is what messages and path() name (the fuzz target
    // feeds buffers here without a file).
    static Network parse(const std::string& text, const std::filesystem::path& path);

    const std::filesystem::path& path() const { return m_path; }
    const Location& location() const { return m_location; }
    const std::string& version() const { return m_version; }
    // Vehicles drive on the left (<net lefthand="true">: the UK, Japan, Australia, ...). Lane 0
    // is the kerb lane either way, and turn letters stay geometric (L turns left), so on such a
    // net the right turn is the one that crosses oncoming traffic.
    bool lefthand() const { return m_lefthand; }

    const std::vector<Edge>& edges() const { return m_edges; }
    const std::vector<Junction>& junctions() const { return m_junctions; }
    const std::vector<Connection>& connections() const { return m_connections; }
    const std::vector<TlLogic>& tl_logics() const { return m_tl_logics; }

    const Edge* find_edge(const std::string& id) const;
    const Junction* find_junction(const std::string& id) const;
    // The lane "edge_index" (internal lanes included).
    const Lane* find_lane(const std::string& lane_id) const;
    const Edge* edge_of_lane(const std::string& lane_id) const;
    // The junction whose original_ids contain `node_id` (a junction id, or an OSM node inside a cluster).
    const Junction* find_junction_by_original_id(const std::string& node_id) const;

    // Connections between normal edges leaving `from` (all lanes).
    std::vector<const Connection*> connections_from(const std::string& from_edge) const;

    // The links of a junction in its request order (incoming lanes in incLanes order, each lane's
    // connections in file order).
    std::vector<JunctionLink> junction_links(const std::string& junction_id) const;

    // The legs of a junction (its incoming normal edges), with bounds from assign_axes().
    std::vector<Leg> legs(const std::string& junction_id) const;
    // The movements of a junction: each distinct (incoming edge, outgoing edge) connection pair.
    std::vector<Movement> movements(const std::string& junction_id) const;

    // Travel bearing of an edge where it ends (arriving) or starts (leaving), from the last
    // (first) `span` metres of its shape, so that a short kink at the stop line does not count.
    double arrival_bearing(const Edge& edge, double span = 20.0) const;
    double departure_bearing(const Edge& edge, double span = 20.0) const;

private:
    std::filesystem::path m_path;
    std::string m_version;
    bool m_lefthand = false;
    Location m_location;
    std::vector<Edge> m_edges;
    std::vector<Junction> m_junctions;
    std::vector<Connection> m_connections;
    std::vector<TlLogic> m_tl_logics;
    std::unordered_map<std::string, size_t> m_edge_index;
    std::unordered_map<std::string, size_t> m_junction_index;
    std::unordered_map<std::string, std::pair<size_t, size_t>> m_lane_index;
    std::unordered_map<std::string, size_t> m_original_id_index;
    std::unordered_map<std::string, std::vector<size_t>> m_connections_from;
    std::unordered_map<std::string, std::string> m_next_internal;  // internal lane -> the next one of its link
};

// A node that only continues a road (an OSM split, a bend): at most two neighbouring junctions.
bool is_plain_node(const Network& net, const std::string& junction);
// The passenger edge that continues `edge` through the plain node at its start (upstream: the
// edge leading into it) or at its end, never the road's own reverse; nullptr when that node is
// a real junction or the network's fringe.
const Edge* continuation_through_plain_node(const Network& net, const Edge& edge, bool upstream);

// Compass bearing (degrees clockwise from north, [0, 360)) of the vector a -> b.
double bearing(const Point& a, const Point& b);
// Smallest absolute difference between two bearings, in [0, 180].
double angle_difference(double a, double b);

// Assigns each travel bearing to one of the four axes 0=NB (0 deg), 1=EB (90), 2=SB (180),
// 3=WB (270). With at most four bearings each axis is used at most once and the total angular
// deviation is minimal (so a skewed or three-leg junction still gets distinct, nearest axes);
// with more, each takes its nearest axis.
std::vector<int> assign_axes(const std::vector<double>& bearings);
const char* axis_bound(int axis);  // "NB", "EB", "SB", "WB"

}  // namespace crossroads::net
