#include "qnet/workers.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "qnet/train.hpp"

#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <optional>

extern char** environ;

namespace crossroads::qnet {
namespace fs = std::filesystem;

namespace {

void send_line(int fd, const std::string& line) {
    std::string text = line + "\n";
    for (size_t at = 0; at < text.size();) {
        ssize_t n = ::send(fd, text.data() + at, text.size() - at, MSG_NOSIGNAL);  // no SIGPIPE
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw Error(std::string("the channel closed: ") + std::strerror(errno));
        at += static_cast<size_t>(n);
    }
}

// The next line from `fd`, without its newline; none at the end of the channel. Lines are short
// and one is in flight at a time, so reading a byte at a time costs nothing here.
std::optional<std::string> read_line(int fd) {
    std::string line;
    for (char c;;) {
        ssize_t n = ::read(fd, &c, 1);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return line.empty() ? std::nullopt : std::optional<std::string>(line);
        if (c == '\n') return line;
        line += c;
    }
}

ExitCode as_exit_code(int code) {
    return code >= 2 && code <= 5 ? static_cast<ExitCode>(code) : ExitCode::external_tool;
}

}  // namespace

RolloutWorkers::RolloutWorkers(const fs::path& program, int count) {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
        if (std::string(*e).rfind("CROSSROADS_QUIET=", 0) != 0) env.emplace_back(*e);
    env.emplace_back("CROSSROADS_QUIET=1");
    env.emplace_back("OPENBLAS_NUM_THREADS=1");  // before the library starts its threads (use_one_thread)
    try {
        for (int i = 0; i < count; ++i) start_worker(program, env);
    } catch (...) {
        stop(true);  // the destructor does not run for a constructor that throws
        throw;
    }
}

void RolloutWorkers::start_worker(const fs::path& program, const std::vector<std::string>& env) {
    int pair[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0)
        throw Error(std::string("cannot make a channel for a rollout worker: ") + std::strerror(errno));
    ProcessSpec spec(program.string(), {"--worker-channel", std::to_string(kChildChannelFd)});
    spec.env = env;
    m_logs.push_back(std::make_unique<UnnamedFile>("train-worker"));
    spec.stderr_file = m_logs.back()->path();
    spec.channel_fd = pair[1];
    pid_t pid = -1;
    try {
        pid = spawn_process(spec);
    } catch (...) {
        ::close(pair[0]);
        ::close(pair[1]);
        throw;
    }
    ::close(pair[1]);  // the worker's end
    m_pids.push_back(pid);
    m_channels.push_back(pair[0]);
}

RolloutWorkers::~RolloutWorkers() {
    stop(std::uncaught_exceptions() > 0);
}

void RolloutWorkers::stop(bool kill) {
    for (size_t i = 0; i < m_pids.size(); ++i) {
        if (kill && m_pids[i] > 0) ::kill(m_pids[i], SIGKILL);
        if (m_channels[i] >= 0) ::close(m_channels[i]);
    }
    for (pid_t pid : m_pids) {
        if (pid <= 0) continue;
        try {
            wait_process(pid);
        } catch (...) {
        }
    }
    m_pids.clear();
    m_channels.clear();
}

void RolloutWorkers::fail(size_t i, const std::string& what, int code) {
    throw Error("rollout worker " + std::to_string(i) + " " + what + ":\n" + m_logs.at(i)->tail(1500),
                as_exit_code(code));
}

void RolloutWorkers::start(size_t i, const fs::path& dir) {
    try {
        send_line(m_channels.at(i), dir.string());
    } catch (const Error& e) {
        fail(i, std::string("cannot be reached (") + e.what() + ")", 1);
    }
}

void RolloutWorkers::finish(size_t i) {
    auto answer = read_line(m_channels.at(i));
    if (answer && *answer == "ok") return;
    if (answer && answer->rfind("fail ", 0) == 0)
        fail(i, "failed (exit " + answer->substr(5) + ")", std::stoi(answer->substr(5)));
    // The worker ended without answering: it crashed or was killed.
    ::close(m_channels[i]);
    m_channels[i] = -1;
    Exit exit = wait_process(m_pids[i]);
    m_pids[i] = -1;
    fail(i, "died (exit " + std::to_string(exit.code) + ")", exit.code);
}

void serve_rollouts(int fd) {
    while (auto dir = read_line(fd)) {
        int code = 0;
        try {
            run_worker(*dir);
        } catch (const std::exception& e) {
            code = report_failure("train worker", e);  // the message goes to the worker's log
        }
        send_line(fd, code == 0 ? "ok" : "fail " + std::to_string(code));
    }
}

}  // namespace crossroads::qnet
