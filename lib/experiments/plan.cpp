#include "experiments/plan.hpp"

#include "format/csv.hpp"

#include <algorithm>
#include <cmath>

namespace crossroads::experiments {
namespace fs = std::filesystem;

const char* experiment_name(Experiment e) {
    switch (e) {
        case Experiment::map_notl:
            return "map-notl";
        case Experiment::map_rv:
            return "map-rv";
        case Experiment::table3:
            return "table3";
        case Experiment::table3_right:
            return "table3-right";
        case Experiment::table3_notl:
            return "table3-notl";
        case Experiment::blackout:
            return "blackout";
        case Experiment::drop:
            return "drop";
        case Experiment::drop_notl:
            return "drop-notl";
        case Experiment::v2v:
            return "v2v";
    }
    return "?";
}

std::vector<double> map_scales(const Settings& s, const PackInfo& pack) {
    std::vector<double> scales(s.demand_fractions.begin(), s.demand_fractions.end());
    if (auto d = pack.reference_junction().demand_vph; d && *d > 0) scales.push_back(s.lowest_demand_vph / *d);
    for (double& x : scales) x = std::clamp(std::round(x * 1e4) / 1e4, 0.01, 10.0);  // eval's --demand-scale range
    std::sort(scales.begin(), scales.end());
    scales.erase(std::unique(scales.begin(), scales.end()), scales.end());
    return scales;
}

std::vector<std::string> rv_policies(const fs::path& dir) {
    std::vector<std::string> out{"go", "queue"};
    std::vector<std::string> files;
    std::error_code ec;
    // A file is an mlp weights file, or a TorchScript module when it ends in .pt; a folder is
    // what `make train` ships (policy.pt beside its training record).
    if (!dir.empty() && fs::is_directory(dir, ec))
        for (const auto& entry : fs::directory_iterator(dir, ec)) {
            if (entry.path().filename().string().front() == '.') continue;
            if (entry.is_regular_file())
                files.push_back((entry.path().extension() == ".pt" ? "torch:" : "mlp:") + entry.path().string());
            else if (entry.is_directory() && fs::is_regular_file(entry.path() / "policy.pt", ec))
                files.push_back("torch:" + (entry.path() / "policy.pt").string());
        }
    std::sort(files.begin(), files.end());
    out.insert(out.end(), files.begin(), files.end());
    return out;
}

namespace {

std::string scale_tag(double scale) {
    return "x" + format::csv_number(scale, 4);
}

// One cell's eval configuration: the settings' run length and seeds, lights-off mode, scale.
Cell make_cell(const PlanInput& in, Experiment e, const PackInfo& pack, const std::string& detail,
               std::vector<std::string> policies, std::vector<double> rates, int seeds, double scale,
               eval::LightsOff mode = eval::LightsOff::allway) {
    Cell cell;
    cell.experiment = e;
    cell.pack = pack.name;
    cell.name = pack.name + "/" + experiment_name(e) + "-" + detail;
    auto& c = cell.config;
    c.scenario = pack.dir;
    c.policies = std::move(policies);
    c.rv_rates = std::move(rates);
    c.steps = in.settings.steps;
    c.warmup = in.settings.warmup;
    c.seeds = seeds;
    c.notl = mode;
    c.demand_scale = scale;
    c.jobs = in.jobs;
    c.self = in.eval_program;
    c.out = in.runs / cell.name;
    return cell;
}

std::vector<std::string> with(std::vector<std::string> list, const std::string& first) {
    list.insert(list.begin(), first);
    return list;
}

void add_event_cells(const PlanInput& in, const PackInfo& pack, double scale, std::vector<Cell>& out) {
    const Settings& s = in.settings;
    auto lengthen = [&](Cell c) {
        c.config.warmup = s.event_warmup;
        c.config.steps = s.event_steps;
        return c;
    };
    Cell blackout = lengthen(
        make_cell(in, Experiment::blackout, pack, scale_tag(scale), in.rv_policies, s.blackout_rates, s.seeds, scale));
    blackout.config.blackout_at = s.event_at;
    out.push_back(blackout);
    std::vector<double> drop_rates;
    for (const auto& d : s.drops) {
        Cell drop = lengthen(
            make_cell(in, Experiment::drop, pack,
                      format::csv_number(d.from, 2) + "to" + format::csv_number(d.to, 2) + "-" + scale_tag(scale),
                      in.rv_policies, {d.from}, s.seeds, scale));
        drop.config.rv_drop = d;
        out.push_back(drop);
        if (std::find(drop_rates.begin(), drop_rates.end(), d.from) == drop_rates.end()) drop_rates.push_back(d.from);
    }
    out.push_back(
        lengthen(make_cell(in, Experiment::drop_notl, pack, scale_tag(scale), {"notl"}, drop_rates, s.seeds, scale)));
}

void add_v2v_cells(const PlanInput& in, const PackInfo& pack, std::vector<Cell>& out) {
    for (const char* range : {"long", "short"})
        for (double per : in.settings.pers) {
            Cell c = make_cell(in, Experiment::v2v, pack, std::string(range) + "-per" + format::csv_number(per, 3),
                               in.rv_policies, {in.settings.v2v_rate}, 1, 1.0);
            c.config.obs = "v2v";
            c.config.v2v = range;
            c.config.per = per;
            out.push_back(c);
        }
}

}  // namespace

std::vector<Cell> probe_cells(const PlanInput& in) {
    std::vector<Cell> out;
    for (const auto& pack : in.packs)
        for (auto mode : in.settings.modes)
            for (double scale : map_scales(in.settings, pack))
                out.push_back(make_cell(in, Experiment::map_notl, pack,
                                        std::string(eval::lights_off_name(mode)) + "-" + scale_tag(scale), {"notl"},
                                        {0}, in.settings.seeds, scale, mode));
    return out;
}

std::vector<Cell> main_cells(const PlanInput& in) {
    // Table 3 and the events of every pack first, the large map grid last: a run cut short
    // (or split over a cluster) has the tables that need the fewest runs soonest.
    std::vector<Cell> out;
    const Settings& s = in.settings;
    for (size_t p = 0; p < in.packs.size(); ++p) {
        const PackInfo& pack = in.packs[p];
        auto it = in.congested_scale.find(pack.name);
        if (it == in.congested_scale.end()) continue;
        double scale = it->second;
        out.push_back(make_cell(in, Experiment::table3, pack, scale_tag(scale), with(in.rv_policies, "tl"),
                                s.table_rates, s.seeds, scale));
        Cell right = make_cell(in, Experiment::table3_right, pack, scale_tag(scale), in.rv_policies, s.table_rates,
                               s.seeds, scale);
        right.config.control_right = true;
        out.push_back(right);
        out.push_back(make_cell(in, Experiment::table3_notl, pack, scale_tag(scale), {"notl"}, {1}, s.seeds, scale));
        if (p == 0) add_event_cells(in, pack, scale, out);
    }
    if (!in.packs.empty()) add_v2v_cells(in, in.packs.front(), out);
    for (const auto& pack : in.packs)
        for (auto mode : s.modes)
            for (double scale : map_scales(s, pack))
                out.push_back(make_cell(in, Experiment::map_rv, pack,
                                        std::string(eval::lights_off_name(mode)) + "-" + scale_tag(scale),
                                        in.rv_policies, s.map_rates, s.map_seeds, scale, mode));
    return out;
}

}  // namespace crossroads::experiments
