#pragma once
// The tensor arithmetic of one DQN update, apart so that tests can check it on hand-made values.
#include <torch/torch.h>

namespace crossroads::qnet {

// y = R + discount * Q_target(o', a*), a* = argmax_a Q_online(o', a) (double Q) or
// argmax_a Q_target(o', a) (plain DQN). discount is g^n, 0 for a terminal transition.
torch::Tensor double_q_targets(const torch::Tensor& reward, const torch::Tensor& discount,
                               const torch::Tensor& q_online_next, const torch::Tensor& q_target_next, bool double_q);

// One Adam step (Kingma & Ba) in place on `p` with gradient `g`, moments `m`, `v` and the step
// count `t` (from 1).
void adam_step(torch::Tensor& p, const torch::Tensor& g, torch::Tensor& m, torch::Tensor& v, long t, double lr,
               double beta1, double beta2, double eps);

}  // namespace crossroads::qnet
