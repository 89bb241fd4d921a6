// Miovision's TMC CSV export (docs/formats.md, "Vendor files"): "Key,Value" lines about the study
// (Study Name, Site Code, Location, Start Date, ...), then the table's header rows, each label
// spanning the columns up to the next one: the approaches ("Southbound"), the movements ("Right",
// "Thru", "Left", "U-Turn", "Peds", "App. Total") and, when the export is per class, the vehicle
// classes ("Lights", "Buses", "Articulated Trucks", ...). The last header row starts with
// "Start Time"; one row per interval follows, its start time first ("07:00", "7:00 AM" or with its
// date), up to a total row. Totals are sums and never read; pedestrians and bicycles are not
// vehicles and are left out with a note. A blank cell is no count, as in the wide form.
#include "counts/readers.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"
#include "counts/fields.hpp"
#include "csv/reader.hpp"

#include <cmath>
#include <map>
#include <optional>

namespace crossroads::counts {
namespace fs = std::filesystem;

namespace {

struct Line {
    long number;
    std::vector<std::string> fields;
};

std::vector<Line> read_lines(const fs::path& path, size_t limit) {
    csv::File csv(path);
    std::vector<Line> out{{csv.header_line(), csv.header()}};
    std::vector<std::string> fields;
    while (out.size() < limit && csv.next(fields)) out.push_back({csv.line(), fields});
    return out;
}

bool is_start_time(const Line& l) {
    return !l.fields.empty() && iequals(trim(l.fields[0]), "start time");
}

// The header: the line whose first field is "Start Time", with an approach row above it.
std::optional<size_t> header_end(const std::vector<Line>& lines) {
    for (size_t i = 1; i < lines.size(); ++i) {
        if (!is_start_time(lines[i])) continue;
        for (size_t up = 1; up <= 2 && up <= i; ++up)
            for (const std::string& f : lines[i - up].fields)
                if (parse_approach(f)) return i;
    }
    return std::nullopt;
}

// Each column's label in a spanning header row: the last label at or left of it.
std::vector<std::string> carried(const std::vector<std::string>& fields, size_t width) {
    std::vector<std::string> out(width);
    std::string current;
    for (size_t c = 1; c < width; ++c) {
        if (c < fields.size() && !trim(fields[c]).empty()) current = trim(fields[c]);
        out[c] = current;
    }
    return out;
}

bool contains(const std::string& text, const std::string& part) {
    return to_lower(text).find(part) != std::string::npos;
}

bool not_a_vehicle(const std::string& movement, const std::string& vehicle_class) {
    return iequals(movement, "peds") || iequals(movement, "ped") || contains(movement, "pedestrian") ||
           class_kind(vehicle_class) == ClassKind::not_vehicles;
}

struct Column {
    size_t index;
    std::string approach, movement, vehicle_class, label;
};

std::vector<Column> columns_of(const std::string& file, const std::vector<Line>& lines, size_t header,
                               std::vector<std::string>& notes) {
    size_t width = lines[header].fields.size();
    // Three header rows (approach, movement, class) when the one above "Start Time" holds movements.
    bool classes = header >= 2 && [&] {
        for (const std::string& f : lines[header - 1].fields)
            if (parse_movement(f)) return true;
        return false;
    }();
    std::vector<std::string> approaches = carried(lines[header - (classes ? 2 : 1)].fields, width);
    std::vector<std::string> movements = classes ? carried(lines[header - 1].fields, width) : lines[header].fields;
    std::vector<Column> out;
    bool totals = false, others = false;
    for (size_t c = 1; c < width; ++c) {
        Column col{c, approaches[c], trim(movements[c]), classes ? trim(lines[header].fields[c]) : "", ""};
        col.label = join({col.approach, col.movement, col.vehicle_class}, " ");
        if (col.approach.empty() && col.movement.empty()) continue;
        if (contains(col.label, "total"))
            totals = true;
        else if (not_a_vehicle(col.movement, col.vehicle_class))
            others = true;
        else
            out.push_back(col);
    }
    if (totals) notes.push_back(file + ": total columns are sums of the others and not read");
    if (others) notes.push_back(file + ": pedestrian and bicycle columns are not vehicles and are left out");
    return out;
}

std::map<std::string, std::string> study_fields(const std::vector<Line>& lines, size_t header) {
    std::map<std::string, std::string> out;
    for (size_t i = 0; i < header; ++i)
        if (lines[i].fields.size() >= 2 && !trim(lines[i].fields[0]).empty())
            out.emplace(to_lower(trim(lines[i].fields[0])), trim(lines[i].fields[1]));
    return out;
}

}  // namespace

bool is_miovision_tmc(const fs::path& path) {
    return header_end(read_lines(path, 60)).has_value();
}

VendorTable miovision_rows(const fs::path& path) {
    const std::string file = path.string();
    std::vector<Line> lines = read_lines(path, SIZE_MAX);
    size_t header = *header_end(lines);
    auto study = study_fields(lines, header);
    auto field = [&](const char* key) { return study.count(key) ? study[key] : std::string(); };
    std::string name = !field("location").empty() ? field("location") : field("study name");
    std::string site = !field("site code").empty() ? field("site code") : name;
    if (site.empty())
        throw InputError(file, lines[header].number, "Site Code",
                         "no Site Code, Location or Study Name line above the table: the site's id is missing");
    VendorTable out;
    std::vector<Column> columns = columns_of(file, lines, header, out.notes);

    // The table's rows: those whose start time continues the ones before by the same step. A row
    // that is no time (an hourly subtotal, a blank row) is passed over, so the hours after it are
    // read too; after such a row a time that does not continue (a peak-hour table below) ends the
    // table. Right after a time it is taken, and interval_from_starts says what is wrong with it
    // (a day past midnight).
    std::vector<double> starts;
    std::vector<long> numbers;
    std::vector<std::string> dates;
    std::vector<size_t> table_rows;
    bool passed_over = false;
    for (size_t i = header + 1; i < lines.size(); ++i) {
        auto start = lines[i].fields.empty() ? std::nullopt : parse_timestamp(lines[i].fields[0]);
        if (!start) {
            passed_over = true;
            continue;
        }
        if (!starts.empty() && passed_over) {
            const bool later = start->seconds > starts.back();
            const bool in_step =
                starts.size() < 2 || std::fabs(start->seconds - 2 * starts.back() + starts[starts.size() - 2]) < 0.5;
            if (!later || !in_step) break;
        }
        starts.push_back(start->seconds);
        numbers.push_back(lines[i].number);
        dates.push_back(start->date.empty() ? field("start date") : start->date);
        table_rows.push_back(i);
        passed_over = false;
    }
    double step = interval_from_starts(file, lines[header].fields[0], starts, numbers);
    for (size_t r = 0; r < table_rows.size(); ++r) {
        const size_t i = table_rows[r];
        const Line& l = lines[i];
        if (l.fields.size() > lines[header].fields.size())
            throw InputError(file, l.number, "", "the row has more fields than the header (an unquoted comma?)");
        for (const Column& c : columns) {
            if (c.index >= l.fields.size() || trim(l.fields[c.index]).empty()) continue;
            const std::string text = trim(l.fields[c.index]);
            auto value = parse_double(text);
            if (!value)
                throw InputError(file, l.number, c.label,
                                 "expected a non-negative integer number of vehicles, got '" + text + "'");
            double count = checked_count(file, l.number, c.label, *value, text);
            double begin = starts[r];
            out.rows.push_back({site, name, dates[r], c.approach, c.movement, c.vehicle_class, begin, begin + step,
                                count, l.number, c.label});
        }
    }
    return out;
}

}  // namespace crossroads::counts
