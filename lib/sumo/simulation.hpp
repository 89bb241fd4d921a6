#pragma once
// An in-process SUMO simulation through libsumo. libsumo holds one simulation per process at
// a time: a second Simulation while one is open is an error. Runs that must be parallel are
// separate processes.
#include "sumo/config.hpp"

#include <string>
#include <vector>

namespace crossroads::sumo {

class Simulation {
public:
    // Starts SUMO with the configuration (plus extra command-line arguments). Throws
    // ToolError with SUMO's message when it does not load.
    explicit Simulation(const SimulationConfig& config, const std::vector<std::string>& extra_args = {});
    // Starts SUMO from a .sumocfg file.
    explicit Simulation(const std::filesystem::path& sumocfg, const std::vector<std::string>& extra_args = {});
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    void step();          // one simulation step
    double time() const;  // current simulation time
    // Vehicles still to come: loaded but not yet inserted plus running ones (0 when done).
    int expected_vehicles() const;
    void close();

private:
    void start(const std::vector<std::string>& args);
    bool m_open = false;
};

}  // namespace crossroads::sumo
