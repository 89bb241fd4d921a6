#pragma once
// Writing SUMO configuration files (.sumocfg) so that every scenario Crossroads writes can be
// run again by hand with `sumo -c`. One writer serves reconstruct, geh-report, mix and eval.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace crossroads::sumo {

struct SimulationConfig {
    std::filesystem::path net_file;
    std::vector<std::filesystem::path> route_files;
    std::vector<std::filesystem::path> additional_files;  // e.g. tls.add.xml
    double begin = 0;
    std::optional<double> end;
    double step_length = 1.0;
    long seed = 42;
    double time_to_teleport = 300;  // SUMO's default; -1 disables teleports
    bool no_step_log = true;
    std::vector<std::pair<std::string, std::string>> extra;  // further options, name -> value
    // Files under this directory are written relative to the config's directory even when that
    // needs "..", so a scenario pack (rv-XXX/scenario.sumocfg next to ../net.net.xml) can be moved
    // as a whole. Empty: only files inside the config's directory are relative.
    std::filesystem::path relative_root;
};

// The configuration as XML. Paths are written relative to `config_path`'s directory when they
// are inside it, so a scenario directory can be moved as a whole.
std::string sumocfg_xml(const SimulationConfig& config, const std::filesystem::path& config_path);
// Writes it atomically.
void write_sumocfg(const SimulationConfig& config, const std::filesystem::path& config_path);

// The files a .sumocfg names as net-file, route-files and additional-files, resolved against its
// directory. Throws InputError naming the config when it is not readable XML.
std::vector<std::filesystem::path> config_inputs(const std::filesystem::path& config_path);
// Checks that each of them exists and is well-formed XML: SUMO reads a route file that was cut
// mid-way (a killed writer, a full disk) up to the cut and runs part of the demand without
// failing. Throws InputError naming the file and the line where it breaks.
void check_config_inputs(const std::filesystem::path& config_path);

// Command-line arguments for sumo (or libsumo's start) equivalent to the configuration.
std::vector<std::string> sumo_arguments(const SimulationConfig& config);

}  // namespace crossroads::sumo
