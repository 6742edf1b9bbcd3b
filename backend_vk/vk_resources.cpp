// backend_vk/vk_resources.cpp — see vk_resources.h.
#include "backend_vk/vk_resources.h"

#include <algorithm>
#include <iterator>
#include <string>

#include "backend_vk/vk_util.h"

namespace lockstep::backend_vk {

using core::Status;

Status VkResources::create(Vk& vk, const VkContext& ctx) {
    vk_ = &vk;
    ctx_ = &ctx;
    VkCommandBuffer* cmds[3] = {&frameCmd, &readCmd, &uploadCmd};
    for (int i = 0; i < 3; ++i) {
        VkCommandPoolCreateInfo cpi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        cpi.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;  // recorded for one submission each time
        cpi.queueFamilyIndex = ctx.queueFamily;
        VK_TRY(vk.CreateCommandPool(ctx.device, &cpi, nullptr, &pools_[i]));
        VkCommandBufferAllocateInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        cbi.commandPool = pools_[i];
        cbi.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        cbi.commandBufferCount = 1;
        VK_TRY(vk.AllocateCommandBuffers(ctx.device, &cbi, cmds[i]));
    }
    VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_TRY(vk.CreateFence(ctx.device, &fci, nullptr, &fence_));
    return {};
}

Status VkResources::begin(VkCommandBuffer c) {
    const VkCommandBuffer cmds[3] = {frameCmd, readCmd, uploadCmd};
    const VkCommandPool pool = pools_[std::find(cmds, cmds + 3, c) - cmds];
    VK_TRY(vk_->ResetCommandPool(ctx_->device, pool, 0));
    return beginOnce(c);
}

Status VkResources::beginOnce(VkCommandBuffer c) {
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_TRY(vk_->BeginCommandBuffer(c, &bi));
    return {};
}

Status VkResources::beginFrameChunk(std::size_t k, VkCommandBuffer& out) {
    if (k == 0) {
        if (frameCmds_.empty()) frameCmds_.push_back(frameCmd);
        VK_TRY(vk_->ResetCommandPool(ctx_->device, pools_[0], 0));
    }
    while (frameCmds_.size() <= k) {
        VkCommandBufferAllocateInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        cbi.commandPool = pools_[0];
        cbi.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        cbi.commandBufferCount = 1;
        VkCommandBuffer c = VK_NULL_HANDLE;
        VK_TRY(vk_->AllocateCommandBuffers(ctx_->device, &cbi, &c));
        frameCmds_.push_back(c);
    }
    out = frameCmds_[k];
    return beginOnce(out);
}

void VkResources::destroy() {
    if (!vk_ || !ctx_->device) return;
    for (Block& blk : blocks_) vk_->FreeMemory(ctx_->device, blk.memory, nullptr);
    blocks_.clear();
    if (fence_) vk_->DestroyFence(ctx_->device, fence_, nullptr);
    for (VkCommandPool& pool : pools_) {
        if (pool) vk_->DestroyCommandPool(ctx_->device, pool, nullptr);
        pool = VK_NULL_HANDLE;
    }
    fence_ = VK_NULL_HANDLE;
    frameCmds_.clear();
}

Status VkResources::createBuffer(VkDeviceSize size, VkBufferUsageFlags usage, Buffer& b, const char* what) {
    destroyBuffer(b);
    Vk& vk = *vk_;
    const VkDevice device = ctx_->device;
    VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bi.size = std::max<VkDeviceSize>(size, 16);
    bi.usage = usage;
    bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_TRY(vk.CreateBuffer(device, &bi, nullptr, &b.buffer));
    VkMemoryRequirements req;
    vk.GetBufferMemoryRequirements(device, b.buffer, &req);
    const uint32_t type = ctx_->memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (type == UINT32_MAX) return Status::error(std::string("backend_vk: no host-visible coherent memory for ") + what);
    b.size = bi.size;
    if (req.size <= kBlockSize / 2) {
        Range r;
        LOCKSTEP_TRY(carve(type, false, req.size, std::max<VkDeviceSize>(req.alignment, 16), r, what));
        b.block = r.block;
        b.offset = r.offset;
        b.reserved = r.reserved;
        const Block& blk = blocks_[std::size_t(b.block)];
        b.memory = blk.memory;
        b.mapped = static_cast<char*>(blk.mapped) + b.offset;
        VK_TRY(vk.BindBufferMemory(device, b.buffer, b.memory, b.offset));
        return {};
    }
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = type;
    VK_TRY(vk.AllocateMemory(device, &ai, nullptr, &b.memory));
    VK_TRY(vk.BindBufferMemory(device, b.buffer, b.memory, 0));
    VK_TRY(vk.MapMemory(device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
    return {};
}

Status VkResources::carve(uint32_t type, bool images, VkDeviceSize size, VkDeviceSize align, Range& r, const char* what, const Range* apart) {
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t i = 0; i < blocks_.size(); ++i) {
            Block& blk = blocks_[i];
            if (blk.type != type || blk.images != images) continue;
            for (auto it = blk.free.begin(); it != blk.free.end(); ++it) {
                const VkDeviceSize start = it->first, end = it->first + it->second;
                VkDeviceSize at = (start + align - 1) / align * align;
                if (apart && apart->block == int(i) && kApart % align == 0 && apart->offset % align == 0) {
                    const VkDeviceSize want = (apart->offset + kApart) % 4096;
                    at += (want + 4096 - at % 4096) % 4096;
                }
                if (at + size > end) continue;
                blk.free.erase(it);
                if (at > start) blk.free.emplace(start, at - start);
                if (at + size < end) blk.free.emplace(at + size, end - (at + size));
                r.block = int(i);
                r.offset = at;
                r.reserved = size;
                return {};
            }
        }
        if (pass == 1) break;
        // No room: a new block; a block of buffers is mapped once for its lifetime.
        Block blk;
        blk.type = type;
        blk.images = images;
        VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        ai.allocationSize = kBlockSize;
        ai.memoryTypeIndex = type;
        VK_TRY(vk_->AllocateMemory(ctx_->device, &ai, nullptr, &blk.memory));
        if (!images) VK_TRY(vk_->MapMemory(ctx_->device, blk.memory, 0, VK_WHOLE_SIZE, 0, &blk.mapped));
        blk.free.emplace(0, kBlockSize);
        blocks_.push_back(std::move(blk));
    }
    return Status::error(std::string("backend_vk: no room for ") + what + " in a new memory block");
}

void VkResources::release(const Range& r) {
    Block& blk = blocks_[std::size_t(r.block)];
    auto it = blk.free.emplace(r.offset, r.reserved).first;
    auto next = std::next(it);  // coalesce with the free ranges on either side
    if (next != blk.free.end() && it->first + it->second == next->first) {
        it->second += next->second;
        blk.free.erase(next);
    }
    if (it != blk.free.begin()) {
        auto prev = std::prev(it);
        if (prev->first + prev->second == it->first) {
            prev->second += it->second;
            blk.free.erase(it);
        }
    }
}

void VkResources::destroyBuffer(Buffer& b) {
    if (!vk_ || !ctx_->device) return;
    if (b.buffer) vk_->DestroyBuffer(ctx_->device, b.buffer, nullptr);
    if (b.block >= 0) release(Range{b.block, b.offset, b.reserved});
    else if (b.memory) vk_->FreeMemory(ctx_->device, b.memory, nullptr);
    b = Buffer{};
}

Status VkResources::createImage(int w, int h, VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect, ImageGpu& out,
                                const ImageGpu* apart) {
    Vk& vk = *vk_;
    const VkDevice device = ctx_->device;
    VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    ii.imageType = VK_IMAGE_TYPE_2D;
    ii.format = format;
    ii.extent = {uint32_t(w), uint32_t(h), 1};
    ii.mipLevels = 1;  // GL side: no mipmaps
    ii.arrayLayers = 1;
    ii.samples = VK_SAMPLE_COUNT_1_BIT;
    ii.tiling = VK_IMAGE_TILING_OPTIMAL;
    ii.usage = usage;
    ii.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VK_TRY(vk.CreateImage(device, &ii, nullptr, &out.image));
    VkMemoryRequirements req;
    vk.GetImageMemoryRequirements(device, out.image, &req);
    uint32_t type = ctx_->memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (type == UINT32_MAX) type = ctx_->memoryType(req.memoryTypeBits, 0);
    if (type == UINT32_MAX) return Status::error("backend_vk: no memory type for an image");
    if (req.size <= kBlockSize / 2) {
        Range r;
        const Range away{apart ? apart->block : -1, apart ? apart->offset : 0, 0};
        LOCKSTEP_TRY(carve(type, true, req.size, std::max<VkDeviceSize>(req.alignment, 16), r, "an image", apart ? &away : nullptr));
        out.block = r.block;
        out.offset = r.offset;
        out.reserved = r.reserved;
        out.memory = blocks_[std::size_t(r.block)].memory;
        VK_TRY(vk.BindImageMemory(device, out.image, out.memory, out.offset));
    } else {
        VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        ai.allocationSize = req.size;
        ai.memoryTypeIndex = type;
        VK_TRY(vk.AllocateMemory(device, &ai, nullptr, &out.memory));
        VK_TRY(vk.BindImageMemory(device, out.image, out.memory, 0));
    }
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = out.image;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format;
    vi.subresourceRange = {aspect, 0, 1, 0, 1};
    VK_TRY(vk.CreateImageView(device, &vi, nullptr, &out.view));
    return {};
}

void VkResources::destroyImage(ImageGpu& t) {
    if (!vk_ || !ctx_->device) return;
    if (t.view) vk_->DestroyImageView(ctx_->device, t.view, nullptr);
    if (t.image) vk_->DestroyImage(ctx_->device, t.image, nullptr);
    if (t.block >= 0) release(Range{t.block, t.offset, t.reserved});
    else if (t.memory) vk_->FreeMemory(ctx_->device, t.memory, nullptr);
    t = ImageGpu{};
}

Status VkResources::uploadTexture(int w, int h, const std::uint8_t* rgba, ImageGpu& out) {
    Vk& vk = *vk_;
    LOCKSTEP_TRY(createImage(w, h, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT, out));
    Buffer staging;
    LOCKSTEP_TRY(createBuffer(VkDeviceSize(w) * VkDeviceSize(h) * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, staging, "texture staging"));
    std::memcpy(staging.mapped, rgba, std::size_t(w) * std::size_t(h) * 4);  // row 0 = t 0, as glTexImage2D
    LOCKSTEP_TRY(begin(uploadCmd));
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcAccessMask = 0;
    b.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = out.image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vk.CmdPipelineBarrier(uploadCmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {uint32_t(w), uint32_t(h), 1};
    vk.CmdCopyBufferToImage(uploadCmd, staging.buffer, out.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    b.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    vk.CmdPipelineBarrier(uploadCmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
    VK_TRY(vk.EndCommandBuffer(uploadCmd));
    LOCKSTEP_TRY(submitAndWait(uploadCmd));
    destroyBuffer(staging);
    return {};
}

Status VkResources::submit(VkCommandBuffer c, bool signal) {
    Vk& vk = *vk_;
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &c;
    if (!signal) {
        VK_TRY(vk.QueueSubmit(ctx_->queue, 1, &si, VK_NULL_HANDLE));
        return {};
    }
    VK_TRY(vk.ResetFences(ctx_->device, 1, &fence_));
    VK_TRY(vk.QueueSubmit(ctx_->queue, 1, &si, fence_));
    return {};
}

Status VkResources::wait() {
    VK_TRY(vk_->WaitForFences(ctx_->device, 1, &fence_, VK_TRUE, UINT64_MAX));
    return {};
}

}  // namespace lockstep::backend_vk
