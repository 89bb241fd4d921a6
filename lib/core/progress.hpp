#pragma once
// Progress of long runs on stderr: a line at most every `interval` seconds of wall time,
// silent when CROSSROADS_QUIET is set. Warnings are not progress: warn() prints them always.
#include <chrono>
#include <string>

namespace crossroads {

// True when CROSSROADS_QUIET is set (to anything): progress and stage lines are left out.
bool quiet();

// "TOOL: warning: TEXT" on stderr, also when quiet(): CROSSROADS_QUIET silences progress only,
// never what a user must know about the result (e.g. vehicles dropped from the counts).
void warn(const std::string& tool, const std::string& text);

class Progress {
public:
    explicit Progress(std::string label, double total = 0, double interval_seconds = 2.0);
    // Reports `done` units (of `total`, if known), with an optional detail text.
    void update(double done, const std::string& detail = "");
    void finish(const std::string& detail = "");

private:
    std::string m_label;
    double m_total;
    double m_interval;
    std::chrono::steady_clock::time_point m_start;
    std::chrono::steady_clock::time_point m_last;
    bool m_quiet;
};

}  // namespace crossroads
