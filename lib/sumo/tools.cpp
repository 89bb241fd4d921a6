#include "sumo/tools.hpp"

#include "core/errors.hpp"
#include "core/process.hpp"
#include "core/text.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace crossroads::sumo {
namespace fs = std::filesystem;

namespace {
// Every line written to `fd` (a file), from its start.
std::vector<std::string> read_lines(int fd) {
    std::string text;
    char buffer[65536];
    for (off_t at = 0;;) {
        ssize_t n = ::pread(fd, buffer, sizeof buffer, at);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        text.append(buffer, static_cast<size_t>(n));
        at += n;
    }
    std::vector<std::string> lines = split(text, '\n');
    if (!lines.empty() && lines.back().empty()) lines.pop_back();
    return lines;
}
}  // namespace

void ensure_sumo_home() {
    if (std::getenv("SUMO_HOME") == nullptr) ::setenv("SUMO_HOME", "/usr/share/sumo", 0);
}

ToolRun run_tool(const std::string& program, const std::vector<std::string>& args, const fs::path& working_dir) {
    ensure_sumo_home();
    // The tool's messages go to a file without a name: created, unlinked at once, and handed to
    // the child as /proc/self/fd/N (it inherits the descriptor until its exec). So no log is left
    // in /tmp however this process ends, even by SIGKILL.
    char log_template[] = "/tmp/crossroads-tool-XXXXXX";
    int log_fd = ::mkostemp(log_template, O_CLOEXEC);
    if (log_fd < 0) throw Error("cannot create a log file for " + program + ": " + std::strerror(errno));
    ::unlink(log_template);
    struct CloseLog {
        int fd;
        ~CloseLog() { ::close(fd); }
    } close_log{log_fd};

    ToolRun run;
    ProcessSpec spec(program, args);
    spec.stdout_file = spec.stderr_file = "/proc/self/fd/" + std::to_string(log_fd);
    spec.working_dir = working_dir;
    run.status = wait_process(spawn_process(spec)).code;
    run.output = read_lines(log_fd);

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
