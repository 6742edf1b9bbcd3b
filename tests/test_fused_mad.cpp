// shaders/ff.vert's fusedMad: a * b + c with one rounding from float operations only (Dekker's
// exact product, TwoSum, a sum rounded to odd, one rounding to nearest), which places legacy GL
// points where the draw module's fused viewport mapping puts them. The same steps in C++, checked
// against std::fma on the shader's domain: window mappings of normalised coordinates, mappings
// that cancel (a vertex near the window's left or bottom edge), and scattered exponents.
// This file is compiled with -ffp-contract=off (tests/CMakeLists.txt): a fused step would make the
// exact transforms inexact, as `precise` forbids in the shader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

namespace {

std::uint32_t bitsOf(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

float fromBits(std::uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

// Line for line as in shaders/ff.vert (fusedMad with kFusedViewport on).
float fusedMad(float a, float b, float c) {
    const float p = a * b;
    if (!(std::fabs(a) < 1e30f && std::fabs(b) < 1e30f)) return p + c;
    const float ca = 4097.0f * a;
    const float ah = ca - (ca - a);
    const float al = a - ah;
    const float cb = 4097.0f * b;
    const float bh = cb - (cb - b);
    const float bl = b - bh;
    const float e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    const float th = c + p;
    const float bb = th - p;
    const float tl = (p - (th - bb)) + (c - bb);
    const float v = tl + e;
    const float b2 = v - tl;
    const float err = (tl - (v - b2)) + (e - b2);
    std::uint32_t bits = bitsOf(v);
    if (err != 0.0f && (bits & 1u) == 0u) {
        if (v == 0.0f) bits = err > 0.0f ? 1u : 0x80000001u;
        else bits = ((err > 0.0f) == (v > 0.0f)) ? bits + 1u : bits - 1u;
    }
    return th + fromBits(bits);
}

// The same float, or both zero (the sign of an exact zero sum is not what a point placement reads).
bool same(float x, float y) { return bitsOf(x) == bitsOf(y) || (x == 0.0f && y == 0.0f); }

TEST(FusedMad, MatchesOneRoundingOnWindowMappings) {
    std::mt19937_64 rng(20261224);
    std::uniform_real_distribution<double> ndc(-1.25, 1.25), unit(0.0, 1.0);
    std::uniform_int_distribution<int> size(1, 4096), origin(-200, 4096);
    int differ = 0, unfusedDiffer = 0;
    for (int i = 0; i < 4000000; ++i) {
        const float scale = float(size(rng)) * 0.5f, translate = float(origin(rng)) + scale;
        const float a = float(ndc(rng));
        const float got = fusedMad(a, scale, translate), want = std::fma(a, scale, translate);
        differ += !same(got, want);
        unfusedDiffer += !same(a * scale + translate, want);
    }
    EXPECT_EQ(differ, 0);
    EXPECT_GT(unfusedDiffer, 100000);  // the unfused mapping is a rounding off often: the test can tell
}

TEST(FusedMad, MatchesOneRoundingWhenTheSumCancels) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ndc(-1.0, 1.0), scale(0.5, 2048.0), rel(-1e-5, 1e-5);
    int differ = 0;
    for (int i = 0; i < 4000000; ++i) {
        const float a = float(ndc(rng)), b = float(scale(rng));
        const float c = -(a * b) * float(1.0 + rel(rng));  // a * b + c near 0: exact cancellation steps
        differ += !same(fusedMad(a, b, c), std::fma(a, b, c));
    }
    EXPECT_EQ(differ, 0);
}

TEST(FusedMad, MatchesOneRoundingOverScatteredExponents) {
    std::mt19937_64 rng(4242);
    int differ = 0;
    for (int i = 0; i < 4000000; ++i) {
        const std::uint64_t r = rng();
        const float a = fromBits(0x30000000u + std::uint32_t(r % 0x20000000u) + ((r >> 40) & 1u ? 0x80000000u : 0u));
        const float b = fromBits(0x38000000u + std::uint32_t((r >> 8) % 0x0f000000u));
        const float c = fromBits(0x38000000u + std::uint32_t((r >> 20) % 0x10000000u) + ((r >> 41) & 1u ? 0x80000000u : 0u));
        differ += !same(fusedMad(a, b, c), std::fma(a, b, c));
    }
    EXPECT_EQ(differ, 0);
}

}  // namespace
