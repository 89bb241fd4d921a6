#include "core/process.hpp"

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/output.hpp"
#include "core/text.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <limits>

extern char** environ;

namespace crossroads {
namespace fs = std::filesystem;

namespace {

// PATH is searched before fork: between fork and exec only async-signal-safe calls are allowed
// (another thread may hold malloc's lock at the fork).
std::string find_program(const std::string& program) {
    if (program.find('/') != std::string::npos) return program;
    const char* path = std::getenv("PATH");
    for (const auto& dir : split(path ? path : "/usr/bin:/bin", ':')) {
        std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + program;
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    throw ToolError(program, 127, {"cannot start: not found in PATH"});
}

std::vector<char*> pointers(std::vector<std::string>& words) {
    std::vector<char*> p;
    for (auto& w : words) p.push_back(w.data());
    p.push_back(nullptr);
    return p;
}

[[noreturn]] void child_fail(const char* what) {
    (void)!::write(STDERR_FILENO, what, std::strlen(what));
    ::_exit(127);
}

void redirect(const char* file, int fd) {
    int opened = ::open(file, fd == STDIN_FILENO ? O_RDONLY : (O_WRONLY | O_CREAT | O_TRUNC), 0644);
    if (opened < 0) child_fail("cannot open a redirection file\n");
    ::dup2(opened, fd);
    ::close(opened);
}

// In the child, before exec: its own process group, killed with this process, signals as new.
[[noreturn]] void exec_child(pid_t parent, const ProcessSpec& spec, const std::string& path, char** argv, char** envp) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) ::signal(s, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    redirect("/dev/null", STDIN_FILENO);
    redirect(spec.stdout_file.c_str(), STDOUT_FILENO);
    if (spec.stderr_file == spec.stdout_file)
        ::dup2(STDOUT_FILENO, STDERR_FILENO);
    else
        redirect(spec.stderr_file.c_str(), STDERR_FILENO);
    if (spec.channel_fd >= 0) {
        if (spec.channel_fd == kChildChannelFd) {
            ::fcntl(kChildChannelFd, F_SETFD, 0);  // dup2 onto itself would keep close-on-exec
        } else if (::dup2(spec.channel_fd, kChildChannelFd) < 0) {
            child_fail("cannot pass the channel descriptor\n");
        }
    }
    if (!spec.working_dir.empty() && ::chdir(spec.working_dir.c_str()) != 0)
        child_fail("cannot enter the working directory\n");
    ::execve(path.c_str(), argv, envp);
    child_fail("cannot execute the program\n");
}

}  // namespace

UnnamedFile::UnnamedFile(const std::string& what) {
    std::string name = temp_template(what);
    m_fd = ::mkostemp(name.data(), O_CLOEXEC);
    if (m_fd < 0) throw Error("cannot create a file for " + what + ": " + std::strerror(errno));
    ::unlink(name.c_str());
}

UnnamedFile::~UnnamedFile() {
    ::close(m_fd);
}

std::string UnnamedFile::path() const {
    return "/proc/self/fd/" + std::to_string(m_fd);
}

std::string UnnamedFile::tail(size_t bytes) const {
    struct stat st {};
    if (::fstat(m_fd, &st) != 0) return "";
    const auto size = static_cast<uintmax_t>(st.st_size);
    auto at = static_cast<off_t>(size > bytes ? size - bytes : 0);
    std::string text;
    char buffer[65536];
    for (;;) {
        ssize_t n = ::pread(m_fd, buffer, sizeof buffer, at);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        text.append(buffer, static_cast<size_t>(n));
        at += n;
    }
    return text;
}

std::string UnnamedFile::text() const {
    return tail(std::numeric_limits<size_t>::max());
}

pid_t spawn_process(const ProcessSpec& spec) {
    std::string path = find_program(spec.program);
    std::vector<std::string> argv_s{spec.program};
    argv_s.insert(argv_s.end(), spec.args.begin(), spec.args.end());
    std::vector<std::string> env_s;
    if (spec.env)
        env_s = *spec.env;
    else
        for (char** e = environ; *e; ++e) env_s.emplace_back(*e);
    auto argv = pointers(argv_s);
    auto envp = pointers(env_s);
    pid_t parent = ::getpid();
    pid_t pid = -1;
    // Registered in the same step as the fork, so an interrupt cannot miss the child.
    uninterrupted([&] {
        pid = ::fork();
        if (pid == 0) exec_child(parent, spec, path, argv.data(), envp.data());
        if (pid > 0) {
            ::setpgid(pid, pid);  // also here: the interrupt may come before the child ran setpgid
            kill_on_interrupt(pid);
        }
    });
    if (pid < 0) throw ToolError(spec.program, 127, {std::string("cannot start: ") + std::strerror(errno)});
    return pid;
}

Exit wait_process(pid_t pid) {
    int status = 0;
    pid_t done = -1;
    while ((done = ::waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
    }
    if (done < 0) throw Error(std::string("waiting for a child process: ") + std::strerror(errno));
    forget_child(done);
    return {done, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)};
}

}  // namespace crossroads
