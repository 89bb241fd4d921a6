#include "core/progress.hpp"

#include <cstdio>
#include <cstdlib>

namespace crossroads {

bool quiet() {
    return std::getenv("CROSSROADS_QUIET") != nullptr;
}

void warn(const std::string& tool, const std::string& text) {
    std::fprintf(stderr, "%s: warning: %s\n", tool.c_str(), text.c_str());
}

Progress::Progress(std::string label, double total, double interval_seconds)
    : m_label(std::move(label)),
      m_total(total),
      m_interval(interval_seconds),
      m_start(std::chrono::steady_clock::now()),
      m_last(m_start),
      m_quiet(quiet()) {}

void Progress::update(double done, const std::string& detail) {
    if (m_quiet) return;
    auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - m_last).count() < m_interval) return;
    m_last = now;
    double elapsed = std::chrono::duration<double>(now - m_start).count();
    if (m_total > 0) {
        std::fprintf(stderr, "%s: %5.1f%% (%.0f/%.0f) %s [%.1f s]\n", m_label.c_str(), 100.0 * done / m_total, done,
                     m_total, detail.c_str(), elapsed);
    } else {
        std::fprintf(stderr, "%s: %.0f %s [%.1f s]\n", m_label.c_str(), done, detail.c_str(), elapsed);
    }
}

void Progress::finish(const std::string& detail) {
    if (m_quiet) return;
    double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    std::fprintf(stderr, "%s: done %s [%.1f s]\n", m_label.c_str(), detail.c_str(), elapsed);
}

}  // namespace crossroads
