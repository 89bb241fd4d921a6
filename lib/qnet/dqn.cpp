#include "qnet/dqn.hpp"

#include "core/errors.hpp"
#include "qnet/dqn_math.hpp"
#include "qnet/net_impl.hpp"

#include <cmath>

namespace crossroads::qnet {
namespace fs = std::filesystem;

torch::Tensor double_q_targets(const torch::Tensor& reward, const torch::Tensor& discount,
                               const torch::Tensor& q_online_next, const torch::Tensor& q_target_next, bool double_q) {
    auto chooser = double_q ? q_online_next : q_target_next;
    auto best = chooser.argmax(1, true);
    return reward + discount * q_target_next.gather(1, best).squeeze(1);
}

void adam_step(torch::Tensor& p, const torch::Tensor& g, torch::Tensor& m, torch::Tensor& v, long t, double lr,
               double beta1, double beta2, double eps) {
    m.mul_(beta1).add_(g, 1 - beta1);
    v.mul_(beta2).addcmul_(g, g, 1 - beta2);
    double c1 = 1 - std::pow(beta1, static_cast<double>(t));
    double c2 = 1 - std::pow(beta2, static_cast<double>(t));
    // p -= lr * (m / c1) / (sqrt(v / c2) + eps)
    auto denom = (v / c2).sqrt_().add_(eps);
    p.addcdiv_(m, denom, -lr / c1);
}

struct DqnLearner::Adam {
    std::vector<torch::Tensor> m, v;
    long t = 0;
};

DqnLearner::DqnLearner(const NetShape& shape, const DqnOptions& options, uint64_t seed)
    : m_shape(shape),
      m_options(options),
      m_online(Net::create(shape, seed)),
      m_target(m_online.clone()),
      m_adam(std::make_unique<Adam>()) {
    for (auto& p : m_online.impl().parameters()) {
        p.requires_grad_(true);
        m_adam->m.push_back(torch::zeros_like(p));
        m_adam->v.push_back(torch::zeros_like(p));
    }
}

DqnLearner::~DqnLearner() = default;

namespace {

// The batch as tensors: observations [B, 97], actions [B, 1], returns, discounts, next observations.
struct BatchTensors {
    torch::Tensor obs, action, reward, discount, next;
};

BatchTensors to_tensors(const std::vector<const learn::Transition*>& batch, int inputs) {
    const auto b = static_cast<int64_t>(batch.size());
    BatchTensors t{torch::empty({b, inputs}), torch::empty({b, 1}, torch::kLong), torch::empty({b}), torch::empty({b}),
                   torch::empty({b, inputs})};
    auto obs = t.obs.accessor<float, 2>(), next = t.next.accessor<float, 2>();
    auto action = t.action.accessor<int64_t, 2>();
    auto reward = t.reward.accessor<float, 1>(), discount = t.discount.accessor<float, 1>();
    for (int64_t i = 0; i < b; ++i) {
        const auto& x = *batch[static_cast<size_t>(i)];
        for (int k = 0; k < inputs; ++k) {
            obs[i][k] = x.obs[static_cast<size_t>(k)];
            next[i][k] = x.next[static_cast<size_t>(k)];
        }
        action[i][0] = x.action;
        reward[i] = x.reward;
        discount[i] = x.discount;
    }
    return t;
}

}  // namespace

std::vector<float> DqnLearner::train(const std::vector<const learn::Transition*>& batch,
                                     const std::vector<float>& weights) {
    auto t = to_tensors(batch, m_shape.inputs);
    torch::Tensor target;
    {
        torch::NoGradGuard no_grad;
        target = double_q_targets(t.reward, t.discount, m_online.impl().forward(t.next),
                                  m_target.impl().forward(t.next), m_options.double_q);
    }
    auto q = m_online.impl().forward(t.obs).gather(1, t.action).squeeze(1);
    auto td = target - q;
    auto w = torch::from_blob(const_cast<float*>(weights.data()), {static_cast<int64_t>(weights.size())}).clone();
    auto loss = (w * torch::huber_loss(q, target, at::Reduction::None, m_options.huber_delta)).mean();
    auto params = m_online.impl().parameters();
    for (auto& p : params) p.mutable_grad() = torch::Tensor();
    loss.backward();
    {
        torch::NoGradGuard no_grad;
        double norm2 = 0;
        for (auto& p : params) norm2 += p.grad().pow(2).sum().item<double>();
        double scale = std::sqrt(norm2) > m_options.grad_clip ? m_options.grad_clip / std::sqrt(norm2) : 1.0;
        ++m_adam->t;
        for (size_t i = 0; i < params.size(); ++i) {
            auto g = scale == 1.0 ? params[i].grad() : params[i].grad() * scale;
            adam_step(params[i], g, m_adam->m[i], m_adam->v[i], m_adam->t, m_options.learning_rate,
                      m_options.adam_beta1, m_options.adam_beta2, m_options.adam_epsilon);
        }
    }
    ++m_updates;
    td = td.detach().contiguous();
    return std::vector<float>(td.data_ptr<float>(), td.data_ptr<float>() + td.numel());
}

void DqnLearner::sync_target() {
    m_target.copy_from(m_online);
}

void DqnLearner::save(const fs::path& dir) const {
    m_online.save(dir / "online.pt");
    m_target.save(dir / "target.pt");
    std::vector<torch::Tensor> state = m_adam->m;
    state.insert(state.end(), m_adam->v.begin(), m_adam->v.end());
    state.push_back(torch::tensor({static_cast<int64_t>(m_adam->t), static_cast<int64_t>(m_updates)}));
    torch::save(state, (dir / "adam.pt").string());
}

void DqnLearner::load(const fs::path& dir) {
    Net online = Net::load(dir / "online.pt", m_shape.inputs), target = Net::load(dir / "target.pt", m_shape.inputs);
    std::vector<torch::Tensor> state;
    torch::load(state, (dir / "adam.pt").string());
    const size_t n = m_adam->m.size();
    if (state.size() != 2 * n + 1 || online.impl().parameters().size() != n)
        throw InputError((dir / "adam.pt").string(), "the checkpoint's network does not have the shape of --hidden");
    m_online.copy_from(online);
    m_target.copy_from(target);
    for (size_t i = 0; i < n; ++i) {
        m_adam->m[i].copy_(state[i]);
        m_adam->v[i].copy_(state[n + i]);
    }
    m_adam->t = state[2 * n][0].item<int64_t>();
    m_updates = state[2 * n][1].item<int64_t>();
}

}  // namespace crossroads::qnet
