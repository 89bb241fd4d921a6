#include "learn/nstep.hpp"

#include <cmath>

namespace crossroads::learn {

void NStepBuilder::decide(const Observation& obs, int action, std::vector<Transition>& out) {
    if (static_cast<int>(m_steps.size()) >= m_n && m_steps.front().rewarded) {
        out.push_back(make(0, &obs));
        m_steps.pop_front();
    }
    m_steps.push_back({obs, action, 0.0, false});
}

void NStepBuilder::reward(double r) {
    if (m_steps.empty()) return;
    m_steps.back().reward = r;
    m_steps.back().rewarded = true;
}

void NStepBuilder::finish(std::vector<Transition>& out) {
    for (size_t i = 0; i < m_steps.size(); ++i)
        if (m_steps[i].rewarded) out.push_back(make(i, nullptr));
    m_steps.clear();
}

// The transition of m_steps[first] over the rewarded steps from there (at most n); `next` null
// for the end of the trajectory.
Transition NStepBuilder::make(size_t first, const Observation* next) const {
    Transition t;
    t.obs = m_steps[first].obs;
    t.action = static_cast<uint8_t>(m_steps[first].action);
    double ret = 0, g = 1;
    for (size_t i = first; i < m_steps.size() && i < first + static_cast<size_t>(m_n) && m_steps[i].rewarded; ++i) {
        ret += g * m_steps[i].reward;
        g *= m_gamma;
    }
    t.reward = static_cast<float>(ret);
    if (next) {
        t.next = *next;
        t.discount = static_cast<float>(g);
    }
    return t;
}

}  // namespace crossroads::learn
