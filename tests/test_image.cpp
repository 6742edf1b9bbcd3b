// Image comparison semantics and PNG output.
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/image.h"

using namespace lockstep::core;

namespace {

Image solid(int w, int h, std::uint8_t v) {
    Image im;
    im.resize(w, h);
    std::fill(im.rgba.begin(), im.rgba.end(), v);
    return im;
}

std::string tempDir() {
    auto d = std::filesystem::temp_directory_path() / ("lockstep-image-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
}

}  // namespace

TEST(Image, IdenticalImagesAreExact) {
    const Image a = solid(8, 8, 100);
    const Comparison c = compare(a, a, {});
    EXPECT_TRUE(c.colorExact());
    EXPECT_TRUE(c.depthExact());
    EXPECT_TRUE(c.pass());
    EXPECT_EQ(colorHash(a), colorHash(solid(8, 8, 100)));
    EXPECT_NE(colorHash(a), colorHash(solid(8, 8, 101)));
}

TEST(Image, ChannelLimitAndBudget) {
    const Image a = solid(8, 8, 100);
    Image b = a;
    b.rgba[(3 * 8 + 4) * 4 + 1] = 102;  // one pixel, green +2
    Tolerance exact;
    Comparison c = compare(a, b, exact);
    EXPECT_FALSE(c.colorPass);
    EXPECT_EQ(c.colorPixelsDiffering, 1u);
    EXPECT_EQ(c.maxChannelDiff[1], 2);
    Tolerance oneLsb;
    oneLsb.channelLsb = 1;
    EXPECT_FALSE(compare(a, b, oneLsb).colorPass);
    oneLsb.pixelBudget = 1;
    EXPECT_TRUE(compare(a, b, oneLsb).colorPass);
    Tolerance twoLsb;
    twoLsb.channelLsb = 2;
    c = compare(a, b, twoLsb);
    EXPECT_TRUE(c.colorPass);
    EXPECT_EQ(c.colorPixelsFailing, 0u);
    EXPECT_FALSE(c.colorExact());
}

TEST(Image, EdgeAwareAcceptsAnEdgeMovedByOnePixel) {
    Image a = solid(8, 8, 0), b = solid(8, 8, 0);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            if (x >= 4) std::fill_n(&a.rgba[(y * 8 + x) * 4], 4, 255);
            if (x >= 5) std::fill_n(&b.rgba[(y * 8 + x) * 4], 4, 255);
        }
    Tolerance plain;
    EXPECT_EQ(compare(a, b, plain).colorPixelsFailing, 8u);
    Tolerance edge;
    edge.edgeAware = true;
    EXPECT_EQ(compare(a, b, edge).colorPixelsFailing, 0u);
    Image c = b;  // an isolated speck has no matching neighbour
    std::fill_n(&c.rgba[(2 * 8 + 1) * 4], 4, 255);
    EXPECT_EQ(compare(a, c, edge).colorPixelsFailing, 1u);
}

TEST(Image, DepthTolerance) {
    Image a = solid(4, 4, 0), b = a;
    b.depth[5] = 1.0f - 1e-6f;
    Tolerance t;
    Comparison c = compare(a, b, t);
    EXPECT_FALSE(c.depthPass);
    EXPECT_NEAR(c.maxDepthDiff, 1e-6f, 1e-7f);
    t.depthAbs = 2e-6f;
    EXPECT_TRUE(compare(a, b, t).depthPass);
    EXPECT_TRUE(compare(a, solid(4, 5, 0), t).sizeMismatch);
}

TEST(Image, DepthFromUnorm24) {
    EXPECT_EQ(depthFromUnorm24(0), 0.0f);
    EXPECT_EQ(depthFromUnorm24(0xFFFFFF), 1.0f);
    EXPECT_EQ(depthFromUnorm24(0xFF000000u | 0x800000u), float(double(0x800000) / 16777215.0));
    // The reciprocal multiply equals the double division for every code.
    std::uint32_t differ = 0;
    for (std::uint32_t z = 0; z < (1u << 24); ++z)
        if (depthFromUnorm24(z) != float(double(z) / 16777215.0)) ++differ;
    EXPECT_EQ(differ, 0u);
}

TEST(Image, PngRoundTripAndWholeOrNothing) {
    Image a = solid(5, 3, 0);
    for (std::size_t i = 0; i < a.rgba.size(); i++) a.rgba[i] = std::uint8_t(i * 7);
    for (std::size_t i = 3; i < a.rgba.size(); i += 4) a.rgba[i] = 255;
    const std::string dir = tempDir();
    ASSERT_TRUE(writeColorPng(a, dir + "/a.png").ok());
    Image back;
    ASSERT_TRUE(readColorPng(dir + "/a.png", back).ok());
    EXPECT_EQ(back.rgba, a.rgba);
    const Status s = writeColorPng(a, dir + "/missing/sub/a.png");
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find("missing/sub/a.png"), std::string::npos) << s.message();
    EXPECT_FALSE(std::filesystem::exists(dir + "/missing"));
    ASSERT_TRUE(writeDiffPng(a, a, dir + "/d.png").ok());
    ASSERT_TRUE(readColorPng(dir + "/d.png", back).ok());
    for (std::size_t i = 0; i < back.rgba.size(); i++) EXPECT_EQ(back.rgba[i], i % 4 == 3 ? 255 : 0);
    std::filesystem::remove_all(dir);
}
