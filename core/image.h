// core/image.h — what a backend returns: RGBA8 colour and float depth, rows top to bottom.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.h"

namespace lockstep::core {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;   // width*height*4, row 0 = top of the picture
    std::vector<float> depth;         // width*height, window-space [0,1], row 0 = top

    void resize(int w, int h) { width = w; height = h; rgba.assign(std::size_t(w) * h * 4, 0); depth.assign(std::size_t(w) * h, 1.0f); }
    const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
    float depthAt(int x, int y) const { return depth[std::size_t(y) * width + x]; }
};

// Both backends store depth as 24-bit UNORM (GL: GL_DEPTH24_STENCIL8 read as GL_UNSIGNED_INT >> 8;
// VK: D24_UNORM_S8_UINT copied as X8_D24) and convert it to float with this one function.
// The value is float(code / (2^24 - 1)) with the division in double; multiplying by the double
// reciprocal gives the same float for every one of the 2^24 codes (tests/test_image.cpp checks them
// all) and lets the compiler vectorise the conversion of a whole readback.
inline float depthFromUnorm24(std::uint32_t z24) { return float(double(z24 & 0xFFFFFFu) * (1.0 / 16777215.0)); }

// A w x h readback whose row 0 is the bottom (GL's window rows, and Vulkan memory with a positive
// viewport height) into `out`, top row first: RGBA8 rows, and 32-bit depth words holding the 24-bit
// depth at bit `depthShift` (GL's GL_UNSIGNED_INT: 8; Vulkan's X8_D24 copy: 0).
void imageFromBottomUp(int w, int h, const std::uint8_t* rgba, const std::uint32_t* depth, int depthShift, Image& out);

// 64-bit FNV-1a of the decoded pixels (colour, then depth bits): the "exact" comparison.
std::uint64_t colorHash(const Image& im);
std::uint64_t depthHash(const Image& im);

struct Tolerance {
    int channelLsb = 0;             // per-channel limit in 8-bit steps; 0 = exact
    std::size_t pixelBudget = 0;    // pixels allowed to exceed channelLsb
    float depthAbs = 0.0f;          // depth absolute difference limit; 0 = exact
    std::size_t depthBudget = 0;    // depth samples allowed to exceed depthAbs
    bool edgeAware = false;         // a pixel also passes if a neighbour within ±1 px matches
    std::string describe() const;   // "exact" or "<=2 LSB, 10 px budget; depth <=1e-6"
};

struct Comparison {
    bool sizeMismatch = false;
    int maxChannelDiff[4] = {0, 0, 0, 0};
    std::size_t colorPixelsDiffering = 0;  // any channel differs at all
    std::size_t colorPixelsFailing = 0;    // beyond the tolerance
    float maxDepthDiff = 0.0f;
    std::size_t depthPixelsDiffering = 0;
    std::size_t depthPixelsFailing = 0;
    bool colorExact() const { return !sizeMismatch && colorPixelsDiffering == 0; }
    bool depthExact() const { return !sizeMismatch && depthPixelsDiffering == 0; }
    // The worst pixel (largest channel difference; the first such in reading order), row 0 at the
    // top, and the worst depth sample; -1 when the buffers agree there.
    int worstX = -1, worstY = -1, worstDiff = 0;
    int worstDepthX = -1, worstDepthY = -1;
    bool colorPass = false, depthPass = false;
    bool pass() const { return colorPass && depthPass; }
    std::string summary() const;  // one line per buffer, for people
};

Comparison compare(const Image& a, const Image& b, const Tolerance& tol);

// PNG bytes in memory (for reports that embed images). Empty on failure.
std::vector<std::uint8_t> encodeColorPng(const Image& im);
std::vector<std::uint8_t> encodeDepthPng(const Image& im);
std::vector<std::uint8_t> encodeDiffPng(const Image& a, const Image& b);
std::vector<std::uint8_t> encodeErrorMaskPng(const Image& a, const Image& b, const Tolerance& tol);

// PNG output. Every writer writes to a temporary file and renames it: whole or not at all.
Status writeColorPng(const Image& im, const std::string& path);
Status writeDepthPng(const Image& im, const std::string& path);   // depth as greyscale, near = dark
// |a-b| per channel amplified (x16, clamped) and lifted so that a 1-LSB difference shows (any
// differing channel is at least 96); alpha differences show as grey; identical pixels are black.
Status writeDiffPng(const Image& a, const Image& b, const std::string& path);
// Red where the pixel fails the tolerance, grey where it differs within tolerance, black where equal.
Status writeErrorMaskPng(const Image& a, const Image& b, const Tolerance& tol, const std::string& path);
// GL | VK | amplified diff, side by side with 4 px gaps, for people.
Status writeSideBySidePng(const Image& a, const Image& b, const std::string& path);
Status readColorPng(const std::string& path, Image& out);
// Any output file (text or binary), written whole or not at all (temporary file + rename).
Status writeFileWhole(const std::string& path, const std::string& bytes);

}  // namespace lockstep::core
