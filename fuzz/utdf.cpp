// libFuzzer target: the UTDF reader (lib/signals) on arbitrary bytes as a combined UTDF CSV file.
#include "signals/utdf.hpp"
#include "fuzz_input.hpp"

using namespace crossroads;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto& path = fuzz::input_file(data, size, "utdf.csv");
    return fuzz::run([&] {
        signals::Timing timing = signals::read_utdf(path);
        timing.ideal_flow();
        for (const auto& [id, in] : timing.intersections) in.used_phases();
    });
}
