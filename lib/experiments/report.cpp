#include "experiments/report.hpp"
#include "core/xml.hpp"

#include "csv/reader.hpp"
#include "experiments/paper_numbers.hpp"
#include "format/csv.hpp"
#include "format/svg.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>

namespace crossroads::experiments {
namespace {

using format::csv_number;
using nlohmann::json;

std::string percent(double rate) {
    return std::to_string(eval::rate_percent(rate)) + "%";
}
std::string opt(const std::optional<double>& v, int decimals = 1) {
    return v ? csv_number(*v, decimals) : "";
}

// A file-name-safe short name of a policy: mlp:data/policies/x.json -> mlp-x,
// torch:data/policies/x.pt -> torch-x, torch:data/policies/NAME/policy.pt -> torch-NAME.
std::string policy_tag(const std::string& policy) {
    for (const std::string kind : {"mlp", "torch"}) {
        if (policy.rfind(kind + ":", 0) != 0) continue;
        std::filesystem::path file(policy.substr(kind.size() + 1));
        std::string name =
            file.filename() == "policy.pt" ? file.parent_path().filename().string() : file.stem().string();
        return kind + "-" + name;
    }
    return policy;
}

const PackInfo* pack_named(const std::vector<PackInfo>& packs, const std::string& name) {
    for (const auto& p : packs)
        if (p.name == name) return &p;
    return nullptr;
}

std::string table3_csv(const std::vector<Table3Entry>& entries) {
    format::CsvWriter w({"pack", "intersection", "junction", "policy", "streams", "baseline", "rv_rate",
                         "reduction_percent", "spread", "seeds", "avg_waiting_time", "baseline_avg_waiting_time",
                         "paper_reduction_percent"});
    for (const auto& e : entries)
        w.row({e.pack, e.label, e.junction, e.policy, std::to_string(e.streams), e.baseline, csv_number(e.rate, 2),
               csv_number(e.reduction, 2), csv_number(e.spread, 2), std::to_string(e.seeds), csv_number(e.waiting, 2),
               csv_number(e.baseline_waiting, 2), opt(paper::table3_value(e.label, e.baseline, e.rate), 2)});
    return w.str();
}

std::string map_csv(const std::vector<MapPoint>& points, const std::vector<PackInfo>& packs) {
    format::CsvWriter w({"pack", "mode", "policy", "demand_scale", "demand_vph", "rv_rate", "junction", "intersection",
                         "mean_speed_zone", "avg_waiting_time", "seeds", "congested"});
    for (const auto& p : points) {
        const PackInfo* pack = pack_named(packs, p.pack);
        const PackJunction* j = pack ? pack->find(p.junction) : nullptr;
        std::optional<double> demand;
        if (j && j->demand_vph) demand = *j->demand_vph * p.scale;
        w.row({p.pack, p.mode, p.policy, csv_number(p.scale, 4), opt(demand, 0), csv_number(p.rate, 2), p.junction,
               j ? j->label : p.junction, csv_number(p.speed, 3), csv_number(p.waiting, 2), std::to_string(p.seeds),
               p.congested() ? "1" : "0"});
    }
    return w.str();
}

// x of a map point: veh/h at the reference junction where the pack has counts, else the scale.
double demand_axis(const PackInfo& pack, double scale) {
    return pack.demand_at(scale).value_or(scale);
}
std::string demand_label(const PackInfo& pack) {
    return pack.reference_junction().demand_vph ? "demand at " + pack.reference_junction().label + " (veh/h)"
                                                : "demand (x the pack's)";
}

// One plot per (pack, mode, RV policy): zone speed at the reference junction against demand,
// one line per RV rate (0%: notl of the mode), and the 1 m/s line below which it is congested.
std::vector<std::pair<std::string, std::string>> map_svgs(const std::vector<MapPoint>& points, const PackInfo& pack) {
    std::set<std::pair<std::string, std::string>> groups;  // mode, policy
    for (const auto& p : points)
        if (p.pack == pack.name && p.policy != "notl") groups.insert({p.mode, p.policy});
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [mode, policy] : groups) {
        std::map<double, format::Series> lines;
        double xmin = 1e300, xmax = -1e300;
        for (const auto& p : points) {
            if (p.pack != pack.name || p.mode != mode || p.junction != pack.reference_junction().id) continue;
            if (p.policy != policy && p.policy != "notl") continue;
            auto& s = lines[p.rate];
            s.name = p.rate == 0 ? "0% (notl)" : percent(p.rate) + " RVs";
            s.x.push_back(demand_axis(pack, p.scale));
            s.y.push_back(p.speed);
            xmin = std::min(xmin, s.x.back());
            xmax = std::max(xmax, s.x.back());
        }
        std::vector<format::Series> series;
        for (auto& [rate, s] : lines) {
            std::vector<size_t> order(s.x.size());
            for (size_t i = 0; i < order.size(); ++i) order[i] = i;
            std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return s.x[a] < s.x[b]; });
            format::Series sorted{s.name, {}, {}};
            for (size_t i : order) sorted.x.push_back(s.x[i]), sorted.y.push_back(s.y[i]);
            series.push_back(std::move(sorted));
        }
        if (series.empty()) continue;
        series.push_back({"congested below 1 m/s", {xmin, xmax}, {eval::kCongestedSpeed, eval::kCongestedSpeed}});
        std::string title =
            "Congestion map, " + pack.name + " " + pack.reference_junction().label + ": " + policy + ", --notl " + mode;
        out.push_back(
            {"map_" + pack.name + "_" + mode + "_" + policy_tag(policy) + ".svg",
             format::svg_lines(series, {title, demand_label(pack), "mean zone speed (m/s)", true, 640, 420})});
    }
    return out;
}

std::string free_rates_csv(const std::vector<FreeRate>& rates, const std::vector<PackInfo>& packs) {
    format::CsvWriter w(
        {"pack", "intersection", "mode", "policy", "demand_scale", "demand_vph", "lowest_free_rv_rate"});
    for (const auto& f : rates) {
        const PackInfo* pack = pack_named(packs, f.pack);
        w.row({f.pack, pack ? pack->reference_junction().label : "", f.mode, f.policy, csv_number(f.scale, 4),
               pack ? opt(pack->demand_at(f.scale), 0) : "", f.rate ? csv_number(*f.rate, 2) : "none"});
    }
    return w.str();
}

std::string event_svg(const std::vector<TimeLine>& lines, const std::string& pack, bool drops,
                      const std::string& title) {
    std::vector<format::Series> series;
    for (const auto& t : lines) {
        bool is_drop = t.label.find("->") != std::string::npos || t.label.rfind("notl", 0) == 0;
        if (t.pack != pack || is_drop != drops) continue;
        series.push_back({t.label, t.step, t.waiting});
    }
    if (series.empty()) return "";
    return format::svg_lines(series, {title, "step (s)", "mean waiting time in the zones (s)", false, 720, 420});
}

std::string events_csv(const std::vector<CellResults>& cells) {
    format::CsvWriter w({"pack", "experiment", "policy", "rv_rate", "drop_to", "seed", "event", "event_step",
                         "mean_speed_zone_after", "congested", "avg_waiting_time"});
    for (const auto& c : cells) {
        auto e = c.cell.experiment;
        if (e != Experiment::blackout && e != Experiment::drop && e != Experiment::drop_notl) continue;
        for (const auto& r : c.results.runs)
            w.row({c.cell.pack, experiment_name(e), r.policy, csv_number(r.rv_rate, 2),
                   c.cell.config.rv_drop ? csv_number(c.cell.config.rv_drop->to, 2) : "", std::to_string(r.seed),
                   r.event, r.event_step ? std::to_string(*r.event_step) : "",
                   csv_number(r.mean_speed_zone_after.value_or(r.mean_speed_zone), 3), r.congested ? "1" : "0",
                   csv_number(r.avg_waiting_time, 2)});
    }
    return w.str();
}

std::string v2v_csv(const std::vector<V2VPoint>& points) {
    format::CsvWriter w(
        {"pack", "range", "max_hops", "per", "queue_error_percent", "waiting_error_percent", "avg_waiting_time"});
    for (const auto& p : points)
        w.row({p.pack, p.range, p.range == "short" ? "3" : "1", csv_number(p.per, 3), opt(p.queue_error, 2),
               opt(p.waiting_error, 2), csv_number(p.avg_waiting, 2)});
    return w.str();
}

std::string v2v_svg(const std::vector<V2VPoint>& points, const std::string& pack) {
    std::map<std::string, format::Series> lines;
    for (const auto& p : points) {
        if (p.pack != pack) continue;
        std::string hops = p.range == "short" ? "up to 3 hops (short)" : "1 hop (long)";
        auto add = [&](const std::string& what, const std::optional<double>& v) {
            if (!v) return;
            auto& s = lines[what + ", " + hops];
            s.name = what + ", " + hops;
            s.x.push_back(100 * p.per);
            s.y.push_back(*v);
        };
        add("queue length", p.queue_error);
        add("waiting time", p.waiting_error);
    }
    std::vector<format::Series> series;
    for (auto& [name, s] : lines) series.push_back(s);
    if (series.empty()) return "";
    return format::svg_lines(series, {"V2V estimation error against the truth, " + pack, "packet error rate (%)",
                                      "relative error (%)", true, 640, 420});
}

std::string html_table(const std::string& csv) {
    std::string out = "<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\">";
    size_t start = 0;
    bool header = true;
    while (start < csv.size()) {
        size_t end = csv.find('\n', start);
        if (end == std::string::npos) end = csv.size();
        auto fields = csv::split_line(csv.substr(start, end - start), "table", 0);
        out += "<tr>";
        for (const auto& f : fields) out += (header ? "<th>" : "<td>") + xml_escape(f) + (header ? "</th>" : "</td>");
        out += "</tr>";
        header = false;
        start = end + 1;
    }
    return out + "</table>";
}

}  // namespace

std::string table3_markdown(const std::vector<Table3Entry>& entries, const std::vector<PackInfo>& packs,
                            const std::vector<double>& rates) {
    std::string out;
    for (const auto& pack : packs) {
        std::set<std::pair<std::string, int>> policies;  // (policy, streams controlled)
        for (const auto& e : entries)
            if (e.pack == pack.name) policies.insert({e.policy, e.streams});
        if (policies.empty()) continue;
        out += "\n" + pack.name +
               ": reduced average waiting time (%), ours (mean ± spread over seeds) and the paper's in brackets; "
               "\"12 streams\": the RVs control the right turns too (eval --control-right)\n\n";
        out += "| intersection | policy |";
        for (double r : rates) out += " vs tl " + percent(r) + " |";
        out += " vs notl 100% |\n|---|---|";
        for (size_t i = 0; i <= rates.size(); ++i) out += "---|";
        out += "\n";
        for (const auto& j : pack.junctions)
            for (const auto& [policy, streams] : policies) {
                out += "| " + j.label + " | " + policy_tag(policy) + (streams == 12 ? ", 12 streams" : "") + " |";
                auto cell = [&](const std::string& baseline, double rate) {
                    for (const auto& e : entries)
                        if (e.pack == pack.name && e.junction == j.id && e.policy == policy && e.streams == streams &&
                            e.baseline == baseline && e.rate == rate) {
                            std::string s = " " + csv_number(e.reduction, 1) + " ± " + csv_number(e.spread, 1);
                            if (auto p = paper::table3_value(j.label, baseline, rate))
                                s += " (" + csv_number(*p, 1) + ")";
                            return s + " |";
                        }
                    return std::string(" |");
                };
                for (double r : rates) out += cell("tl", r);
                out += cell("notl", 1.0) + "\n";
            }
    }
    return out;
}

void write_report(StagingDir& staging, const ReportInput& in) {
    auto points = map_points(in.cells);
    auto t3 = table3(in.cells, in.packs);
    auto lines = event_lines(in.cells);
    auto v2v = v2v_points(in.cells);
    std::vector<FreeRate> rates;
    json summary{{"format", "crossroads-paper-summary"}, {"quick", in.quick}, {"packs", json::array()}};
    format::CsvWriter congested({"pack", "intersection", "mode", "notl_onset_scale", "notl_onset_vph",
                                 "congested_demand_scale", "congested_demand_vph", "paper_onset_vph"});
    std::string body = "<h1>The paper's experiments (Wang et al. 2024)</h1><p>docs/paper.md explains each part.</p>";
    std::string plots_html;
    for (const auto& pack : in.packs) {
        auto free = free_rates(points, pack);
        rates.insert(rates.end(), free.begin(), free.end());
        const CongestedDemand& cd = in.congested.at(pack.name);
        json pj{{"pack", pack.name},
                {"reference", pack.reference_junction().label},
                {"congested_demand_scale", cd.scale},
                {"congested_demand_found", cd.found},
                {"congested_demand_vph", pack.demand_at(cd.scale) ? json(*pack.demand_at(cd.scale)) : json(nullptr)},
                {"notl_onset", json::object()}};
        for (auto mode : in.settings.modes) {
            std::string m = eval::lights_off_name(mode);
            auto onset = congestion_onset(points, pack, m);
            pj["notl_onset"][m] = onset ? json(*onset) : json(nullptr);
            congested.row({pack.name, pack.reference_junction().label, m, opt(onset, 4),
                           onset ? opt(pack.demand_at(*onset), 0) : "", csv_number(cd.scale, 4),
                           opt(pack.demand_at(cd.scale), 0), csv_number(paper::kNotlOnsetVph, 0)});
        }
        summary["packs"].push_back(pj);
        for (const auto& [file, svg] : map_svgs(points, pack)) {
            write_file_atomic(staging / file, svg);
            plots_html += "<div>" + svg + "</div>";
        }
        std::string blackout = event_svg(lines, pack.name, false, "Blackout, " + pack.name + " (Figures 9-10)");
        std::string drop = event_svg(lines, pack.name, true, "RV drop, " + pack.name + " (Figure 11)");
        std::string error = v2v_svg(v2v, pack.name);
        if (!blackout.empty()) write_file_atomic(staging / ("blackout_" + pack.name + ".svg"), blackout);
        if (!drop.empty()) write_file_atomic(staging / ("drop_" + pack.name + ".svg"), drop);
        if (!error.empty()) write_file_atomic(staging / ("v2v_error_" + pack.name + ".svg"), error);
        plots_html += "<div>" + blackout + "</div><div>" + drop + "</div><div>" + error + "</div>";
    }
    std::string t3csv = table3_csv(t3), md = table3_markdown(t3, in.packs, in.settings.table_rates);
    write_file_atomic(staging / "table3.csv", t3csv);
    write_file_atomic(staging / "table3.md", md);
    write_file_atomic(staging / "congestion_map.csv", map_csv(points, in.packs));
    write_file_atomic(staging / "free_rates.csv", free_rates_csv(rates, in.packs));
    write_file_atomic(staging / "congested_demand.csv", congested.str());
    write_file_atomic(staging / "events.csv", events_csv(in.cells));
    write_file_atomic(staging / "v2v_error.csv", v2v_csv(v2v));
    write_file_atomic(staging / "summary.json", summary.dump(2) + "\n");
    body += "<h2>Congested demand and the no-light onset (paper: " + csv_number(paper::kNotlOnsetVph, 0) +
            " veh/h at I)</h2>" + html_table(congested.str());
    body += "<h2>Lowest RV rate that keeps the reference junction free (paper: 5% at 700 veh/h)</h2>" +
            html_table(free_rates_csv(rates, in.packs));
    body += "<h2>Table 3 (paper values in the last column)</h2>" + html_table(t3csv);
    body += "<h2>Blackout, RV drop, V2V</h2><p>" + xml_escape(paper::kBlackout) + "</p><p>" + xml_escape(paper::kDrop) +
            "</p><p>" + xml_escape(paper::kV2V) + "</p>" + html_table(events_csv(in.cells)) + html_table(v2v_csv(v2v));
    body += "<h2>Plots</h2>" + plots_html;
    write_file_atomic(staging / "report.html", format::html_page("The paper's experiments", body));
}

}  // namespace crossroads::experiments
