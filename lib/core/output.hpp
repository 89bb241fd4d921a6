#pragma once
// Outputs. The first rule: a command deletes or replaces only what it wrote itself.
// - An output directory is claimed first (OutputClaim): refused when it is an input, holds one
//   or lies inside one, is an existing file, or is an existing directory that is neither empty
//   nor a previous output of the same command (its marker file, kMarkerFile); a lock beside it
//   makes a second writer fail at once.
// - It is then built under "<target>.partial-<pid>" (StagingDir) and put in place by commit()
//   in one atomic exchange; destroying an uncommitted one removes what it wrote, and so does an
//   interrupt (core/interrupt.hpp). What a killed run left (its PID no longer running) is
//   removed by the next claim of the same target.
// - Files are written to a temporary name beside the target and renamed when complete.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace crossroads {

// Written into every output directory: "crossroads COMMAND".
inline constexpr const char* kMarkerFile = ".crossroads-output";

// Writes `content` to `path` atomically (temporary file in the same directory, then rename).
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// A file being written. Use stream(), then commit(); without commit() the temporary is removed.
class AtomicFile {
public:
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ofstream& stream() { return m_stream; }
    const std::filesystem::path& temporary_path() const { return m_temporary; }
    void commit();

private:
    std::filesystem::path m_target;
    std::filesystem::path m_temporary;
    std::ofstream m_stream;
    bool m_committed = false;
};

// The right of one run of `command` to write the directory `target` (see the rules above).
// Throws UsageError (exit 2) with what to do instead when the target may not be written.
// `inputs` are the files and directories the command reads.
class OutputClaim {
public:
    OutputClaim(std::filesystem::path target, std::string command,
                const std::vector<std::filesystem::path>& inputs = {});
    ~OutputClaim();
    OutputClaim(const OutputClaim&) = delete;
    OutputClaim& operator=(const OutputClaim&) = delete;

    const std::filesystem::path& target() const { return m_target; }
    const std::string& command() const { return m_command; }

private:
    std::filesystem::path m_target;
    std::string m_command;
    std::filesystem::path m_lock;
    int m_lock_fd = -1;
};

// A claimed output directory being built under "<target>.partial-<pid>"; commit() puts it in
// place, replacing the previous output of the same command.
class StagingDir {
public:
    explicit StagingDir(const OutputClaim& claim);
    ~StagingDir();
    StagingDir(const StagingDir&) = delete;
    StagingDir& operator=(const StagingDir&) = delete;

    // Where to write now (the staging directory).
    const std::filesystem::path& path() const { return m_staging; }
    std::filesystem::path operator/(const std::string& name) const { return m_staging / name; }
    const std::filesystem::path& target() const { return m_target; }
    void commit();

private:
    std::filesystem::path m_target;
    std::string m_command;
    std::filesystem::path m_staging;
    bool m_committed = false;
};

// "<temporary directory>/crossroads-<what>-XXXXXX": the mkstemp/mkdtemp template of every
// temporary file or directory a command makes (TempDir, UnnamedFile); TMPDIR is honoured.
std::string temp_template(const std::string& what);

// A private directory under the system's temporary one ("crossroads-<what>-XXXXXX"), for files a
// command writes and reads back itself (SUMO's statistic output): removed with everything in it
// when the object goes, and on Ctrl-C or SIGTERM.
class TempDir {
public:
    explicit TempDir(const std::string& what);
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }
    std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

private:
    std::filesystem::path m_path;
};

// `text` with every staging path of this process replaced by its target, so that messages name
// the directory the user asked for, not "DIR.partial-PID".
std::string user_paths(std::string text);

// Reads a whole file; throws InputError naming the file when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace crossroads
