#pragma once
// Shared by the libFuzzer targets: the readers that take a path get the fuzz input through one
// scratch file per process (tmpfs when there is one), rewritten for every input, so no reader
// needs a second, buffer-only code path just for fuzzing.
#include "core/errors.hpp"

#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace crossroads::fuzz {

// The scratch file `name` (its extension matters to some readers), holding `size` bytes of `data`.
inline const std::filesystem::path& input_file(const uint8_t* data, size_t size, const std::string& name) {
    // Removed when the fuzzer exits normally (a crash leaves it, next to the crash's artifact).
    struct Scratch {
        std::filesystem::path path;
        ~Scratch() {
            std::error_code ignored;
            std::filesystem::remove(path, ignored);
        }
    };
    static const Scratch scratch{[&] {
        std::filesystem::path dir =
            std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
        return dir / ("crossroads-fuzz-" + std::to_string(getpid()) + "-" + name);
    }()};
    const std::filesystem::path& path = scratch.path;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

// Runs one reader on one input: an InputError is the documented answer to bad input; anything
// else that escapes (another exception, a crash, a sanitizer report) is a finding.
template <class Read>
int run(Read&& read) {
    try {
        read();
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace crossroads::fuzz
