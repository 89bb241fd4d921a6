// geh-report: simulate a scenario directory and compare its turning counts with the observed
// ones (formats.md section 4). Exit 0 when the acceptance criteria pass, 5 when they fail.
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "geh/report.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace {
double time_option(const std::string& text, const char* name) {
    auto t = crossroads::parse_time_of_day(text);
    if (!t)
        throw crossroads::UsageError(std::string(name) + ": expected HH:MM, HH:MM:SS or seconds, got '" + text + "'");
    return *t;
}
}  // namespace

int main(int argc, char** argv) {
    crossroads::handle_interrupts();  // first, before any thread exists
    crossroads::geh::GehReportConfig config;
    std::string begin, end;
    CLI::App app{"Simulate a scenario with SUMO and compare its turning counts with the observed counts (GEH)."};
    app.add_option("--scenario", config.scenario,
                   "scenario directory (net.net.xml, movements.csv, counts.csv, routes.rou.xml)")
        ->required();
    app.add_option("--out,-o", config.out, "report directory (default reports/<scenario name>)");
    // Ranges are checked by geh::validate, with the documented bounds in the message.
    app.add_option("--seeds", config.seeds, "number of seeds (runs), reported as mean and spread");
    app.add_option("--seed", config.seed, "first random seed");
    app.add_option("-b,--begin", begin, "start of the compared period (time of day; default: first count interval)");
    app.add_option("-e,--end", end,
                   "end of the compared period (time of day; default: end of the last count interval)");
    app.add_option("--time-to-teleport", config.time_to_teleport,
                   "SUMO's --time-to-teleport (s; -1 disables teleports)");
    app.add_option("--drain", config.drain,
                   "s simulated after the period without counting, so late departures can still be inserted")
        ->capture_default_str();
    app.add_option("--min-share-geh5", config.acceptance.min_share_geh5,
                   "acceptance: least share of movement-intervals with GEH < 5");
    bool no_diagnosis = false;
    app.add_flag(
        "--no-diagnosis", no_diagnosis,
        "skip the diagnosis (insertion backlog, spill-back, unused lanes, teleports by cause; diagnosis.json)");
    app.add_option("--max-total-geh", config.acceptance.max_total_geh,
                   "acceptance: GEH of the total flow must be below this");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : static_cast<int>(crossroads::ExitCode::usage);
    }
    try {
        config.diagnose = !no_diagnosis;
        if (!begin.empty()) config.begin = time_option(begin, "--begin");
        if (!end.empty()) config.end = time_option(end, "--end");
        return crossroads::geh::run_geh_report(config);
    } catch (const std::exception& e) {
        return crossroads::report_failure("geh-report", e);
    }
}
