// app/diagnose.h — a disagreement in words: the worst pixel, both values, the draw that wrote it.
#pragma once
#include <string>

#include "core/backend.h"
#include "core/image.h"

namespace lockstep::app {

// Which draw last changed pixel (x, y) (row 0 at the top) on `backend`: renders the frame's
// prefixes (draws 0..k) from the longest down and returns the index of the last draw after which
// colour or depth at that pixel changed, or -1 when only the clear wrote it. Renders at most
// draws.size() frames; an error is reported as -2.
int lastWriter(const core::Frame& frame, core::Backend& backend, const core::Image& final, int x, int y);

// Lines for people: the worst colour pixel (x, y from the top) with both RGBA values and depths,
// the draw that last wrote it on each side, and the same for the worst depth sample when it is
// elsewhere. Empty when the buffers agree. `gl` / `vk` may be null (then no draw is named).
std::string describeDisagreement(const core::Frame& frame, const core::Image& glImage, const core::Image& vkImage,
                                 const core::Comparison& cmp, core::Backend* gl, core::Backend* vk);

}  // namespace lockstep::app
