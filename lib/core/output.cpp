#include "core/output.hpp"

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>
#include <system_error>
#include <utility>

namespace crossroads {
namespace fs = std::filesystem;

namespace {

std::string pid_text() {
    return std::to_string(::getpid());
}

fs::path temporary_beside(const fs::path& target, const std::string& tag) {
    return target.parent_path() / ("." + target.filename().string() + "." + tag + "-" + pid_text());
}

// "DIR/" names DIR; "." and ".." keep their meaning.
fs::path without_trailing_slash(fs::path p) {
    p = p.lexically_normal();
    if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
    return p;
}

// Absolute, symbolic links resolved as far as the path exists, for comparing paths.
fs::path resolved(const fs::path& p) {
    return without_trailing_slash(fs::weakly_canonical(fs::absolute(p)));
}

// Whether `inner` is `outer` or lies below it.
bool within(const fs::path& inner, const fs::path& outer) {
    auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
    return o == outer.end();
}

// A process that no longer runs (a PID of another user's live process counts as running).
bool pid_gone(const std::string& digits) {
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
        return false;
    pid_t pid = static_cast<pid_t>(std::stol(digits));
    return pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH;
}

// The PID in `name` after `prefix`, if `name` is prefix + digits.
std::string pid_after(const std::string& name, const std::string& prefix) {
    return name.rfind(prefix, 0) == 0 ? name.substr(prefix.size()) : std::string();
}

// Removes what killed runs left beside `target`: "<name>.partial-PID" (a staging directory),
// "<name>.cases-PID" (the sweep directory of older versions), ".<name>.tmp-PID" (a file being
// written). "<name>.old-PID" is a previous output moved aside for a replacement that never
// finished: it goes back into place when the target is missing.
void remove_stale(const fs::path& target) {
    const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    const std::string name = target.filename().string();
    std::error_code ec;
    std::vector<fs::path> stale;
    for (const auto& entry : fs::directory_iterator(parent, ec)) {
        const std::string entry_name = entry.path().filename().string();
        for (const std::string& prefix : {name + ".partial-", name + ".cases-", "." + name + ".tmp-", name + ".old-"})
            if (pid_gone(pid_after(entry_name, prefix))) stale.push_back(entry.path());
    }
    for (const auto& path : stale) {
        if (path.filename().string().rfind(name + ".old-", 0) == 0 && !fs::exists(fs::symlink_status(target))) {
            fs::rename(path, target, ec);
            continue;
        }
        fs::remove_all(path, ec);
        if (!ec) std::fprintf(stderr, "removed %s, left by an interrupted run\n", path.c_str());
    }
}

std::string marker_of(const fs::path& dir) {
    std::ifstream in(dir / kMarkerFile);
    std::string line;
    std::getline(in, line);
    return trim(line);
}

// An existing target may be replaced only when nothing in it would be lost that this command
// did not write: an empty directory, or a previous output of the same command.
void check_replaceable(const fs::path& target, const std::string& command) {
    const auto status = fs::symlink_status(target);
    if (!fs::exists(status)) return;
    const std::string shown = "output directory " + target.string();
    if (fs::is_symlink(status))
        throw UsageError(shown + " is a symbolic link: give the directory itself, or a new directory");
    if (!fs::is_directory(status))
        throw UsageError(shown + " is an existing file, which is never replaced by a directory: choose another name");
    if (fs::is_empty(target)) return;
    const std::string marker = marker_of(target);
    if (marker == "crossroads " + command) return;
    if (!marker.empty())
        throw UsageError(shown + " holds an output of '" + marker + "', not of " + command +
                         ": choose another directory, or remove it yourself");
    throw UsageError(shown + " exists and is not an output of " + command + " (no " + kMarkerFile +
                     " in it), so it is not replaced: choose a new directory, or remove this one yourself if "
                     "nothing in it is needed");
}

// Writing `target` must not delete or overwrite what the command reads, nor the directory the
// user is in.
void check_apart_from_inputs(const fs::path& target, const std::vector<fs::path>& inputs) {
    const fs::path out = resolved(target);
    const std::string shown = "output directory " + target.string();
    for (const auto& input : inputs) {
        if (input.empty()) continue;
        const fs::path in = resolved(input);
        if (in == out)
            throw UsageError(shown + " is the input " + input.string() +
                             ": writing it would delete the input; "
                             "choose another directory");
        if (within(in, out))
            throw UsageError(
                shown + " contains the input " + input.string() +
                ": replacing it would delete the input; choose a directory of its own, outside the inputs");
        if (within(out, in))
            throw UsageError(shown + " lies inside the input " + input.string() +
                             ": choose a directory outside the inputs");
    }
    if (within(resolved(fs::current_path()), out))
        throw UsageError(shown + " is the current directory or contains it: choose a directory of its own, e.g. " +
                         (target / "out").string());
}

void make_parent(const fs::path& target) {
    if (target.parent_path().empty()) return;
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec)
        throw UsageError("output directory " + target.string() + ": cannot create " + target.parent_path().string() +
                         " (" + ec.message() + "): choose a directory you can write");
}

// flock on ".<name>.lock" beside the target: released by the kernel however the holder ends.
// The file is removed on release; a lock taken on a file another run just removed is retried.
int take_lock(const fs::path& lock, const fs::path& target) {
    for (;;) {
        int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0)
            throw UsageError("output directory " + target.string() + ": cannot write " + lock.string() + " (" +
                             std::strerror(errno) + "): choose a directory you can write");
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            char holder[32] = {0};
            (void)!::pread(fd, holder, sizeof holder - 1, 0);
            ::close(fd);
            const std::string who = trim(holder).empty() ? "" : "process " + trim(holder) + ", ";
            throw UsageError("output directory " + target.string() + " is being written by another run (" + who +
                             "lock " + lock.string() + "): wait until it ends, or choose another directory");
        }
        struct stat held {
        }, named{};
        if (::fstat(fd, &held) == 0 && ::stat(lock.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
            held.st_dev == named.st_dev) {
            std::string pid = pid_text() + "\n";
            (void)!::ftruncate(fd, 0);
            (void)!::pwrite(fd, pid.data(), pid.size(), 0);
            return fd;
        }
        ::close(fd);
    }
}

void release_lock(const fs::path& lock, int fd) {
    ::unlink(lock.c_str());
    ::close(fd);
    keep_on_interrupt(lock);
}

// Staging path -> target, for user_paths(). Kept after the staging directory is gone: the
// message naming it is printed later.
std::mutex aliases_lock;
std::vector<std::pair<std::string, std::string>>& aliases() {
    static std::vector<std::pair<std::string, std::string>> a;
    return a;
}

}  // namespace

void write_file_atomic(const fs::path& path, const std::string& content) {
    AtomicFile file(path);
    file.stream() << content;
    file.commit();
}

AtomicFile::AtomicFile(fs::path target) : m_target(std::move(target)), m_temporary(temporary_beside(m_target, "tmp")) {
    if (!m_target.parent_path().empty()) fs::create_directories(m_target.parent_path());
    remove_stale(m_target);
    remove_on_interrupt(m_temporary);
    m_stream.open(m_temporary, std::ios::binary | std::ios::trunc);
    if (!m_stream)
        throw UsageError("cannot write " + m_target.string() + " (" + std::strerror(errno) +
                         "): choose an output you can write");
}

AtomicFile::~AtomicFile() {
    if (!m_committed) {
        m_stream.close();
        std::error_code ec;
        fs::remove(m_temporary, ec);
        keep_on_interrupt(m_temporary);
    }
}

void AtomicFile::commit() {
    m_stream.flush();
    if (!m_stream) throw UsageError("error while writing " + m_target.string() + " (is the disk full?)");
    m_stream.close();
    uninterrupted([&] {
        fs::rename(m_temporary, m_target);
        keep_on_interrupt(m_temporary);
        m_committed = true;
    });
}

OutputClaim::OutputClaim(fs::path target, std::string command, const std::vector<fs::path>& inputs)
    : m_target(without_trailing_slash(std::move(target))), m_command(std::move(command)) {
    if (m_target.empty()) throw UsageError("no output directory given");
    check_apart_from_inputs(m_target, inputs);
    make_parent(m_target);
    m_lock = m_target.parent_path() / ("." + m_target.filename().string() + ".lock");
    m_lock_fd = take_lock(m_lock, m_target);
    remove_on_interrupt(m_lock);
    try {
        remove_stale(m_target);
        check_replaceable(m_target, m_command);
    } catch (...) {
        release_lock(m_lock, m_lock_fd);
        throw;
    }
}

OutputClaim::~OutputClaim() {
    release_lock(m_lock, m_lock_fd);
}

StagingDir::StagingDir(const OutputClaim& claim)
    : m_target(claim.target()),
      m_command(claim.command()),
      m_staging(m_target.parent_path() / (m_target.filename().string() + ".partial-" + pid_text())) {
    {
        std::lock_guard<std::mutex> hold(aliases_lock);
        aliases().emplace_back(m_staging.string(), m_target.string());
    }
    remove_on_interrupt(m_staging);
    std::error_code ec;
    fs::remove_all(m_staging, ec);  // this process's own, from an earlier staging of the same target
    fs::create_directories(m_staging, ec);
    if (ec) throw UsageError("output directory " + m_target.string() + ": cannot create it (" + ec.message() + ")");
    write_file_atomic(m_staging / kMarkerFile, "crossroads " + claim.command() + "\n");
}

StagingDir::~StagingDir() {
    if (!m_committed) {
        std::error_code ec;
        fs::remove_all(m_staging, ec);
        keep_on_interrupt(m_staging);
    }
}

void StagingDir::commit() {
    fs::path previous;
    uninterrupted([&] {
        check_replaceable(m_target, m_command);  // again: the lock keeps out other runs, not other programs
        if (!fs::exists(fs::symlink_status(m_target))) {
            fs::rename(m_staging, m_target);
            keep_on_interrupt(m_staging);
        } else if (::renameat2(AT_FDCWD, m_staging.c_str(), AT_FDCWD, m_target.c_str(), RENAME_EXCHANGE) == 0) {
            previous = m_staging;  // now the previous output, still removed if interrupted
        } else {
            // A file system without atomic exchange: two renames, the previous output kept aside
            // under a name the next run puts back if this one dies in between.
            previous = m_target.parent_path() / (m_target.filename().string() + ".old-" + pid_text());
            remove_on_interrupt(previous);
            fs::rename(m_target, previous);
            fs::rename(m_staging, m_target);
            keep_on_interrupt(m_staging);
        }
        m_committed = true;
    });
    if (!previous.empty()) {
        std::error_code ec;
        fs::remove_all(previous, ec);
        keep_on_interrupt(previous);
    }
}

std::string temp_template(const std::string& what) {
    return (fs::temp_directory_path() / ("crossroads-" + what + "-XXXXXX")).string();
}

TempDir::TempDir(const std::string& what) {
    std::string name = temp_template(what);
    std::vector<char> buffer(name.begin(), name.end());
    buffer.push_back('\0');
    // Registered before it exists and in one step with its creation, so an interrupt in between
    // cannot leave it behind.
    uninterrupted([&] {
        if (::mkdtemp(buffer.data()) == nullptr)
            throw Error("cannot create a temporary directory " + name + ": " + std::strerror(errno));
        m_path = buffer.data();
        remove_on_interrupt(m_path);
    });
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(m_path, ec);
    keep_on_interrupt(m_path);
}

std::string user_paths(std::string text) {
    std::lock_guard<std::mutex> hold(aliases_lock);
    for (const auto& [staging, target] : aliases())
        for (size_t pos = 0; (pos = text.find(staging, pos)) != std::string::npos; pos += target.size())
            text.replace(pos, staging.size(), target);
    return text;
}

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string(), "cannot open file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace crossroads
