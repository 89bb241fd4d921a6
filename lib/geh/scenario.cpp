#include "geh/scenario.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"

namespace crossroads::geh {
namespace fs = std::filesystem;

namespace {
void require_file(const fs::path& file, const std::string& what) {
    if (!fs::is_regular_file(file))
        throw InputError(file.string(), "missing " + what +
                                            " (a scenario directory needs net.net.xml, movements.csv, "
                                            "counts.csv and routes.rou.xml; see docs/formats.md section 3)");
}
}  // namespace

Scenario load_scenario(const fs::path& dir) {
    Scenario s;
    s.paths.dir = dir;
    if (!fs::is_directory(dir))
        throw InputError(dir.string(), "not a scenario directory (it does not exist or is not a directory)");
    require_file(s.paths.net(), "network");
    require_file(s.paths.movements(), "movement table");
    require_file(s.paths.counts(), "counts");
    require_file(s.paths.routes(), "route file");
    s.net = net::Network::load(s.paths.net());
    s.movements = movements::read_csv(s.paths.movements());
    s.counts = counts::read_counts(s.paths.counts());
    s.routes = demand::read_routes(s.paths.routes());
    if (s.counts.rows.empty()) throw InputError(s.paths.counts().string(), "no counts");
    if (fs::exists(s.paths.manifest())) {
        try {
            s.manifest = nlohmann::json::parse(read_file(s.paths.manifest()));
        } catch (const nlohmann::json::exception& e) {
            throw InputError(s.paths.manifest().string(), std::string("not JSON: ") + e.what());
        }
    }
    return s;
}

}  // namespace crossroads::geh
