#include "experiments/demand.hpp"

#include "core/scenario.hpp"
#include "counts/counts.hpp"
#include "eval/runner.hpp"
#include "movements/movements.hpp"

#include <algorithm>
#include <limits>

namespace crossroads::experiments {
namespace fs = std::filesystem;

std::map<std::string, double> counted_flow_vph(const fs::path& counts_csv, double window_seconds) {
    auto table = counts::read_counts(counts_csv);
    double begin = std::numeric_limits<double>::max();
    for (const auto& row : table.rows) begin = std::min(begin, row.begin);
    const double end = begin + window_seconds;
    std::map<std::string, double> vehicles;
    for (const auto& row : table.rows) {
        double overlap = std::min(row.end, end) - std::max(row.begin, begin);
        if (overlap <= 0 || row.end <= row.begin) continue;
        vehicles[row.intersection] += row.count * overlap / (row.end - row.begin);
    }
    for (auto& [site, n] : vehicles) n *= 3600.0 / window_seconds;
    return vehicles;
}

std::optional<double> PackInfo::demand_at(double scale) const {
    const auto& d = reference_junction().demand_vph;
    if (!d) return std::nullopt;
    return *d * scale;
}

const PackJunction* PackInfo::find(const std::string& id) const {
    for (const auto& j : junctions)
        if (j.id == id) return &j;
    return nullptr;
}

PackInfo read_pack(const fs::path& dir, const std::string& junctions, double window_seconds) {
    PackInfo pack;
    pack.dir = dir;
    pack.name = fs::absolute(dir).lexically_normal().filename().string();
    if (pack.name.empty()) pack.name = fs::absolute(dir).lexically_normal().parent_path().filename().string();
    eval::EvalConfig probe;
    probe.scenario = dir;
    probe.junctions = junctions;
    ScenarioPaths paths{dir};
    // Site names and counted flows, when the pack was made by reconstruct (hand-made test packs
    // have neither: their junctions go by id and the map's axis by demand scale).
    std::map<std::string, std::string> site_of;
    if (fs::exists(paths.movements()))
        for (const auto& m : movements::read_csv(paths.movements()).rows) site_of.emplace(m.junction, m.intersection);
    std::map<std::string, double> flow;
    fs::path counts = paths.counts();
    if (fs::exists(counts) && !site_of.empty()) flow = counted_flow_vph(counts, window_seconds);
    for (const auto& id : eval::check_inputs(probe)) {
        PackJunction j{id, id, std::nullopt};
        if (auto s = site_of.find(id); s != site_of.end()) {
            j.label = s->second;
            if (auto f = flow.find(s->second); f != flow.end()) j.demand_vph = f->second;
        }
        pack.junctions.push_back(j);
    }
    for (size_t i = 0; i < pack.junctions.size(); ++i)
        if (pack.junctions[i].demand_vph.value_or(-1) > pack.junctions[pack.reference].demand_vph.value_or(-1))
            pack.reference = i;
    return pack;
}

}  // namespace crossroads::experiments
