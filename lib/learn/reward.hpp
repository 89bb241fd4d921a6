#pragma once
// The conflict-aware reward of the paper (section 3.2.4, equations 3-5):
//   r = lambda_L r_L + p_c,  r_L = -w/w_max after a Stop, +w/w_max after a Go,  p_c = -1 on a conflict,
// w the average waiting time of all vehicles of the RV's stream in the zone one step later.
// A conflict is a Go that the mechanism turned into Stop (policy-runner.md, "conflict decision").
// One term the paper does not have, off by default: - lambda_G W/w_max, W the mean waiting time of
// every vehicle in the junction's zone one step later. Under the paper's reward alone Go earns
// +w and Stop -w, so the best policy Goes whenever the mechanism lets it, which is `go` itself;
// the global term is what can pay an RV for a Stop that lets another stream's queue through.
#include "policy/snapshot.hpp"

namespace crossroads::learn {

struct RewardOptions {
    double lambda_local = 1.0;          // lambda_L (Table 1)
    double w_max = 200.0;               // s, normalizes w (3.2.4)
    double conflict_punishment = -1.0;  // p_c of a conflict (equation 5)
    double lambda_global = 0.0;         // lambda_G of the zone's waiting (not the paper's; 0: off)
};

// Mean waiting time (s) of every vehicle in the snapshot's zone; 0 when it is empty.
double zone_waiting(const policy::JunctionSnapshot& snapshot);

// Mean waiting time (s) of every vehicle (RV or HV) in the snapshot's zone on `stream`; 0 when the
// stream has none.
double stream_waiting(const policy::JunctionSnapshot& snapshot, int stream);

// Equation 3 for the policy's own decision `chosen`, the stream's waiting time `waiting_next` (s)
// one step later and whether the mechanism overruled a Go, plus the global term with the zone's
// waiting `zone_waiting_next` (s). Both w/w_max are clipped to [0, 1], as the observation's
// waiting times are.
double reward(policy::Action chosen, double waiting_next, bool conflict, const RewardOptions& options = {},
              double zone_waiting_next = 0.0);

}  // namespace crossroads::learn
