#include "eval/eval.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/process.hpp"
#include "core/progress.hpp"
#include "core/text.hpp"
#include "eval/command_line.hpp"
#include "eval/results.hpp"
#include "eval/runner.hpp"
#include "format/csv.hpp"
#include "sumo/tools.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>

extern char** environ;

namespace crossroads::eval {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string meta_json(const EvalConfig& c) {
    json j{{"scenario", c.scenario.string()},
           {"policies", c.policies},
           {"rv_rates", c.rv_rates},
           {"steps", c.steps},
           {"warmup", c.warmup},
           {"seeds", c.seeds},
           {"seed", c.seed},
           {"obs", c.obs},
           {"v2v", c.v2v},
           {"per", c.per},
           {"mechanism", c.mechanism},
           {"control_right", c.control_right},
           {"conflicts", c.conflicts},
           {"zone", c.zone},
           {"junctions", c.junctions},
           {"demand_scale", c.demand_scale},
           {"notl", lights_off_name(c.notl)},
           {"sumo_version", sumo::version()}};
    j["inputs"] = input_hashes(c);
    j["blackout_at"] = c.blackout_at ? json(*c.blackout_at) : json(nullptr);
    j["rv_drop"] = c.rv_drop ? json{{"from", c.rv_drop->from}, {"to", c.rv_drop->to}, {"at_step", c.rv_drop->at_step}}
                             : json(nullptr);
    return j.dump();
}

std::string title_of(const EvalConfig& c) {
    return "Policy runner: " + c.scenario.filename().string();
}

// Shell quoting for --emit-jobs lines (single quotes unless the word is plain).
std::string shell_word(const std::string& w) {
    if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./:=@,+") ==
                          std::string::npos)
        return w;
    std::string out = "'";
    for (char ch : w) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return out + "'";
}

std::string tail_of(const fs::path& log, size_t lines = 8) {
    std::string text;
    try {
        text = read_file(log);
    } catch (...) {
        return "";
    }
    size_t pos = text.size();
    for (size_t n = 0; n <= lines && pos > 0; ++n) {
        pos = text.rfind('\n', pos - 1);
        if (pos == std::string::npos) return text;
    }
    return text.substr(pos + 1);
}

struct Child {
    pid_t pid = -1;
    size_t index = 0;
    fs::path out;
    fs::path log;
};

// One run of a sweep: this program again, in its own process group (core/process.hpp).
pid_t spawn_case(const fs::path& self, const std::vector<std::string>& args, const fs::path& log) {
    // The child's own progress is not wanted (one line per finished run comes from here);
    // its stderr goes to a log that is shown when it fails.
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
        if (std::string(*e).rfind("CROSSROADS_QUIET=", 0) != 0) env.emplace_back(*e);
    env.emplace_back("CROSSROADS_QUIET=1");
    ProcessSpec spec(self.string(), args);
    spec.env = std::move(env);
    spec.stderr_file = log;
    return spawn_process(spec);
}

// What eval reads: the pack, the policies' weight files and the outputs it merges.
std::vector<fs::path> input_paths(const EvalConfig& c) {
    std::vector<fs::path> inputs{c.scenario};
    for (const auto& p : c.policies)
        if (p.rfind("mlp:", 0) == 0)
            inputs.emplace_back(p.substr(4));
        else if (p.rfind("torch:", 0) == 0)
            inputs.emplace_back(p.substr(6));
    inputs.insert(inputs.end(), c.merge.begin(), c.merge.end());
    return inputs;
}

void print_done(size_t done, size_t total, const RunInfo& info) {
    if (quiet()) return;
    std::fprintf(stderr, "eval: run %zu/%zu done: %s\n", done, total, describe_run(info).c_str());
}

// Runs the cases as child processes into work/LABEL, at most c.jobs at a time; returns their
// output directories in case order. The first failing run stops new ones and, once the running
// ones ended, is thrown with its log's last lines and its own exit code.
std::vector<fs::path> run_sweep(const EvalConfig& c, const std::vector<CaseSpec>& cases, const fs::path& work) {
    std::map<pid_t, Child> running;
    std::vector<fs::path> outputs(cases.size());
    size_t next = 0, done = 0;
    std::string failure;
    int failure_code = 0;
    while (done < cases.size()) {
        while (failure.empty() && next < cases.size() && running.size() < static_cast<size_t>(c.jobs)) {
            Child child;
            child.index = next;
            child.out = work / cases[next].label();
            child.log = work / (cases[next].label() + ".log");
            child.pid = spawn_case(c.self, case_arguments(c, cases[next], child.out), child.log);
            running[child.pid] = child;
            ++next;
        }
        if (running.empty()) break;
        Exit exit = wait_process();
        auto it = running.find(exit.pid);
        if (it == running.end()) continue;
        Child child = it->second;
        running.erase(it);
        ++done;
        if (exit.code != 0) {
            if (failure.empty()) {
                failure = "run " + cases[child.index].label() + " failed (exit " + std::to_string(exit.code) + "):\n" +
                          tail_of(child.log);
                failure_code = exit.code;
            }
            continue;
        }
        outputs[child.index] = child.out;
        print_done(done, cases.size(), read_runs(child.out / "summary.json").front());
    }
    // A run that exited with a documented code (2-5) passes it on; one killed by a signal
    // (128 + N: out of memory, killed by hand) is reported as an external failure.
    if (!failure.empty())
        throw Error(failure, failure_code >= 2 && failure_code <= 5 ? static_cast<ExitCode>(failure_code)
                             : failure_code > 128                   ? ExitCode::external_tool
                                                                    : ExitCode::failure);
    return outputs;
}

}  // namespace

std::map<std::string, std::string> input_hashes(const EvalConfig& c) {
    std::map<std::string, std::string> hashes;
    for (const auto& path : input_paths(c)) {
        if (!fs::is_directory(path)) {
            if (fs::is_regular_file(path)) hashes[path.string()] = sha256_file(path.string());
            continue;
        }
        for (const char* name : {"manifest.json", "mix.json"})
            if (fs::is_regular_file(path / name)) hashes[(path / name).string()] = sha256_file((path / name).string());
    }
    return hashes;
}

std::string describe_run(const RunInfo& r) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer,
                  "%s at %d%% RVs, seed %ld%s: avg waiting %.2f s, zone speed %.2f m/s%s, %ld vehicles [%.1f s]",
                  r.policy.c_str(), rate_percent(r.rv_rate), r.seed,
                  r.event.empty() ? "" : (", " + r.event + " at step " + std::to_string(*r.event_step)).c_str(),
                  r.avg_waiting_time, r.mean_speed_zone_after ? *r.mean_speed_zone_after : r.mean_speed_zone,
                  r.congested ? " (congested)" : "", r.vehicles_inserted, r.wall_seconds);
    return buffer;
}

void run(const EvalConfig& c) {
    if (!c.merge.empty()) {
        if (c.out.empty()) throw UsageError("--merge needs --out DIR for the joined report");
        OutputClaim claim(c.out, "eval", input_paths(c));
        Results all;
        json sources = json::array();
        for (const auto& dir : c.merge) {
            all.append(read_outputs(dir));
            sources.push_back(dir.string());
        }
        StagingDir staging(claim);
        write_outputs(staging, all, json{{"merged_from", sources}}.dump(), "Policy runner (merged)");
        return;
    }
    validate(c);
    check_inputs(c);
    auto cases = expand_cases(c);

    if (!c.bench.empty()) {
        // One timed run for bench/eval.sh, which starts one process per mode (libsumo holds one
        // simulation per process) and compares vehicle-steps per second of the step loops.
        double vehicle_steps = 0, seconds = 0, sumo_seconds = 0;
        if (c.bench == "plain") {
            auto p = run_plain(c, cases.front());
            vehicle_steps = p.vehicle_steps;
            seconds = p.loop_seconds;
            sumo_seconds = p.loop_seconds;
        } else {
            auto r = run_case(c, cases.front());
            vehicle_steps = r.runs.front().vehicle_steps;
            seconds = r.runs.front().loop_seconds;
            sumo_seconds = r.runs.front().sumo_seconds;
        }
        std::printf("bench=%s vehicle_steps=%.0f loop_seconds=%.4f sumo_seconds=%.4f vehicle_steps_per_second=%.0f\n",
                    c.bench.c_str(), vehicle_steps, seconds, sumo_seconds, seconds > 0 ? vehicle_steps / seconds : 0.0);
        return;
    }

    if (!c.emit_jobs.empty()) {
        if (c.out.empty()) throw UsageError("--emit-jobs needs --out DIR: the runs write into DIR/cases/");
        fs::path self = c.self.empty() ? fs::path("eval") : c.self;
        std::string lines;
        for (const auto& spec : cases) {
            std::string line = shell_word(self.string());
            for (const auto& a : case_arguments(c, spec, c.out / "cases" / spec.label())) line += " " + shell_word(a);
            lines += line + "\n";
        }
        write_file_atomic(c.emit_jobs, lines);
        std::fprintf(stderr, "eval: %zu runs written to %s; after they ran: %s --merge %s/cases/* --out %s\n",
                     cases.size(), c.emit_jobs.c_str(), shell_word(self.string()).c_str(),
                     shell_word(c.out.string()).c_str(), shell_word(c.out.string()).c_str());
        return;
    }

    // Claimed before the runs, so a refused --out costs nothing.
    OutputClaim claim(c.out, "eval", input_paths(c));
    if (cases.size() == 1) {
        Results r = run_case(c, cases.front());
        StagingDir staging(claim);
        write_outputs(staging, r, meta_json(c), title_of(c));
        print_done(1, 1, r.runs.front());
        return;
    }

    // A sweep: one process per case (libsumo holds one simulation per process), at most --jobs
    // at a time, each writing its own output directory inside the staging directory (so an
    // interrupt or a failure removes them with it); then one merged report.
    if (c.self.empty()) throw Error("the sweep needs the path of the eval program");
    StagingDir staging(claim);
    const fs::path work = staging / ".cases";
    fs::create_directories(work);
    std::vector<fs::path> outputs = run_sweep(c, cases, work);
    Results all;
    for (const auto& dir : outputs) all.append(read_outputs(dir));
    fs::remove_all(work);
    write_outputs(staging, all, meta_json(c), title_of(c));
}

}  // namespace crossroads::eval
