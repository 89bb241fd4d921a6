#pragma once
// Experience of one RV as n-step transitions (Rainbow's multi-step returns): from the decision at
// o_t, R = r_t + g r_{t+1} + ... + g^{n-1} r_{t+n-1} and the observation o_{t+n} to bootstrap from
// with discount g^n; an RV's trajectory ends when it leaves the control zone (it has crossed or
// turned into an HV): the remaining decisions get their partial returns and discount 0.
#include "policy/observation.hpp"

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

namespace crossroads::learn {

using Observation = std::array<float, policy::kObservationSize>;

struct Transition {
    Observation obs{};
    uint8_t action = 0;  // 0 stop, 1 go (the policy's choice, before the mechanism)
    float reward = 0;    // the n-step return
    float discount = 0;  // g^n for o_next, 0 when the trajectory ended before n steps
    Observation next{};
};

class NStepBuilder {
public:
    NStepBuilder(int n, double gamma) : m_n(n), m_gamma(gamma) {}
    // A new decision at `obs`. When n rewarded decisions are waiting, the oldest becomes a
    // transition with `obs` as its o_{t+n} (appended to `out`).
    void decide(const Observation& obs, int action, std::vector<Transition>& out);
    // The reward of the latest decision (known one step after it).
    void reward(double r);
    // The trajectory ended: every waiting decision with a reward becomes a terminal transition.
    void finish(std::vector<Transition>& out);
    bool empty() const { return m_steps.empty(); }

private:
    struct Step {
        Observation obs;
        int action;
        double reward;
        bool rewarded;
    };
    Transition make(size_t first, const Observation* next) const;
    int m_n;
    double m_gamma;
    std::deque<Step> m_steps;
};

}  // namespace crossroads::learn
