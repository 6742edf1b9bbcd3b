// tests/parity_cases.h — hand-built Frames that both backends must render alike.
#pragma once
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/image.h"

namespace lockstep::tests {

// A pixel both backends must show (so they cannot both be wrong the same way).
struct Probe {
    int x, y;                 // top-to-bottom image coordinates
    glm::ivec4 rgba;          // expected colour, 0..255
    int tolerance = 2;        // per channel
};

struct ParityCase {
    std::string name;         // gtest-safe: letters, digits, underscores
    std::string what;         // what it exercises, for people
    core::Frame frame;
    core::Tolerance tolerance;  // exact unless `toleranceWhy` says why not
    std::string toleranceWhy;
    std::vector<Probe> probes;
    int minCovered = 1;       // pixels that must differ from the clear colour (0 for clear-only)
};

std::vector<ParityCase> parityCases();

}  // namespace lockstep::tests
