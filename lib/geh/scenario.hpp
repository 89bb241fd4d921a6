#pragma once
// A scenario directory in memory (formats.md section 3): what the comparison and the
// calibration loop read of it. geh-report loads it from the directory once (load_scenario);
// reconstruct hands over the one it has just built and written, so `--calibrate K` reads no
// file of its own output back (issue 14: the net was loaded K + 2 times, the counts K + 1).
#include "core/scenario.hpp"
#include "counts/counts.hpp"
#include "demand/vehicles.hpp"
#include "movements/movements.hpp"
#include "net/network.hpp"

#include <nlohmann/json.hpp>

namespace crossroads::geh {

struct Scenario {
    ScenarioPaths paths;
    net::Network net;                    // DIR/net.net.xml
    movements::MovementTable movements;  // DIR/movements.csv
    counts::Table counts;                // DIR/counts.csv: the compared period's counts
    // DIR/routes.rou.xml as SUMO reads it (departures at the file's 0.01 s, demand::as_written):
    // the calibration loop changes it in memory and writes it before each simulation.
    demand::RouteFile routes;
    nlohmann::json manifest;  // DIR/manifest.json; null when the directory has none
};

// Reads the directory. Throws InputError naming the missing or unreadable file.
Scenario load_scenario(const std::filesystem::path& dir);

}  // namespace crossroads::geh
