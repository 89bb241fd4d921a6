// Child processes: an output file without a name, and a channel descriptor the child finds at 3.
#include "core/process.hpp"

#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <string>

using namespace crossroads;

TEST(Process, UnnamedFileTakesAChildsOutputAndLeavesNoName) {
    UnnamedFile log("test");
    ProcessSpec spec("sh", {"-c", "echo one; echo two >&2; readlink /proc/self/fd/1"});
    spec.stdout_file = spec.stderr_file = log.path();
    EXPECT_EQ(wait_process(spawn_process(spec)).code, 0);
    const std::string text = log.text();
    const std::string made_in = (std::filesystem::temp_directory_path() / "crossroads-test-").string();
    EXPECT_EQ(text.rfind("one\ntwo\n" + made_in, 0), 0u) << text;
    EXPECT_NE(text.find(" (deleted)\n"), std::string::npos) << text;
    EXPECT_EQ(log.tail(8), text.substr(text.size() - 8));
    EXPECT_EQ(log.tail(100000), text);
}

TEST(Process, TheChildFindsItsChannelAtDescriptor3) {
    int pair[2];
    ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair), 0);
    ProcessSpec spec("sh", {"-c", "read line <&3; echo \"got $line\" >&3"});
    spec.channel_fd = pair[1];
    pid_t pid = spawn_process(spec);
    ::close(pair[1]);
    ASSERT_EQ(::write(pair[0], "ping\n", 5), 5);
    char buffer[64] = {};
    std::string answer;
    for (ssize_t n; answer.find('\n') == std::string::npos && (n = ::read(pair[0], buffer, sizeof buffer)) > 0;)
        answer.append(buffer, static_cast<size_t>(n));
    EXPECT_EQ(answer, "got ping\n");
    EXPECT_EQ(wait_process(pid).code, 0);
    ::close(pair[0]);
}
