#pragma once
// The readers behind read_counts (counts.hpp), one per layout. The vendor readers turn their file
// into SourceRows, which tabulate() checks and merges exactly as the CSV reader does its rows
// (labels, dropped non-movements, periods, overlaps, gaps), so every layout gives the same Table.
#include "counts/counts.hpp"
#include "counts/workbook.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace crossroads::counts {

// Layout names, as written to Table::files and manifest.json.
inline constexpr const char* layout_long = "long";
inline constexpr const char* layout_wide = "wide";
inline constexpr const char* layout_gridsmart = "gridsmart-xls";
inline constexpr const char* layout_miovision = "miovision-tmc-csv";

// One count as a vendor file gives it, its labels as written.
struct SourceRow {
    std::string site;
    std::string name;           // the intersection's name, when the file gives one
    std::string date;           // as written, when the file gives one
    std::string approach;       // "Northbound", "SB", "Unassigned", ...
    std::string movement;       // "R", "Thru", ...
    std::string vehicle_class;  // empty when the file has no classes
    double begin = 0;
    double end = 0;
    double count = 0;
    long line = 0;       // the text line, or the sheet row as a spreadsheet numbers it
    std::string column;  // the column as the user sees it ("B (Northbound R)")
};

// What a vendor reader found: the counts, and notes on what it left out on purpose (totals are
// sums and never read; pedestrians and bicycles are not vehicles).
struct VendorTable {
    std::vector<SourceRow> rows;
    std::vector<std::string> notes;
};

// Checks and merges one file's rows (see read_counts for what is refused and what warned).
Table tabulate(const std::string& file, const std::string& layout, const VendorTable& vendor,
               const ReadOptions& options);

// A count's value: a non-negative whole number of vehicles, else InputError at file:line, column
// showing `text` (the value as the user wrote or sees it).
double checked_count(const std::string& file, long line, const std::string& column, double value,
                     const std::string& text);

// counts.cpp: the long and the wide CSV forms.
Table read_csv_counts(const std::filesystem::path& path, const ReadOptions& options);

// gridsmart.cpp: a GRIDSMART "Turning Movement Counts" workbook (docs/formats.md).
bool is_gridsmart(const Workbook& book);
VendorTable gridsmart_rows(const std::string& file, const Workbook& book);

// miovision.cpp: Miovision's TMC CSV export, told apart from the tidy forms by its header block.
bool is_miovision_tmc(const std::filesystem::path& path);
VendorTable miovision_rows(const std::filesystem::path& path);

// The interval length of a vendor table that gives start times only: the step between
// consecutive starts, which must be the same all through (else InputError at the first row
// that breaks it). `lines` are the rows' lines for that message.
double interval_from_starts(const std::string& file, const std::string& column, const std::vector<double>& starts,
                            const std::vector<long>& lines);

}  // namespace crossroads::counts
