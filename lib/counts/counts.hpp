#pragma once
// Turning-movement counts (formats.md section 1): long and wide forms, read with
// fast-cpp-csv-parser, validated with located errors.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace crossroads::counts {

// What every join of counts, network movements and simulated counts is keyed on: the count
// site, the bound of its approach and the turn (the movements table's intersection, approach,
// movement columns).
struct MovementKey {
    std::string site;   // the count site's id (intersection)
    std::string bound;  // canonical approach bound: NB SB EB WB NE NW SE SW
    char turn = 'T';    // L T R U
    auto operator<=>(const MovementKey&) const = default;
};

// One count: vehicles of one movement at one site in one interval.
struct CountRow {
    std::string intersection;  // the count site's id
    std::string approach;      // canonical bound: NB SB EB WB NE NW SE SW
    char movement = 'T';       // L T R U
    double begin = 0;          // seconds since midnight
    double end = 0;
    double count = 0;  // vehicles in the interval (summed over vehicle classes)
    long line = 0;     // first source line it came from (for messages)
    MovementKey key() const { return {intersection, approach, movement}; }
};

struct Interval {
    double begin = 0;
    double end = 0;
    bool operator<(const Interval& o) const { return std::tie(begin, end) < std::tie(o.begin, o.end); }
    bool operator==(const Interval& o) const { return begin == o.begin && end == o.end; }
};

// The period counts are kept for: intervals that lie wholly inside [begin, end) (an open bound
// keeps everything on its side). One rule for reading, the warm-up split and the comparison.
struct Period {
    std::optional<double> begin;
    std::optional<double> end;
    bool holds(double interval_begin, double interval_end) const {
        return (!begin || interval_begin >= *begin) && (!end || interval_end <= *end);
    }
    bool holds(const Interval& i) const { return holds(i.begin, i.end); }
};

struct ReadOptions {
    std::optional<std::string> vehicle_class;  // keep only this class (when the file has one)
    std::optional<double> begin;               // keep intervals inside [begin, end)
    std::optional<double> end;
    // Keep only this day (as written in the `date` column). A file with several dates needs it,
    // since times of day of different days would otherwise overlap.
    std::optional<std::string> date;
};

// Vehicles of one label that names no movement (e.g. approach "Unassigned"), left out.
struct DroppedLabel {
    std::string intersection;
    std::string label;    // as written, e.g. "Unassigned" or the wide column "UnassignedT"
    std::string column;   // the column it was found in
    double vehicles = 0;  // in the period read
    long first_line = 0;
    std::string why = "it names no movement";  // why its vehicles are not counted
};

// One file read and the layout it was read as: "long", "wide", "gridsmart-xls" or
// "miovision-tmc-csv" (docs/formats.md).
struct SourceFile {
    std::string path;
    std::string layout;
};

struct Table {
    std::string source;                        // the file read (the first one when there are several)
    std::vector<SourceFile> files;             // every file read, in order, with its layout
    std::vector<CountRow> rows;                // merged: one row per (intersection, approach, movement, interval)
    std::vector<std::string> warnings;         // dropped labels with their vehicle totals, gaps, ...
    std::map<std::string, std::string> names;  // intersection id -> intersection_name, when given
    // (lat, lon) per intersection when the file has lat/lon columns.
    std::map<std::string, std::pair<double, double>> positions;
    std::vector<DroppedLabel> dropped;  // the same facts as the "dropped" warnings, as data
    bool wide = false;                  // the file was in the wide form

    // The file an intersection's counts came from (source when it is not known), for messages.
    std::map<std::string, std::string> site_files;
    const std::string& file_of(const std::string& intersection) const;

    std::vector<std::string> intersections() const;  // sorted, unique
    std::vector<Interval> intervals() const;         // sorted, unique
    double total(const std::string& intersection) const;
};

// The counts inputs of one run: files, and directories whose files are all read (in name order,
// hidden files left out). Implicit from one path, since most callers read one file.
struct Sources {
    std::vector<std::filesystem::path> paths;
    Sources() = default;
    Sources(std::filesystem::path path) : paths{std::move(path)} {}
    Sources(std::vector<std::filesystem::path> list) : paths(std::move(list)) {}
    bool empty() const { return paths.empty(); }
};

// Reads counts in any layout of docs/formats.md, each file's layout detected from its contents,
// never from its name: the long or the wide CSV form (from the header: the long form has
// `approach` and `movement` columns, the wide form instead has columns named approach + turn,
// e.g. NBL), a GRIDSMART "Turning Movement Counts" .xls workbook, or Miovision's TMC CSV. A
// workbook of another kind, an .xlsx/.ods (zip), UTF-16 text or a binary file is refused with what
// it is and what to export instead. Several files are merged; one site in two files is refused.
// Throws InputError naming the file, line and column for: missing or misspelt columns (with the
// closest accepted name), a negative, fractional or non-numeric count, an unknown approach or
// movement, a bad time, end <= begin, overlapping intervals of one site (naming both lines),
// several dates without ReadOptions::date (or none with that date), nothing left in the selected period.
// Warnings (Table::warnings): labels that name no movement with their vehicle totals per
// intersection, gaps between intervals, unknown extra columns that were ignored, intervals that
// straddle the selected period (left out, not cut).
// Rows of one key and interval are summed (vehicle classes). In the wide form a blank cell is no
// count (the movement does not exist there), while 0 is a counted zero; in the long form a blank
// count is an error. Accepted column names are listed in counts.cpp (column_specs) and
// docs/formats.md; header names match ignoring case, with spaces or dashes as underscores.
Table read_counts(const Sources& sources, const ReadOptions& options = {});

// The files a Sources stands for: each file as given, each directory's regular files. Throws
// InputError for a path that does not exist or a directory without files.
std::vector<std::filesystem::path> source_files(const Sources& sources);

// The table with only the rows of `period` (everything else as it is).
Table select_period(const Table& table, const Period& period);

// Writes the long canonical form (intersection,approach,movement,begin,end,count).
std::string to_long_csv(const Table& table);

// GEH = sqrt(2 (M - C)^2 / (M + C)) with M the simulated and C the observed flow, both hourly
// (formats.md section 4); 0 when both are 0. The one definition the fit summary and the
// calibration report share.
double geh(double simulated_hourly, double observed_hourly);

// Canonical approach ("NB" ...) from any accepted spelling, or nothing.
std::optional<std::string> parse_approach(const std::string& text);
// Canonical movement letter from any accepted spelling ("C" means T), or nothing.
std::optional<char> parse_movement(const std::string& text);
// True for labels that name no movement and are dropped with a warning rather than rejected:
// Unassigned, Unknown, Unclassified, Other, Total, All (any case).
bool is_non_movement_label(const std::string& text);
// A wide-form column name split into approach and movement ("NBL", "NB_Left", "Northbound Thru").
std::optional<std::pair<std::string, char>> parse_wide_label(const std::string& text);

}  // namespace crossroads::counts
