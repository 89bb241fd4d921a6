// libFuzzer target: the mlp policy loader (lib/policy) on arbitrary bytes, then one forward pass
// of whatever it accepted.
#include "policy/mlp.hpp"
#include "fuzz_input.hpp"

#include <vector>

using namespace crossroads;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    return fuzz::run([&] {
        policy::MlpNetwork net = policy::MlpNetwork::parse(text, "fuzz.json");
        std::vector<float> observation(static_cast<size_t>(net.inputs()), 0.5f);
        net.q_values(observation.data());
    });
}
