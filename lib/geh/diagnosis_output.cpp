// diagnosis.json and the diagnosis sections of report.md and report.html (geh/diagnosis.hpp).
#include "geh/diagnosis.hpp"

#include "core/text.hpp"
#include "core/xml.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

namespace crossroads::geh {

namespace {

nlohmann::json spillback_json(const SpillBack& s) {
    return {{"edge", s.edge},
            {"edges", s.edges},
            {"blocked_junction", s.blocked_junction},
            {"queue_junction", s.queue_junction},
            {"at_fringe", s.at_fringe},
            {"first", format_time_of_day(s.first)},
            {"seconds", s.seconds},
            {"longest_seconds", s.longest},
            {"episodes", s.episodes}};
}

nlohmann::json site_json(const IntersectionDiagnosis& site) {
    nlohmann::json j{{"junction", site.junction},
                     {"never_inserted", site.never_inserted},
                     {"teleports", site.teleports},
                     {"teleport_lanes", site.teleport_lanes}};
    j["spillbacks"] = nlohmann::json::array();
    for (const auto& s : site.spillbacks) j["spillbacks"].push_back(spillback_json(s));
    j["exits_blocked"] = nlohmann::json::array();
    for (const auto& s : site.exits_blocked) j["exits_blocked"].push_back(spillback_json(s));
    j["unused_lanes"] = nlohmann::json::array();
    for (const auto& l : site.unused_lanes) j["unused_lanes"].push_back({{"lane", l.lane}, {"edge", l.edge}});
    j["failing_movements"] = nlohmann::json::array();
    for (const auto& f : site.failing)
        j["failing_movements"].push_back({{"approach", f.approach},
                                          {"movement", std::string(1, f.movement)},
                                          {"from_edge", f.from_edge},
                                          {"to_edge", f.to_edge},
                                          {"observed_hourly", f.observed_hourly},
                                          {"simulated_hourly", f.simulated_hourly},
                                          {"geh", f.geh},
                                          {"failing_intervals", f.failing_intervals},
                                          {"intervals", f.intervals},
                                          {"causes", f.causes},
                                          {"reasons", f.reasons}});
    return j;
}

std::string fixed(double v, int decimals) {
    return format_fixed(v, decimals);
}

std::string teleport_text(const std::map<std::string, long>& by_cause) {
    std::string s;
    for (const auto& [cause, n] : by_cause) s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + cause;
    return s.empty() ? "none" : s;
}

std::string spillback_text(const SpillBack& s, bool exit) {
    std::string where = s.at_fringe ? "the network's edge (entry " + s.edge + ")"
                                    : "junction " + s.blocked_junction + " (edge " + s.edge + ")";
    std::string what = exit ? "the queue of junction " + s.queue_junction + " reached back to " + where
                            : "the queue reached back to " + where;
    return what + ": " + fixed(s.seconds / 60, 1) + " min in " + std::to_string(s.episodes) + " episode(s), first at " +
           format_time_of_day(s.first) + ", longest " + fixed(s.longest / 60, 1) + " min";
}

// The findings of one site as (label, text) lines, shared by the markdown and HTML writers.
std::vector<std::pair<std::string, std::string>> finding_lines(const IntersectionDiagnosis& site) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& s : site.spillbacks) out.push_back({"spill-back", spillback_text(s, false)});
    for (const auto& s : site.exits_blocked) out.push_back({"exit blocked", spillback_text(s, true)});
    for (const auto& l : site.unused_lanes)
        out.push_back({"unused lane", l.lane + " never used while its neighbours queued"});
    if (site.never_inserted > 0)
        out.push_back({"never inserted", std::to_string(site.never_inserted) + " vehicles of its movements"});
    if (!site.teleports.empty()) {
        std::string lanes;
        for (const auto& [lane, n] : site.teleport_lanes)
            lanes += (lanes.empty() ? "" : ", ") + lane + " (" + std::to_string(n) + ")";
        out.push_back({"teleports", teleport_text(site.teleports) + " on " + lanes});
    }
    return out;
}

std::string causes_text(const MovementFinding& f, const char* separator) {
    std::string s;
    for (size_t k = 0; k < f.causes.size(); ++k) s += (k ? separator : "") + f.causes[k] + ": " + f.reasons[k];
    return s;
}

long total(const std::map<std::string, long>& by_key) {
    long n = 0;
    for (const auto& [key, v] : by_key) n += v;
    return n;
}

// The summary's cells of one site, shared by both writers.
std::vector<std::string> summary_cells(const IntersectionDiagnosis& s) {
    double spilled = 0, blocked = 0;
    for (const auto& x : s.spillbacks) spilled += x.seconds;
    for (const auto& x : s.exits_blocked) blocked += x.seconds;
    return {s.site,
            std::to_string(s.failing.size()),
            fixed(spilled / 60, 1),
            fixed(blocked / 60, 1),
            std::to_string(s.never_inserted),
            std::to_string(total(s.teleports)),
            std::to_string(s.unused_lanes.size())};
}

const char* kSummaryHeader[] = {"intersection",   "failing movements", "spill-back (min)", "exits blocked (min)",
                                "never inserted", "teleports",         "unused lanes"};

}  // namespace

std::string diagnosis_summary_markdown(const Diagnosis& d) {
    std::ostringstream m;
    m << "## Diagnosis (seed " << d.seed << ")\n\n|";
    for (const char* h : kSummaryHeader) m << " " << h << " |";
    m << "\n|---|---|---|---|---|---|---|\n";
    for (const auto& site : d.intersections) {
        m << "|";
        for (const auto& c : summary_cells(site)) m << " " << c << " |";
        m << "\n";
    }
    return m.str();
}

std::string diagnosis_summary_html(const Diagnosis& d) {
    std::ostringstream h;
    h << "<h2>Diagnosis (seed " << d.seed << ")</h2>\n<table class=\"diagnosis-summary\">\n<tr>";
    for (const char* c : kSummaryHeader) h << "<th>" << c << "</th>";
    h << "</tr>\n";
    for (const auto& site : d.intersections) {
        h << "<tr>";
        for (const auto& c : summary_cells(site)) h << "<td>" << xml_escape(c) << "</td>";
        h << "</tr>\n";
    }
    return h.str() + "</table>\n";
}

std::string diagnosis_json(const Diagnosis& d) {
    nlohmann::json j{{"seed", d.seed},
                     {"teleports", d.teleports},
                     {"never_inserted", d.never_inserted},
                     {"spillback_edges", d.spillback_edges}};
    nlohmann::json times = nlohmann::json::array();
    for (double t : d.backlog_times) times.push_back(format_time_of_day(t));
    j["backlog"] = {{"times", times}, {"per_entry", d.backlog}};
    j["intersections"] = nlohmann::json::object();
    for (const auto& site : d.intersections) j["intersections"][site.site] = site_json(site);
    return j.dump(2) + "\n";
}

std::string diagnosis_markdown(const IntersectionDiagnosis& site) {
    std::ostringstream m;
    m << "### Diagnosis\n\n";
    auto lines = finding_lines(site);
    if (lines.empty()) m << "No spill-back, unused lane, insertion backlog or teleport here.\n";
    for (const auto& [label, text] : lines) m << "- **" << label << "**: " << text << "\n";
    if (site.failing.empty()) return m.str() + "\nNo failing movement.\n";
    m << "\n| approach | movement | GEH | intervals GEH >= 5 | likely cause |\n|---|---|---|---|---|\n";
    for (const auto& f : site.failing)
        m << "| " << f.approach << " | " << f.movement << " | " << fixed(f.geh, 2) << " | " << f.failing_intervals
          << "/" << f.intervals << " | " << causes_text(f, "; ") << " |\n";
    return m.str();
}

std::string diagnosis_html(const IntersectionDiagnosis& site) {
    std::ostringstream h;
    h << "<h3>Diagnosis</h3>\n";
    auto lines = finding_lines(site);
    if (lines.empty())
        h << "<p>No spill-back, unused lane, insertion backlog or teleport here.</p>\n";
    else {
        h << "<ul>\n";
        for (const auto& [label, text] : lines)
            h << "<li><strong>" << label << "</strong>: " << xml_escape(text) << "</li>\n";
        h << "</ul>\n";
    }
    if (site.failing.empty()) return h.str() + "<p>No failing movement.</p>\n";
    h << "<table class=\"diagnosis\">\n<tr><th>approach</th><th>movement</th><th>GEH</th><th>intervals GEH &gt;= 5</th>"
      << "<th>likely cause</th></tr>\n";
    for (const auto& f : site.failing)
        h << "<tr><td>" << xml_escape(f.approach) << "</td><td>" << f.movement << "</td><td>" << fixed(f.geh, 2)
          << "</td><td>" << f.failing_intervals << "/" << f.intervals << "</td><td style=\"text-align:left\">"
          << xml_escape(causes_text(f, "; ")) << "</td></tr>\n";
    h << "</table>\n";
    return h.str();
}

}  // namespace crossroads::geh
