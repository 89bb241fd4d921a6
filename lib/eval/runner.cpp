#include "eval/runner.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/scenario.hpp"
#include "core/text.hpp"
#include "eval/case_run.hpp"
#include "eval/lights_off.hpp"
#include "format/csv.hpp"
#include "net/network.hpp"
#include "policy/controller.hpp"
#include "policy/streams.hpp"
#include "sumo/config.hpp"
#include "sumo/simulation.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace crossroads::eval {
namespace fs = std::filesystem;

std::vector<double> pack_rates(const fs::path& pack) {
    std::vector<double> rates;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(pack, ec)) {
        auto name = entry.path().filename().string();
        if (name.size() == 6 && name.rfind("rv-", 0) == 0 && fs::exists(entry.path() / ScenarioPaths::config_file())) {
            auto p = parse_integer(name.substr(3));
            if (p && *p >= 0 && *p <= 100) rates.push_back(static_cast<double>(*p) / 100.0);
        }
    }
    std::sort(rates.begin(), rates.end());
    return rates;
}

fs::path rate_config(const fs::path& pack, double rate) {
    ScenarioPaths paths{pack};
    fs::path dir = paths.rate_dir(rate);
    fs::path config = dir / ScenarioPaths::config_file();
    // 0.201 is no rate of any pack: it must not run rv-020 as if it were.
    bool whole_percent = std::fabs(rate * 100 - rate_percent(rate)) < 1e-6;
    if (whole_percent && fs::exists(config)) return config;
    auto rates = pack_rates(pack);
    std::string have;
    for (double r : rates) have += (have.empty() ? "" : ", ") + format::csv_number(r, 2);
    std::string why =
        whole_percent ? "no rate folder for --rv-rate " + format::csv_number(rate, 4) + " (" + dir.filename().string() +
                            "/" + ScenarioPaths::config_file() + ")"
                      : "--rv-rate " + format::csv_number(rate, 6) +
                            " is not a whole percent, so not a rate of the pack (its folders are rv-000 ... rv-100)";
    throw InputError(whole_percent ? dir.string() : pack.string(),
                     why + "; the pack has " + (have.empty() ? std::string("no rv-XXX folders") : "the rates " + have));
}

policy::StreamOptions stream_options(const EvalConfig& c) {
    policy::StreamOptions o;
    o.control_right = c.control_right;
    o.conflicts = c.conflicts == "net" ? policy::ConflictSource::net : policy::ConflictSource::paper;
    return o;
}

policy::ControlOptions control_options(const EvalConfig& c, long seed) {
    policy::ControlOptions o;
    o.zone = c.zone;
    o.mechanism = c.mechanism;
    o.obs = c.obs == "v2v" ? policy::ObservationSource::v2v : policy::ObservationSource::truth;
    o.v2v = c.v2v == "short" ? policy::V2VMode::short_range : policy::V2VMode::long_range;
    o.per = c.per;
    o.seed = static_cast<uint64_t>(seed);
    return o;
}

bool is_rv_control(const std::string& policy) {
    return policy != "tl" && policy != "notl";
}

bool signals_off_at(const EvalConfig& c, const CaseSpec& spec, int step) {
    if (c.blackout_at) return step == *c.blackout_at;
    return step == 0 && spec.policy != "tl";
}

std::vector<std::string> controlled_ids(const net::Network& net, const std::string& which) {
    std::vector<std::string> controllable;
    std::string reasons;
    for (const auto& verdict : policy::find_controllable(net)) {
        if (verdict.controllable)
            controllable.push_back(verdict.junction);
        else if (reasons.size() < 400)
            reasons += "; " + verdict.junction + ": " + verdict.reason;
    }
    if (controllable.empty())
        throw InputError(net.path().string(),
                         "no controllable junction in the pack's network (a junction with 3 or 4 legs "
                         "where roads cross)" +
                             reasons);
    if (which == "all") return controllable;
    if (which == "signals") {
        // The intersections whose signals tl runs and notl/blackout switch off; a net without
        // signals has its controllable junctions controlled instead.
        std::vector<std::string> signalised;
        for (const auto& id : controllable)
            if (const net::Junction* j = net.find_junction(id); j && j->type.find("traffic_light") != std::string::npos)
                signalised.push_back(id);
        return signalised.empty() ? controllable : signalised;
    }
    std::vector<std::string> ids;
    for (const auto& part : split(which, ',')) {
        std::string id = trim(part);
        auto verdict = policy::controllability(net, id);
        if (!verdict.controllable)
            throw InputError(net.path().string(), 0, "junction",
                             "--junctions: '" + id + "' cannot be controlled: " + verdict.reason);
        ids.push_back(id);
    }
    return ids;
}

std::vector<std::string> check_inputs(const EvalConfig& c) {
    ScenarioPaths paths{c.scenario};
    if (!fs::is_directory(c.scenario)) throw InputError(c.scenario.string(), "the scenario pack does not exist");
    if (!fs::exists(paths.net())) throw InputError(paths.net().string(), "the pack has no network (net.net.xml)");
    for (double rate : c.rv_rates) sumo::check_config_inputs(rate_config(c.scenario, rate));
    auto net = pack_network(c.scenario);
    auto ids = controlled_ids(*net, c.junctions);
    auto junction = policy::ControlledJunction::build(*net, ids.front(), stream_options(c));
    for (const auto& p : c.policies)
        if (is_rv_control(p)) policy::JunctionController(junction, p, control_options(c, c.seed));
    return ids;
}

// tl runs the pack's signal programs: tls.add.xml where the pack has one, else the net's. mix
// lists tls.add.xml in every scenario.sumocfg; a configuration without additional files gets it
// here (one that names other additional files is left as it is: the command line would replace them).
std::vector<std::string> with_pack_signals(const EvalConfig& c, const fs::path& config, std::vector<std::string> args) {
    fs::path tls = ScenarioPaths{c.scenario}.tls();
    if (!fs::exists(tls)) return args;
    std::string text = read_file(config);
    if (text.find("additional-files") == std::string::npos) {
        args.push_back("--additional-files");
        args.push_back(fs::absolute(tls).string());
    }
    return args;
}

std::vector<std::string> sumo_options(const EvalConfig& c, const CaseSpec& spec) {
    // Junction collisions are only detected with the check on; the collision metric needs them.
    // They are counted, not acted on ("warn"): SUMO's default teleports colliding vehicles away,
    // which would clear a jam by removing its cause and flatter exactly the runs that collide.
    std::vector<std::string> args{
        "--seed", std::to_string(spec.seed), "--no-warnings", "true", "--collision.check-junctions",
        "true",   "--collision.action",      "warn"};
    if (c.demand_scale != 1) {
        args.push_back("--scale");
        args.push_back(format::csv_number(c.demand_scale, 6));
    }
    return args;
}

PlainRun run_plain(const EvalConfig& c, const CaseSpec& spec) {
    fs::path config = rate_config(c.scenario, spec.rv_rate);
    sumo::Simulation sim(config, with_pack_signals(c, config, sumo_options(c, spec)));
    PlainRun out;
    auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < c.warmup + c.steps; ++k) {
        // The signals as the runner would have them for this policy, so that the two compare the
        // same junction logic and differ only in what the runner reads and commands.
        if (signals_off_at(c, spec, k)) switch_lights_off(c.notl);
        sim.step();
        out.vehicle_steps += libsumo::Vehicle::getIDCount();
    }
    out.loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

namespace {

Results run_case_in_sumo(const EvalConfig& c, const CaseSpec& spec, const StepHook& hook) {
    CaseRun run(c, spec);
    while (!run.done()) run.step(hook);
    return run.finish();
}

}  // namespace

Results run_case(const EvalConfig& c, const CaseSpec& spec, const StepHook& hook) {
    try {
        return run_case_in_sumo(c, spec, hook);
    } catch (const libsumo::TraCIException& e) {
        // A command SUMO refused mid-run (for instance a pack without the vType "hv" for an RV
        // drop): SUMO's message, as a tool failure.
        throw ToolError("sumo (libsumo)", 1, {e.what()});
    }
}

}  // namespace crossroads::eval
