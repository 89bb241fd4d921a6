#include "sumo/tools.hpp"

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/process.hpp"
#include "core/text.hpp"

#include <unistd.h>
#include <cstdlib>
#include <fstream>

namespace crossroads::sumo {
namespace fs = std::filesystem;

void ensure_sumo_home() {
    if (std::getenv("SUMO_HOME") == nullptr) ::setenv("SUMO_HOME", "/usr/share/sumo", 0);
}

ToolRun run_tool(const std::string& program, const std::vector<std::string>& args, const fs::path& working_dir) {
    ensure_sumo_home();
    char log_template[] = "/tmp/crossroads-tool-XXXXXX";
    int log_fd = ::mkstemp(log_template);
    if (log_fd < 0) throw Error("cannot create a log file for " + program);
    ::close(log_fd);
    const fs::path log_path = log_template;
    remove_on_interrupt(log_path);

    ToolRun run;
    try {
        ProcessSpec spec(program, args);
        spec.stdout_file = spec.stderr_file = log_path;
        spec.working_dir = working_dir;
        run.status = wait_process(spawn_process(spec)).code;
    } catch (...) {
        fs::remove(log_path);
        keep_on_interrupt(log_path);
        throw;
    }
    std::ifstream log(log_path);
    for (std::string line; std::getline(log, line);) run.output.push_back(line);
    fs::remove(log_path);
    keep_on_interrupt(log_path);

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
