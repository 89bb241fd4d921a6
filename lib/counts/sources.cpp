// read_counts: which reader a file needs (from its contents, not its name), and several files
// merged into one Table.
#include "counts/counts.hpp"
#include "counts/grid.hpp"
#include "counts/readers.hpp"
#include "counts/workbook.hpp"

#include "core/errors.hpp"
#include "core/file_kind.hpp"
#include "core/text.hpp"

#include <algorithm>
#include <cmath>

namespace crossroads::counts {
namespace fs = std::filesystem;

namespace {

const char* export_hint =
    "export the counts as CSV (UTF-8, comma-separated) in the long or wide form of docs/formats.md, "
    "or give the vendor's own export (GRIDSMART .xls, Miovision TMC CSV)";

std::string sheet_names(const Workbook& book) {
    std::vector<std::string> names;
    for (const Sheet& s : book.sheets) names.push_back("'" + s.name + "'");
    return names.empty() ? "none" : join(names, ", ");
}

Table read_file(const fs::path& path, const ReadOptions& options) {
    const std::string file = path.string();
    switch (detect_file_kind(path)) {
        case FileKind::text:  // an empty file too: the CSV reader says it is empty
            if (is_miovision_tmc(path)) return tabulate(file, layout_miovision, miovision_rows(path), options);
            return read_csv_counts(path, options);
        case FileKind::ole2_document: {
            Workbook book = read_workbook(path);
            if (is_gridsmart(book)) return tabulate(file, layout_gridsmart, gridsmart_rows(file, book), options);
            throw InputError(file, "an Excel 97-2003 workbook (sheets " + sheet_names(book) +
                                       ") but not a GRIDSMART Turning Movement Counts export; " + export_hint);
        }
        default:
            // UTF-16/32 text, a zip (.xlsx, .ods), binary data: the one message every CSV reader gives.
            require_text_file(path);
    }
    throw InputError(file, "unreadable file");
}

// One site in two files would be counted twice (or its intervals checked apart): refused.
void merge_into(Table& all, Table&& next) {
    for (const std::string& site : next.intersections()) {
        if (std::any_of(all.rows.begin(), all.rows.end(), [&](const CountRow& r) { return r.intersection == site; })) {
            auto first = std::find_if(next.rows.begin(), next.rows.end(),
                                      [&](const CountRow& r) { return r.intersection == site; });
            throw InputError(next.source, first->line, "intersection",
                             "intersection '" + site + "' is also in an earlier counts file (" + all.source +
                                 " ...); give each site's counts in one file");
        }
    }
    for (const std::string& site : next.intersections()) all.site_files[site] = next.source;
    all.rows.insert(all.rows.end(), next.rows.begin(), next.rows.end());
    all.files.insert(all.files.end(), next.files.begin(), next.files.end());
    all.warnings.insert(all.warnings.end(), next.warnings.begin(), next.warnings.end());
    all.names.insert(next.names.begin(), next.names.end());
    all.positions.insert(next.positions.begin(), next.positions.end());
    all.dropped.insert(all.dropped.end(), next.dropped.begin(), next.dropped.end());
    all.wide = all.wide && next.wide;
}

}  // namespace

std::vector<fs::path> source_files(const Sources& sources) {
    std::vector<fs::path> out;
    for (const fs::path& p : sources.paths) {
        std::error_code error;
        if (!fs::is_directory(p, error)) {
            if (!fs::exists(p, error)) throw InputError(p.string(), "no such file or directory");
            out.push_back(p);
            continue;
        }
        std::vector<fs::path> files;
        for (const auto& entry : fs::directory_iterator(p))
            if (entry.is_regular_file() && entry.path().filename().string().front() != '.')
                files.push_back(entry.path());
        if (files.empty()) throw InputError(p.string(), "the directory holds no counts files");
        std::sort(files.begin(), files.end());
        out.insert(out.end(), files.begin(), files.end());
    }
    return out;
}

Table read_counts(const Sources& sources, const ReadOptions& options) {
    std::vector<fs::path> files = source_files(sources);
    if (files.empty()) throw InputError("", "no counts file given");
    Table all = read_file(files.front(), options);
    if (files.size() > 1)
        for (const std::string& site : all.intersections()) all.site_files[site] = all.source;
    for (size_t i = 1; i < files.size(); ++i) merge_into(all, read_file(files[i], options));
    if (files.size() > 1) {
        // One interval grid for the sites of all files, as for the sites of one.
        SiteIntervals intervals;
        for (const CountRow& r : all.rows) {
            auto [it, inserted] = intervals[r.intersection].emplace(Interval{r.begin, r.end}, r.line);
            if (!inserted) it->second = std::min(it->second, r.line);
        }
        all.rows = to_common_grid(std::move(all.rows), intervals, all.source, "begin", all.warnings, all.site_files);
        std::sort(all.rows.begin(), all.rows.end(), [](const CountRow& a, const CountRow& b) {
            return std::tie(a.intersection, a.begin, a.end, a.approach, a.movement) <
                   std::tie(b.intersection, b.begin, b.end, b.approach, b.movement);
        });
    }
    // Nothing to reconstruct: a scenario without a vehicle would "pass" every GEH test.
    if (std::all_of(all.rows.begin(), all.rows.end(), [](const CountRow& r) { return r.count == 0; })) {
        std::string period =
            format_time_of_day(options.begin.value_or(0)) + "-" + format_time_of_day(options.end.value_or(86400));
        throw InputError(all.source, 0, "",
                         "every count " + (options.begin || options.end ? "inside the period " + period + " " : "") +
                             "is zero (" + std::to_string(all.rows.size()) +
                             " movement-intervals): there is no demand to reconstruct or compare");
    }
    return all;
}

double interval_from_starts(const std::string& file, const std::string& column, const std::vector<double>& starts,
                            const std::vector<long>& lines) {
    if (starts.size() < 2)
        throw InputError(file, lines.empty() ? 0 : lines.front(), column,
                         "one interval only: its length cannot be told from the start times");
    double step = starts[1] - starts[0];
    for (size_t i = 1; i < starts.size(); ++i)
        if (std::fabs(starts[i] - starts[i - 1] - step) > 0.5 || step <= 0)
            throw InputError(file, lines[i], column,
                             "interval starting at " + format_time_of_day(starts[i]) + " does not follow " +
                                 format_time_of_day(starts[i - 1]) + " by " + format_time_of_day(step) +
                                 " like the rows before it; the start times must step evenly");
    return step;
}

}  // namespace crossroads::counts
