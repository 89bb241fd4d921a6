#include "learn/replay.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>

namespace crossroads::learn {

PrioritizedReplay::PrioritizedReplay(size_t capacity, double alpha)
    : m_capacity(std::max<size_t>(capacity, 1)), m_alpha(alpha), m_leaves(1) {
    while (m_leaves < m_capacity) m_leaves *= 2;
    m_tree.assign(2 * m_leaves, 0.0);
    m_items.resize(m_capacity);
}

void PrioritizedReplay::set(size_t index, double priority) {
    size_t node = m_leaves + index;
    m_tree[node] = std::pow(priority, m_alpha);
    for (node /= 2; node >= 1; node /= 2) m_tree[node] = m_tree[2 * node] + m_tree[2 * node + 1];
}

void PrioritizedReplay::add(const Transition& t) {
    m_items[m_next] = t;
    set(m_next, m_max_priority);
    m_next = (m_next + 1) % m_capacity;
    m_size = std::min(m_size + 1, m_capacity);
}

// The leaf whose cumulative mass interval contains `mass`.
size_t PrioritizedReplay::find(double mass) const {
    size_t node = 1;
    while (node < m_leaves) {
        if (mass < m_tree[2 * node] || m_tree[2 * node + 1] <= 0) {
            node = 2 * node;
        } else {
            mass -= m_tree[2 * node];
            node = 2 * node + 1;
        }
    }
    return std::min(node - m_leaves, m_size - 1);
}

PrioritizedReplay::Sample PrioritizedReplay::sample(size_t batch, double beta, std::mt19937_64& rng) const {
    if (m_size == 0) throw Error("replay: sampling from an empty buffer");
    Sample s;
    const double total = m_tree[1];
    const double slice = total / static_cast<double>(batch);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    double max_weight = 0;
    for (size_t i = 0; i < batch; ++i) {
        size_t index = find((static_cast<double>(i) + uniform(rng)) * slice);
        double p = m_tree[m_leaves + index] / total;
        double w = std::pow(static_cast<double>(m_size) * p, -beta);
        max_weight = std::max(max_weight, w);
        s.indices.push_back(index);
        s.weights.push_back(static_cast<float>(w));
    }
    for (auto& w : s.weights) w = static_cast<float>(w / max_weight);
    return s;
}

void PrioritizedReplay::update(const std::vector<size_t>& indices, const std::vector<float>& td_errors) {
    for (size_t i = 0; i < indices.size() && i < td_errors.size(); ++i) {
        double p = std::fabs(static_cast<double>(td_errors[i])) + kEpsilon;
        m_max_priority = std::max(m_max_priority, p);
        set(indices[i], p);
    }
}

void PrioritizedReplay::write(std::ostream& out) const {
    uint64_t header[3] = {m_capacity, m_next, m_size};
    out.write(reinterpret_cast<const char*>(header), sizeof header);
    out.write(reinterpret_cast<const char*>(&m_max_priority), sizeof m_max_priority);
    out.write(reinterpret_cast<const char*>(m_tree.data() + m_leaves),
              static_cast<std::streamsize>(m_size * sizeof(double)));
    out.write(reinterpret_cast<const char*>(m_items.data()), static_cast<std::streamsize>(m_size * sizeof(Transition)));
}

void PrioritizedReplay::read(std::istream& in) {
    uint64_t header[3] = {0, 0, 0};
    in.read(reinterpret_cast<char*>(header), sizeof header);
    if (!in || header[0] != m_capacity || header[2] > m_capacity || header[1] >= m_capacity)
        throw Error("replay: the checkpoint's buffer does not match --replay-capacity");
    m_next = header[1];
    m_size = header[2];
    in.read(reinterpret_cast<char*>(&m_max_priority), sizeof m_max_priority);
    std::vector<double> leaves(m_size);
    in.read(reinterpret_cast<char*>(leaves.data()), static_cast<std::streamsize>(m_size * sizeof(double)));
    in.read(reinterpret_cast<char*>(m_items.data()), static_cast<std::streamsize>(m_size * sizeof(Transition)));
    if (!in) throw Error("replay: the checkpoint's buffer is truncated");
    std::fill(m_tree.begin(), m_tree.end(), 0.0);
    for (size_t i = 0; i < m_size; ++i) m_tree[m_leaves + i] = leaves[i];
    for (size_t node = m_leaves - 1; node >= 1; --node) m_tree[node] = m_tree[2 * node] + m_tree[2 * node + 1];
}

}  // namespace crossroads::learn
