// eval: the policy runner. Options into EvalConfig, one call to eval::run, errors to exit codes.
// The options themselves are defined in lib/eval/command_line.cpp, beside the code that passes
// them on to each case's child process.
#include "eval/eval.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "eval/command_line.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>

int main(int argc, char** argv) {
    crossroads::handle_interrupts();  // first, before any thread exists
    using namespace crossroads;
    eval::EvalConfig config;
    CLI::App app{
        "eval: evaluates traffic-light, no-light and robot-vehicle policies on a scenario pack "
        "(policy-runner.md). Exit codes: 0 ok, 1 internal, 2 usage, 3 input, 4 SUMO failed."};
    eval::define_options(app, config);
    try {
        try {
            app.parse(argc, argv);
        } catch (const CLI::ParseError& e) {
            return app.exit(e) == 0 ? 0 : static_cast<int>(ExitCode::usage);
        }
        eval::require_run_options(config);
        std::error_code ec;
        config.self = std::filesystem::read_symlink("/proc/self/exe", ec);
        eval::run(config);
    } catch (const std::exception& e) {
        return crossroads::report_failure("eval", e);
    }
    return 0;
}
