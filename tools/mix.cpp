// mix: writes a scenario pack's mixed-traffic variants, one rv-XXX/ folder per RV rate.
#include "mix/mix.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    crossroads::handle_interrupts();  // first, before any thread exists
    crossroads::mix::MixConfig config;
    CLI::App app{
        "mix: one rv-XXX/ folder (flows.rou.xml with vehicle types hv and rv, scenario.sumocfg) "
        "per robot-vehicle rate of a scenario pack; the RV share is exact per route and interval"};
    app.add_option("--scenario", config.scenario, "scenario pack directory (written by reconstruct)")->required();
    app.add_option("--rv-rates", config.rates, "RV shares in [0,1], whole percents, e.g. 0,0.05,0.1,1")
        ->required()
        ->delimiter(',');
    app.add_option("--seed", config.seed, "which vehicles are RVs, and the SUMO seed of the configs")
        ->capture_default_str();
    app.add_option("--hv-param", config.hv_params, "override an hv vType attribute, e.g. accel=2.0 (repeatable)");
    app.add_option("--rv-param", config.rv_params, "override an rv vType attribute, e.g. decel=4.0 (repeatable)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : static_cast<int>(crossroads::ExitCode::usage);
    }
    try {
        auto result = crossroads::mix::run(config);
        for (const auto& r : result.rates)
            std::cout << r.dir.string() << ": " << r.rvs << " RVs of " << r.vehicles << " vehicles\n";
        return 0;
    } catch (const std::exception& e) {
        return crossroads::report_failure("mix", e);
    }
}
