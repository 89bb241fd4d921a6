#pragma once
// Child processes, started one way for every command (SUMO's tools, the runs of an eval sweep):
// each in its own process group, so a terminal's Ctrl-C reaches only this command, which then
// stops them (core/interrupt.hpp); each killed when this process dies, even by SIGKILL
// (PR_SET_PDEATHSIG), so no child goes on writing into an output nobody will finish.
#include <sys/types.h>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace crossroads {

struct ProcessSpec {
    ProcessSpec(std::string program_, std::vector<std::string> args_)
        : program(std::move(program_)), args(std::move(args_)) {}
    std::string program;                          // a path, or a name looked up in PATH
    std::vector<std::string> args;                // without the program
    std::optional<std::vector<std::string>> env;  // NAME=value; none: this process's environment
    std::filesystem::path stdout_file = "/dev/null";
    std::filesystem::path stderr_file = "/dev/null";  // the same path as stdout_file: one stream
    std::filesystem::path working_dir;
    // A descriptor of this process (e.g. one end of a socketpair) that the child gets as its fd 3,
    // to talk with it beside its output; -1: none.
    int channel_fd = -1;
};

// The descriptor a child started with ProcessSpec::channel_fd finds its channel at.
constexpr int kChildChannelFd = 3;

// A file without a name, for a child's output (ProcessSpec::stdout_file = path()): made in the
// temporary directory (temp_template) and unlinked at once, handed to the child as /proc/self/fd/N (it inherits the
// descriptor until its exec), read back from the descriptor. Nothing is left behind however the command ends, even by
// SIGKILL.
class UnnamedFile {
public:
    explicit UnnamedFile(const std::string& what);  // "what": the name it has for a moment
    ~UnnamedFile();
    UnnamedFile(const UnnamedFile&) = delete;
    UnnamedFile& operator=(const UnnamedFile&) = delete;
    std::string path() const;  // for the child, /proc/self/fd/N
    std::string text() const;  // everything written to it so far
    std::string tail(size_t bytes) const;

private:
    int m_fd = -1;
};

// Starts the process; throws Error when the program cannot be found or started.
pid_t spawn_process(const ProcessSpec& spec);

struct Exit {
    pid_t pid = -1;
    int code = 0;  // the exit status, or 128 + the signal that ended it
};

// Waits for `pid` (or for any child, pid -1) and forgets it.
Exit wait_process(pid_t pid = -1);

}  // namespace crossroads
