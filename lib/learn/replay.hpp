#pragma once
// Prioritised experience replay (Schaul et al. 2016, proportional variant; Rainbow's): a ring of
// `capacity` transitions, each drawn with probability p_i^alpha / sum p^alpha, corrected by the
// importance-sampling weight (N P(i))^-beta / max_j w_j. New transitions get the largest priority
// seen so far, so each is replayed at least once soon.
#include "learn/nstep.hpp"

#include <cstdint>
#include <iosfwd>
#include <random>
#include <vector>

namespace crossroads::learn {

class PrioritizedReplay {
public:
    PrioritizedReplay(size_t capacity, double alpha);

    void add(const Transition& t);
    size_t size() const { return m_size; }
    size_t capacity() const { return m_capacity; }
    const Transition& at(size_t index) const { return m_items[index]; }

    struct Sample {
        std::vector<size_t> indices;
        std::vector<float> weights;  // importance-sampling weights, max 1
    };
    // `batch` indices, one from each of `batch` equal slices of the priority mass (stratified).
    Sample sample(size_t batch, double beta, std::mt19937_64& rng) const;
    // New priorities from the TD errors of a sampled batch: p = |delta| + epsilon.
    void update(const std::vector<size_t>& indices, const std::vector<float>& td_errors);
    // p_i^alpha of one stored transition (tests).
    double weight_of(size_t index) const { return m_tree[m_leaves + index]; }
    double total() const { return m_tree[1]; }

    // Binary form for checkpoints (the transitions, priorities and ring position).
    void write(std::ostream& out) const;
    void read(std::istream& in);

    static constexpr double kEpsilon = 1e-6;

private:
    void set(size_t index, double priority);
    size_t find(double mass) const;
    size_t m_capacity;
    double m_alpha;
    size_t m_leaves;             // power of two >= capacity
    std::vector<double> m_tree;  // sum tree: node i has children 2i, 2i+1; leaves at m_leaves + index
    std::vector<Transition> m_items;
    size_t m_next = 0, m_size = 0;
    double m_max_priority = 1.0;
};

}  // namespace crossroads::learn
