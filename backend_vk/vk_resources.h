// backend_vk/vk_resources.h — buffers, images, memory, staging uploads, and the command buffers
// and fence they are submitted with.
//
// Every buffer is host-visible and coherent, mapped for its lifetime (lavapipe's memory is host
// memory: a staging copy would only add a memcpy); images are device-local when the device says
// so and are filled through a staging buffer. Buffers are sub-allocated: blocks of kBlockSize
// bytes of host-visible coherent memory, each mapped once, carved first-fit at the buffer's
// alignment and given back (coalesced) when the buffer is destroyed; a buffer larger than half a
// block gets memory of its own. Images (the target, textures) are carved the same way from blocks
// of their own (device-local, not mapped; images and buffers never share a block, so
// bufferImageGranularity never applies); an image larger than half a block gets its own memory.
// Each command buffer has a pool of its own, reset whole before recording (the best-practices
// layer's advice: resetting a pool is cheaper than resetting its command buffers one by one).
#pragma once
#include <cstring>
#include <map>
#include <vector>

#include <vulkan/vulkan.h>

#include "backend_vk/vk_api.h"
#include "backend_vk/vk_context.h"
#include "core/status.h"

namespace lockstep::backend_vk {

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;  // its own, or the block's (block >= 0)
    VkDeviceSize size = 0;
    void* mapped = nullptr;
    int block = -1;                          // index of the block it lives in, -1: memory of its own
    VkDeviceSize offset = 0, reserved = 0;   // its range in the block
};

struct ImageGpu {  // a 2D image with one level and its view
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;  // its own, or the block's (block >= 0)
    VkImageView view = VK_NULL_HANDLE;
    int block = -1;                          // as Buffer
    VkDeviceSize offset = 0, reserved = 0;
};

class VkResources {
public:
    VkCommandBuffer frameCmd = VK_NULL_HANDLE;   // draw(): the frame
    VkCommandBuffer readCmd = VK_NULL_HANDLE;    // readback(): image -> buffer copies
    VkCommandBuffer uploadCmd = VK_NULL_HANDLE;  // staging uploads

    // The three command buffers (a pool each) and the fence.
    core::Status create(Vk& vk, const VkContext& ctx);
    // Resets the pool of `c` (one of the three) and begins `c` for one submission.
    core::Status begin(VkCommandBuffer c);
    void destroy();

    // A mapped host-visible coherent buffer of at least `size` bytes (min 16); replaces `b`.
    core::Status createBuffer(VkDeviceSize size, VkBufferUsageFlags usage, Buffer& b, const char* what);
    template <typename T>
    core::Status uploadArray(const std::vector<T>& data, VkBufferUsageFlags usage, Buffer& b, const char* what) {
        LOCKSTEP_TRY(createBuffer(VkDeviceSize(data.size() * sizeof(T)), usage, b, what));
        if (!data.empty()) std::memcpy(b.mapped, data.data(), data.size() * sizeof(T));
        return {};
    }
    void destroyBuffer(Buffer& b);

    // A w x h optimal-tiling image (device-local memory when there is any) and its view. With
    // `apart`, an image carved from the same block is placed 1024 bytes (mod 4096) from it: the
    // depth image beside the colour image (see kApart).
    core::Status createImage(int w, int h, VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect, ImageGpu& out,
                             const ImageGpu* apart = nullptr);
    void destroyImage(ImageGpu& img);
    // A R8G8B8A8_UNORM texture (GL_RGBA8, row 0 = t 0) filled through a staging buffer and left in
    // SHADER_READ_ONLY_OPTIMAL. Submits on uploadCmd and waits.
    core::Status uploadTexture(int w, int h, const std::uint8_t* rgba, ImageGpu& out);

    // Begins the frame's command buffer number `k` (0 = frameCmd; the others are allocated from
    // its pool when first needed). k = 0 resets the pool, which frees none of them.
    core::Status beginFrameChunk(std::size_t k, VkCommandBuffer& out);

    // Submits one recorded command buffer (submit; signalling the fence unless `signal` is false)
    // and waits for the fence (wait).
    core::Status submit(VkCommandBuffer c, bool signal = true);
    core::Status wait();
    core::Status submitAndWait(VkCommandBuffer c) {
        LOCKSTEP_TRY(submit(c));
        return wait();
    }

    static constexpr VkDeviceSize kBlockSize = VkDeviceSize(16) << 20;
    // Where an image goes from the one it is created `apart` from, modulo 4096 bytes. Carved one
    // after the other, two images of 1 MB start at the same address modulo 4096, so llvmpipe's
    // fragment code finds a pixel's colour and its depth in the same L1 set (and its depth loads
    // alias its colour stores): scripts/fs-cache-sim.sh counted 17 to 25 % more L1 read misses in
    // VK's fragment shading than in GL's, whose two buffers are separate allocations, and as many
    // as GL's with the depth image a quarter of the way (16 lines of 64 bytes) further on.
    static constexpr VkDeviceSize kApart = 1024;
    std::size_t blockCount() const { return blocks_.size(); }

private:
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        uint32_t type = 0;
        bool images = false;  // a block of images (not mapped) or of buffers (mapped)
        void* mapped = nullptr;
        std::map<VkDeviceSize, VkDeviceSize> free;  // offset -> size of each free range
    };
    struct Range {
        int block = -1;
        VkDeviceSize offset = 0, reserved = 0;
    };
    // Places `size` bytes at `align` in a block of memory type `type` holding images or buffers
    // (a new block when none fits); in block `apart->block`, at apart->offset + kApart modulo 4096.
    core::Status carve(uint32_t type, bool images, VkDeviceSize size, VkDeviceSize align, Range& r, const char* what,
                       const Range* apart = nullptr);
    void release(const Range& r);
    core::Status beginOnce(VkCommandBuffer c);  // vkBeginCommandBuffer for one submission

    std::vector<Block> blocks_;
    Vk* vk_ = nullptr;
    const VkContext* ctx_ = nullptr;
    VkCommandPool pools_[3] = {};  // of frameCmd, readCmd, uploadCmd
    VkFence fence_ = VK_NULL_HANDLE;
    std::vector<VkCommandBuffer> frameCmds_;  // frameCmd, then the further ones of beginFrameChunk()
};

}  // namespace lockstep::backend_vk
