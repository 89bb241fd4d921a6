#pragma once
// `mix`: a scenario pack's fitted demand (routes.rou.xml) written once per RV rate as
// rv-XXX/flows.rou.xml (vehicle types hv and rv, exact shares) and rv-XXX/scenario.sumocfg.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace crossroads::mix {

struct MixConfig {
    std::filesystem::path scenario;      // the pack (ScenarioPaths)
    std::vector<double> rates;           // RV shares in [0, 1], whole percents
    long long seed = 42;                 // which vehicles are RVs; also the sumocfg seed (0..kMaxSeed)
    std::vector<std::string> hv_params;  // "name=value" vType overrides for hv
    std::vector<std::string> rv_params;  // ... and for rv
};

struct RateSummary {
    int percent = 0;
    std::filesystem::path dir;
    long vehicles = 0;
    long rvs = 0;
};

struct MixResult {
    std::size_t groups = 0;  // route-intervals
    std::vector<RateSummary> rates;
};

// Rates as whole percents (0..100), validated: each in [0, 1], a whole percent (the rv-XXX
// folders are named by percent), no duplicates. Throws UsageError.
std::vector<int> rate_percents(const std::vector<double>& rates);

// Validates everything before writing anything; every rv-XXX folder is built under a staging
// name and renamed into place only when all of them are complete; also writes DIR/mix.json.
// UsageError for bad options or a missing scenario directory, InputError for a bad pack file.
MixResult run(const MixConfig& config);

}  // namespace crossroads::mix
