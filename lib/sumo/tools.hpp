#pragma once
// Running SUMO's programs (netconvert, netgenerate, duarouter, jtrrouter, sumo) with
// SUMO_HOME set and their output captured, in one place.
#include <filesystem>
#include <string>
#include <vector>

namespace crossroads::sumo {

// Sets SUMO_HOME=/usr/share/sumo (Debian's location) in this process when it is unset:
// without it netconvert cannot load its OSM type map and sumo tries to fetch schemas.
void ensure_sumo_home();

struct ToolRun {
    int status = 0;
    std::vector<std::string> output;  // all lines the program printed (stdout and stderr)
};

// Runs `program` with `args`, output captured. Throws ToolError (program, exit code, the
// last lines it printed) when it exits non-zero or cannot be started.
ToolRun run_tool(const std::string& program, const std::vector<std::string>& args,
                 const std::filesystem::path& working_dir = {});

// "1.15.0", read once from `sumo --version`.
const std::string& version();

}  // namespace crossroads::sumo
