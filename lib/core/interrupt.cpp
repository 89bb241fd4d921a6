#include "core/interrupt.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

extern char* program_invocation_short_name;

namespace crossroads {
namespace fs = std::filesystem;

namespace {

// What an interrupt must undo. The watcher takes the lock and never gives it back (it ends the
// process), so a thread that registers, forgets or commits after the interrupt waits there
// until the process is gone: nothing new is started or put in place once cleanup began.
// Recursive because uninterrupted() steps register and forget paths themselves.
struct Registry {
    std::recursive_mutex lock;
    std::set<fs::path> paths;
    std::set<pid_t> children;
};

// Never destroyed: the watcher may still hold the lock while exit() runs static destructors.
Registry& registry() {
    static Registry* r = new Registry;
    return *r;
}

sigset_t interrupt_signals() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    return set;
}

[[noreturn]] void clean_up_and_exit(int signal) {
    Registry& r = registry();
    r.lock.lock();
    for (pid_t child : r.children) ::kill(-child, SIGKILL);
    for (pid_t child : r.children) {
        // Reaped here, or by the thread that was waiting for it (then ECHILD): either way gone.
        while (::waitpid(child, nullptr, 0) < 0 && errno == EINTR) {
        }
    }
    // A path is removed again while it is still there: a dying child may create an entry (its
    // log) while the tree is being removed, which makes one pass fail with ENOTEMPTY.
    size_t removed = 0;
    for (const auto& path : r.paths) {
        std::error_code ec;
        bool existed = fs::exists(fs::symlink_status(path, ec));
        for (int pass = 0; pass < 20 && fs::exists(fs::symlink_status(path, ec)); ++pass) fs::remove_all(path, ec);
        if (existed && !fs::exists(fs::symlink_status(path, ec))) ++removed;
    }
    const char* name = sigabbrev_np(signal);
    std::fprintf(stderr, "%s: interrupted by SIG%s: %zu child process%s stopped, %zu partial output%s removed\n",
                 program_invocation_short_name, name ? name : "?", r.children.size(),
                 r.children.size() == 1 ? "" : "es", removed, removed == 1 ? "" : "s");
    std::fflush(stderr);
    ::_exit(128 + signal);
}

// The write end of the pipe the signal handler writes the signal's number to; the watcher
// reads it. A handler, not only a blocked mask and sigwait: a library may start a thread before
// main (one of libsumo's dependencies does) whose mask lets the signal in, and a shell starts a
// background job with SIGINT ignored; a handler catches the signal in whichever thread gets it.
int g_signal_pipe = -1;

// Async-signal-safe: write() only. A full pipe means an interrupt is already on its way.
void forward_signal(int signal) {
    const int saved = errno;
    const unsigned char number = static_cast<unsigned char>(signal);
    [[maybe_unused]] ssize_t written = ::write(g_signal_pipe, &number, 1);
    errno = saved;
}

}  // namespace

void handle_interrupts() {
    static std::once_flag once;
    std::call_once(once, [] {
        int fds[2];
        if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
        g_signal_pipe = fds[1];
        sigset_t set = interrupt_signals();
        // Threads started from here on (libsumo's, the sweep's waiters) leave the signals to the
        // watcher; the handler serves any thread that still takes one.
        ::pthread_sigmask(SIG_BLOCK, &set, nullptr);
        std::thread([set, read_end = fds[0]] {
            ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
            unsigned char number = 0;
            while (::read(read_end, &number, 1) != 1) {
            }
            clean_up_and_exit(number);
        }).detach();
        struct sigaction action {};
        action.sa_handler = forward_signal;
        action.sa_flags = SA_RESTART;
        sigfillset(&action.sa_mask);
        for (int signal : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(signal, &action, nullptr);
    });
}

void remove_on_interrupt(const fs::path& path) {
    std::lock_guard<std::recursive_mutex> hold(registry().lock);
    registry().paths.insert(path);
}

void keep_on_interrupt(const fs::path& path) {
    std::lock_guard<std::recursive_mutex> hold(registry().lock);
    registry().paths.erase(path);
}

void uninterrupted(const std::function<void()>& step) {
    std::lock_guard<std::recursive_mutex> hold(registry().lock);
    step();
}

void kill_on_interrupt(pid_t pid) {
    std::lock_guard<std::recursive_mutex> hold(registry().lock);
    registry().children.insert(pid);
}

void forget_child(pid_t pid) {
    std::lock_guard<std::recursive_mutex> hold(registry().lock);
    registry().children.erase(pid);
}

}  // namespace crossroads
