#include "experiments/experiments.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/progress.hpp"
#include "core/text.hpp"
#include "eval/eval.hpp"
#include "eval/results.hpp"
#include "experiments/plan.hpp"
#include "experiments/report.hpp"
#include "format/csv.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

namespace crossroads::experiments {
namespace fs = std::filesystem;

namespace {

fs::path jobs_dir(const Cell& cell) {
    return cell.config.out.string() + ".jobs";
}

// A finished cell: its summary.json exists and was written for the same runs of the same pack
// and policies (input_hashes: a pack rebuilt since, or a retrained policy, runs again; a
// merged one from --emit-jobs is taken as it is: its runs were checked when it was merged).
bool cell_done(const Cell& cell) {
    fs::path summary = cell.config.out / "summary.json";
    if (!fs::exists(summary)) return false;
    auto j = nlohmann::json::parse(read_file(summary), nullptr, false);
    if (j.is_discarded() || !j.contains("config")) return false;
    const auto& c = j["config"];
    if (c.contains("merged_from")) return true;
    const auto& e = cell.config;
    return c.value("policies", std::vector<std::string>{}) == e.policies &&
           c.value("rv_rates", std::vector<double>{}) == e.rv_rates && c.value("steps", 0) == e.steps &&
           c.value("warmup", -1) == e.warmup && c.value("seeds", 0) == e.seeds &&
           c.value("inputs", std::map<std::string, std::string>{}) == eval::input_hashes(e);
}

// The cluster's case outputs of a cell, when every one has finished.
std::optional<std::vector<fs::path>> finished_cases(const Cell& cell) {
    std::vector<fs::path> dirs;
    for (const auto& spec : eval::expand_cases(cell.config)) {
        fs::path d = jobs_dir(cell) / "cases" / spec.label();
        if (!fs::exists(d / "summary.json")) return std::nullopt;
        dirs.push_back(d);
    }
    return dirs;
}

// Brings a cell to done: kept, merged from the cluster's outputs, or run here. When emitting,
// a cell not done is written as command lines (appended to `lines`) instead; returns whether
// the cell is done.
bool ensure_cell(const Cell& cell, bool emit, std::string& lines) {
    if (cell_done(cell)) return true;
    fs::create_directories(cell.config.out.parent_path());
    if (auto dirs = finished_cases(cell)) {
        eval::EvalConfig merge;
        merge.merge = *dirs;
        merge.out = cell.config.out;
        eval::run(merge);
        return true;
    }
    if (emit) {
        eval::EvalConfig c = cell.config;
        c.out = jobs_dir(cell);
        c.emit_jobs = jobs_dir(cell).string() + ".txt";
        eval::run(c);
        lines += read_file(c.emit_jobs);
        fs::remove(c.emit_jobs);
        return false;
    }
    eval::run(cell.config);
    return true;
}

// Every cell done (true), or the ones not done emitted.
bool ensure_cells(const std::vector<Cell>& cells, bool emit, std::string& lines) {
    bool all = true;
    for (size_t i = 0; i < cells.size(); ++i) {
        if (!quiet() && !emit)
            std::fprintf(stderr, "paper: cell %zu/%zu %s\n", i + 1, cells.size(), cells[i].name.c_str());
        all = ensure_cell(cells[i], emit, lines) && all;
    }
    return all;
}

std::vector<CellResults> read_cells(const std::vector<Cell>& cells) {
    std::vector<CellResults> out;
    for (const auto& c : cells) out.push_back({c, eval::read_outputs(c.config.out)});
    return out;
}

std::vector<fs::path> inputs_of(const PaperConfig& config) {
    std::vector<fs::path> inputs = config.packs;
    if (!config.policies_dir.empty()) inputs.push_back(config.policies_dir);
    inputs.push_back(config.runs);
    return inputs;
}

void write_emitted(const PaperConfig& config, const std::string& lines, bool stage_two_left) {
    write_file_atomic(config.emit_jobs, lines);
    size_t n = static_cast<size_t>(std::count(lines.begin(), lines.end(), '\n'));
    std::fprintf(stderr, "paper: %zu runs written to %s; run them (one line each), then run this command again%s\n", n,
                 config.emit_jobs.c_str(),
                 stage_two_left ? ": it merges them and writes the runs that need the congested demand (Table 3, "
                                  "blackout, drop)"
                                : ": it merges them and writes the report");
}

}  // namespace

void run(const PaperConfig& config) {
    if (config.packs.empty()) throw UsageError("--pack DIR is required (one or more)");
    if (config.out.empty()) throw UsageError("--out DIR is required");
    if (config.runs.empty()) throw UsageError("the runs folder is not set");
    OutputClaim claim(config.out, "paper", inputs_of(config));
    PlanInput in;
    in.settings = config.quick ? quick_settings() : full_settings();
    for (const auto& p : config.packs)
        in.packs.push_back(read_pack(p, "signals", in.settings.warmup + in.settings.steps));
    in.rv_policies = rv_policies(config.policies_dir);
    in.runs = config.runs;
    in.eval_program = config.eval_program;
    in.jobs = config.jobs;
    const bool emit = !config.emit_jobs.empty();

    std::string lines;
    auto probe = probe_cells(in);
    bool probed = ensure_cells(probe, emit, lines);
    ReportInput input;
    if (probed) {
        input.cells = read_cells(probe);
        auto points = map_points(input.cells);
        for (const auto& pack : in.packs) {
            auto cd = congested_demand(points, pack, map_scales(in.settings, pack));
            input.congested[pack.name] = cd;
            in.congested_scale[pack.name] = cd.scale;
        }
    }
    auto cells = main_cells(in);
    bool done = ensure_cells(cells, emit, lines) && probed;
    if (!done) return write_emitted(config, lines, !probed);
    if (emit) std::fprintf(stderr, "paper: every run is done; writing the report\n");
    auto rest = read_cells(cells);
    input.cells.insert(input.cells.end(), rest.begin(), rest.end());
    input.settings = in.settings;
    input.quick = config.quick;
    input.packs = in.packs;
    StagingDir staging(claim);
    write_report(staging, input);
    staging.commit();
    for (const auto& pack : in.packs) {
        const auto& cd = input.congested.at(pack.name);
        auto vph = pack.demand_at(cd.scale);
        std::fprintf(
            stdout, "paper: %s: congested demand x%s%s%s\n", pack.name.c_str(), format::csv_number(cd.scale, 4).c_str(),
            vph ? (" (" + format::csv_number(*vph, 0) + " veh/h at " + pack.reference_junction().label + ")").c_str()
                : "",
            cd.found ? "" : " (notl allway does not congest on the grid: its largest demand)");
    }
    std::fprintf(stdout, "paper: %s/report.html, table3.md, congestion_map.csv, free_rates.csv\n", config.out.c_str());
}

}  // namespace crossroads::experiments
