#include "qnet/net_impl.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"
#include "policy/mlp.hpp"

#include <dlfcn.h>
#include <cmath>
#include <cstdio>
#include <map>

namespace crossroads::qnet {
namespace fs = std::filesystem;

std::vector<int> parse_hidden(const std::string& text, const std::string& option) {
    std::vector<int> sizes;
    for (const auto& part : split(text, ',')) {
        auto n = parse_integer(trim(part));
        if (!n || *n < 1 || *n > 4096)
            throw UsageError(option + ": expected layer sizes such as 512,512,512, got '" + text + "'");
        sizes.push_back(static_cast<int>(*n));
    }
    if (sizes.empty()) throw UsageError(option + ": at least one hidden layer");
    return sizes;
}

namespace {

// TorchScript source of forward for `layers` hidden layers: matmul keeps both one observation
// [97] and a batch [N, 97] working.
std::string forward_source(size_t layers, bool dueling) {
    std::string s = "def forward(self, x):\n    h = x\n";
    for (size_t i = 0; i < layers; ++i)
        s += "    h = torch.relu(torch.matmul(h, self.w" + std::to_string(i) + ".t()) + self.b" + std::to_string(i) +
             ")\n";
    if (dueling) {
        s += "    v = torch.matmul(h, self.wv.t()) + self.bv\n";
        s += "    a = torch.matmul(h, self.wa.t()) + self.ba\n";
        s += "    return v + a - a.mean(dim=-1, keepdim=True)\n";
    } else {
        s += "    return torch.matmul(h, self.wa.t()) + self.ba\n";
    }
    return s;
}

void add_linear(torch::jit::Module& m, const std::string& name, int in, int out) {
    double bound = 1.0 / std::sqrt(static_cast<double>(in));
    m.register_parameter("w" + name, torch::empty({out, in}).uniform_(-bound, bound), false);
    m.register_parameter("b" + name, torch::empty({out}).uniform_(-bound, bound), false);
}

using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

policy::MlpNetwork::Layer layer_of(const torch::Tensor& w, const torch::Tensor& b, policy::Activation activation) {
    policy::MlpNetwork::Layer layer;
    layer.weights = Eigen::Map<const RowMajor>(w.data_ptr<float>(), w.size(0), w.size(1));
    layer.bias = Eigen::Map<const Eigen::VectorXf>(b.data_ptr<float>(), b.size(0));
    layer.activation = activation;
    return layer;
}

// Q = V + A - mean(A) with V = wv h + bv and A = Wa h + ba: row i of the folded layer is
// wv + Wa_i - mean_j Wa_j, its bias bv + ba_i - mean_j ba_j.
policy::MlpNetwork::Layer fold_dueling(const policy::MlpNetwork::Layer& value,
                                       const policy::MlpNetwork::Layer& advantage) {
    policy::MlpNetwork::Layer q;
    Eigen::RowVectorXf mean_w = advantage.weights.colwise().mean();
    float mean_b = advantage.bias.mean();
    q.weights = advantage.weights.rowwise() + (value.weights.row(0) - mean_w);
    q.bias = advantage.bias.array() + (value.bias(0) - mean_b);
    q.activation = policy::Activation::linear;
    return q;
}

// Observations that reach every unit of a layer with varied signs, without touching torch's
// random generator (training must stay deterministic).
torch::Tensor probe_observations(int inputs) {
    constexpr int kProbes = 8;
    std::vector<float> values(size_t(kProbes * inputs));
    for (size_t k = 0; k < values.size(); ++k) values[k] = float(std::sin(0.7 * double(k) + 0.3));
    return torch::from_blob(values.data(), {kProbes, inputs}, torch::kFloat32).clone();
}

}  // namespace

std::optional<policy::MlpNetwork> Net::to_mlp() const {
    torch::NoGradGuard no_grad;
    std::map<std::string, torch::Tensor> named;
    for (const auto& p : m_impl->module.named_parameters(/*recurse=*/true))
        named[p.name] = p.value.detach().to(torch::kFloat32).contiguous();
    auto take = [&](const std::string& name) -> std::optional<torch::Tensor> {
        auto it = named.find(name);
        if (it == named.end()) return std::nullopt;
        torch::Tensor t = it->second;
        named.erase(it);
        return t;
    };
    std::vector<policy::MlpNetwork::Layer> layers;
    for (int i = 0;; ++i) {
        auto w = take("w" + std::to_string(i)), b = take("b" + std::to_string(i));
        if (!w || !b) {
            if (w || b) return std::nullopt;
            break;
        }
        if (w->dim() != 2 || b->dim() != 1) return std::nullopt;
        layers.push_back(layer_of(*w, *b, policy::Activation::relu));
    }
    auto wa = take("wa"), ba = take("ba"), wv = take("wv"), bv = take("bv");
    if (!wa || !ba || wa->dim() != 2 || ba->dim() != 1 || bool(wv) != bool(bv) || !named.empty()) return std::nullopt;
    auto advantage = layer_of(*wa, *ba, policy::Activation::linear);
    if (wv) {
        if (wv->dim() != 2 || wv->size(0) != 1 || bv->dim() != 1 || wv->size(1) != wa->size(1)) return std::nullopt;
        layers.push_back(fold_dueling(layer_of(*wv, *bv, policy::Activation::linear), advantage));
    } else {
        layers.push_back(std::move(advantage));
    }
    std::optional<policy::MlpNetwork> mlp;
    try {
        mlp = policy::MlpNetwork::from_layers(std::move(layers));
    } catch (const Error&) {
        return std::nullopt;
    }
    // The parameter names are ours, but a module saved elsewhere could compute something else
    // with them: keep the fold only where it gives the module's own Q-values.
    torch::Tensor x = probe_observations(m_impl->inputs);
    torch::Tensor q = m_impl->forward(x).contiguous();
    if (q.dim() != 2 || q.size(0) != x.size(0) || q.size(1) != 2) return std::nullopt;
    for (int64_t r = 0; r < x.size(0); ++r) {
        auto mine = mlp->q_values(x[r].data_ptr<float>());
        for (int a = 0; a < 2; ++a) {
            float theirs = q[r][a].item<float>();
            if (std::abs(mine[size_t(a)] - theirs) > 1e-4f * (1.0f + std::abs(theirs))) return std::nullopt;
        }
    }
    return mlp;
}

std::vector<torch::Tensor> Net::Impl::parameters() const {
    std::vector<torch::Tensor> out;
    for (const auto& p : module.parameters()) out.push_back(p);
    return out;
}

torch::Tensor Net::Impl::forward(const torch::Tensor& batch) const {
    return const_cast<torch::jit::Module&>(module).forward({batch}).toTensor();
}

Net::Net() : m_impl(std::make_unique<Impl>()) {}
Net::~Net() = default;
Net::Net(Net&&) noexcept = default;
Net& Net::operator=(Net&&) noexcept = default;

Net Net::create(const NetShape& shape, uint64_t seed) {
    torch::manual_seed(seed);
    Net net;
    net.m_impl->module = torch::jit::Module("CrossroadsQNet");
    net.m_impl->inputs = shape.inputs;
    int in = shape.inputs;
    for (size_t i = 0; i < shape.hidden.size(); ++i) {
        add_linear(net.m_impl->module, std::to_string(i), in, shape.hidden[i]);
        in = shape.hidden[i];
    }
    if (shape.dueling) add_linear(net.m_impl->module, "v", in, 1);
    add_linear(net.m_impl->module, "a", in, 2);
    net.m_impl->module.define(forward_source(shape.hidden.size(), shape.dueling));
    return net;
}

Net Net::load(const fs::path& file, int inputs) {
    Net net;
    try {
        net.m_impl->module = torch::jit::load(file.string());
    } catch (const std::exception& e) {
        throw InputError(file.string(),
                         std::string("not a TorchScript module (torch.jit.save): ") + split(e.what(), '\n').front());
    }
    net.m_impl->inputs = inputs;
    torch::NoGradGuard no_grad;
    torch::Tensor q;
    try {
        q = net.m_impl->forward(torch::zeros({1, inputs}));
    } catch (const std::exception& e) {
        throw InputError(file.string(), "its forward does not take a batch of " + std::to_string(inputs) +
                                            "-value observations: " + split(e.what(), '\n').front());
    }
    if (q.dim() != 2 || q.size(0) != 1 || q.size(1) != 2)
        throw InputError(file.string(),
                         "its forward must return two Q-values (stop, go) per observation, not a tensor of shape " +
                             std::string(c10::str(q.sizes())));
    return net;
}

Net Net::clone() const {
    Net copy;
    copy.m_impl->module = m_impl->module.deepcopy();
    copy.m_impl->inputs = m_impl->inputs;
    return copy;
}

void Net::copy_from(const Net& other) {
    torch::NoGradGuard no_grad;
    auto mine = m_impl->parameters();
    auto theirs = other.m_impl->parameters();
    for (size_t i = 0; i < mine.size(); ++i) mine[i].copy_(theirs[i]);
}

void Net::save(const fs::path& file) const {
    fs::path tmp = file;
    tmp += ".tmp-" + std::to_string(::getpid());
    m_impl->module.save(tmp.string());
    fs::rename(tmp, file);
}

std::array<float, 2> Net::q_values(const float* observation) const {
    torch::NoGradGuard no_grad;
    auto x = torch::from_blob(const_cast<float*>(observation), {m_impl->inputs}, torch::kFloat32);
    auto q = m_impl->forward(x).contiguous();
    const float* p = q.data_ptr<float>();
    return {p[0], p[1]};
}

void use_one_thread() {
    // OpenBLAS (Debian's libopenblas0-pthread behind libblas.so.3) starts a thread per core and
    // spins them; torch::set_num_threads does not reach it in this build. With the learner and two
    // workers on two cores, 500 Adam steps of a 97-128-128-128 network took 33 s with it and 8 s
    // with one thread (measured here under load).
    if (auto set = reinterpret_cast<void (*)(int)>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
    torch::set_num_threads(1);
    try {
        torch::set_num_interop_threads(1);
    } catch (const std::exception&) {
        // only allowed once, before any inter-op work: a second call changes nothing
    }
    // The graph executor's profiling runs and re-optimisations cost more than they give on a
    // forward of a few matrix products: run the ops as written.
    torch::jit::setGraphExecutorOptimize(false);
}

}  // namespace crossroads::qnet
