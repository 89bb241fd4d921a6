// libFuzzer target: the sites reader on arbitrary bytes.
#include "sites/sites.hpp"
#include "fuzz_input.hpp"

using namespace crossroads;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto& path = fuzz::input_file(data, size, "sites.csv");
    return fuzz::run([&] {
        sites::SitesFile file = sites::read_sites(path);
        for (const auto& site : file.sites) file.find(site.intersection);
    });
}
