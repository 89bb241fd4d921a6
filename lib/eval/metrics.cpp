#include "eval/metrics.hpp"

namespace crossroads::eval {

StreamTotals& StreamTotals::operator+=(const StreamTotals& o) {
    passages += o.passages;
    waiting += o.waiting;
    entered += o.entered;
    samples += o.samples;
    speed_sum += o.speed_sum;
    return *this;
}

PassageTracker::PassageTracker(int junctions, int streams_per_junction, double step_length)
    : m_streams(streams_per_junction),
      m_dt(step_length),
      m_totals(junctions, std::vector<StreamTotals>(streams_per_junction)) {}

void PassageTracker::begin_step(long step, bool measuring) {
    m_step = step;
    m_measuring = measuring;
    m_step_vehicles = 0;
    m_step_waiting = 0;
    m_step_speed = 0;
}

double PassageTracker::observe(int slot, int junction, int stream, double speed) {
    if (slot >= static_cast<int>(m_passages.size())) m_passages.resize(slot + 1);
    Passage& p = m_passages[slot];
    // A vehicle that moved on to the next junction's zone without a gap step: a new passage.
    if (p.active && (p.junction != junction || p.last_seen < m_step - 1)) close(slot, true);
    if (!p.active) {
        bool listed = p.listed;
        p = Passage{junction, stream, m_step, true, true};
        m_waiting.finish(slot);  // starts from zero
        if (!listed) m_active.push_back(slot);
    }
    p.stream = stream;  // a lane change in the zone can change the stream; the last one counts
    p.last_seen = m_step;
    m_waiting.observe(slot, speed, m_dt);
    double waiting = m_waiting.current(slot);
    if (m_measuring && stream >= 0) {
        auto& t = m_totals[junction][stream];
        ++t.samples;
        t.speed_sum += speed;
    }
    ++m_step_vehicles;
    m_step_waiting += waiting;
    m_step_speed += speed;
    return waiting;
}

void PassageTracker::close(int slot, bool entered) {
    Passage& p = m_passages[slot];
    if (!p.active) return;
    p.active = false;
    double waiting = m_waiting.finish(slot);
    if (m_measuring && p.stream >= 0) {
        auto& t = m_totals[p.junction][p.stream];
        ++t.passages;
        t.waiting += waiting;
        if (entered) ++t.entered;
    }
}

void PassageTracker::end_step() {
    size_t keep = 0;
    for (size_t i = 0; i < m_active.size(); ++i) {
        int slot = m_active[i];
        Passage& p = m_passages[slot];
        if (p.active && p.last_seen == m_step) {
            m_active[keep++] = slot;
            continue;
        }
        close(slot, true);
        p.listed = false;
    }
    m_active.resize(keep);
}

void PassageTracker::drop(int slot) {
    if (slot < static_cast<int>(m_passages.size()) && m_passages[slot].active) close(slot, false);
    // the slot stays in m_active until end_step() sees it inactive
}

void PassageTracker::finish() {
    for (int slot : m_active) {
        close(slot, false);
        m_passages[slot].listed = false;
    }
    m_active.clear();
}

}  // namespace crossroads::eval
