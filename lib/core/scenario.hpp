#pragma once
// The layout of a scenario directory (formats.md section 3), shared by reconstruct,
// geh-report, mix and eval so that no command spells a file name of its own.
#include <cstdio>
#include <filesystem>
#include <string>

namespace crossroads {

struct ScenarioPaths {
    std::filesystem::path dir;

    std::filesystem::path net() const { return dir / "net.net.xml"; }
    std::filesystem::path movements() const { return dir / "movements.csv"; }
    std::filesystem::path counts() const { return dir / "counts.csv"; }
    std::filesystem::path routes() const { return dir / "routes.rou.xml"; }
    std::filesystem::path tls() const { return dir / "tls.add.xml"; }
    std::filesystem::path manifest() const { return dir / "manifest.json"; }
    std::filesystem::path reconstruct_log() const { return dir / "reconstruct.json"; }
    std::filesystem::path fit_summary() const { return dir / "fit.json"; }
    // rv-000 ... rv-100: the folder of one RV rate (rate in [0, 1], rounded to whole percent).
    std::filesystem::path rate_dir(double rate) const {
        char name[16];
        std::snprintf(name, sizeof name, "rv-%03d", static_cast<int>(rate * 100 + 0.5));
        return dir / name;
    }
    static const char* flows_file() { return "flows.rou.xml"; }
    static const char* config_file() { return "scenario.sumocfg"; }
};

}  // namespace crossroads
