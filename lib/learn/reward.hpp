#pragma once
// The conflict-aware reward of the paper (section 3.2.4, equations 3-5):
//   r = lambda_L r_L + p_c,  r_L = -w/w_max after a Stop, +w/w_max after a Go,  p_c = -1 on a conflict,
// w the average waiting time of all vehicles of the RV's stream in the zone one step later.
// A conflict is a Go that the mechanism turned into Stop (policy-runner.md, "conflict decision").
#include "policy/snapshot.hpp"

namespace crossroads::learn {

struct RewardOptions {
    double lambda_local = 1.0;          // lambda_L (Table 1)
    double w_max = 200.0;               // s, normalizes w (3.2.4)
    double conflict_punishment = -1.0;  // p_c of a conflict (equation 5)
};

// Mean waiting time (s) of every vehicle (RV or HV) in the snapshot's zone on `stream`; 0 when the
// stream has none.
double stream_waiting(const policy::JunctionSnapshot& snapshot, int stream);

// Equation 3 for the policy's own decision `chosen`, the stream's waiting time `waiting_next` (s)
// one step later and whether the mechanism overruled a Go. w/w_max is clipped to [0, 1], as the
// observation's waiting times are.
double reward(policy::Action chosen, double waiting_next, bool conflict, const RewardOptions& options = {});

} // namespace crossroads::learn
