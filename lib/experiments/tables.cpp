#include "experiments/tables.hpp"

#include "eval/options.hpp"
#include "format/csv.hpp"

#include <algorithm>
#include <map>
#include <tuple>

namespace crossroads::experiments {

namespace {

using eval::mean;
using eval::spread;

bool is_junction_row(const eval::ResultRow& r) {
    return r.stream == "all" && r.intersection != "all";
}

// The junction rows of a cell grouped by (policy, rate, junction): speeds and waits over seeds.
struct Samples {
    std::vector<double> speed, waiting;
};
std::map<std::tuple<std::string, double, std::string>, Samples> junction_samples(const CellResults& c) {
    std::map<std::tuple<std::string, double, std::string>, Samples> out;
    for (const auto& r : c.results.rows) {
        if (!is_junction_row(r)) continue;
        auto& s = out[{r.policy, r.rv_rate, r.intersection}];
        s.speed.push_back(r.mean_speed);
        s.waiting.push_back(r.avg_waiting_time);
    }
    return out;
}

const MapPoint* find_point(const std::vector<MapPoint>& points, const std::string& pack, const std::string& mode,
                           const std::string& policy, double scale, double rate, const std::string& junction) {
    for (const auto& p : points)
        if (p.pack == pack && p.mode == mode && p.policy == policy && p.scale == scale && p.rate == rate &&
            p.junction == junction)
            return &p;
    return nullptr;
}

std::vector<double> scales_of(const std::vector<MapPoint>& points, const std::string& pack) {
    std::vector<double> out;
    for (const auto& p : points)
        if (p.pack == pack) out.push_back(p.scale);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace

std::vector<MapPoint> map_points(const std::vector<CellResults>& cells) {
    std::vector<MapPoint> out;
    for (const auto& c : cells) {
        if (c.cell.experiment != Experiment::map_notl && c.cell.experiment != Experiment::map_rv) continue;
        for (const auto& [key, s] : junction_samples(c)) {
            MapPoint p;
            p.pack = c.cell.pack;
            p.mode = eval::lights_off_name(c.cell.config.notl);
            std::tie(p.policy, p.rate, p.junction) = key;
            p.scale = c.cell.config.demand_scale;
            p.speed = mean(s.speed);
            p.waiting = mean(s.waiting);
            p.seeds = static_cast<int>(s.speed.size());
            out.push_back(p);
        }
    }
    return out;
}

std::optional<double> congestion_onset(const std::vector<MapPoint>& points, const PackInfo& pack,
                                       const std::string& mode) {
    const std::string& junction = pack.reference_junction().id;
    for (double scale : scales_of(points, pack.name))
        if (const MapPoint* p = find_point(points, pack.name, mode, "notl", scale, 0, junction); p && p->congested())
            return scale;
    return std::nullopt;
}

CongestedDemand congested_demand(const std::vector<MapPoint>& points, const PackInfo& pack,
                                 const std::vector<double>& scales) {
    if (auto onset = congestion_onset(points, pack, "allway")) return {*onset, true};
    return {scales.empty() ? 1.0 : scales.back(), false};
}

std::vector<FreeRate> free_rates(const std::vector<MapPoint>& points, const PackInfo& pack) {
    const std::string& junction = pack.reference_junction().id;
    std::map<std::tuple<std::string, std::string, double>, std::vector<const MapPoint*>> groups;  // mode, policy, scale
    for (const auto& p : points)
        if (p.pack == pack.name && p.junction == junction && p.policy != "notl")
            groups[{p.mode, p.policy, p.scale}].push_back(&p);
    std::vector<FreeRate> out;
    for (auto& [key, list] : groups) {
        FreeRate f{pack.name, std::get<0>(key), std::get<1>(key), std::get<2>(key), std::nullopt};
        const MapPoint* notl = find_point(points, pack.name, f.mode, "notl", f.scale, 0, junction);
        if (notl && !notl->congested()) {
            f.rate = 0.0;
        } else {
            std::sort(list.begin(), list.end(), [](const MapPoint* a, const MapPoint* b) { return a->rate < b->rate; });
            for (const MapPoint* p : list)
                if (!p->congested()) {
                    f.rate = p->rate;
                    break;
                }
        }
        out.push_back(f);
    }
    return out;
}

std::vector<Table3Entry> table3(const std::vector<CellResults>& cells, const std::vector<PackInfo>& packs) {
    // Waiting per (pack, policy, streams controlled, rate, seed, junction); the baselines control none (0).
    using RunKey = std::tuple<std::string, std::string, int, double, long, std::string>;
    std::map<RunKey, double> wait;
    for (const auto& c : cells) {
        const auto e = c.cell.experiment;
        if (e != Experiment::table3 && e != Experiment::table3_right && e != Experiment::table3_notl) continue;
        for (const auto& r : c.results.rows) {
            if (!is_junction_row(r)) continue;
            const bool baseline = r.policy == "tl" || r.policy == "notl";
            const int streams = baseline ? 0 : c.cell.config.control_right ? 12 : 8;
            wait[{c.cell.pack, r.policy, streams, r.rv_rate, r.seed, r.intersection}] = r.avg_waiting_time;
        }
    }
    // Reductions per (pack, junction, policy, streams, baseline, rate) over seeds.
    std::map<std::tuple<std::string, std::string, std::string, int, std::string, double>,
             std::array<std::vector<double>, 3>>
        samples;
    for (const auto& [key, w] : wait) {
        const auto& [pack, policy, streams, rate, seed, junction] = key;
        if (streams == 0) continue;
        auto compare = [&](const std::string& baseline, double base_rate) {
            auto b = wait.find({pack, baseline, 0, base_rate, seed, junction});
            if (b == wait.end() || b->second <= 0) return;  // no baseline run, or nobody waited there
            auto& s = samples[{pack, junction, policy, streams, baseline, rate}];
            s[0].push_back(100.0 * (b->second - w) / b->second);
            s[1].push_back(w);
            s[2].push_back(b->second);
        };
        compare("tl", rate);
        if (rate == 1) compare("notl", 1);
    }
    std::vector<Table3Entry> out;
    for (const auto& [key, s] : samples) {
        Table3Entry e;
        std::tie(e.pack, e.junction, e.policy, e.streams, e.baseline, e.rate) = key;
        e.label = e.junction;
        for (const auto& p : packs)
            if (p.name == e.pack)
                if (const PackJunction* j = p.find(e.junction)) e.label = j->label;
        e.reduction = mean(s[0]);
        e.spread = spread(s[0]);
        e.seeds = static_cast<int>(s[0].size());
        e.waiting = mean(s[1]);
        e.baseline_waiting = mean(s[2]);
        out.push_back(e);
    }
    return out;
}

std::vector<TimeLine> event_lines(const std::vector<CellResults>& cells) {
    std::vector<TimeLine> out;
    for (const auto& c : cells) {
        const auto e = c.cell.experiment;
        if (e != Experiment::blackout && e != Experiment::drop && e != Experiment::drop_notl) continue;
        // (policy, rate) -> step -> values over seeds
        std::map<std::pair<std::string, double>, std::map<long, std::pair<std::vector<double>, std::vector<double>>>>
            lines;
        for (const auto& s : c.results.series) {
            auto& v = lines[{s.policy, s.rv_rate}][s.step];
            v.first.push_back(s.avg_waiting_time);
            v.second.push_back(s.mean_speed_zone);
        }
        for (const auto& [key, steps] : lines) {
            TimeLine t;
            t.pack = c.cell.pack;
            std::string rate = std::to_string(eval::rate_percent(key.second)) + "%";
            if (e == Experiment::drop)
                rate += "->" + std::to_string(eval::rate_percent(c.cell.config.rv_drop->to)) + "%";
            t.label = key.first + " " + rate + " RVs" + (e == Experiment::blackout ? " (blackout)" : "");
            for (const auto& [step, v] : steps) {
                t.step.push_back(static_cast<double>(step));
                t.waiting.push_back(mean(v.first));
                t.speed.push_back(mean(v.second));
            }
            out.push_back(std::move(t));
        }
    }
    return out;
}

std::vector<V2VPoint> v2v_points(const std::vector<CellResults>& cells) {
    std::vector<V2VPoint> out;
    for (const auto& c : cells) {
        if (c.cell.experiment != Experiment::v2v) continue;
        V2VPoint p;
        p.pack = c.cell.pack;
        p.range = c.cell.config.v2v;
        p.per = c.cell.config.per;
        std::vector<double> queue, waiting, awt;
        for (const auto& s : c.results.series) {
            if (s.step < c.cell.config.warmup) continue;
            if (s.queue_error) queue.push_back(*s.queue_error);
            if (s.waiting_error) waiting.push_back(*s.waiting_error);
        }
        for (const auto& r : c.results.runs) awt.push_back(r.avg_waiting_time);
        if (!queue.empty()) p.queue_error = mean(queue);
        if (!waiting.empty()) p.waiting_error = mean(waiting);
        p.avg_waiting = mean(awt);
        out.push_back(p);
    }
    return out;
}

}  // namespace crossroads::experiments
