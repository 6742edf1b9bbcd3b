// app/bisect.h — the first divergent draw (`conform --bisect`, `render --bisect`) and depth
// differences in D24 steps: what both commands show about a frame on which GL and Vulkan disagree.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/frame.h"
#include "core/image.h"

namespace lockstep::backend_gl { class GlBackend; }
namespace lockstep::backend_vk { class VkBackend; }

namespace lockstep::app {

// Window-space depth [0,1] as a D24 value (round to nearest), the unit of depth differences.
std::uint32_t d24(float depth);

// The depth difference of two images in D24 steps, amplified so that one step is visible: black
// where equal, then a log ramp from dark red (1 step) to yellow-white (the largest). Empty when
// the depths are equal (or the sizes differ). `worst` gets the 8 worst pixels [{x, y, gl, vk, diff}]
// (raw D24, `a` is "gl"); `steps`, if given, how the differing pixels differ:
// {"pixels", "aLower", "aHigher", "maxSteps", "bySteps": {"1": n, "2": n, ..., "9+": n}} (null when equal).
std::vector<std::uint8_t> depthDiffPng(const core::Image& a, const core::Image& b, nlohmann::json& worst, nlohmann::json* steps = nullptr);

// The draw as the Frame gives it to both backends, in GL's terms (node, mesh, mode, submission,
// every render state, the front material, the texture).
nlohmann::json drawState(const core::Draw& draw);

// The first draw after which the buffers are beyond `tol`: renders the frame with its first 1, 2,
// … draws on both backends (reading back after each) and stops at the first prefix that
// disagrees. Returns
//   {"draw": k (0-based), "draws", "name", "state": drawState, "colorPixelsFailing", "depthPixelsFailing",
//    "maxChannelDiff": [4], "maxDepthDiff", "worstDepth", "images": {gl, vk, diff, depth-diff: base64 PNG},
//    "glCalls", "vkCalls": the calls each backend made for that draw (traced: the frame with the draw
//    minus the frame without it)}
// or {"note": "every prefix of the draws is within tolerance"} or {"error": "GL: ..."}. The
// backends' traces are unset on return; they last rendered a prefix, not `frame`.
nlohmann::json bisect(const core::Frame& frame, const core::Tolerance& tol, backend_gl::GlBackend& gl, backend_vk::VkBackend& vk);

// bisect()'s answer in lines for people: the draw, the differences, each state that matters and
// the calls on both sides (at most `maxCalls` lines each).
std::string describeBisect(const nlohmann::json& b, std::size_t maxCalls = 40);

}  // namespace lockstep::app
