// Finding 4 of issue 12: an interrupted run removes its partial output and stops its children.
// The interrupt is sent to a child process of the test (the handling ends the process).
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/output.hpp"
#include "core/process.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <functional>
#include <thread>

using namespace crossroads;
namespace fs = std::filesystem;

namespace {

// Runs `body` in a child process that handles interrupts; returns how the child ended.
// `before` runs in the child first, before handle_interrupts (what a library or the shell did).
int in_child(
    const std::function<void()>& body, const std::function<void()>& before = [] {}) {
    pid_t pid = ::fork();
    if (pid == 0) {
        ::alarm(60);  // a signal that is lost would leave the child waiting: SIGALRM ends it instead
        before();
        handle_interrupts();
        body();
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// In the child: an output being replaced, a child process running, then `signal` to itself.
void interrupted_replacement(const fs::path& dir, int signal) {
    OutputClaim claim(dir / "out", "test");
    StagingDir staging(claim);
    write_file_atomic(staging / "results.csv", "new\n");
    pid_t sleeper = spawn_process({"sleep", {"600"}});
    write_file_atomic(dir / "sleeper.pid", std::to_string(sleeper));
    ::kill(::getpid(), signal);
    for (;;) ::pause();  // the watcher thread ends the process
}

void write_previous_output(const fs::path& dir) {
    OutputClaim claim(dir / "out", "test");
    StagingDir staging(claim);
    write_file_atomic(staging / "results.csv", "previous\n");
    staging.commit();
}

void expect_clean_after(
    const fs::path& dir, int signal, const std::function<void()>& before = [] {}) {
    write_previous_output(dir);
    EXPECT_EQ(in_child([&] { interrupted_replacement(dir, signal); }, before), 128 + signal);
    // The previous output is intact; no partial directory, temporary or lock file is left.
    EXPECT_EQ(read_file(dir / "out" / "results.csv"), "previous\n");
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{"out", "sleeper.pid"}));
    // The child process was stopped (and reaped).
    pid_t sleeper = static_cast<pid_t>(std::stol(read_file(dir / "sleeper.pid")));
    EXPECT_EQ(::kill(sleeper, 0), -1);
    EXPECT_EQ(errno, ESRCH);
}

}  // namespace

TEST(Interrupt, SigintRemovesThePartialOutputAndStopsChildren) {
    expect_clean_after(test::scratch_dir("interrupt_int"), SIGINT);
}

TEST(Interrupt, SigtermRemovesThePartialOutputAndStopsChildren) {
    expect_clean_after(test::scratch_dir("interrupt_term"), SIGTERM);
}

// eval links libraries, one of which starts a thread before main with every signal open, and a
// shell starts a background job with SIGINT ignored: `eval ... &` then `kill -INT` used to lose
// the signal in that thread (the run went on and exited 0). Both at once here.
TEST(Interrupt, ASignalTakenByAThreadStartedBeforeMainStillCleansUp) {
    expect_clean_after(test::scratch_dir("interrupt_early_thread"), SIGINT, [] {
        ::signal(SIGINT, SIG_IGN);
        std::thread([] {
            for (;;) ::pause();
        }).detach();
    });
}

TEST(Process, ChildrenRunInTheirOwnProcessGroupWithTheirExitCode) {
    pid_t pid = spawn_process({"sh", {"-c", "kill -STOP $$; exit 3"}});
    // Stopped by itself: it has run setpgid by then.
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, WUNTRACED), pid);
    EXPECT_TRUE(WIFSTOPPED(status));
    EXPECT_EQ(::getpgid(pid), pid);
    ::kill(pid, SIGCONT);
    Exit exit = wait_process(pid);
    EXPECT_EQ(exit.pid, pid);
    EXPECT_EQ(exit.code, 3);
}

TEST(Process, AMissingProgramIsAToolError) {
    EXPECT_THROW(spawn_process({"crossroads-no-such-program", {}}), ToolError);
}
