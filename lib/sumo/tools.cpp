#include "sumo/tools.hpp"

#include "core/errors.hpp"
#include "core/process.hpp"
#include "core/text.hpp"

#include <cstdlib>

namespace crossroads::sumo {
namespace fs = std::filesystem;

void ensure_sumo_home() {
    if (std::getenv("SUMO_HOME") == nullptr) ::setenv("SUMO_HOME", "/usr/share/sumo", 0);
}

ToolRun run_tool(const std::string& program, const std::vector<std::string>& args, const fs::path& working_dir) {
    ensure_sumo_home();
    // Its messages go to a file without a name, so no log is left in /tmp however this ends.
    UnnamedFile log("tool");
    ToolRun run;
    ProcessSpec spec(program, args);
    spec.stdout_file = spec.stderr_file = log.path();
    spec.working_dir = working_dir;
    run.status = wait_process(spawn_process(spec)).code;
    run.output = split(log.text(), '\n');
    if (!run.output.empty() && run.output.back().empty()) run.output.pop_back();

    if (run.status != 0) {
        size_t keep = std::min<size_t>(run.output.size(), 12);
        throw ToolError(program, run.status,
                        std::vector<std::string>(run.output.end() - static_cast<long>(keep), run.output.end()));
    }
    return run;
}

const std::string& version() {
    static const std::string cached = [] {
        try {
            auto run = run_tool("sumo", {"--version"});
            for (const auto& line : run.output) {
                auto pos = line.find("Version ");
                if (pos != std::string::npos) return trim(line.substr(pos + 8));
            }
        } catch (const Error&) {
        }
        return std::string("unknown");
    }();
    return cached;
}

}  // namespace crossroads::sumo
