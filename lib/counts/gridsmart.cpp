// GRIDSMART "Turning Movement Counts" workbook (docs/formats.md, "Vendor files"): a worksheet with
// an "Intersection" and a "Date" label, a daily summary, then the interval table: one row of
// approach names (each spanning its movement columns), one row of movement letters (R T L U), and
// one row per interval with its start time in the first column, up to a "Total" row. A blank
// count cell is a counted zero (GRIDSMART leaves zeros blank); the summary and total rows are sums
// and never read. The site id comes from the Intersection cell: GRIDSMART processors are named
// "<id>) <name>" by their operators (e.g. "0412) Shallowford Rd & Amin Dr"), and a name without
// that prefix is the id itself.
#include "counts/readers.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"
#include "format/csv.hpp"

#include <cmath>
#include <ctime>
#include <optional>

namespace crossroads::counts {

namespace {

// Limits on what a few cells can make: 64 movement columns, and a week of 1-minute intervals.
constexpr size_t max_movement_columns = 64;
constexpr size_t max_intervals = 7 * 24 * 60;

// Where the interval table of a sheet is.
struct Layout {
    const Sheet* sheet = nullptr;
    int approach_row = -1;  // the movement row is the next one, the first interval the one after
    int time_column = -1;
};

struct MovementColumn {
    int column;
    std::string approach;
    std::string movement;
};

bool is_approach_label(const std::string& text) {
    return parse_approach(text) || iequals(trim(text), "unassigned");
}

// The first text to the right of a label cell ("Intersection" -> its name).
std::optional<std::string> labelled_value(const Sheet& sheet, const std::string& label) {
    for (const auto& [at, cell] : sheet.cells) {
        if (!cell.is_text || !iequals(trim(cell.text), label)) continue;
        for (auto it = sheet.cells.upper_bound(at); it != sheet.cells.end() && it->first.first == at.first; ++it)
            if (it->second.is_text ? !trim(it->second.text).empty() : true)
                return it->second.is_text ? trim(it->second.text) : format::csv_number(it->second.number, 0);
    }
    return std::nullopt;
}

// A start time: text "HH:MM", or a number formatted as a time (a fraction of a day).
std::optional<double> start_time(const Cell* cell) {
    if (!cell) return std::nullopt;
    // Text with a colon only: a bare number in a text cell is no time.
    if (cell->is_text)
        return cell->text.find(':') != std::string::npos ? parse_time_of_day(trim(cell->text)) : std::nullopt;
    if (cell->number >= 0 && cell->number < 1) return std::round(cell->number * 86400);
    return std::nullopt;
}

// An approach row with at least two approaches, a movement row under it, an interval under that.
std::optional<Layout> find_layout(const Sheet& sheet) {
    std::map<int, int> approaches_per_row;
    for (const auto& [at, cell] : sheet.cells)
        if (cell.is_text && is_approach_label(cell.text)) ++approaches_per_row[at.first];
    for (const auto& [row, n] : approaches_per_row) {
        if (n < 2) continue;
        int movements = 0;
        for (auto it = sheet.cells.lower_bound({row + 1, 0}); it != sheet.cells.end() && it->first.first == row + 1;
             ++it)
            if (it->second.is_text && parse_movement(it->second.text)) ++movements;
        if (movements < 2) continue;
        for (auto it = sheet.cells.lower_bound({row + 2, 0}); it != sheet.cells.end() && it->first.first == row + 2;
             ++it)
            if (start_time(&it->second)) return Layout{&sheet, row, it->first.second};
    }
    return std::nullopt;
}

std::optional<Layout> find_layout(const Workbook& book) {
    for (const Sheet& sheet : book.sheets)
        if (labelled_value(sheet, "Intersection"))
            if (auto layout = find_layout(sheet)) return layout;
    return std::nullopt;
}

// Each movement column under the approach it belongs to (the nearest approach cell at or left
// of it); total columns are sums and left out.
std::vector<MovementColumn> movement_columns(const std::string& file, const Layout& layout) {
    const Sheet& sheet = *layout.sheet;
    std::map<int, std::string> approaches;  // column -> the approach label that starts there
    for (auto it = sheet.cells.lower_bound({layout.approach_row, layout.time_column + 1});
         it != sheet.cells.end() && it->first.first == layout.approach_row; ++it)
        if (it->second.is_text && !trim(it->second.text).empty()) approaches[it->first.second] = trim(it->second.text);
    std::vector<MovementColumn> out;
    for (auto it = sheet.cells.lower_bound({layout.approach_row + 1, layout.time_column + 1});
         it != sheet.cells.end() && it->first.first == layout.approach_row + 1; ++it) {
        const int column = it->first.second;
        const std::string movement = it->second.is_text ? trim(it->second.text) : "";
        auto approach = approaches.upper_bound(column);
        if (movement.empty() || iequals(movement, "total") || approach == approaches.begin()) continue;
        if (iequals((--approach)->second, "total")) continue;
        out.push_back({column, approach->second, movement});
    }
    // Blank cells are zeros, so rows x columns records come from a few cells: bounded (formats.md).
    if (out.size() > max_movement_columns)
        throw InputError(file, layout.approach_row + 2, column_letters(out[max_movement_columns].column),
                         std::to_string(out.size()) + " movement columns; a GRIDSMART table has at most " +
                             std::to_string(max_movement_columns) + " (9 approaches x 4 movements, and room)");
    return out;
}

// "<id>) <name>" -> (id, name); anything else is both.
std::pair<std::string, std::string> site_of(const std::string& intersection) {
    auto close = intersection.find(')');
    if (close != std::string::npos && close > 0) {
        std::string id = trim(intersection.substr(0, close));
        std::string name = trim(intersection.substr(close + 1));
        if (id.find(' ') == std::string::npos && !name.empty()) return {id, name};
    }
    return {intersection, intersection};
}

// An Excel date serial (days since 1899-12-30) as M/D/YYYY, the way GRIDSMART writes dates as text.
std::string date_text(const std::string& value) {
    auto serial = parse_double(value);
    if (!serial || *serial < 1 || *serial > 2958465) return value;
    std::time_t t = static_cast<std::time_t>((*serial - 25569) * 86400);
    std::tm tm{};
    gmtime_r(&t, &tm);
    return std::to_string(tm.tm_mon + 1) + "/" + std::to_string(tm.tm_mday) + "/" + std::to_string(tm.tm_year + 1900);
}

double count_of(const std::string& file, long line, const std::string& column, const Cell* cell) {
    if (!cell || (cell->is_text && trim(cell->text).empty())) return 0;
    if (cell->is_text) {
        auto value = parse_double(trim(cell->text));
        if (!value)
            throw InputError(file, line, column,
                             "expected a non-negative integer number of vehicles, got '" + cell->text + "'");
        return checked_count(file, line, column, *value, trim(cell->text));
    }
    return checked_count(file, line, column, cell->number, format::csv_number(cell->number, 3));
}

}  // namespace

bool is_gridsmart(const Workbook& book) {
    return find_layout(book).has_value();
}

VendorTable gridsmart_rows(const std::string& file, const Workbook& book) {
    auto layout = find_layout(book);
    if (!layout) throw InputError(file, "not a GRIDSMART Turning Movement Counts workbook");
    const Sheet& sheet = *layout->sheet;
    auto [site, name] = site_of(*labelled_value(sheet, "Intersection"));
    std::string date = date_text(labelled_value(sheet, "Date").value_or(""));
    std::vector<MovementColumn> columns = movement_columns(file, *layout);

    std::vector<double> starts;
    std::vector<long> lines;
    for (int row = layout->approach_row + 2;; ++row) {
        auto start = start_time(sheet.at(row, layout->time_column));
        if (!start) break;  // the Total row, or the end of the table
        if (starts.size() == max_intervals)
            throw InputError(file, row + 1, column_letters(layout->time_column),
                             "more than " + std::to_string(max_intervals) +
                                 " intervals (a week of 1-minute intervals); "
                                 "export at most a week per file");
        starts.push_back(*start);
        lines.push_back(row + 1);
    }
    const std::string time_column = column_letters(layout->time_column) + " (start time)";
    double step = interval_from_starts(file, time_column, starts, lines);

    VendorTable out;
    for (size_t i = 0; i < starts.size(); ++i) {
        const int row = static_cast<int>(lines[i]) - 1;
        for (const MovementColumn& m : columns) {
            std::string column = column_letters(m.column) + " (" + m.approach + " " + m.movement + ")";
            double count = count_of(file, lines[i], column, sheet.at(row, m.column));
            out.rows.push_back(
                {site, name, date, m.approach, m.movement, "", starts[i], starts[i] + step, count, lines[i], column});
        }
    }
    return out;
}

}  // namespace crossroads::counts
