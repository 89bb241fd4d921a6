#pragma once
// geh-report: simulate a scenario directory (one or several seeds), compare every counted
// movement and interval with the counts, judge the acceptance criteria and write the report
// (formats.md section 4: geh.csv, summary.json, report.md, report.html).
#include "core/output.hpp"
#include "geh/corridor_map.hpp"
#include "geh/diagnosis.hpp"
#include "geh/geh.hpp"
#include "geh/scenario.hpp"
#include "geh/simulate.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

namespace crossroads::geh {

// The field's usual acceptance: GEH < 5 for at least 85% of movement-intervals, and the GEH of
// the total flow below 5 (applied to the sum over all compared movements).
struct Acceptance {
    double min_share_geh5 = 0.85;
    double max_total_geh = 5.0;
};

struct Verdict {
    bool passed = true;
    std::vector<std::string> failures;  // one sentence per failed criterion
};

Verdict judge(const Statistics& overall, const Acceptance& acceptance);

struct GehReportConfig {
    std::filesystem::path scenario;  // scenario directory (ScenarioPaths)
    std::filesystem::path out;       // report directory; default reports/<scenario name>
    int seeds = 1;
    long seed = 42;                 // first seed; the others are seed+1, seed+2, ...
    std::optional<double> begin;    // seconds since midnight; default: the counts' first interval
    std::optional<double> end;      // default: the counts' last interval end
    double time_to_teleport = 300;  // SUMO's default
    // s the simulation runs on after the period, counting nothing, so that vehicles departing
    // in its last minutes can still be inserted (a vehicle due at 17:59:50 waits for a gap like
    // any other); "never inserted" is what is still waiting after it.
    double drain = 300;
    Acceptance acceptance;
    bool write_scenario_config = true;  // DIR/scenario.sumocfg
    // Diagnose why movements fail (geh/diagnosis.hpp), measured in the first seed's run.
    bool diagnose = true;
    DiagnosisOptions diagnosis_options;
};

// The documented ranges of the options (docs/option-ranges.md). Throws UsageError.
void validate(const GehReportConfig& config);

struct Report {
    std::string scenario;
    std::string sumo_version;
    double begin = 0;
    double end = 0;
    std::vector<long> seeds;
    std::vector<ComparisonRow> rows;
    Statistics overall;
    std::vector<std::pair<std::string, Statistics>> per_intersection;
    std::vector<Statistics> per_seed;
    std::vector<RunStats> runs;
    std::unordered_set<std::string> inserted;  // vehicles the first seed's run inserted
    double route_vehicles = 0;                 // vehicles in the route file departing in [begin, end)
    double drain = 0;                          // s simulated after the period (GehReportConfig::drain)
    double warmup_vehicles = 0;                // vehicles in the route file departing before the period (a warm-up)
    double counts_total = 0;                   // sum of the compared counts (each vehicle counted at every site)
    // Counted movements in the period that the scenario has no movement for (reconstruct found
    // none in the net, e.g. a U-turn it lacks: reconstruct.json "unmatched"): "SITE BOUND+TURN"
    // -> vehicles. No figure above includes them, so a pass says nothing about them.
    std::map<std::string, double> uncompared;
    Verdict verdict;
    std::optional<Diagnosis> diagnosis;  // from the first seed's run, when asked
    MapGeometry map;                     // the corridor map's geometry, from the net
};

// Simulates and compares; writes DIR/scenario.sumocfg when asked. Throws InputError for a bad
// scenario directory (missing or unreadable files, movements naming edges the net lacks).
Report evaluate(const GehReportConfig& config);
// The same on a scenario already in memory (config.scenario is not read; scenario.paths.dir is
// where SUMO reads the files from, and they must hold what `scenario` holds).
Report evaluate(const GehReportConfig& config, const Scenario& scenario);

// Writes geh.csv, summary.json, report.md, report.html and (with a diagnosis) diagnosis.json into
// the claimed directory, as a whole.
void write_report(const Report& report, const OutputClaim& out);

// The command: evaluate, write, and return ok or acceptance.
int run_geh_report(const GehReportConfig& config);

// Pieces of the report, exposed for tests.
std::string geh_csv(const Report& report);
std::string summary_json(const Report& report);
std::string report_markdown(const Report& report);
std::string report_html(const Report& report);

}  // namespace crossroads::geh
