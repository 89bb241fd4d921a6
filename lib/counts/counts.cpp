#include "counts/counts.hpp"

#include "core/errors.hpp"
#include "core/quote.hpp"
#include "core/text.hpp"
#include "counts/fields.hpp"
#include "counts/grid.hpp"
#include "counts/limits.hpp"
#include "counts/readers.hpp"
#include "csv/reader.hpp"
#include "format/csv.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace crossroads::counts {
namespace fs = std::filesystem;

namespace {

enum Column {
    c_intersection,
    c_approach,
    c_movement,
    c_begin,
    c_end,
    c_count,
    c_date,
    c_name,
    c_class,
    c_lat,
    c_lon,
    c_columns
};

const std::vector<csv::ColumnSpec>& column_specs() {
    static const std::vector<csv::ColumnSpec> specs{
        {"intersection", {"intersection", "intersection_id", "site", "site_id"}},
        {"approach", {"approach"}},
        {"movement", {"movement"}},
        {"begin", {"begin", "interval_start", "start", "time"}},
        {"end", {"end", "interval_end"}},
        {"count", {"count", "volume", "vehicles"}},
        {"date", {"date"}},
        {"intersection_name", {"intersection_name"}},
        {"vehicle_class", {"vehicle_class", "class"}},
        {"lat", {"lat", "latitude"}},
        {"lon", {"lon", "lng", "longitude"}},
    };
    return specs;
}

std::vector<std::string> all_accepted_names() {
    std::vector<std::string> out;
    for (const auto& spec : column_specs()) out.insert(out.end(), spec.names.begin(), spec.names.end());
    return out;
}

const char* approach_help =
    "expected an approach bound: NB, SB, EB, WB, NE, NW, SE, SW, Northbound ... Southwestbound, or the leg it "
    "arrives on: From North ... From Southwest, North Leg ... Southwest Leg";
const char* movement_help =
    "expected a movement: L, T, R, U, Left, Thru, Through, Straight, Right, U-turn, UTurn or C (= T)";

std::vector<std::string> approach_spellings() {
    return {"NB",
            "SB",
            "EB",
            "WB",
            "NE",
            "NW",
            "SE",
            "SW",
            "Northbound",
            "Southbound",
            "Eastbound",
            "Westbound",
            "Northeastbound",
            "Northwestbound",
            "Southeastbound",
            "Southwestbound"};
}
std::vector<std::string> movement_spellings() {
    return {"L", "T", "R", "U", "Left", "Thru", "Through", "Straight", "Right", "U-turn", "UTurn"};
}

std::string with_hint(std::string message, const std::string& hint) {
    if (!hint.empty()) message += " (did you mean '" + hint + "'?)";
    return message;
}

// A count above kMaxHourlyFlow over its interval (`hours` long): refused at its row, for every
// layout, before it can size anything (vehicles, routes, memory).
double check_cap(const std::string& file, long line, const std::string& column, double value, const std::string& text,
                 double hours) {
    if (value > kMaxHourlyFlow * hours)
        throw InputError(file, line, column,
                         "count " + quoted_value(text) + " is impossible: more than " +
                             format::csv_number(kMaxHourlyFlow, 0) + " vehicles per hour (" +
                             format::csv_number(kMaxHourlyFlow * hours, 0) +
                             " in this interval) on one movement; the cap is documented in docs/formats.md");
    return value;
}

// `hours`: the interval's length, for the cap on the hourly flow (kMaxHourlyFlow). A count over
// it is refused here, at its row, before it can size anything (vehicles, routes, memory).
double parse_count(const std::string& file, long line, const std::string& column, const std::string& text,
                   double hours) {
    auto value = parse_double(text);
    if (!value)
        throw InputError(file, line, column,
                         "expected a non-negative integer number of vehicles, got " + quoted_value(text));
    return check_cap(file, line, column, checked_count(file, line, column, *value, text), text, hours);
}

// The shortest count interval read (s): a turning-movement count is binned by the minute at least.
constexpr double kShortestInterval = 60;

// A time cell: a time of day (HH:MM, HH:MM:SS, seconds, or with AM/PM) or a date and time, as
// spreadsheets and databases export them (parse_timestamp).
Timestamp parse_time(const std::string& file, long line, const std::string& column, const std::string& text) {
    if (auto value = parse_time_of_day(text)) return {*value, ""};
    if (auto stamp = parse_timestamp(text)) return *stamp;
    throw InputError(file, line, column,
                     "expected a time of day as HH:MM, HH:MM:SS, H:MM AM/PM or seconds (at most 24:00), or a date "
                     "and time such as 2024-05-14 16:00, got " +
                         quoted_value(text));
}

// A row's interval: its begin and end, an end at midnight (00:00, 12:00 AM, or the next day's
// 00:00) after a later begin read as 24:00, and the date the begin's timestamp gives (empty for a
// time of day).
struct RowTimes {
    double begin = 0, end = 0;
    std::string date;
};
RowTimes row_times(const std::string& file, long line, const std::pair<std::string, std::string>& columns,
                   const std::string& begin_text, const std::string& end_text) {
    Timestamp begin = parse_time(file, line, columns.first, begin_text);
    Timestamp end = parse_time(file, line, columns.second, end_text);
    if (end.seconds == 0 && begin.seconds > 0) end.seconds = 24 * 3600;
    return {begin.seconds, end.seconds, begin.date};
}

using Key = std::tuple<std::string, std::string, char, double, double>;  // site, approach, movement, begin, end
// What else tells two rows of one movement and interval apart: the vehicle class and the date
// (empty without their columns; several dates are an error of their own).
struct RowTag {
    std::string vehicle_class;
    std::string date;
};
// A row's identity for the duplicate check: site, label (movement or dropped label), begin, end,
// vehicle class (lower case), date.
using RowId = std::tuple<std::string, std::string, double, double, std::string, std::string>;

struct Accumulator {
    std::string file;
    const ReadOptions* options = nullptr;
    // Rows of one key and interval but different vehicle classes are summed: the demand needs
    // their total. The same key, interval and class twice is refused (check_unique).
    std::map<Key, CountRow> rows;
    std::map<RowId, long> first_line;
    // Every interval of each site with the first line it appears on, for the overlap and gap checks.
    std::map<std::string, std::map<Interval, long>> intervals;
    std::map<std::pair<std::string, std::string>, DroppedLabel> dropped;

    bool in_period(double begin, double end) const { return Period{options->begin, options->end}.holds(begin, end); }

    void add_interval(const std::string& site, double begin, double end, long line) {
        intervals[site].emplace(Interval{begin, end}, line);
    }

    // A row given twice would be counted twice: refused with both lines (docs/formats.md), not
    // summed, since nothing tells a copied row from a second count of the same vehicles.
    void check_unique(const std::string& site, const std::string& label, double begin, double end, const RowTag& tag,
                      long line, const std::string& column) {
        auto [it, inserted] =
            first_line.try_emplace(RowId{site, label, begin, end, to_lower(tag.vehicle_class), tag.date}, line);
        if (inserted) return;
        std::string what = "intersection " + quoted_value(site) + ": " + label + " " + format_time_of_day(begin) + "-" +
                           format_time_of_day(end) +
                           (tag.vehicle_class.empty() ? "" : " (class " + quoted_value(tag.vehicle_class) + ")");
        throw InputError(
            file, line, column,
            what +
                (it->second == line
                     ? " is counted twice on this row"
                     : " is counted twice, on lines " + std::to_string(it->second) + " and " + std::to_string(line)) +
                "; remove the duplicate row (rows that differ by vehicle class need a vehicle_class column)");
    }

    void add(const std::string& site, const std::string& approach, char movement, double begin, double end,
             double count, long line, const RowTag& tag, const std::string& column) {
        check_unique(site, approach + " " + std::string(1, movement), begin, end, tag, line, column);
        if (!in_period(begin, end)) return;
        auto [it, inserted] = rows.try_emplace(Key{site, approach, movement, begin, end});
        if (inserted) it->second = CountRow{site, approach, movement, begin, end, 0, line};
        it->second.count += count;
    }

    void drop(const std::string& site, const std::string& label, const std::string& column, double begin, double end,
              double count, long line, const char* why = nullptr) {
        if (!in_period(begin, end)) return;
        auto [it, inserted] = dropped.try_emplace({site, label});
        if (inserted) it->second = DroppedLabel{site, label, column, 0, line};
        if (inserted && why) it->second.why = why;
        it->second.vehicles += count;
    }

    // Why a row's vehicle class is not counted (a total of the others, or not motor vehicles),
    // or null. A class the user selected (ReadOptions::vehicle_class) is counted whatever it is.
    const char* class_not_counted(const RowTag& tag) const {
        if (tag.vehicle_class.empty() || options->vehicle_class) return nullptr;
        switch (class_kind(tag.vehicle_class)) {
            case ClassKind::total:
                return "a total of the other classes";
            case ClassKind::not_vehicles:
                return "not motor vehicles";
            case ClassKind::vehicles:
                return nullptr;
        }
        return nullptr;
    }
};

// Overlapping intervals of one site are an error: the same vehicles would be counted twice.
// Gaps are allowed (a camera outage) but reported.
void check_intervals(const Accumulator& acc, const std::string& begin_column, Table& table) {
    for (const auto& [site, intervals] : acc.intervals) {
        const std::pair<const Interval, long>* previous = nullptr;
        for (const auto& entry : intervals) {
            if (previous) {
                const Interval& a = previous->first;
                const Interval& b = entry.first;
                if (b.begin < a.end) {
                    long first = std::min(previous->second, entry.second);
                    long second = std::max(previous->second, entry.second);
                    throw InputError(acc.file, second, begin_column,
                                     "intersection '" + site + "': interval " + format_time_of_day(b.begin) + "-" +
                                         format_time_of_day(b.end) + " (line " + std::to_string(entry.second) +
                                         ") overlaps " + format_time_of_day(a.begin) + "-" + format_time_of_day(a.end) +
                                         " (line " + std::to_string(previous->second) +
                                         "); intervals of one site must not overlap (lines " + std::to_string(first) +
                                         " and " + std::to_string(second) + ")");
                }
                if (b.begin > a.end && acc.in_period(a.end, b.begin))
                    table.warnings.push_back("intersection '" + site + "': no counts from " +
                                             format_time_of_day(a.end) + " to " + format_time_of_day(b.begin) +
                                             " (gap before line " + std::to_string(entry.second) + ")");
            }
            previous = &entry;
        }
    }
}

// A movement above one lane's saturation flow: one warning per movement, at its busiest interval.
void warn_implausible(Table& table) {
    struct Worst {
        const CountRow* row = nullptr;
        double hourly = 0;
        size_t intervals = 0;
    };
    std::map<std::tuple<std::string, std::string, char>, Worst> worst;
    for (const auto& r : table.rows) {
        double hourly = r.count * 3600.0 / (r.end - r.begin);
        if (hourly <= kLaneSaturationFlow) continue;
        Worst& w = worst[{r.intersection, r.approach, r.movement}];
        ++w.intervals;
        if (hourly > w.hourly) w = {&r, hourly, w.intervals};
    }
    for (const auto& [key, w] : worst)
        table.warnings.push_back(
            "intersection " + quoted_value(w.row->intersection) + ": " + w.row->approach + " " +
            std::string(1, w.row->movement) + " counts " + format::csv_number(w.row->count, 0) + " vehicles in " +
            format_time_of_day(w.row->begin) + "-" + format_time_of_day(w.row->end) + " (line " +
            std::to_string(w.row->line) + "), " + format::csv_number(w.hourly, 0) +
            " per hour: more than one lane's saturation flow (" + format::csv_number(kLaneSaturationFlow, 0) +
            " veh/h)" +
            (w.intervals > 1 ? ", and so do " + std::to_string(w.intervals - 1) + " more of its intervals" : "") +
            "; plausible only if the movement has several lanes");
}

[[noreturn]] void missing_column(const csv::File& csv, const csv::HeaderColumns& map, Column column) {
    const csv::ColumnSpec& spec = column_specs()[column];
    std::vector<std::string> unknown;
    for (size_t i : map.unknown) unknown.push_back(csv.header()[i]);
    // Which unknown header is closest to one of this column's names?
    std::string hint;
    size_t best = SIZE_MAX;
    for (const auto& name : spec.names) {
        std::string candidate = closest_name(name, unknown);
        if (!candidate.empty() && edit_distance(name, candidate) < best) {
            best = edit_distance(name, candidate);
            hint = candidate;
        }
    }
    std::string accepted = join(spec.names, ", ");
    std::string message = "missing column '" + std::string(spec.canonical) + "' (accepted names: " + accepted + ")";
    if (!hint.empty())
        message += "; the header has '" + hint + "': did you mean '" + closest_name(hint, spec.names) + "'?";
    else {
        std::string header = join(csv.header(), ",");  // cut: a binary "header" can be a whole file
        message += "; the header is: " + (header.size() <= 200 ? header : quoted_value(header, 200));
    }
    throw InputError(csv.file(), csv.header_line(), spec.canonical, message);
}

const std::string& field(const std::vector<std::string>& fields, const csv::HeaderColumns& map, Column column) {
    static const std::string empty;
    int i = map.index[column];
    return i >= 0 && static_cast<size_t>(i) < fields.size() ? fields[static_cast<size_t>(i)] : empty;
}

}  // namespace

double checked_count(const std::string& file, long line, const std::string& column, double value,
                     const std::string& text) {
    if (value < 0)
        throw InputError(
            file, line, column,
            "negative count " + format::csv_number(value, 0) + "; expected a non-negative integer number of vehicles");
    if (!std::isfinite(value) || std::floor(value) != value)
        throw InputError(file, line, column, "expected a whole number of vehicles, got " + quoted_value(text));
    return value;
}

std::optional<std::string> parse_approach(const std::string& text) {
    std::string t = to_lower(trim(text));
    t.erase(std::remove_if(t.begin(), t.end(), [](char c) { return c == ' ' || c == '-' || c == '_'; }), t.end());
    static const std::vector<std::pair<std::string, std::vector<std::string>>> table{
        {"NB", {"nb", "northbound"}},
        {"SB", {"sb", "southbound"}},
        {"EB", {"eb", "eastbound"}},
        {"WB", {"wb", "westbound"}},
        {"NE", {"ne", "neb", "northeastbound"}},
        {"NW", {"nw", "nwb", "northwestbound"}},
        {"SE", {"se", "seb", "southeastbound"}},
        {"SW", {"sw", "swb", "southwestbound"}},
    };
    for (const auto& [canonical, spellings] : table)
        for (const auto& s : spellings)
            if (t == s) return canonical;
    // Named by the leg it arrives on: "From North", "North Leg" (N leg) travel south. ("North
    // Approach" is not read: it is written for both.)
    static const std::vector<std::pair<std::string, std::vector<std::string>>> legs{
        {"SB", {"n", "north"}},      {"NB", {"s", "south"}},      {"WB", {"e", "east"}},
        {"EB", {"w", "west"}},       {"SW", {"ne", "northeast"}}, {"SE", {"nw", "northwest"}},
        {"NW", {"se", "southeast"}}, {"NE", {"sw", "southwest"}},
    };
    for (const auto& [canonical, sides] : legs)
        for (const auto& side : sides)
            if (t == "from" + side || t == side + "leg") return canonical;
    return std::nullopt;
}

std::optional<char> parse_movement(const std::string& text) {
    std::string t = to_lower(trim(text));
    t.erase(std::remove_if(t.begin(), t.end(), [](char c) { return c == ' ' || c == '-' || c == '_'; }), t.end());
    if (t == "l" || t == "left") return 'L';
    if (t == "t" || t == "thru" || t == "through" || t == "straight" || t == "c") return 'T';
    if (t == "r" || t == "right") return 'R';
    if (t == "u" || t == "uturn") return 'U';
    return std::nullopt;
}

bool is_non_movement_label(const std::string& text) {
    std::string t = to_lower(trim(text));
    return t == "unassigned" || t == "unknown" || t == "unclassified" || t == "other" || t == "total" || t == "all";
}

// No approach and turn spelling is longer ("Southwestbound U-turn"): a longer header is no label,
// and trying every split of a 1 MB one would take hours.
constexpr size_t kLongestLabel = 40;

std::optional<std::pair<std::string, char>> parse_wide_label(const std::string& text) {
    std::string t = trim(text);
    if (t.size() > kLongestLabel) return std::nullopt;
    for (size_t k = 1; k < t.size(); ++k) {
        auto approach = parse_approach(t.substr(0, k));
        if (!approach) continue;
        auto movement = parse_movement(t.substr(k));
        if (movement) return std::make_pair(*approach, *movement);
    }
    return std::nullopt;
}

namespace {

// A wide column that is not a movement: a known non-movement label in front of or instead of
// a turn ("UnassignedT", "NBTotal", "Total").
bool is_non_movement_column(const std::string& text) {
    std::string t = trim(text);
    if (t.size() > kLongestLabel) return false;
    if (is_non_movement_label(t)) return true;
    for (size_t k = 1; k < t.size(); ++k) {
        std::string head = trim(t.substr(0, k)), tail = t.substr(k);
        while (!tail.empty() && (tail[0] == ' ' || tail[0] == '_' || tail[0] == '-')) tail.erase(0, 1);
        if (is_non_movement_label(head) && (parse_movement(tail) || is_non_movement_label(tail))) return true;
        if (parse_approach(head) && is_non_movement_label(tail)) return true;
    }
    return false;
}

// One count under its labels as written: added, dropped with a warning (a label that names no
// movement) or refused, the same for the long CSV form and every vendor layout.
struct Labelled {
    const std::string& site;
    const std::string& approach;
    const std::string& movement;
    double begin, end, count;
    long line;
    RowTag tag;
};

// Every row, dropped or added, goes through the duplicate check (Accumulator::check_unique).
void add_labelled(Accumulator& acc, const Labelled& r, const std::string& approach_column,
                  const std::string& movement_column, const std::string& count_column) {
    if (const char* why = acc.class_not_counted(r.tag)) {
        const std::string label = "class " + r.tag.vehicle_class;
        acc.check_unique(r.site, r.approach + " " + r.movement, r.begin, r.end, r.tag, r.line, count_column);
        return acc.drop(r.site, label, "vehicle_class", r.begin, r.end, r.count, r.line, why);
    }
    auto approach = parse_approach(r.approach);
    if (!approach) {
        if (is_non_movement_label(r.approach)) {
            acc.check_unique(r.site, r.approach + " " + r.movement, r.begin, r.end, r.tag, r.line, approach_column);
            return acc.drop(r.site, r.approach, approach_column, r.begin, r.end, r.count, r.line);
        }
        throw InputError(acc.file, r.line, approach_column,
                         with_hint("unknown approach " + quoted_value(r.approach) + "; " + approach_help,
                                   closest_name(r.approach, approach_spellings())));
    }
    auto movement = parse_movement(r.movement);
    if (!movement) {
        if (is_non_movement_label(r.movement)) {
            acc.check_unique(r.site, *approach + " " + r.movement, r.begin, r.end, r.tag, r.line, movement_column);
            return acc.drop(r.site, *approach + " " + r.movement, movement_column, r.begin, r.end, r.count, r.line);
        }
        throw InputError(acc.file, r.line, movement_column,
                         with_hint("unknown movement " + quoted_value(r.movement) + "; " + movement_help,
                                   closest_name(r.movement, movement_spellings())));
    }
    acc.add(r.site, *approach, *movement, r.begin, r.end, r.count, r.line, r.tag, count_column);
}

// What every layout checks once all rows are in: one date, a class that was found, intervals that
// do not overlap, something left in the period; then the merged rows, sorted, and the warnings.
struct Finish {
    const std::set<std::string>& dates;
    std::string date_column;
    bool class_seen;
    std::string class_column;
    std::string begin_column;
    long header_line;
};

void finish_table(const Accumulator& acc, const Finish& f, const ReadOptions& options, Table& table) {
    const std::string& file = acc.file;
    const std::vector<std::string> list(f.dates.begin(), f.dates.end());
    if (options.date && list.empty()) {
        table.warnings.push_back(file + ": the file gives no dates, so --date " + *options.date +
                                 " does not apply to it; all its rows are read");
    } else if (options.date && !f.dates.count(*options.date)) {
        throw InputError(file, f.header_line, f.date_column,
                         "no row has the date '" + *options.date + "' (the file has " + join(list, ", ") + ")");
    } else if (!options.date && list.size() > 1) {
        throw InputError(file, f.header_line, f.date_column,
                         "the counts cover " + std::to_string(list.size()) + " dates (" + join(list, ", ") +
                             "); select one day with --date, as written in the file");
    }
    if (options.vehicle_class && !f.class_seen)
        throw InputError(file, f.header_line, f.class_column,
                         "no row has vehicle_class '" + *options.vehicle_class + "'");
    if (acc.intervals.empty()) throw InputError(file, f.header_line, "", "the file has a header but no counts");

    check_intervals(acc, f.begin_column, table);

    for (auto& [key, row] : acc.rows) table.rows.push_back(row);
    std::sort(table.rows.begin(), table.rows.end(), [](const CountRow& a, const CountRow& b) {
        return std::tie(a.intersection, a.begin, a.end, a.approach, a.movement) <
               std::tie(b.intersection, b.begin, b.end, b.approach, b.movement);
    });
    SiteIntervals kept;
    for (const auto& [site, intervals] : acc.intervals)
        for (const auto& [interval, line] : intervals)
            if (acc.in_period(interval.begin, interval.end)) kept[site].emplace(interval, line);
    table.rows = to_common_grid(std::move(table.rows), kept, file, f.begin_column, table.warnings);
    warn_implausible(table);
    for (auto& [key, d] : acc.dropped) {
        table.warnings.push_back("intersection '" + d.intersection + "': dropped " + format::csv_number(d.vehicles, 0) +
                                 " vehicles counted under '" + d.label + "' (column '" + d.column + "', from line " +
                                 std::to_string(d.first_line) + "): " + d.why);
        table.dropped.push_back(d);
    }
    if (table.rows.empty()) {
        std::string period =
            format_time_of_day(options.begin.value_or(0)) + "-" + format_time_of_day(options.end.value_or(86400));
        throw InputError(file, 0, "",
                         (options.begin || options.end) ? "no counted movement inside the period " + period
                                                        : "no counted movement (every row was dropped)");
    }
    if (options.begin || options.end) {
        // Intervals that straddle the period's bounds are left out, not cut: say so.
        for (const auto& [site, intervals] : acc.intervals)
            for (const auto& [interval, line] : intervals) {
                bool inside = acc.in_period(interval.begin, interval.end);
                bool touches = interval.end > options.begin.value_or(0) && interval.begin < options.end.value_or(86400);
                if (!inside && touches)
                    table.warnings.push_back("intersection '" + site + "': interval " +
                                             format_time_of_day(interval.begin) + "-" +
                                             format_time_of_day(interval.end) + " (line " + std::to_string(line) +
                                             ") straddles the selected period and is left out");
            }
    }
}

// Wide form: every unknown column must be a movement (NBL ...) or a label that names none.
struct WideColumn {
    size_t index;
    std::optional<std::pair<std::string, char>> movement;  // nothing: dropped with a warning
};

// The header checked: the form (long or wide: table.wide), the required columns, the wide
// form's movement columns (returned); unknown columns are an error in the wide form, a warning
// in the long one.
std::vector<WideColumn> check_header(const csv::File& csv, const csv::HeaderColumns& map, const ReadOptions& options,
                                     Table& table) {
    const std::string& file = csv.file();
    table.wide = !map.has(c_approach) && !map.has(c_movement);
    std::vector<WideColumn> wide_columns;
    if (table.wide) {
        for (size_t i : map.unknown) {
            const std::string& name = csv.header()[i];
            if (auto m = parse_wide_label(name))
                wide_columns.push_back({i, m});
            else if (is_non_movement_column(name))
                wide_columns.push_back({i, std::nullopt});
        }
        if (std::none_of(wide_columns.begin(), wide_columns.end(), [](const WideColumn& w) { return w.movement; }))
            missing_column(csv, map, c_approach);  // neither long nor wide: say what the long form needs
    }
    std::vector<Column> required{c_intersection, c_begin, c_end};
    if (!table.wide) required.insert(required.end(), {c_approach, c_movement, c_count});
    for (Column c : required)
        if (!map.has(c)) missing_column(csv, map, c);
    for (size_t i : map.unknown) {
        const std::string& name = csv.header()[i];
        bool used =
            std::any_of(wide_columns.begin(), wide_columns.end(), [&](const WideColumn& w) { return w.index == i; });
        if (used) continue;
        if (table.wide)
            throw InputError(file, csv.header_line(), name,
                             with_hint("not a movement column; expected an approach and a turn such as NBL, "
                                       "EBT, Westbound Right, or a known column (" +
                                           join(all_accepted_names(), ", ") + ")",
                                       closest_name(name, all_accepted_names())));
        table.warnings.push_back(file + ": column '" + name + "' is not a counts column; ignored");
    }
    if (options.vehicle_class && !map.has(c_class))
        throw InputError(file, csv.header_line(), "vehicle_class",
                         "a vehicle class filter ('" + *options.vehicle_class +
                             "') was given but the file has no vehicle_class column");
    return wide_columns;
}

// A row with as many fields as the header (a short row names the first column it lacks).
void check_row_width(const csv::File& csv, const std::vector<std::string>& fields) {
    const size_t n = csv.header().size();
    if (fields.size() < n)
        throw InputError(csv.file(), csv.line(), csv.header()[fields.size()],
                         "the row has " + std::to_string(fields.size()) + " fields, the header " + std::to_string(n));
    if (fields.size() > n)
        throw InputError(csv.file(), csv.line(), "",
                         "the row has " + std::to_string(fields.size()) + " fields, the header only " +
                             std::to_string(n) + " (an unquoted comma?)");
}

// The row's lat/lon into table.positions: both columns or neither, one place per site.
void read_position(const csv::File& csv, const csv::HeaderColumns& map, const std::vector<std::string>& fields,
                   const std::string& site, Table& table) {
    if (!map.has(c_lat) && !map.has(c_lon)) return;
    const std::string& file = csv.file();
    auto header_name = [&](Column c) { return csv.header()[static_cast<size_t>(map.index[c])]; };
    if (!map.has(c_lat) || !map.has(c_lon))
        throw InputError(file, csv.header_line(), map.has(c_lat) ? "lon" : "lat",
                         "positions need both a lat and a lon column");
    double lat = parse_degrees(file, csv.line(), header_name(c_lat), field(fields, map, c_lat), 90);
    double lon = parse_degrees(file, csv.line(), header_name(c_lon), field(fields, map, c_lon), 180);
    auto [it, inserted] = table.positions.emplace(site, std::make_pair(lat, lon));
    // One site, one place: 1e-4 degrees is about 10 m.
    if (!inserted && (std::fabs(it->second.first - lat) > 1e-4 || std::fabs(it->second.second - lon) > 1e-4))
        throw InputError(file, csv.line(), header_name(c_lat),
                         "intersection '" + site + "' is at another position than on its first row");
}

// The counts of one row: its one count (long form) or one per movement column (wide form).
void add_row_counts(const csv::File& csv, const csv::HeaderColumns& map, const std::vector<WideColumn>& wide_columns,
                    const std::vector<std::string>& fields, const Labelled& row, double hours, bool wide,
                    Accumulator& acc) {
    const std::string& file = csv.file();
    const long line = csv.line();
    auto header_name = [&](Column c) { return csv.header()[static_cast<size_t>(map.index[c])]; };
    if (!wide) {
        Labelled counted = row;
        counted.count = parse_count(file, line, header_name(c_count), field(fields, map, c_count), hours);
        add_labelled(acc, counted, header_name(c_approach), header_name(c_movement), header_name(c_count));
        return;
    }
    for (const WideColumn& w : wide_columns) {
        const std::string& text = fields[w.index];
        // Vendors leave cells blank where a movement does not exist (a one-way ramp): no row,
        // rather than a counted zero.
        if (text.empty()) continue;
        const std::string& column = csv.header()[w.index];
        double count = parse_count(file, line, column, text, hours);
        if (const char* why = acc.class_not_counted(row.tag)) {
            acc.check_unique(row.site, column, row.begin, row.end, row.tag, line, column);
            acc.drop(row.site, "class " + row.tag.vehicle_class, header_name(c_class), row.begin, row.end, count, line,
                     why);
        } else if (w.movement) {
            acc.add(row.site, w.movement->first, w.movement->second, row.begin, row.end, count, line, row.tag, column);
        } else {
            acc.check_unique(row.site, column, row.begin, row.end, row.tag, line, column);
            acc.drop(row.site, column, column, row.begin, row.end, count, line);
        }
    }
}

}  // namespace

Table read_csv_counts(const fs::path& path, const ReadOptions& options) {
    csv::File csv(path);
    const std::string& file = csv.file();
    // A spreadsheet saved with another separator (';' where the comma is the decimal mark, tabs)
    // reads as one column: said as such, not as the columns it lacks.
    for (const auto& [separator, name] : {std::pair<char, const char*>{';', "';'"}, {'\t', "tabs"}})
        if (csv.header().size() == 1 && csv.header()[0].find(separator) != std::string::npos)
            throw InputError(file, csv.header_line(), "",
                             std::string("the fields are separated by ") + name + "; expected a comma-separated file");
    csv::HeaderColumns map = csv::match_header(csv, column_specs());
    Table table;
    table.source = file;
    const std::vector<WideColumn> wide_columns = check_header(csv, map, options, table);

    auto header_name = [&](Column c) { return csv.header()[static_cast<size_t>(map.index[c])]; };
    Accumulator acc;
    acc.file = file;
    acc.options = &options;
    std::set<std::string> dates;
    bool class_seen = false;
    std::vector<std::string> fields;
    while (csv.next(fields)) {
        long line = csv.line();
        check_row_width(csv, fields);
        if (map.has(c_date)) {
            const std::string& date = field(fields, map, c_date);
            dates.insert(date);
            if (options.date && date != *options.date) continue;
        }
        if (options.vehicle_class) {
            if (!iequals(field(fields, map, c_class), *options.vehicle_class)) continue;
            class_seen = true;
        }
        std::string site = field(fields, map, c_intersection);
        if (site.empty()) throw InputError(file, line, header_name(c_intersection), "empty intersection id");
        const RowTimes times = row_times(file, line, {header_name(c_begin), header_name(c_end)},
                                         field(fields, map, c_begin), field(fields, map, c_end));
        const double begin = times.begin, end = times.end;
        // Without a date column, the date of a timestamp is the row's (several days need --date).
        const std::string date = map.has(c_date) ? field(fields, map, c_date) : times.date;
        if (!map.has(c_date) && !date.empty()) {
            dates.insert(date);
            if (options.date && date != *options.date) continue;
        }
        if (end <= begin)
            throw InputError(file, line, header_name(c_end),
                             "the interval ends at " + field(fields, map, c_end) + ", not after its begin " +
                                 field(fields, map, c_begin) + " (write 24:00 for midnight)");
        // Times without a colon are seconds: "0700,0715" (HHMM) would be a 15-second interval.
        if (end - begin < kShortestInterval)
            throw InputError(file, line, header_name(c_begin),
                             "the interval " + field(fields, map, c_begin) + "-" + field(fields, map, c_end) + " is " +
                                 format_fixed(end - begin, 0) +
                                 " s long; counts come in minutes (times without a colon are seconds: write "
                                 "07:00, not 0700)");
        acc.add_interval(site, begin, end, line);
        const RowTag tag{field(fields, map, c_class), date};
        if (map.has(c_name) && !field(fields, map, c_name).empty())
            table.names.emplace(site, field(fields, map, c_name));
        read_position(csv, map, fields, site, table);
        const std::string none;
        const Labelled row{site,
                           table.wide ? none : field(fields, map, c_approach),
                           table.wide ? none : field(fields, map, c_movement),
                           begin,
                           end,
                           0,
                           line,
                           tag};
        add_row_counts(csv, map, wide_columns, fields, row, (end - begin) / 3600.0, table.wide, acc);
    }
    finish_table(acc,
                 {dates, map.has(c_date) ? header_name(c_date) : header_name(c_begin), class_seen,
                  map.has(c_class) ? header_name(c_class) : "vehicle_class", header_name(c_begin), csv.header_line()},
                 options, table);
    table.files.push_back({file, table.wide ? layout_wide : layout_long});
    return table;
}

Table tabulate(const std::string& file, const std::string& layout, const VendorTable& vendor,
               const ReadOptions& options) {
    const std::vector<SourceRow>& rows = vendor.rows;
    Table table;
    table.warnings = vendor.notes;
    table.source = file;
    table.files.push_back({file, layout});
    Accumulator acc;
    acc.file = file;
    acc.options = &options;
    std::set<std::string> dates;
    bool has_classes =
        std::any_of(rows.begin(), rows.end(), [](const SourceRow& r) { return !r.vehicle_class.empty(); });
    if (options.vehicle_class && !has_classes)
        throw InputError(
            file, 0, "vehicle_class",
            "a vehicle class filter ('" + *options.vehicle_class + "') was given but the file has no vehicle classes");
    bool class_seen = false;
    for (const SourceRow& r : rows) {
        if (!r.date.empty()) dates.insert(r.date);
        if (options.date && r.date != *options.date) continue;
        if (options.vehicle_class) {
            if (!iequals(r.vehicle_class, *options.vehicle_class)) continue;
            class_seen = true;
        }
        acc.add_interval(r.site, r.begin, r.end, r.line);
        if (!r.name.empty()) table.names.emplace(r.site, r.name);
        check_cap(file, r.line, r.column, r.count, format::csv_number(r.count, 0), (r.end - r.begin) / 3600.0);
        add_labelled(acc, {r.site, r.approach, r.movement, r.begin, r.end, r.count, r.line, {r.vehicle_class, r.date}},
                     r.column, r.column, r.column);
    }
    finish_table(acc, {dates, "date", class_seen, "vehicle_class", "start time", 0}, options, table);
    return table;
}

const std::string& Table::file_of(const std::string& intersection) const {
    auto it = site_files.find(intersection);
    return it == site_files.end() ? source : it->second;
}

std::vector<std::string> Table::intersections() const {
    std::set<std::string> ids;
    for (const auto& r : rows) ids.insert(r.intersection);
    return {ids.begin(), ids.end()};
}

std::vector<Interval> Table::intervals() const {
    std::set<Interval> set;
    for (const auto& r : rows) set.insert({r.begin, r.end});
    return {set.begin(), set.end()};
}

double Table::total(const std::string& intersection) const {
    double sum = 0;
    for (const auto& r : rows)
        if (r.intersection == intersection) sum += r.count;
    return sum;
}

Table select_period(const Table& table, const Period& period) {
    Table out = table;
    out.rows.clear();
    for (const auto& r : table.rows)
        if (period.holds(r.begin, r.end)) out.rows.push_back(r);
    return out;
}

std::string to_long_csv(const Table& table) {
    format::CsvWriter out({"intersection", "approach", "movement", "begin", "end", "count"});
    for (const auto& r : table.rows)
        out.row({r.intersection, r.approach, std::string(1, r.movement), format_time_of_day(r.begin),
                 format_time_of_day(r.end), format::csv_number(r.count, 3)});
    return out.str();
}

double geh(double simulated_hourly, double observed_hourly) {
    double sum = simulated_hourly + observed_hourly;
    if (sum <= 0) return 0;
    double d = simulated_hourly - observed_hourly;
    return std::sqrt(2.0 * d * d / sum);
}

}  // namespace crossroads::counts
