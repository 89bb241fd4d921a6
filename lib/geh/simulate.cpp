#include "geh/simulate.hpp"

#include "geh/probe.hpp"

#include "core/errors.hpp"
#include "core/progress.hpp"
#include "sumo/simulation.hpp"

#include <libsumo/libsumo.h>
#include <pugixml.hpp>

#include <chrono>
#include <cstdio>
#include <memory>
#include <unordered_map>

namespace crossroads::geh {

void read_statistics(const std::filesystem::path& file, RunStats& stats) {
    pugi::xml_document doc;
    auto ok = doc.load_file(file.c_str());
    if (!ok) throw InputError(file.string(), "cannot read SUMO's statistic output: " + std::string(ok.description()));
    auto root = doc.child("statistics");
    auto vehicles = root.child("vehicles");
    stats.loaded = vehicles.attribute("loaded").as_llong();
    stats.inserted = vehicles.attribute("inserted").as_llong();
    stats.running = vehicles.attribute("running").as_llong();
    stats.backlog = vehicles.attribute("waiting").as_llong();
    stats.teleports = root.child("teleports").attribute("total").as_llong();
    auto trips = root.child("vehicleTripStatistics");
    stats.arrived = trips.attribute("count").as_llong();
    stats.mean_route_length = trips.attribute("routeLength").as_double();
    stats.mean_time_loss = trips.attribute("timeLoss").as_double();
    stats.mean_duration = trips.attribute("duration").as_double();
}

RunResult simulate(const sumo::SimulationConfig& config, const std::vector<CountedMovement>& movements,
                   const std::vector<counts::Interval>& intervals, const std::filesystem::path& statistics_file,
                   const DiagnosisPlan* diagnosis, const DiagnosisOptions& diagnosis_options) {
    if (!config.end) throw Error("geh::simulate needs an end time");
    MovementCounter counter(movements, intervals);
    // Vehicles share named routes: each route's edges are read from SUMO once.
    std::unordered_map<std::string, MovementCounter::Route> routes;
    auto route_of = [&routes](const std::string& vehicle) {
        auto& route = routes[libsumo::Vehicle::getRouteID(vehicle)];
        if (!route) route = std::make_shared<const std::vector<std::string>>(libsumo::Vehicle::getRoute(vehicle));
        return route;
    };
    RunResult result;
    std::optional<DiagnosisProbe> probe;
    std::vector<std::string> extra{
        "--statistic-output", statistics_file.string(), "--duration-log.statistics", "true", "--no-warnings", "true"};
    auto log = std::filesystem::path(statistics_file).replace_extension(".warnings.log");
    if (diagnosis) {
        probe.emplace(*diagnosis, diagnosis_options, route_of);
        for (auto& a : probe->sumo_arguments(log)) extra.push_back(std::move(a));
    }
    auto started = std::chrono::steady_clock::now();
    double steps = 0;
    {
        sumo::Simulation sim(config, extra);
        Progress progress("sumo seed " + std::to_string(config.seed), *config.end - config.begin);
        double t = sim.time();
        long running = 0;
        while (t < *config.end) {
            sim.step();
            t = sim.time();
            ++steps;
            // The running vehicles are kept from the per-step departed/arrived lists:
            // Vehicle::getIDList() walks every loaded vehicle, and with an insertion backlog of
            // thousands that alone cost more than the simulation. Plain getters are cheaper
            // than subscriptions in-process (sumo-notes.md).
            for (const auto& id : libsumo::Simulation::getDepartedIDList()) {
                counter.departed(id, route_of(id));
                result.inserted.insert(id);
            }
            auto arrived = libsumo::Simulation::getArrivedIDList();
            for (const auto& id : arrived) counter.arrived(id, t);
            running += static_cast<long>(libsumo::Simulation::getDepartedNumber()) - static_cast<long>(arrived.size());
            counter.observe_all(
                [](const std::string& id) {
                    return MovementCounter::Position{libsumo::Vehicle::getRoadID(id),
                                                     libsumo::Vehicle::getRouteIndex(id)};
                },
                t);
            if (probe) probe->step(t);
            double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            char detail[128];
            std::snprintf(detail, sizeof detail, "t=%.0f s, %ld vehicles, %.0f steps/s", t, running,
                          wall > 0 ? steps / wall : 0.0);
            progress.update(t - config.begin, detail);
        }
        if (probe) probe->finish();
        sim.close();  // writes the statistic output
        progress.finish();
    }
    result.counts = counter.counts();
    result.stats.seed = config.seed;
    result.stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    result.stats.steps_per_second = result.stats.wall_seconds > 0 ? steps / result.stats.wall_seconds : 0;
    read_statistics(statistics_file, result.stats);
    if (probe) {
        result.diagnosis = probe->result(log, config.seed);
        std::filesystem::remove(log);
    }
    return result;
}

}  // namespace crossroads::geh
