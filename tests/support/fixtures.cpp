#include "support/fixtures.hpp"

#include "core/output.hpp"
#include "sumo/tools.hpp"

#include <fstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace crossroads::test {
namespace fs = std::filesystem;

fs::path source_dir() {
    return CROSSROADS_SOURCE_DIR;
}
fs::path shared_dir() {
    return fs::weakly_canonical(fs::path(CROSSROADS_SHARED_DIR));
}
fs::path fixture_dir() {
    return CROSSROADS_FIXTURE_DIR;
}

fs::path fixture_net(const std::string& name) {
    fs::create_directories(fixture_dir());
    fs::path out = fixture_dir() / (name + ".net.xml");
    // Tests run in parallel (ctest -j): a lock file keeps two of them from building one net.
    fs::path lock_path = fixture_dir() / (name + ".lock");
    int fd = ::open(lock_path.c_str(), O_CREAT | O_RDWR, 0644);
    ::flock(fd, LOCK_EX);
    fs::path src = source_dir() / "data" / "fixtures";
    bool stale = !fs::exists(out) || fs::last_write_time(out) < fs::last_write_time(src / (name + ".edg.xml"));
    if (stale) {
        fs::path nodes = src / (name + ".nod.xml");
        if (!fs::exists(nodes) && name.find('-') != std::string::npos)
            nodes = src / (name.substr(0, name.find('-')) + ".nod.xml");
        std::vector<std::string> args{"--node-files", nodes.string(), "--edge-files",
                                      (src / (name + ".edg.xml")).string()};
        if (fs::exists(src / (name + ".con.xml"))) {
            args.push_back("--connection-files");
            args.push_back((src / (name + ".con.xml")).string());
        }
        if (fs::exists(src / (name + ".tll.xml"))) {
            args.push_back("--tllogic-files");
            args.push_back((src / (name + ".tll.xml")).string());
        }
        fs::path tmp = fixture_dir() / (name + ".net.xml.tmp");
        args.insert(args.end(), {"--output-file", tmp.string(), "--no-warnings", "true"});
        sumo::run_tool("netconvert", args);
        fs::rename(tmp, out);
    }
    ::flock(fd, LOCK_UN);
    ::close(fd);
    return out;
}

fs::path scratch_dir(const std::string& name) {
    fs::path dir = fixture_dir() / "scratch" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

fs::path cross_scenario(const std::string& name, bool far_counts) {
    auto dir = scratch_dir(name) / "scenario";
    fs::copy(source_dir() / "data/fixtures/calib/cross", dir, fs::copy_options::recursive);
    if (far_counts)
        fs::copy_file(source_dir() / "data/fixtures/calib/counts-far.csv", dir / "counts.csv",
                      fs::copy_options::overwrite_existing);
    return dir;
}

fs::path write_edited(const fs::path& source, const fs::path& out, const Edits& edits) {
    std::string text = read_file(source);
    for (const auto& [from, to] : edits) {
        auto at = text.find(from);
        if (at == std::string::npos)
            throw std::runtime_error("write_edited: '" + from + "' is not in " + source.string());
        text.replace(at, from.size(), to);
    }
    std::ofstream(out) << text;
    return out;
}

fs::path chattanooga_dir() {
    return shared_dir() / "data" / "chattanooga_shallowford";
}

std::vector<std::string> naive_csv_fields(const std::string& line) {
    std::vector<std::string> fields;
    std::string current;
    bool quoted = false;
    for (char c : line) {
        if (c == '"') {
            quoted = !quoted;
        } else if (c == ',' && !quoted) {
            fields.push_back(current);
            current.clear();
        } else {
            current += c;
        }
    }
    fields.push_back(current);
    return fields;
}

bool real_data_available() {
    return fs::exists(chattanooga_dir() / "tmc_15min_long.csv");
}

}  // namespace crossroads::test
