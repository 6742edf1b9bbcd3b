// app/viewer/split.cpp — GL | VK | heat map, and the frame's agreement line.
#include "app/viewer/split.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lockstep::app::viewer {

core::Image composite(const core::Image& gl, const core::Image& vk) {
    const int w = gl.width, h = gl.height;
    core::Image out;
    out.resize(3 * w + 2 * kGap, h);
    std::fill(out.rgba.begin(), out.rgba.end(), std::uint8_t(64));
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const std::size_t i = (std::size_t(y) * w + x) * 4;
            auto put = [&](int panel, const std::uint8_t* c) {
                std::uint8_t* d = &out.rgba[(std::size_t(y) * out.width + panel * (w + kGap) + x) * 4];
                d[0] = c[0], d[1] = c[1], d[2] = c[2], d[3] = 255;
            };
            put(0, &gl.rgba[i]);
            put(1, &vk.rgba[i]);
            int dmax = 0;
            for (int c = 0; c < 4; c++) dmax = std::max(dmax, std::abs(int(gl.rgba[i + c]) - int(vk.rgba[i + c])));
            std::uint8_t heat[3] = {0, 0, 0};
            if (dmax > 0) {
                const double t = std::min(1.0, std::log2(double(dmax)) / 7.0);  // 1 LSB: 0, 128 LSB: 1
                const double r = std::clamp(t * 3 - 1, 0.0, 1.0), g = std::clamp(t < 0.67 ? t * 3 : 3 - t * 3, 0.0, 1.0);
                heat[0] = std::uint8_t(64 + 191 * r);
                heat[1] = std::uint8_t(64 + 191 * g);
                heat[2] = std::uint8_t(255 * (1 - r));
            }
            put(2, heat);
        }
    return out;
}

std::string agreement(const core::Image& gl, const core::Image& vk) {
    const core::Comparison c = core::compare(gl, vk, core::Tolerance{});
    int worst = 0, wx = -1, wy = -1;
    for (int y = 0; y < gl.height; y++)
        for (int x = 0; x < gl.width; x++) {
            const std::size_t i = (std::size_t(y) * gl.width + x) * 4;
            int d = 0;
            for (int k = 0; k < 4; k++) d = std::max(d, std::abs(int(gl.rgba[i + k]) - int(vk.rgba[i + k])));
            if (d > worst) worst = d, wx = x, wy = y;
        }
    char b[256];
    if (worst == 0)
        std::snprintf(b, sizeof b, "colour exact, depth %s (%zu px differ)", c.depthExact() ? "exact" : "differs", c.depthPixelsDiffering);
    else
        std::snprintf(b, sizeof b, "colour: %zu px differ, max %d LSB, worst pixel (%d,%d); depth %zu px differ", c.colorPixelsDiffering, worst,
                      wx, wy, c.depthPixelsDiffering);
    return b;
}

}  // namespace lockstep::app::viewer
