// paper: the paper's experiments (docs/paper.md). Options into PaperConfig, one call to
// experiments::run, errors to exit codes.
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "experiments/experiments.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>

int main(int argc, char** argv) {
    crossroads::handle_interrupts();  // first, before any thread exists
    using namespace crossroads;
    experiments::PaperConfig config;
    std::vector<std::string> packs;
    std::string runs;
    CLI::App app{
        "paper: runs the paper's experiments (Table 3, the congestion map, blackout, RV drop, V2V error) as eval "
        "sweeps and writes them beside the paper's numbers (docs/paper.md). Exit codes: 0 ok, 1 internal, "
        "2 usage, 3 input, 4 SUMO failed."};
    app.add_option("--pack", packs, "scenario packs (networks/NAME); the first also runs blackout, drop and V2V")
        ->expected(1, -1);
    app.add_option("-o,--out", config.out, "the report directory (reports/paper)");
    app.add_option("--runs", runs, "where the eval runs are kept (default: OUT-runs)");
    app.add_option("--policies", config.policies_dir, "every file in this folder joins go and queue as mlp:FILE");
    app.add_flag("--quick", config.quick, "one seed, short runs, a small grid (make test)");
    app.add_option("-j,--jobs", config.jobs, "parallel eval processes")->capture_default_str();
    app.add_option("--emit-jobs", config.emit_jobs, "write the runs not done yet as command lines into FILE");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : static_cast<int>(ExitCode::usage);
    }
    try {
        for (const auto& p : packs) config.packs.emplace_back(p);
        config.runs = runs.empty() ? std::filesystem::path(config.out.string() + "-runs") : std::filesystem::path(runs);
        std::error_code ec;
        config.eval_program = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() / "eval";
        experiments::run(config);
    } catch (const std::exception& e) {
        return crossroads::report_failure("paper", e);
    }
    return 0;
}
