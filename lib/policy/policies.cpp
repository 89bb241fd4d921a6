#include "policy/policies.hpp"

#include "core/errors.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>

namespace crossroads::policy {

void QueuePolicy::begin_step(const PolicyInput& input) {
    const ControlledJunction& junction = input.junction;
    if (!m_pairs_built) {
        for (int a = 0; a < kStreams; ++a) {
            if (!junction.controlled(a)) continue;
            bool partner = false;
            for (int b = a + 1; b < kStreams; ++b)
                if (junction.controlled(b) && !junction.conflicts(a, b)) {
                    m_pairs.push_back({a, b});
                    partner = true;
                }
            for (int b = 0; b < a; ++b)
                if (junction.controlled(b) && !junction.conflicts(a, b)) partner = true;
            if (!partner) m_pairs.push_back({a, -1});
        }
        m_pairs_built = true;
    }
    const double now = input.snapshot.time;
    if (m_clearing && now >= m_clearance_until) m_clearing = false;
    if (!m_clearing && now >= m_green_until) {
        std::array<double, kStreams> product{};
        std::array<int, kStreams> queue{};
        for (const auto& v : input.snapshot.zone) {
            if (v.stream < 0 || v.stream >= kStreams) continue;
            product[size_t(v.stream)] += v.waiting;
            ++queue[size_t(v.stream)];
        }
        auto score = [&](std::pair<int, int> p, auto& arr) {
            double s = arr[size_t(p.first)];
            if (p.second >= 0) s += arr[size_t(p.second)];
            return double(s);
        };
        // The current pair keeps Go on a tie (no clearance lost when nothing changed, e.g. an
        // empty junction).
        int best = -1;
        for (size_t k = 0; k < m_pairs.size(); ++k)
            if (m_pairs[k] == m_active) best = int(k);
        for (size_t k = 0; k < m_pairs.size(); ++k) {
            if (best < 0) {
                best = int(k);
                continue;
            }
            double pk = score(m_pairs[k], product), pb = score(m_pairs[size_t(best)], product);
            double qk = score(m_pairs[k], queue), qb = score(m_pairs[size_t(best)], queue);
            if (pk > pb || (pk == pb && qk > qb)) best = int(k);
        }
        if (best >= 0) {
            auto chosen = m_pairs[size_t(best)];
            if (m_active.first < 0 || chosen == m_active) {
                m_active = chosen;
                m_green_until = now + kGreen;
            } else {
                m_active = chosen;
                m_clearing = true;
                m_clearance_until = now + kClearance;
                m_green_until = m_clearance_until + kGreen;
            }
        }
    }
    m_go.fill(false);
    if (!m_clearing && m_active.first >= 0) {
        m_go[size_t(m_active.first)] = true;
        if (m_active.second >= 0) m_go[size_t(m_active.second)] = true;
    }
}

Action QueuePolicy::decide_one(const PolicyInput& input, int index, const float*) {
    int s = input.snapshot.zone[size_t(index)].stream;
    return s >= 0 && s < kStreams && m_go[size_t(s)] ? Action::go : Action::stop;
}

Action MlpPolicy::decide_one(const PolicyInput&, int, const float* observation) {
    auto q = m_network.q_values(observation);
    return q[1] > q[0] ? Action::go : Action::stop;
}

namespace {
std::map<std::string, PolicyMaker>& makers() {
    static std::map<std::string, PolicyMaker> registered;
    return registered;
}
// A policy kind built as a plugin beside the program (crossroads-KIND-policy.so, exporting
// crossroads_KIND_policy_maker): `eval` registers torch: this way, so that only the runs that use
// a TorchScript policy load libtorch. A missing plugin leaves the kind unregistered.
void load_plugin(const std::string& kind) {
    std::error_code ec;
    auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return;
    auto path = self.parent_path() / ("crossroads-" + kind + "-policy.so");
    if (!std::filesystem::exists(path)) return;
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw Error("cannot load " + path.string() + ": " + ::dlerror());
    auto entry = reinterpret_cast<void* (*)()>(::dlsym(handle, ("crossroads_" + kind + "_policy_maker").c_str()));
    if (!entry) throw Error(path.string() + " is not a Crossroads policy plugin");
    std::unique_ptr<PolicyMaker> maker(static_cast<PolicyMaker*>(entry()));
    makers()[kind] = *maker;  // the plugin stays loaded for the rest of the process
}

}  // namespace

std::unique_ptr<Policy> make_policy(const std::string& spec) {
    if (spec == "go") return std::make_unique<GoPolicy>();
    if (spec == "queue") return std::make_unique<QueuePolicy>();
    if (spec.rfind("mlp:", 0) == 0) {
        std::string file = spec.substr(4);
        if (file.empty()) throw UsageError("--policy mlp:FILE needs a weights file");
        // One parse per file and process: a corridor has a controller per junction, and the
        // paper's network (97-512-512-512-2) is a 12 MB JSON file.
        static std::mutex mutex;
        static std::map<std::string, MlpNetwork> cache;
        std::lock_guard<std::mutex> lock(mutex);
        auto it = cache.find(file);
        if (it == cache.end()) it = cache.emplace(file, MlpNetwork::load(file)).first;
        return std::make_unique<MlpPolicy>(it->second);
    }
    if (spec.rfind("torch:", 0) == 0) {
        std::string file = spec.substr(6);
        if (file.empty()) throw UsageError("--policy torch:FILE needs a TorchScript file (.pt)");
        if (makers().find("torch") == makers().end()) load_plugin("torch");
        if (auto it = makers().find("torch"); it != makers().end()) return it->second(file);
        throw UsageError(
            "--policy " + spec +
            ": this build of Crossroads has no libtorch (torch: policies need "
            "libtorch-dev at configure time: scripts/install-deps.sh, then cmake again); mlp:FILE runs without it");
    }
    throw UsageError("unknown policy '" + spec + "' (expected tl, notl, go, queue, mlp:FILE or torch:FILE)");
}

void register_policy_kind(const std::string& kind, PolicyMaker maker) {
    makers()[kind] = std::move(maker);
}

}  // namespace crossroads::policy
