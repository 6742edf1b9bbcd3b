// backend_vk's memory carving (vk_resources.h): images carved from one block, and the depth image
// placed VkResources::kApart bytes (modulo 4096) from the colour image it is created apart from, so
// that a pixel's colour and depth do not fall in the same L1 set (scripts/fs-cache-sim.sh).
#include <gtest/gtest.h>

#include "backend_vk/vk_api.h"
#include "backend_vk/vk_context.h"
#include "backend_vk/vk_resources.h"

using namespace lockstep;
using namespace lockstep::backend_vk;

namespace {

TEST(VkResources, TheDepthImageIsCarvedApartFromTheColourImage) {
    Vk vk;
    VkContext ctx;
    core::Status s = ctx.create(vk, true, "");
    ASSERT_TRUE(s.ok()) << s.message();
    {
        VkResources res;
        s = res.create(vk, ctx);
        ASSERT_TRUE(s.ok()) << s.message();
        const VkImageUsageFlags colorUse = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        const VkImageUsageFlags depthUse = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        const VkImageAspectFlags depthAspect = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
        // Sizes whose images are carved (at most half a block), one of them after a texture, so
        // that the colour image does not start at the block's start.
        for (const auto& [w, h] : {std::pair{512, 512}, {96, 96}, {640, 480}, {1024, 1024}, {333, 77}}) {
            ImageGpu texture, color, depth, plain;
            if (w == 640) {
                ASSERT_TRUE(res.createImage(5, 3, kColorFormat, VK_IMAGE_USAGE_SAMPLED_BIT, VK_IMAGE_ASPECT_COLOR_BIT, texture).ok());
            }
            ASSERT_TRUE(res.createImage(w, h, kColorFormat, colorUse, VK_IMAGE_ASPECT_COLOR_BIT, color).ok());
            ASSERT_TRUE(res.createImage(w, h, kDepthFormat, depthUse, depthAspect, depth, &color).ok());
            ASSERT_GE(color.block, 0) << w << "x" << h;
            ASSERT_EQ(depth.block, color.block) << w << "x" << h;
            EXPECT_EQ((depth.offset + 4096 - color.offset % 4096) % 4096, VkResources::kApart) << w << "x" << h;
            // The two do not overlap.
            EXPECT_TRUE(depth.offset >= color.offset + color.reserved || color.offset >= depth.offset + depth.reserved) << w << "x" << h;
            // Without `apart`, nothing is asked of its place beyond the alignment.
            ASSERT_TRUE(res.createImage(w, h, kDepthFormat, depthUse, depthAspect, plain).ok());
            EXPECT_GE(plain.block, 0);
            for (ImageGpu* img : {&plain, &depth, &color, &texture})
                if (img->image) res.destroyImage(*img);
        }
        res.destroy();
    }
    ctx.destroy(vk);
}

}  // namespace
