#pragma once
// Test fixtures shared by every test binary: small networks built from data/fixtures/ sources,
// paths to the repository and to ../shared, and the rule for the real data.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace crossroads::test {

std::filesystem::path source_dir();   // the repository
std::filesystem::path shared_dir();   // ../shared
std::filesystem::path fixture_dir();  // build/fixtures (generated, cached)

// Builds data/fixtures/<name>.nod.xml + .edg.xml (+ .con.xml if present) with netconvert into
// build/fixtures/<name>.net.xml once per build and returns its path. A variant "<base>-<what>"
// without nodes of its own takes <base>.nod.xml (the same junctions, other edges or lanes).
std::filesystem::path fixture_net(const std::string& name);

// A fresh empty scratch directory under build/fixtures/scratch/<name>.
std::filesystem::path scratch_dir(const std::string& name);

// A copy of the scenario pack data/fixtures/calib/cross (a signalised cross with its routes and
// counts) in scratch_dir(name)/scenario; with `far_counts` its counts are counts-far.csv, far
// from what its routes carry.
std::filesystem::path cross_scenario(const std::string& name, bool far_counts = false);

// Writes `source` to `out` (which may be `source`) with each edit's first text replaced by its
// second, at its first occurrence, and returns `out`. An edit whose text the file lacks throws,
// so a changed fixture cannot make a test edit nothing.
using Edits = std::vector<std::pair<std::string, std::string>>;
std::filesystem::path write_edited(const std::filesystem::path& source, const std::filesystem::path& out,
                                   const Edits& edits);

// The Chattanooga corridor in ../shared/data/chattanooga_shallowford. Returns an empty path
// when it is absent; a test then calls GTEST_SKIP() unless CI=true, where it must fail
// (require_real_data does both).
std::filesystem::path chattanooga_dir();
bool real_data_available();

// Fields of one CSV line split the simplest way (double quotes toggle quoting, no escapes), so
// that tests can compute expected figures from raw files independently of the readers under test.
std::vector<std::string> naive_csv_fields(const std::string& line);

}  // namespace crossroads::test

// Use at the start of a test that needs ../shared/data: skips locally, fails in CI.
#define CROSSROADS_REQUIRE_REAL_DATA()                                                    \
    do {                                                                                  \
        if (!::crossroads::test::real_data_available()) {                                 \
            if (std::getenv("CI") && std::string(std::getenv("CI")) == "true")            \
                FAIL() << "real data missing: " << ::crossroads::test::chattanooga_dir(); \
            GTEST_SKIP() << "real data not found in ../shared/data";                      \
        }                                                                                 \
    } while (0)
