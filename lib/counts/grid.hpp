#pragma once
// One interval grid for every count site. Vendors export sites in different interval lengths
// (5 minutes at one camera, 15 at the others); the demand fit needs one set of intervals, since
// a vehicle is fitted to, and named after, the interval it departs in. read_counts calls this.
#include "counts/counts.hpp"

#include <map>
#include <string>
#include <vector>

namespace crossroads::counts {

// Each site's intervals with the first line they appear on.
using SiteIntervals = std::map<std::string, std::map<Interval, long>>;

// Brings `rows` to the grid of the longest interval in `intervals` (the intervals of the rows):
// every interval must be a whole fraction of it and lie inside one of its steps, else an
// InputError at the line of the interval that does not fit (naming the interval it should line up
// with). Rows of shorter intervals are summed to the long ones, with a warning per site; a long
// interval a site counted only in part is left out with a warning. `column` is where the interval
// begins (for the error). Rows come back sorted as read_counts sorts them when anything was summed.
// `site_files`: the file a site came from, for its errors, when the rows are of several files
// (read_counts calls this once per file, then once over all files); `file` for the others.
std::vector<CountRow> to_common_grid(std::vector<CountRow> rows, const SiteIntervals& intervals,
                                     const std::string& file, const std::string& column,
                                     std::vector<std::string>& warnings,
                                     const std::map<std::string, std::string>& site_files = {});

}  // namespace crossroads::counts
