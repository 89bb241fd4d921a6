#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

using namespace crossroads;
namespace fs = std::filesystem;

TEST(Output, AtomicFileAppearsOnlyOnCommit) {
    fs::path dir = test::scratch_dir("atomic");
    {
        AtomicFile file(dir / "a.txt");
        file.stream() << "hello";
        EXPECT_FALSE(fs::exists(dir / "a.txt"));
    }
    EXPECT_FALSE(fs::exists(dir / "a.txt"));
    EXPECT_TRUE(fs::is_empty(dir));
    write_file_atomic(dir / "b.txt", "world");
    EXPECT_EQ(read_file(dir / "b.txt"), "world");
}

namespace {
// The message of the UsageError that claiming `target` throws ("" when the claim is granted).
std::string refusal(const fs::path& target, const std::string& command, const std::vector<fs::path>& inputs = {}) {
    try {
        OutputClaim claim(target, command, inputs);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

// A PID that no longer runs: a child that has exited and been reaped.
pid_t dead_pid() {
    pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    ::waitpid(pid, nullptr, 0);
    return pid;
}
}  // namespace

TEST(Output, StagingDirIsRemovedWithoutCommit) {
    fs::path dir = test::scratch_dir("staging");
    {
        OutputClaim claim(dir / "result", "test");
        StagingDir out(claim);
        write_file_atomic(out / "x.csv", "1\n");
        EXPECT_FALSE(fs::exists(dir / "result"));
    }
    EXPECT_TRUE(fs::is_empty(dir));  // no partial directory, no lock file
    {
        OutputClaim claim(dir / "result", "test");
        StagingDir out(claim);
        write_file_atomic(out / "x.csv", "2\n");
        out.commit();
    }
    EXPECT_EQ(read_file(dir / "result" / "x.csv"), "2\n");
    EXPECT_EQ(read_file(dir / "result" / kMarkerFile), "crossroads test\n");
    {
        OutputClaim claim(dir / "result", "test");
        StagingDir out(claim);
        write_file_atomic(out / "y.csv", "3\n");
        out.commit();
    }
    EXPECT_FALSE(fs::exists(dir / "result" / "x.csv"));  // replaced whole
    EXPECT_TRUE(fs::exists(dir / "result" / "y.csv"));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // nothing beside it
}

TEST(Output, TempDirIsPrivateAndGoesWithEverythingInIt) {
    fs::path where;
    {
        TempDir scratch("test");
        where = scratch.path();
        EXPECT_EQ(where.parent_path(), fs::temp_directory_path());
        EXPECT_EQ(where.filename().string().rfind("crossroads-test-", 0), 0u) << where;
        ASSERT_TRUE(fs::is_directory(where));
        EXPECT_EQ(fs::status(where).permissions() & fs::perms::all, fs::perms::owner_all);  // mkdtemp's 0700
        write_file_atomic(scratch / "stats.xml", "<statistics/>\n");
        TempDir other("test");
        EXPECT_NE(other.path(), where);
    }
    EXPECT_FALSE(fs::exists(where));
}

// Finding 1 of issue 12: --out deleted what was there, even the input.
TEST(Output, ClaimRefusesWhatTheCommandDidNotWrite) {
    fs::path dir = test::scratch_dir("claim_refuses");
    fs::create_directories(dir / "reports" / "other");
    write_file_atomic(dir / "reports" / "other" / "report.md", "someone's report\n");
    EXPECT_NE(refusal(dir / "reports", "geh-report").find("is not an output of geh-report"), std::string::npos);
    EXPECT_NE(refusal(dir / "reports", "geh-report").find("choose a new directory, or remove this one yourself"),
              std::string::npos);
    write_file_atomic(dir / "file.txt", "keep\n");
    EXPECT_NE(refusal(dir / "file.txt", "eval").find("is an existing file, which is never replaced"),
              std::string::npos);
    // A previous output of another command is not replaced either.
    fs::create_directories(dir / "pack");
    write_file_atomic(dir / "pack" / kMarkerFile, "crossroads reconstruct\n");
    EXPECT_NE(refusal(dir / "pack", "eval").find("holds an output of 'crossroads reconstruct', not of eval"),
              std::string::npos);
    // Nothing was removed, and no lock file is left.
    EXPECT_EQ(read_file(dir / "reports" / "other" / "report.md"), "someone's report\n");
    EXPECT_EQ(read_file(dir / "file.txt"), "keep\n");
    EXPECT_FALSE(fs::exists(dir / ".reports.lock"));
    // An empty directory and a previous output of the same command may be replaced.
    fs::create_directories(dir / "empty");
    EXPECT_EQ(refusal(dir / "empty", "eval"), "");
    EXPECT_EQ(refusal(dir / "pack", "reconstruct"), "");
}

TEST(Output, ClaimRefusesInputsAndTheCurrentDirectory) {
    fs::path dir = test::scratch_dir("claim_inputs");
    fs::create_directories(dir / "networks" / "demo");
    write_file_atomic(dir / "networks" / "demo" / "net.net.xml", "<net/>\n");
    const std::vector<fs::path> inputs{dir / "networks" / "demo"};
    EXPECT_NE(refusal(dir / "networks" / "demo", "eval", inputs).find("is the input"), std::string::npos);
    EXPECT_NE(refusal(dir / "networks" / "demo/", "eval", inputs).find("is the input"), std::string::npos);
    EXPECT_NE(refusal(dir / "networks", "eval", inputs).find("contains the input"), std::string::npos);
    EXPECT_NE(refusal(dir / "networks" / "demo" / "out", "eval", inputs).find("lies inside the input"),
              std::string::npos);
    EXPECT_NE(refusal(dir / "networks" / ".." / "networks" / "demo", "eval", inputs).find("is the input"),
              std::string::npos);
    EXPECT_NE(refusal(".", "eval").find("is the current directory or contains it"), std::string::npos);
    EXPECT_NE(refusal("..", "eval").find("is the current directory or contains it"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "networks" / "demo" / "net.net.xml"));
    EXPECT_EQ(refusal(dir / "networks" / "demo-eval", "eval", inputs), "");  // beside the input is fine
}

TEST(Output, ASecondWriterFailsAtOnce) {
    fs::path dir = test::scratch_dir("claim_lock");
    OutputClaim first(dir / "out", "eval");
    EXPECT_TRUE(fs::exists(dir / ".out.lock"));
    EXPECT_NE(
        refusal(dir / "out", "eval").find("is being written by another run (process " + std::to_string(::getpid())),
        std::string::npos);
}

TEST(Output, AnUnwritableOutputIsAUsageError) {
    fs::path dir = test::scratch_dir("claim_unwritable");
    write_file_atomic(dir / "file", "x\n");
    // Below a file: no directory can be made there (root may write anywhere else).
    EXPECT_NE(refusal(dir / "file" / "out", "eval").find("cannot create"), std::string::npos);
    EXPECT_THROW(write_file_atomic(dir / "file" / "x.csv", "1\n"), std::exception);
}

// Finding 4: what a killed run left is removed by the next run over the same output, once its
// PID no longer runs; what a running process (or another output) has is left alone.
TEST(Output, TheNextClaimRemovesWhatKilledRunsLeft) {
    fs::path dir = test::scratch_dir("claim_stale");
    const std::string dead = std::to_string(dead_pid());
    const std::string alive = std::to_string(::getppid());
    for (const std::string& name :
         {"out.partial-" + dead, "out.cases-" + dead, "out.partial-" + alive, "other.partial-" + dead})
        fs::create_directories(dir / name / "sub");
    write_file_atomic(dir / (".out.tmp-" + dead), "half\n");
    { OutputClaim claim(dir / "out", "eval"); }
    EXPECT_FALSE(fs::exists(dir / ("out.partial-" + dead)));
    EXPECT_FALSE(fs::exists(dir / ("out.cases-" + dead)));
    EXPECT_FALSE(fs::exists(dir / (".out.tmp-" + dead)));
    EXPECT_TRUE(fs::exists(dir / ("out.partial-" + alive)));
    EXPECT_TRUE(fs::exists(dir / ("other.partial-" + dead)));
}

TEST(Output, APreviousOutputMovedAsideGoesBackIntoPlace) {
    fs::path dir = test::scratch_dir("claim_restore");
    const std::string dead = std::to_string(dead_pid());
    fs::create_directories(dir / ("out.old-" + dead));
    write_file_atomic(dir / ("out.old-" + dead) / kMarkerFile, "crossroads eval\n");
    { OutputClaim claim(dir / "out", "eval"); }
    EXPECT_EQ(read_file(dir / "out" / kMarkerFile), "crossroads eval\n");
    EXPECT_FALSE(fs::exists(dir / ("out.old-" + dead)));
}

// Finding 8 (with 6): messages name the output the user asked for, not the staging directory.
TEST(Output, MessagesNameTheTargetNotTheStagingDirectory) {
    fs::path dir = test::scratch_dir("claim_paths");
    OutputClaim claim(dir / "out", "reconstruct");
    StagingDir staging(claim);
    const std::string message = (staging / "net.net.xml").string() + ":3: bad";
    EXPECT_EQ(user_paths(message), (dir / "out" / "net.net.xml").string() + ":3: bad");
}

TEST(Output, Sha256OfKnownContent) {
    fs::path dir = test::scratch_dir("sha");
    write_file_atomic(dir / "abc", "abc");
    EXPECT_EQ(sha256_file((dir / "abc").string()), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}
