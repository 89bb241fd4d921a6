#pragma once
// The Q-network as a TorchScript module (libtorch's C++ API): observation in, (Q_stop, Q_go) out,
// the same form `eval --policy torch:FILE.pt` loads and a network exported from Python with
// torch.jit.save has. Fully connected ReLU layers, then a dueling head (Wang et al. 2016):
// Q(o, a) = V(o) + A(o, a) - mean_a A(o, a). No torch header here: the module is held behind Net.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace crossroads::policy {
class MlpNetwork;
}

namespace crossroads::qnet {

struct NetShape {
    int inputs = 97;                         // policy::kObservationSize
    std::vector<int> hidden{512, 512, 512};  // the paper's three FC layers of 512 (Table 1)
    bool dueling = true;
};

// "512,512,512" -> {512, 512, 512}; UsageError naming `option` on a bad list.
std::vector<int> parse_hidden(const std::string& text, const std::string& option = "--hidden");

class Net {
public:
    // A fresh network, initialised as torch.nn.Linear is (uniform in +-1/sqrt(fan_in)), from `seed`.
    static Net create(const NetShape& shape, uint64_t seed);
    // A TorchScript file (torch.jit.save / Net::save). InputError naming the file when it does not
    // load or its forward does not map `inputs` values to 2.
    static Net load(const std::filesystem::path& file, int inputs = 97);
    Net();
    ~Net();
    Net(Net&&) noexcept;
    Net& operator=(Net&&) noexcept;
    Net clone() const;  // a deep copy (the target network)

    // Written atomically; the file is a plain TorchScript module.
    void save(const std::filesystem::path& file) const;
    // Q-values of one observation (no autograd).
    std::array<float, 2> q_values(const float* observation) const;
    // Copies every parameter from `other` (same shape).
    void copy_from(const Net& other);
    // The same function as a plain Eigen network (the dueling head folded into the last layer,
    // which is exact: V + A - mean(A) is linear in the last hidden layer), for a module of the
    // form create() makes, whoever saved it; nullopt for any other module. A forward of a
    // 97-128-128-128 net through TorchScript costs more than a SUMO step of the demo; through
    // Eigen it costs microseconds (docs/train.md).
    std::optional<policy::MlpNetwork> to_mlp() const;

    struct Impl;
    Impl& impl() { return *m_impl; }
    const Impl& impl() const { return *m_impl; }

private:
    std::unique_ptr<Impl> m_impl;
};

// One intra-op thread for this process: rollout workers are processes of their own, and two
// threads on two cores made a training step about 2x slower (torch-notes.md).
void use_one_thread();

}  // namespace crossroads::qnet
