// app/viewer/split.h — the split view's picture and numbers (window-free, tested).
#pragma once
#include <string>

#include "core/image.h"

namespace lockstep::app::viewer {

constexpr int kGap = 4;  // grey columns between the three panels

// GL | VK | heat map of the largest channel difference per pixel, kGap apart: black = equal,
// 1 LSB already bright blue, then cyan, yellow, red at >= 128 LSB (log scale). Same-size inputs.
core::Image composite(const core::Image& gl, const core::Image& vk);

// One line: "colour exact, depth exact (0 px differ)" or the differing pixel count, the largest
// difference in LSB and the worst pixel (x, y from the top left), and the depth count.
std::string agreement(const core::Image& gl, const core::Image& vk);

}  // namespace lockstep::app::viewer
