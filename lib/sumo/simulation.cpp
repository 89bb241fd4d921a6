#include "sumo/simulation.hpp"

#include "core/errors.hpp"
#include "sumo/tools.hpp"

#include <libsumo/libsumo.h>

namespace crossroads::sumo {

namespace {
bool g_simulation_open = false;
}

Simulation::Simulation(const SimulationConfig& config, const std::vector<std::string>& extra_args) {
    std::vector<std::string> args{"sumo"};
    auto more = sumo_arguments(config);
    args.insert(args.end(), more.begin(), more.end());
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    start(args);
}

Simulation::Simulation(const std::filesystem::path& sumocfg, const std::vector<std::string>& extra_args) {
    std::vector<std::string> args{"sumo", "-c", sumocfg.string()};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    start(args);
}

void Simulation::start(const std::vector<std::string>& args) {
    if (g_simulation_open) throw Error("a libsumo simulation is already open in this process");
    ensure_sumo_home();
    try {
        libsumo::Simulation::start(args);
    } catch (const libsumo::TraCIException& e) {
        throw ToolError("sumo (libsumo)", 1, {e.what()});
    } catch (const std::exception& e) {
        throw ToolError("sumo (libsumo)", 1, {e.what()});
    }
    g_simulation_open = true;
    m_open = true;
}

Simulation::~Simulation() {
    try {
        close();
    } catch (...) {
    }
}

void Simulation::step() {
    try {
        libsumo::Simulation::step();
    } catch (const libsumo::TraCIException& e) {
        throw ToolError("sumo (libsumo)", 1, {e.what()});
    }
}

double Simulation::time() const {
    return libsumo::Simulation::getTime();
}

int Simulation::expected_vehicles() const {
    return libsumo::Simulation::getMinExpectedNumber();
}

void Simulation::close() {
    if (!m_open) return;
    m_open = false;
    g_simulation_open = false;
    libsumo::Simulation::close();
}

}  // namespace crossroads::sumo
