#include "signals/utdf.hpp"

#include "core/errors.hpp"
#include "core/quote.hpp"
#include "core/text.hpp"
#include "csv/reader.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

namespace crossroads::signals {
namespace fs = std::filesystem;

namespace {

struct Row {
    long line = 0;
    std::vector<std::string> fields;
    const std::string& at(size_t i) const {
        static const std::string empty;
        return i < fields.size() ? fields[i] : empty;
    }
};

// One section ([Lanes], [Phases], [Timeplans]) or one separate file: the RECORDNAME header
// and the data rows after it.
struct Section {
    std::string file;
    long line = 0;  // where the section starts
    std::vector<std::string> header;
    long header_line = 0;
    std::vector<Row> rows;
};

bool blank(const std::vector<std::string>& fields) {
    return std::all_of(fields.begin(), fields.end(), [](const std::string& f) { return f.empty(); });
}

// The canonical section name of "[Lanes]" or of a separate file's name.
std::string section_key(std::string name) {
    name = to_lower(trim(name));
    if (name == "timing" || name == "timeplans" || name == "timeplan" || name == "timings") return "timeplans";
    if (name == "phases" || name == "phasing") return "phases";
    if (name == "lanes") return "lanes";
    return name;
}

// Reads the sections of one file. `default_section` names the section of a separate file
// that has no [..] line of its own (empty for the combined file).
void read_sections(const fs::path& path, const std::string& default_section, std::map<std::string, Section>& out) {
    csv::Records records(path);
    std::string current = default_section;
    Section* section = nullptr;
    if (!current.empty()) {
        section = &out[current];
        section->file = path.string();
        section->line = 1;
    }
    for (std::vector<std::string> fields; records.next(fields);) {
        long line_number = records.line();
        if (blank(fields)) continue;
        const std::string& first = fields[0];
        if (first.size() >= 2 && first.front() == '[' && first.back() == ']') {
            current = section_key(first.substr(1, first.size() - 2));
            if (out.count(current) && !out[current].header.empty())
                throw InputError(path.string(), line_number, "",
                                 "section [" + first.substr(1, first.size() - 2) + "] appears twice");
            section = &out[current];
            section->file = path.string();
            section->line = line_number;
            continue;
        }
        if (!section) continue;  // text before the first section (e.g. a format version line)
        if (section->header.empty()) {
            // Title lines ("Lane Group Data") come before the RECORDNAME header.
            if (iequals(first, "RECORDNAME")) {
                section->header = fields;
                section->header_line = line_number;
                if (section->header.size() < 3 || !iequals(section->header[1], "INTID"))
                    throw InputError(path.string(), line_number, "INTID",
                                     "the header must read RECORDNAME,INTID,... (UTDF layout)");
            }
            continue;
        }
        section->rows.push_back({line_number, std::move(fields)});
    }
}

std::optional<int> phase_column(const std::string& name) {
    if (name.size() < 2 || (name[0] != 'D' && name[0] != 'd')) return std::nullopt;
    auto n = parse_integer(name.substr(1));
    if (!n || *n < 1 || *n > 40) return std::nullopt;
    return static_cast<int>(*n);
}

// "NBL" -> (NB, L). Synchro also has columns it calls NBL2/NBR2 (a second left or right),
// PED and HOLD; those are not movements we can tie to the network and are left out.
std::optional<std::pair<std::string, char>> group_column(const std::string& name) {
    static const std::set<std::string> approaches{"NB", "EB", "SB", "WB", "NE", "NW", "SE", "SW"};
    if (name.size() != 3) return std::nullopt;
    std::string approach = name.substr(0, 2);
    for (auto& c : approach) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    char turn = static_cast<char>(std::toupper(static_cast<unsigned char>(name[2])));
    if (!approaches.count(approach) || std::string("LTRU").find(turn) == std::string::npos) return std::nullopt;
    return std::make_pair(approach, turn);
}

double number(const Section& s, const Row& row, size_t column, const std::string& what, double fallback = 0) {
    const std::string& text = row.at(column);
    if (text.empty()) return fallback;
    auto value = parse_double(text);
    if (!value || !std::isfinite(*value))
        throw InputError(s.file, row.line, s.header[column], what + " must be a number, not " + quoted_value(text));
    return *value;
}

// A code written as a number (Recall, Control Type, Referenced To, Reference Phase): a whole
// number from 0 to 9999, so that a huge value cannot overflow the int it is kept in.
int code(const Section& s, const Row& row, size_t column, const std::string& what, int fallback = 0) {
    double value = number(s, row, column, what, fallback);
    if (value < 0 || value > 9999 || value != std::floor(value))
        throw InputError(s.file, row.line, s.header[column],
                         what + " must be a whole number from 0 to 9999, not '" + row.at(column) + "'");
    return static_cast<int>(value);
}

const Section& require(const std::map<std::string, Section>& sections, const std::string& key, const std::string& where,
                       const char* label) {
    auto it = sections.find(key);
    if (it == sections.end() || it->second.header.empty())
        throw InputError(where, std::string("no ") + label + " data: expected a " + label +
                                    " section with a RECORDNAME,INTID,... header");
    return it->second;
}

// One Lanes, Shared, Storage, StLanes or IdealFlow row into the intersection's lane counts.
// Counts are whole numbers (Lanes up to 8, Shared 0-3); Storage is a length in feet, IdealFlow
// veh/h per lane.
void read_lane_geometry(const Section& s, const Row& row, const std::string& key,
                        const std::map<size_t, std::pair<std::string, char>>& columns, Intersection& in) {
    for (auto& [c, group] : columns) {
        const std::string& text = row.at(c);
        if (text.empty()) continue;
        LaneCount& count = in.lane_counts[group.first + group.second];
        const std::string& column = s.header[c];
        if (key == "storage" || key == "idealflow") {
            double value = number(s, row, c, row.at(0));
            if (value < 0)
                throw InputError(s.file, row.line, column,
                                 row.at(0) + " must not be negative, not " + quoted_value(text));
            (key == "storage" ? count.storage_ft : count.ideal_flow) = value;
            continue;
        }
        auto value = parse_integer(text);
        long most = key == "shared" ? 3 : 8;
        if (!value || *value < 0 || *value > most)
            throw InputError(s.file, row.line, column,
                             row.at(0) + " must be a whole number from 0 to " + std::to_string(most) + ", not " +
                                 quoted_value(text));
        int v = static_cast<int>(*value);
        if (key == "lanes") {
            count.lanes = v;
            count.origin = {s.file, row.line};
        } else if (key == "shared") {
            count.shared = v;
        } else {
            count.storage_lanes = v;
        }
    }
}

void read_lanes(const Section& s, Timing& timing, std::map<std::string, long>& first_line) {
    // Column index -> lane group key.
    std::map<size_t, std::pair<std::string, char>> columns;
    for (size_t c = 2; c < s.header.size(); ++c)
        if (auto g = group_column(s.header[c])) columns[c] = *g;
    if (columns.empty())
        throw InputError(s.file, s.header_line, "", "the lanes header names no lane group (NBL, NBT, ... WBR)");
    std::map<std::string, std::map<size_t, LaneGroup>> groups;  // INTID -> column -> group
    for (const Row& row : s.rows) {
        const std::string& record = row.at(0);
        const std::string& intid = row.at(1);
        if (intid.empty()) throw InputError(s.file, row.line, "INTID", "a lanes row without an intersection id");
        first_line.emplace(intid, row.line);
        std::string key = to_lower(record);
        bool is_protected = key.rfind("phase", 0) == 0 && parse_integer(key.substr(5)).has_value();
        bool is_permitted = key.rfind("permphase", 0) == 0 && parse_integer(key.substr(9)).has_value();
        bool is_rtor = key == "allow rtor";
        if (key == "lanes" || key == "shared" || key == "storage" || key == "stlanes" || key == "idealflow") {
            Intersection& in = timing.intersections[intid];
            in.id = intid;
            read_lane_geometry(s, row, key, columns, in);
            continue;
        }
        if (!is_protected && !is_permitted && !is_rtor) continue;
        for (size_t c = 2; c < row.fields.size(); ++c) {
            const std::string& text = row.fields[c];
            if (text.empty()) continue;
            auto col = columns.find(c);
            if (col == columns.end()) {
                if (c < s.header.size() && (is_protected || is_permitted))
                    timing.warnings.push_back(s.file + ":" + std::to_string(row.line) + ": INTID " + intid +
                                              ": column '" + s.header[c] +
                                              "' is not a movement (NB/EB/SB/WB + L/T/R/U); its phase is left out");
                continue;
            }
            auto value = parse_integer(text);
            LaneGroup& group = groups[intid][c];
            group.approach = col->second.first;
            group.turn = col->second.second;
            if (is_rtor) {
                if (!value || (*value != 0 && *value != 1))
                    throw InputError(s.file, row.line, s.header[c],
                                     "Allow RTOR must be 0 or 1, not " + quoted_value(text));
                group.allow_rtor = *value == 1;
                continue;
            }
            if (!value || *value < 0 || *value > 40)
                throw InputError(s.file, row.line, s.header[c],
                                 record + " must be a phase number (1-40), not " + quoted_value(text));
            if (*value == 0) continue;  // Synchro writes 0 for "no phase" in some exports
            if (group.origin.line == 0) group.origin = {s.file, row.line};
            auto& list = is_protected ? group.protected_phases : group.permitted_phases;
            if (std::find(list.begin(), list.end(), *value) == list.end()) list.push_back(static_cast<int>(*value));
        }
    }
    for (auto& [intid, by_column] : groups) {
        Intersection& in = timing.intersections[intid];
        in.id = intid;
        for (auto& [c, group] : by_column) {
            if (group.turn == 'R') in.allow_rtor[group.name()] = group.allow_rtor;
            if (!group.protected_phases.empty() || !group.permitted_phases.empty()) in.lane_groups.push_back(group);
        }
    }
}

void read_phases(const Section& s, Timing& timing) {
    std::map<size_t, int> columns;
    for (size_t c = 2; c < s.header.size(); ++c)
        if (auto p = phase_column(s.header[c])) columns[c] = *p;
    if (columns.empty()) throw InputError(s.file, s.header_line, "", "the phases header names no phase (D1 ... D8)");
    // INTID -> phase -> timing; BRP decides whether a phase exists.
    std::map<std::string, std::map<int, PhaseTiming>> phases;
    std::map<std::string, std::map<int, const Row*>> brp_rows;
    for (const Row& row : s.rows) {
        std::string key = to_lower(row.at(0));
        const std::string& intid = row.at(1);
        if (intid.empty()) throw InputError(s.file, row.line, "INTID", "a phases row without an intersection id");
        for (auto [c, number_of_phase] : columns) {
            PhaseTiming& p = phases[intid][number_of_phase];
            p.number = number_of_phase;
            const std::string& text = row.at(c);
            if (key == "brp") {
                if (text.empty()) continue;
                auto brp = parse_integer(text);
                if (!brp || *brp < 111 || *brp > 999 || (*brp / 10) % 10 == 0 || *brp % 10 == 0)
                    throw InputError(
                        s.file, row.line, s.header[c],
                        "BRP must be three digits: barrier, ring, position (e.g. 112), not " + quoted_value(text));
                p.barrier = static_cast<int>(*brp / 100);
                p.ring = static_cast<int>((*brp / 10) % 10);
                p.position = static_cast<int>(*brp % 10);
                p.origin = {s.file, row.line};
            } else if (key == "mingreen") {
                p.min_green = number(s, row, c, "MinGreen");
            } else if (key == "maxgreen") {
                p.max_green = number(s, row, c, "MaxGreen");
            } else if (key == "vehext") {
                p.vehicle_extension = number(s, row, c, "VehExt");
            } else if (key == "yellow") {
                p.yellow = number(s, row, c, "Yellow");
            } else if (key == "allred") {
                p.all_red = number(s, row, c, "AllRed");
            } else if (key == "recall") {
                p.recall = code(s, row, c, "Recall");
            } else if (key == "walk") {
                p.walk = number(s, row, c, "Walk");
            } else if (key == "dontwalk") {
                p.dont_walk = number(s, row, c, "DontWalk");
            } else {
                continue;
            }
            bool negative = p.min_green < 0 || p.max_green < 0 || p.vehicle_extension < 0 || p.yellow < 0 ||
                            p.all_red < 0 || p.walk < 0 || p.dont_walk < 0;
            if (negative) throw InputError(s.file, row.line, s.header[c], row.at(0) + " must not be negative");
        }
    }
    for (auto& [intid, by_number] : phases) {
        Intersection& in = timing.intersections[intid];
        in.id = intid;
        for (auto& [n, p] : by_number)
            if (p.barrier > 0) in.phases[n] = p;
    }
}

void read_timeplans(const Section& s, Timing& timing) {
    for (const Row& row : s.rows) {
        std::string key = to_lower(row.at(0));
        const std::string& intid = row.at(1);
        if (intid.empty()) throw InputError(s.file, row.line, "INTID", "a timing plan row without an intersection id");
        Intersection& in = timing.intersections[intid];
        in.id = intid;
        TimingPlan& plan = in.plan;
        if (key == "cycle length") {
            plan.cycle = number(s, row, 2, "Cycle Length");
            if (plan.cycle <= 0) throw InputError(s.file, row.line, s.header[2], "Cycle Length must be positive");
            plan.origin = {s.file, row.line};
        } else if (key == "offset") {
            plan.offset = number(s, row, 2, "Offset");
        } else if (key == "control type") {
            plan.control_type = code(s, row, 2, "Control Type", 3);
        } else if (key == "referenced to") {
            plan.referenced_to = code(s, row, 2, "Referenced To");
        } else if (key == "reference phase") {
            // Two phases are written as one number, two digits for the second: 206 = 2 and 6.
            auto value = code(s, row, 2, "Reference Phase");
            plan.reference_phases.clear();
            if (value >= 100) {
                plan.reference_phases = {value / 100, value % 100};
            } else if (value > 0) {
                plan.reference_phases = {value};
            }
        }
    }
}

}  // namespace

const LaneGroup* Intersection::find_group(const std::string& approach, char turn) const {
    for (const auto& g : lane_groups)
        if (g.approach == approach && g.turn == turn) return &g;
    return nullptr;
}

std::vector<int> Intersection::used_phases() const {
    std::set<int> used;
    for (const auto& g : lane_groups) {
        used.insert(g.protected_phases.begin(), g.protected_phases.end());
        used.insert(g.permitted_phases.begin(), g.permitted_phases.end());
    }
    return {used.begin(), used.end()};
}

const Intersection* Timing::find(const std::string& id) const {
    auto it = intersections.find(id);
    return it == intersections.end() ? nullptr : &it->second;
}

namespace {

// The UTDF sections of `path`: one combined file, or a folder of the separate files (names as
// Synchro writes them, any case); each file read goes into timing.files.
std::map<std::string, Section> read_utdf_sections(const fs::path& path, Timing& timing) {
    std::map<std::string, Section> sections;
    if (!fs::is_directory(path)) {
        if (!fs::exists(path)) throw InputError(path.string(), "cannot open the signal timing file");
        read_sections(path, "", sections);
        timing.files.push_back(path);
        return sections;
    }
    for (const auto& entry : fs::directory_iterator(path)) {
        if (!entry.is_regular_file()) continue;
        std::string name = to_lower(entry.path().filename().string());
        std::string key;
        if (name == "lanes.csv")
            key = "lanes";
        else if (name == "phases.csv")
            key = "phases";
        else if (name == "timing.csv" || name == "timeplans.csv")
            key = "timeplans";
        if (key.empty()) continue;
        if (sections.count(key))
            throw InputError(entry.path().string(), "both Timing.csv and Timeplans.csv are present; keep one");
        read_sections(entry.path(), key, sections);
        timing.files.push_back(entry.path());
    }
    std::sort(timing.files.begin(), timing.files.end());
    return sections;
}

// Every phase a lane group of `in` names has a BRP and a MaxGreen, and no two share a BRP.
void check_phases(const Intersection& in) {
    std::map<std::tuple<int, int, int>, int> brp_seen;
    for (int n : in.used_phases()) {
        auto p = in.phases.find(n);
        for (const auto& g : in.lane_groups) {
            bool names = std::count(g.protected_phases.begin(), g.protected_phases.end(), n) ||
                         std::count(g.permitted_phases.begin(), g.permitted_phases.end(), n);
            if (!names) continue;
            if (p == in.phases.end())
                throw InputError(g.origin.file, g.origin.line, g.name(),
                                 "INTID " + in.id + ": phase " + std::to_string(n) + " has no BRP in [Phases]");
            if (p->second.max_green <= 0)
                throw InputError(p->second.origin.file, p->second.origin.line, "D" + std::to_string(n),
                                 "INTID " + in.id + ": phase " + std::to_string(n) + " serves " + g.name() +
                                     " but its MaxGreen is 0");
            break;
        }
        const PhaseTiming& t = p->second;
        auto key = std::make_tuple(t.barrier, t.ring, t.position);
        auto [seen, fresh] = brp_seen.emplace(key, n);
        if (!fresh)
            throw InputError(t.origin.file, t.origin.line, "D" + std::to_string(n),
                             "INTID " + in.id + ": phases " + std::to_string(seen->second) + " and " +
                                 std::to_string(n) + " have the same BRP");
    }
}

}  // namespace

Timing read_utdf(const fs::path& path) {
    Timing timing;
    std::map<std::string, Section> sections = read_utdf_sections(path, timing);
    std::string where = path.string();
    const Section& lanes = require(sections, "lanes", where, "[Lanes]");
    const Section& phases = require(sections, "phases", where, "[Phases]");
    const Section& plans = require(sections, "timeplans", where, "[Timeplans]");

    std::map<std::string, long> first_lane_line;
    read_lanes(lanes, timing, first_lane_line);
    read_phases(phases, timing);
    read_timeplans(plans, timing);

    // Every intersection the lanes describe needs phases and a cycle; a lane group that names
    // a phase without timing cannot be turned into a program.
    for (auto it = timing.intersections.begin(); it != timing.intersections.end();) {
        Intersection& in = it->second;
        auto lane_line = first_lane_line.find(in.id);
        if (lane_line == first_lane_line.end()) {
            timing.warnings.push_back(where + ": INTID " + in.id + " has timing but no [Lanes] rows; it is left out");
            it = timing.intersections.erase(it);
            continue;
        }
        if (in.lane_groups.empty())
            throw InputError(lanes.file, lane_line->second, "Phase1",
                             "INTID " + in.id + ": no lane group names a phase");
        if (in.phases.empty())
            throw InputError(phases.file, phases.header_line, "BRP",
                             "INTID " + in.id + " has no [Phases] rows with a BRP");
        if (in.plan.cycle <= 0)
            throw InputError(plans.file, plans.header_line, "Cycle Length", "INTID " + in.id + " has no Cycle Length");
        check_phases(in);
        ++it;
    }
    if (timing.intersections.empty()) throw InputError(where, "the timing file describes no intersection");
    return timing;
}

double Timing::ideal_flow() const {
    std::vector<double> flows;
    for (const auto& [id, in] : intersections)
        for (const auto& [column, count] : in.lane_counts)
            if (count.ideal_flow > 0) flows.push_back(count.ideal_flow);
    if (flows.empty()) return 0;
    std::sort(flows.begin(), flows.end());
    size_t n = flows.size();
    return n % 2 ? flows[n / 2] : (flows[n / 2 - 1] + flows[n / 2]) / 2;
}

}  // namespace crossroads::signals
