// tests/fuzz/fuzz_common.h — shared by the libFuzzer harnesses: the readers take paths, so each
// input is written to a private folder in /dev/shm (or /tmp) under a fixed name first. Limits are
// lowered so that a legal but huge file is refused instead of exceeding libFuzzer's RSS limit.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/io/limits.h"

namespace lockstep::fuzz {

inline std::string scratch(const std::string& name) {
    static const std::string dir = [] {
        const std::string base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
        const std::string d = base + "/lockstep-fuzz-" + std::to_string(::getpid());
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir + "/" + name;
}

inline bool writeInput(const std::string& path, const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    const bool ok = std::fwrite(data, 1, size, f) == size;
    return std::fclose(f) == 0 && ok;
}

inline core::io::Limits fuzzLimits() {
    core::io::Limits l;
    l.memoryBytes = 256ull << 20;
    l.fileBytes = 4ull << 20;
    l.nodes = 10000;
    l.textureSide = 2048;
    return l;
}

}  // namespace lockstep::fuzz
