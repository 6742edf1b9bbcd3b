// core/fuzz/fuzz_case.h — random *valid* frames as case files, and their shrinking.
//
// `lockstep fuzz` (app/cmd_fuzz.cpp) draws each generated case on both backends and compares the
// buffers exactly. Cases are generated as the JSON of docs/case-format.md, so a frame that makes
// the backends disagree is already a case file: shrinking removes parts of that JSON (draws,
// primitives, lights, state keys ...) while the disagreement stays, and what is left is written
// out for `lockstep conform` to reproduce.
//
// Deterministic: the case for (seed, index) is the same on every run and every machine with the
// same build. Valid means GL defines the result: convex planar quads and polygons, sizes and
// ranges GL accepts, point sizes and line widths both backends support, finite numbers.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/frame.h"

namespace lockstep::core::fuzz {

struct Generated {
    nlohmann::json doc;                 // a case file (docs/case-format.md)
    std::vector<std::string> features;  // what it exercises: "prim:GL_QUADS", "light:spot", ...
};

// The case for frame `index` of the stream `seed`. `modelShare` (0..1): the probability that it
// is a built-in model at a random time and control values instead of generated geometry.
Generated generateCase(std::uint64_t seed, std::uint64_t index, double modelShare = 0.15);

// Every feature name generateCase can report, for the summary (counted even when zero).
const std::vector<std::string>& featureNames();

// Smaller variants of `doc`, most aggressive first (drop half the draws, a draw, a light, a
// primitive, a state key, an array, a transform ...). Each is a valid case; none equals `doc`.
std::vector<nlohmann::json> shrinkCandidates(const nlohmann::json& doc);

// `frame` as an inline case (every draw a chain of nodes with its mesh, materials, state and
// texture; lights with the modelview they are given under): parsing it gives the same Frame, so
// a built-in model's frame can be shrunk down to single primitives.
nlohmann::json frameToCase(const Frame& frame, const std::string& name);

// A size measure for shrinking progress (nodes, vertices, lights, keys).
std::size_t caseWeight(const nlohmann::json& doc);

}  // namespace lockstep::core::fuzz
