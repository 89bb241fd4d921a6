#pragma once
// The diagnosis measurements (geh/diagnosis.hpp) taken in a running libsumo simulation. Cost is
// kept small: the approach lanes not yet seen used are read every step (one getter each, so a
// vehicle crossing a 5 m OSM edge is still seen), the watched links and the queues every sample period, the pending
// vehicles every backlog period; teleport causes come from SUMO's own warnings, written to a log
// file (--error-log) instead of the terminal, and read once after the run.
#include "geh/counter.hpp"
#include "geh/diagnosis.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

namespace crossroads::geh {

class DiagnosisProbe {
public:
    using RouteOf = std::function<MovementCounter::Route(const std::string& vehicle)>;
    DiagnosisProbe(const DiagnosisPlan& plan, const DiagnosisOptions& options, RouteOf route_of);

    // SUMO options the probe needs (the warning log).
    std::vector<std::string> sumo_arguments(const std::filesystem::path& log) const;
    // After every simulation step.
    void step(double time);
    // At the end, while the simulation is still open: the vehicles never inserted.
    void finish();
    // After the simulation closed: the teleports from the warning log; returns the measurements.
    RunDiagnosis result(const std::filesystem::path& log, long seed);

private:
    struct WatchedLane {
        std::string id;
        double length = 0;
    };
    bool lane_full(const WatchedLane& lane) const;
    bool link_full(size_t link) const;
    void sample_queues(double time);
    void sample_backlog(double time);
    std::string entry_of(const std::string& vehicle);

    const DiagnosisPlan& m_plan;
    DiagnosisOptions m_options;
    RouteOf m_route_of;
    std::vector<std::vector<std::vector<WatchedLane>>> m_link_lanes;  // link -> edge -> lanes
    std::vector<EpisodeTracker> m_trackers;                           // per link
    RunDiagnosis m_run;
    double m_next_sample = -1;
    double m_next_backlog = -1;
};

}  // namespace crossroads::geh
