#pragma once
// The paper report: CSV tables, Table 3 as Markdown, SVG plots and one report.html, each with
// the paper's own numbers beside ours (docs/paper.md "Outputs").
#include "core/output.hpp"
#include "experiments/tables.hpp"

#include <map>
#include <string>
#include <vector>

namespace crossroads::experiments {

struct ReportInput {
    Settings settings;
    bool quick = false;
    std::vector<PackInfo> packs;
    std::vector<CellResults> cells;
    std::map<std::string, CongestedDemand> congested;  // per pack
};

// Table 3 as a Markdown table per pack: "ours ± spread (paper)" per RV rate.
std::string table3_markdown(const std::vector<Table3Entry>& entries, const std::vector<PackInfo>& packs,
                            const std::vector<double>& rates);

// Writes table3.csv, table3.md, congestion_map.csv, free_rates.csv, congested_demand.csv,
// events.csv, v2v_error.csv, the SVG plots, summary.json and report.html into `staging`.
void write_report(StagingDir& staging, const ReportInput& input);

}  // namespace crossroads::experiments
