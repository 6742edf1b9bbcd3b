// backend_vk/vk_backend.cpp — the frame: target, mesh and texture caches, recording, readback.
//
// What to draw is decided in core (core::ff::planDraw: split rules, passes, polygon offset, wide
// points and lines, the shader key); this file turns each plan into pipelines (vk_pipeline),
// buffers and images (vk_resources) and commands, every call through the dispatch table (vk_api).
#include "backend_vk/vk_backend.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <string_view>
#include <thread>
#include <tuple>
#include <unordered_map>

#include <vulkan/vulkan.h>

#include "backend_vk/vk_api.h"
#include "backend_vk/vk_context.h"
#include "backend_vk/vk_pipeline.h"
#include "backend_vk/vk_resources.h"
#include "backend_vk/vk_util.h"
#include "core/ff/plan.h"

namespace lockstep::backend_vk {

using core::Status;
using core::ff::PrimitiveList;
using core::ff::SplitRules;
using core::ff::Topology;

namespace {

// glClearDepth takes a double, which Mesa clamps and packs into D24 as lrint(z * 0xffffff)
// (util_pack_z); VkClearDepthStencilValue is a float, and float(0.3) packs one code higher. The
// float nearest to GL's code / 0xffffff is within a quarter code of it, so it packs to the same code.
float d24ClearDepth(double z) {
    z = std::clamp(z, 0.0, 1.0);
    return float(std::nearbyint(z * 16777215.0) / 16777215.0);
}
constexpr float kSamplerMaxLod = VK_LOD_CLAMP_NONE;  // GL's default GL_TEXTURE_MAX_LOD (1000)

// A split quad / quad strip / polygon list with its own three corners per triangle, for the
// GL_LINE and GL_POINT passes that must honour GL's edge flags (ff.frag FF_EDGE_FLAGS).
struct EdgeFlagGeometry {
    Buffer positions, normals, colors, texcoords, corners, internal, indices;
    uint32_t count = 0;
};

struct MeshGpu {
    Buffer positions, normals, colors, texcoords;
    std::map<std::string, std::pair<Buffer, PrimitiveList>> lists;  // by splitKey(SplitRules)
    std::map<std::string, EdgeFlagGeometry> edgeFlagged;         // same key, built on first use
    std::uint64_t lastFrame = 0;                                  // the last frame that drew it
};

// The caches of meshes and textures drop what no frame has drawn for this many frames, so a long
// run over many different frames (conform, fuzz) does not grow; an animation keeps everything.
constexpr std::uint64_t kKeepFrames = 64;

// A cached set-1 descriptor set and the pool it came from.
struct TextureSet {
    VkDescriptorSet set = VK_NULL_HANDLE;
    std::size_t pool = 0;
};

// One sampler per filter/wrap combination: (min, mag, wrapS, wrapT).
using SamplerKey = std::tuple<core::Texture::Filter, core::Texture::Filter, core::Texture::Wrap, core::Texture::Wrap>;

VkFilter vkFilter(core::Texture::Filter f) { return f == core::Texture::Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

VkSamplerAddressMode vkWrap(core::Texture::Wrap w) {
    switch (w) {
    case core::Texture::Wrap::Repeat: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case core::Texture::Wrap::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case core::Texture::Wrap::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

}  // namespace

// The recorded form of one pass of one draw (two passes per primitive when glPolygonMode differs
// between front and back faces: each primitive is recorded on its own, in order).
struct Recorded {
    std::size_t draw;
    VkPipeline pipeline;
    const MeshGpu* mesh;
    const std::pair<Buffer, PrimitiveList>* list;
    const EdgeFlagGeometry* edges;  // non-null: a GL_LINE / GL_POINT pass over split polygons
    uint32_t offset;                // of the draw's FFUniforms
    VkDescriptorSet textureSet;
    bool dynamicBias;               // the pipeline takes vkCmdSetDepthBias (depth bias enabled)
    float biasUnits, biasFactor;
    uint32_t first, count;          // index range (UINT32_MAX: all) of the list or edge geometry
    bool wideViewport;              // recorded under `viewport` instead of the frame's
    VkViewport viewport;
    bool geometryStage = false;     // a clip-points or clip-lines pass (it also draws the draw's zero-area triangles)
    bool splittable = false;        // filled triangles, each on its own: may be cut between two submissions (see cut())
};

// A frame is cut into this many submissions when it has at least splitIndices() indices
// (vk_backend.h; see record()); smaller frames go in one.
constexpr std::size_t kSubmissions = 2;

std::uint64_t indexCount(const Recorded& r) {
    if (r.list->second.indices.empty()) return 0;
    return r.count != UINT32_MAX ? r.count : r.edges ? r.edges->count : r.list->second.indices.size();
}

// The index at which the k-th of `n` runs of `total` indices ends (k < n): the first run takes
// `firstShare` of them (VkOptions::firstShare), the others the rest in equal parts; every run an
// equal part when `firstShare` is 0 or less, or not below 1/n.
std::uint64_t cutTarget(std::uint64_t total, std::size_t k, std::size_t n, double firstShare) {
    if (!(firstShare > 0 && firstShare < 1.0 / double(n))) return total * k / n;
    const auto first = std::uint64_t(double(total) * firstShare);
    return first + (total - first) * (k - 1) / (n - 1);
}

// Cuts `recs` (`total` indices) into `n` runs (their sizes from cutTarget) and returns where each
// run ends. A splittable pass that straddles a cut is split there, at a triangle boundary: the two
// parts draw the same triangles in the same order. Runs are never empty, so there may be fewer than `n`.
std::vector<std::size_t> cut(std::vector<Recorded>& recs, std::size_t n, std::uint64_t total, double firstShare) {
    std::vector<std::size_t> ends;
    std::uint64_t done = 0;
    for (std::size_t i = 0, k = 1; i < recs.size() && k < n; ++i) {
        const std::uint64_t m = indexCount(recs[i]), target = cutTarget(total, k, n, firstShare);
        if (recs[i].splittable && done < target && done + m > target) {
            const uint32_t before = uint32_t((target - done) / 3 * 3);  // indices of recs[i] before the cut
            if (before > 0 && before < m) {
                Recorded tail = recs[i];
                recs[i].count = before;
                tail.first = recs[i].first + before;
                tail.count = uint32_t(m) - before;
                recs.insert(recs.begin() + std::ptrdiff_t(i) + 1, tail);
                ends.push_back(i + 1);
                ++k;
                done += before;
                continue;
            }
        }
        done += m;
        if (done >= target && (ends.empty() || ends.back() < i + 1)) {
            ends.push_back(i + 1);
            ++k;
        }
    }
    if (ends.empty() || ends.back() < recs.size()) ends.push_back(recs.size());
    return ends;
}

struct VkBackend::Impl {
    Vk vk;
    VkContext ctx;
    VkResources res;
    VkPipelines pipes;
    int submissions = 0;   // VkOptions::submissions
    double firstShare = kFirstShare;  // VkOptions::firstShare
    std::size_t lastSubmissions = 0;  // of the last frame
    ClearScene clearScene = ClearScene::Auto;      // VkOptions::clearScene
    ClearScene lastClear = ClearScene::Auto;       // where the last frame's clear went
    std::uint64_t splitAt = kSplitIndices;         // splitIndices(), from LP_NUM_THREADS when created
    int positionForm = 0;  // ff.vert specialisation constant FF_SPEC_POSITION_FORM (experiments only)

    // target, recreated on size change
    int width = 0, height = 0;
    ImageGpu color, depth;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    Buffer colorReadback, depthReadback;
    bool haveFrame = false;

    VkDescriptorPool descriptorPool = VK_NULL_HANDLE;  // the set-0 and set-2 descriptor sets
    VkDescriptorSet descriptorSet = VK_NULL_HANDLE;  // set 0: FFUniforms for the vertex stage
    VkDescriptorSet fragmentSet = VK_NULL_HANDLE;    // set 2: the fragment stage's 32 bytes of them
    Buffer uniforms;  // per-draw FFUniforms at aligned offsets
    VkDeviceSize uniformStride = 0;

    std::unordered_map<core::MeshId, MeshGpu> meshes;
    std::unordered_map<std::uint64_t, ImageGpu> textures;  // by core::Texture::id (0: see tempTextures)
    std::vector<ImageGpu> tempTextures;                    // textures without an id, freed after the next wait
    std::vector<TextureSet> tempSets;                      // their descriptor sets, freed with them
    std::map<SamplerKey, VkSampler> samplers;
    std::unordered_map<std::uint64_t, std::uint64_t> textureFrame;  // by id: the last frame that drew it
    std::map<std::pair<VkImageView, VkSampler>, TextureSet> textureSets;
    std::vector<VkDescriptorPool> texturePools;            // 64 sets each (freeable), added when all are full
    std::vector<uint32_t> texturePoolLive;                 // sets allocated and not freed, per pool
    std::uint64_t frameNo = 0;                             // frames drawn
    ImageGpu dummyTexture;                                 // bound for untextured draws (1x1 white)
    core::FrameTiming timing;                              // of the last draw() / readback()

    ~Impl() { destroy(); }

    Status init(const VkOptions& opt);
    void destroy();
    void destroyTarget();
    void destroyMesh(MeshGpu& m);
    void evict();
    Status ensureTarget(int w, int h);
    Status ensureUniforms(std::size_t draws);
    Status ensureMesh(const core::Mesh& mesh, const core::ff::SplitRules& rules, MeshGpu*& gpu, const std::pair<Buffer, core::ff::PrimitiveList>*& list);
    Status ensureEdgeFlagged(const core::Mesh& mesh, const core::ff::SplitRules& rules, MeshGpu& gpu, const core::ff::PrimitiveList& list, const EdgeFlagGeometry*& out);
    Status textureSet(const core::Draw* d, VkDescriptorSet& out);
    Status drawFrame(const core::Frame& frame);
    Status prepare(const core::Frame& frame, std::vector<Recorded>& recs);       // plans, caches, pipelines
    Status record(const core::Frame& frame, std::vector<Recorded>& recs);  // the command buffers, submitted
    Status readback(core::Image& out);
};

// ---------------------------------------------------------------------------------------------
Status VkBackend::Impl::init(const VkOptions& opt) {
    core::TracePhaseScope setup(vk.trace(), core::TracePhase::Setup);
    LOCKSTEP_TRY(ctx.create(vk, opt.validation, opt.deviceHint));
    LOCKSTEP_TRY(res.create(vk, ctx));
    LOCKSTEP_TRY(pipes.create(vk, ctx, opt.textbookShader ? shaders::ShaderKind::Textbook : shaders::ShaderKind::Exact));
    submissions = opt.submissions;
    firstShare = opt.firstShare;
    clearScene = opt.clearScene;
    // llvmpipe's raster threads: LP_NUM_THREADS, or one per core when it is unset (lp_screen.c).
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const char* threads = std::getenv("LP_NUM_THREADS");
    char* end = nullptr;
    const long n = threads && *threads ? std::strtol(threads, &end, 10) : -1;
    const unsigned rasterThreads = n >= 0 && end && *end == '\0' ? unsigned(std::min(n, 1024L)) : cores;
    splitAt = rasterThreads == 0 ? UINT64_MAX : rasterThreads < cores ? kSplitIndices : kSplitIndicesAllCores;
    // The set-0 and set-2 descriptors: a dynamic uniform buffer each (all of a draw's constants for
    // the vertex stage, the fragment stage's 32 bytes), written when the buffer is (re)created.
    VkDescriptorPoolSize ps{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 2};
    VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpi.maxSets = 2;
    dpi.poolSizeCount = 1;
    dpi.pPoolSizes = &ps;
    VK_TRY(vk.CreateDescriptorPool(ctx.device, &dpi, nullptr, &descriptorPool));
    const VkDescriptorSetLayout layouts[2] = {pipes.setLayout, pipes.fragmentSetLayout};
    VkDescriptorSet sets[2] = {};
    VkDescriptorSetAllocateInfo dsa{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    dsa.descriptorPool = descriptorPool;
    dsa.descriptorSetCount = 2;
    dsa.pSetLayouts = layouts;
    VK_TRY(vk.AllocateDescriptorSets(ctx.device, &dsa, sets));
    descriptorSet = sets[0];
    fragmentSet = sets[1];
    const VkDeviceSize align = std::max<VkDeviceSize>(ctx.props.limits.minUniformBufferOffsetAlignment, 16);
    uniformStride = (sizeof(core::FFUniforms) + align - 1) / align * align;
    if (const char* env = std::getenv("LOCKSTEP_VK_POSITION_FORM")) positionForm = std::atoi(env);  // experiments only
    const std::uint8_t white[4] = {255, 255, 255, 255};
    return res.uploadTexture(1, 1, white, dummyTexture);
}

void VkBackend::Impl::destroy() {
    if (ctx.device) {
        vk.DeviceWaitIdle(ctx.device);
        pipes.destroy();
        for (auto& [id, m] : meshes) destroyMesh(m);
        meshes.clear();
        res.destroyBuffer(uniforms);
        destroyTarget();
        for (auto& [id, t] : textures) res.destroyImage(t);
        textures.clear();
        for (ImageGpu& t : tempTextures) res.destroyImage(t);
        tempTextures.clear();
        tempSets.clear();
        res.destroyImage(dummyTexture);
        for (auto& [k, smp] : samplers) vk.DestroySampler(ctx.device, smp, nullptr);
        samplers.clear();
        for (VkDescriptorPool pool : texturePools) vk.DestroyDescriptorPool(ctx.device, pool, nullptr);
        texturePools.clear();
        texturePoolLive.clear();
        if (descriptorPool) vk.DestroyDescriptorPool(ctx.device, descriptorPool, nullptr);
        descriptorPool = VK_NULL_HANDLE;
        res.destroy();
    }
    ctx.destroy(vk);
}

void VkBackend::Impl::destroyMesh(MeshGpu& m) {
    for (Buffer* b : {&m.positions, &m.normals, &m.colors, &m.texcoords}) res.destroyBuffer(*b);
    for (auto& [k, l] : m.lists) res.destroyBuffer(l.first);
    for (auto& [k, e] : m.edgeFlagged)
        for (Buffer* b : {&e.positions, &e.normals, &e.colors, &e.texcoords, &e.corners, &e.internal, &e.indices}) res.destroyBuffer(*b);
}

// After a frame has been waited for: meshes and textures that no frame drew for kKeepFrames go,
// with the descriptor sets of those textures.
void VkBackend::Impl::evict() {
    if (frameNo <= kKeepFrames) return;
    const std::uint64_t before = frameNo - kKeepFrames;
    for (auto it = meshes.begin(); it != meshes.end();) {
        if (it->second.lastFrame >= before) { ++it; continue; }
        destroyMesh(it->second);
        it = meshes.erase(it);
    }
    for (auto it = textures.begin(); it != textures.end();) {
        if (textureFrame[it->first] >= before) { ++it; continue; }
        for (auto s = textureSets.begin(); s != textureSets.end();) {
            if (s->first.first != it->second.view) { ++s; continue; }
            vk.FreeDescriptorSets(ctx.device, texturePools[s->second.pool], 1, &s->second.set);
            --texturePoolLive[s->second.pool];
            s = textureSets.erase(s);
        }
        res.destroyImage(it->second);
        textureFrame.erase(it->first);
        it = textures.erase(it);
    }
}

void VkBackend::Impl::destroyTarget() {
    if (!ctx.device) return;
    if (framebuffer) vk.DestroyFramebuffer(ctx.device, framebuffer, nullptr);
    framebuffer = VK_NULL_HANDLE;
    res.destroyImage(color);
    res.destroyImage(depth);
    res.destroyBuffer(colorReadback);
    res.destroyBuffer(depthReadback);
    width = height = 0;
    haveFrame = false;
}

// The offscreen target: colour + depth images, views, framebuffer, readback buffers.
Status VkBackend::Impl::ensureTarget(int w, int h) {
    if (w == width && h == height && color.image) return {};
    if (w <= 0 || h <= 0) return Status::error("backend_vk: frame size " + std::to_string(w) + "x" + std::to_string(h) + " is empty");
    vk.DeviceWaitIdle(ctx.device);
    destroyTarget();
    LOCKSTEP_TRY(res.createImage(w, h, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                 VK_IMAGE_ASPECT_COLOR_BIT, color));
    LOCKSTEP_TRY(res.createImage(w, h, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                 VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT, depth, &color));
    VkImageView views[2] = {color.view, depth.view};
    VkFramebufferCreateInfo fbi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fbi.renderPass = pipes.renderPass;
    fbi.attachmentCount = 2;
    fbi.pAttachments = views;
    fbi.width = uint32_t(w);
    fbi.height = uint32_t(h);
    fbi.layers = 1;
    VK_TRY(vk.CreateFramebuffer(ctx.device, &fbi, nullptr, &framebuffer));
    const VkDeviceSize pixels = VkDeviceSize(w) * VkDeviceSize(h);
    LOCKSTEP_TRY(res.createBuffer(pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, colorReadback, "colour readback"));
    LOCKSTEP_TRY(res.createBuffer(pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, depthReadback, "depth readback"));
    width = w;
    height = h;
    return {};
}

// Per-draw constants, laid out at aligned offsets in one host-visible buffer.
Status VkBackend::Impl::ensureUniforms(std::size_t draws) {
    const VkDeviceSize need = uniformStride * std::max<std::size_t>(draws, 1);
    if (uniforms.size >= need) return {};
    vk.DeviceWaitIdle(ctx.device);
    LOCKSTEP_TRY(res.createBuffer(std::max(need, uniforms.size * 2), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, uniforms, "uniforms"));
    // Set 2 starts at flags: all the fragment stage reads (core::kFFFragmentOffset; ff_common.glsl).
    const VkDescriptorBufferInfo dbi[2] = {{uniforms.buffer, 0, sizeof(core::FFUniforms)},
                                           {uniforms.buffer, core::kFFFragmentOffset, core::kFFFragmentSize}};
    VkWriteDescriptorSet w[2]{};
    for (uint32_t i = 0; i < 2; ++i) {
        w[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        w[i].dstSet = i == 0 ? descriptorSet : fragmentSet;
        w[i].dstBinding = 0;
        w[i].descriptorCount = 1;
        w[i].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
        w[i].pBufferInfo = &dbi[i];
    }
    vk.UpdateDescriptorSets(ctx.device, 2, w, 0, nullptr);
    return {};
}

// The cache key of one way of splitting a mesh's primitives.
std::string splitKey(const core::ff::SplitRules& r) {
    std::string k = {r.flat ? 'f' : 's', r.indexedPath ? 'i' : 'n', r.asList ? 'l' : 'p'};
    for (bool c : r.pipelineChunks) k += c ? '1' : '0';
    return k;
}

Status VkBackend::Impl::ensureMesh(const core::Mesh& mesh, const core::ff::SplitRules& rules, MeshGpu*& gpu,
                                   const std::pair<Buffer, core::ff::PrimitiveList>*& list) {
    auto it = meshes.find(mesh.id);
    if (it == meshes.end()) {
        const std::size_t n = mesh.positions.size();  // checked by core::ff::checkFrame
        MeshGpu m;
        // Missing arrays take GL's current values: normal (0,0,1), texcoord (0,0) (backend_gl sets
        // it for textured draws); colours are then ignored by the shader.
        std::vector<glm::vec3> normals = mesh.normals.empty() ? std::vector<glm::vec3>(n, core::ff::kCurrentNormal) : mesh.normals;
        std::vector<glm::vec4> colors = mesh.colors.empty() ? std::vector<glm::vec4>(n, core::ff::kUnreadColor) : mesh.colors;
        std::vector<glm::vec2> texcoords = mesh.texcoords.empty() ? std::vector<glm::vec2>(n, core::ff::kCurrentTexcoord) : mesh.texcoords;
        LOCKSTEP_TRY(res.uploadArray(mesh.positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.positions, "positions"));
        LOCKSTEP_TRY(res.uploadArray(normals, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.normals, "normals"));
        LOCKSTEP_TRY(res.uploadArray(colors, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.colors, "colours"));
        LOCKSTEP_TRY(res.uploadArray(texcoords, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.texcoords, "texcoords"));
        it = meshes.emplace(mesh.id, std::move(m)).first;
    }
    gpu = &it->second;
    gpu->lastFrame = frameNo;
    const std::string key = splitKey(rules);
    auto lit = gpu->lists.find(key);
    if (lit == gpu->lists.end()) {
        std::pair<Buffer, core::ff::PrimitiveList> entry;
        entry.second = core::ff::convertPrimitives(mesh, rules);
        LOCKSTEP_TRY(res.uploadArray(entry.second.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, entry.first, "indices"));
        lit = gpu->lists.emplace(key, std::move(entry)).first;
    }
    list = &lit->second;
    return {};
}

// Every triangle of `list` with three corners of its own (the mesh's attributes copied), a one-hot
// corner coordinate and the triangle's internal-edge mask on each corner, drawn 0, 1, 2, ...
Status VkBackend::Impl::ensureEdgeFlagged(const core::Mesh& mesh, const core::ff::SplitRules& rules, MeshGpu& gpu, const core::ff::PrimitiveList& list,
                                          const EdgeFlagGeometry*& out) {
    const std::string key = splitKey(rules);
    if (auto it = gpu.edgeFlagged.find(key); it != gpu.edgeFlagged.end()) { out = &it->second; return {}; }
    const std::size_t corners = list.indices.size();
    std::vector<glm::vec4> positions(corners), colors(corners, core::ff::kUnreadColor);
    std::vector<glm::vec3> normals(corners, core::ff::kCurrentNormal), corner(corners);
    std::vector<glm::vec2> texcoords(corners, core::ff::kCurrentTexcoord);
    std::vector<uint32_t> internal(corners), indices(corners);
    for (std::size_t c = 0; c < corners; ++c) {
        const uint32_t v = list.indices[c];
        positions[c] = mesh.positions[v];
        if (!mesh.normals.empty()) normals[c] = mesh.normals[v];
        if (!mesh.colors.empty()) colors[c] = mesh.colors[v];
        if (!mesh.texcoords.empty()) texcoords[c] = mesh.texcoords[v];
        corner[c] = glm::vec3(0.0f);
        corner[c][int(c % 3)] = 1.0f;
        internal[c] = list.internalEdges[c / 3];
        indices[c] = uint32_t(c);
    }
    EdgeFlagGeometry g;
    LOCKSTEP_TRY(res.uploadArray(positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.positions, "positions (edge flags)"));
    LOCKSTEP_TRY(res.uploadArray(normals, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.normals, "normals (edge flags)"));
    LOCKSTEP_TRY(res.uploadArray(colors, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.colors, "colours (edge flags)"));
    LOCKSTEP_TRY(res.uploadArray(texcoords, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.texcoords, "texcoords (edge flags)"));
    LOCKSTEP_TRY(res.uploadArray(corner, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.corners, "corners (edge flags)"));
    LOCKSTEP_TRY(res.uploadArray(internal, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.internal, "internal edges (edge flags)"));
    LOCKSTEP_TRY(res.uploadArray(indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, g.indices, "indices (edge flags)"));
    g.count = uint32_t(corners);
    out = &gpu.edgeFlagged.emplace(key, std::move(g)).first->second;
    return {};
}

// The set-1 descriptor of a draw: its texture with the sampler of its filter/wrap combination, or
// the dummy texture for untextured draws (the shaders never read it then). Cached per (view, sampler).
Status VkBackend::Impl::textureSet(const core::Draw* d, VkDescriptorSet& out) {
    const core::Texture* t = d ? d->texture.get() : nullptr;
    VkImageView view = dummyTexture.view;
    if (t) {
        const std::string what = "draw '" + d->name + "': texture '" + t->name + "'";
        if (uint32_t(t->width) > ctx.props.limits.maxImageDimension2D || uint32_t(t->height) > ctx.props.limits.maxImageDimension2D)
            return Status::error("backend_vk: " + what + " exceeds maxImageDimension2D " + std::to_string(ctx.props.limits.maxImageDimension2D));
        ImageGpu* gpu = nullptr;
        if (t->id != 0) {
            auto it = textures.find(t->id);
            if (it == textures.end()) {
                ImageGpu g;
                Status s = res.uploadTexture(t->width, t->height, t->rgba.data(), g);
                if (!s) { res.destroyImage(g); return Status::error(s.message() + " (" + what + ")"); }
                it = textures.emplace(t->id, g).first;
            }
            gpu = &it->second;
            textureFrame[t->id] = frameNo;
        } else {
            tempTextures.emplace_back();
            Status s = res.uploadTexture(t->width, t->height, t->rgba.data(), tempTextures.back());
            if (!s) return Status::error(s.message() + " (" + what + ")");
            gpu = &tempTextures.back();
        }
        view = gpu->view;
    }
    const SamplerKey sk = t ? SamplerKey{t->minFilter, t->magFilter, t->wrapS, t->wrapT}
                            : SamplerKey{core::Texture::Filter::Nearest, core::Texture::Filter::Nearest, core::Texture::Wrap::Repeat, core::Texture::Wrap::Repeat};
    auto sit = samplers.find(sk);
    if (sit == samplers.end()) {
        // GL's sampler state for a texture without mipmaps, as st/mesa hands it to llvmpipe:
        // normalised coordinates, no anisotropy or compare, LOD range [0, 1000] (GL's default
        // MAX_LOD; the one-level image selects level 0), r clamped. maxLod must not be 0: the
        // clamped LOD then always selects magFilter, and a minified texture with min LINEAR / mag
        // NEAREST differed from GL in 4839 of 4841 pixels (measured).
        VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
        sci.minFilter = vkFilter(std::get<0>(sk));
        sci.magFilter = vkFilter(std::get<1>(sk));
        sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        sci.addressModeU = vkWrap(std::get<2>(sk));
        sci.addressModeV = vkWrap(std::get<3>(sk));
        sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        sci.minLod = 0.0f;
        sci.maxLod = kSamplerMaxLod;
        sci.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
        sci.unnormalizedCoordinates = VK_FALSE;
        VkSampler smp = VK_NULL_HANDLE;
        VK_TRY(vk.CreateSampler(ctx.device, &sci, nullptr, &smp));
        sit = samplers.emplace(sk, smp).first;
    }
    const auto setKey = std::make_pair(view, sit->second);
    auto dit = textureSets.find(setKey);
    if (dit != textureSets.end()) { out = dit->second.set; return {}; }
    std::size_t pool = 0;
    while (pool < texturePools.size() && texturePoolLive[pool] == 64) ++pool;
    if (pool == texturePools.size()) {
        VkDescriptorPoolSize ps{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 64};
        VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        dpi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;  // sets of evicted textures go back
        dpi.maxSets = 64;
        dpi.poolSizeCount = 1;
        dpi.pPoolSizes = &ps;
        VkDescriptorPool p = VK_NULL_HANDLE;
        VK_TRY(vk.CreateDescriptorPool(ctx.device, &dpi, nullptr, &p));
        texturePools.push_back(p);
        texturePoolLive.push_back(0);
    }
    VkDescriptorSetAllocateInfo dsa{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    dsa.descriptorPool = texturePools[pool];
    dsa.descriptorSetCount = 1;
    dsa.pSetLayouts = &pipes.textureSetLayout;
    VK_TRY(vk.AllocateDescriptorSets(ctx.device, &dsa, &out));
    ++texturePoolLive[pool];
    VkDescriptorImageInfo dii{sit->second, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = out;
    w.dstBinding = 0;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = &dii;
    vk.UpdateDescriptorSets(ctx.device, 1, &w, 0, nullptr);
    if (t && t->id == 0) {  // a temporary view: not cached, freed with it
        tempSets.push_back(TextureSet{out, pool});
        return {};
    }
    textureSets.emplace(setKey, TextureSet{out, pool});
    return {};
}


Status VkBackend::Impl::drawFrame(const core::Frame& frame) {
    if (Status s = core::ff::checkFrame(frame, ctx.limits); !s) return Status::error("backend_vk: " + s.message());
    std::vector<Recorded> recs;
    {
        core::TracePhaseScope setup(vk.trace(), core::TracePhase::Setup);  // what is created here is cached across frames
        LOCKSTEP_TRY(prepare(frame, recs));
    }
    // Record and submit, then wait (the render pass leaves colour and depth in TRANSFER_SRC_OPTIMAL).
    LOCKSTEP_TRY(record(frame, recs));
    const auto submitted = std::chrono::steady_clock::now();
    LOCKSTEP_TRY(res.wait());
    timing.waitMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - submitted).count();
    haveFrame = true;
    ++frameNo;
    evict();
    return {};
}

// The target, the uniforms, and per draw its plan, mesh buffers, texture and pipelines.
Status VkBackend::Impl::prepare(const core::Frame& frame, std::vector<Recorded>& recs) {
    core::Trace* trace = vk.trace();
    LOCKSTEP_TRY(ensureTarget(frame.width, frame.height));
    for (ImageGpu& t : tempTextures) res.destroyImage(t);  // the previous frame has been waited for
    tempTextures.clear();
    for (const TextureSet& ts : tempSets) {
        vk.FreeDescriptorSets(ctx.device, texturePools[ts.pool], 1, &ts.set);
        --texturePoolLive[ts.pool];
    }
    tempSets.clear();
    LOCKSTEP_TRY(ensureUniforms(frame.draws.size()));
    for (std::size_t i = 0; i < frame.draws.size(); ++i) {
        const core::Draw& d = frame.draws[i];
        if (trace) trace->beginNode(d.name);
        if (!meshes.count(d.mesh->id))  // checked once, before it is planned and uploaded the first time
            if (Status st = core::ff::checkMesh(*d.mesh); !st) return Status::error("backend_vk: " + core::ff::drawLabel(i, d) + ": " + st.message());
        const core::ff::DrawPlan plan = core::ff::planDraw(frame, i, ctx.limits, positionForm);
        MeshGpu* gpu = nullptr;
        const std::pair<Buffer, PrimitiveList>* list = nullptr;
        LOCKSTEP_TRY(ensureMesh(*d.mesh, plan.rules, gpu, list));
        VkDescriptorSet texSet = VK_NULL_HANDLE;
        LOCKSTEP_TRY(textureSet(&d, texSet));
        const uint32_t offset = uint32_t(uniformStride * i);
        std::memcpy(static_cast<char*>(uniforms.mapped) + offset, &plan.uniforms, sizeof(plan.uniforms));
        const VkViewport wide{plan.viewport[0], plan.viewport[1], plan.viewport[2], plan.viewport[3], plan.viewport[4], plan.viewport[5]};
        const float* cp = plan.clipPointsViewport;
        const VkViewport clipPointsViewport{cp[0], cp[1], cp[2], cp[3], cp[4], cp[5]};
        std::vector<Recorded> passes;
        for (const core::ff::RasterPass& pass : plan.passes) {
            const EdgeFlagGeometry* edges = nullptr;
            if (pass.edgeFlags && !list->second.internalEdges.empty())
                LOCKSTEP_TRY(ensureEdgeFlagged(*d.mesh, plan.rules, *gpu, list->second, edges));
            core::ff::RasterPass p = pass;
            if (!edges) {  // nothing was split: no edge flags to honour
                p.edgeFlags = false;
                p.variant &= ~unsigned(FF_VARIANT_EDGE_FLAGS);
                p.key[core::ff::kSpecEdgePass] = 0;
            }
            VkPipeline pipeline = VK_NULL_HANDLE;
            const PipelineKey key = pipelineKey(plan, p, d, list->second.topology);
            LOCKSTEP_TRY(pipes.get(key, pipeline));
            passes.push_back({i, pipeline, gpu, list, edges, offset, texSet, key.depthBias, pass.biasUnits, pass.biasFactor, 0, UINT32_MAX, plan.wideViewport || pass.geometryStage(),
                              pass.geometryStage() ? clipPointsViewport : wide, pass.geometryStage()});
            passes.back().splittable = !edges && !pass.geometryStage() && list->second.topology == core::ff::Topology::TriangleList &&
                                       key.polygonMode == core::PolygonMode::Fill;
        }
        // Zero-area triangles (plan.zeroArea) go to their own pass and to the geometry-stage passes,
        // or nowhere; the other passes draw runs of the remaining triangles (one triangle at a time
        // when passes interleave).
        std::vector<std::uint8_t> zero;
        if (plan.zeroArea) zero = core::ff::zeroAreaTriangles(*d.mesh, list->second.indices, plan.uniforms);
        std::vector<Recorded> zeroPass;
        for (std::size_t k = 0; k < plan.passes.size(); ++k)
            if (plan.passes[k].zeroArea) {
                if (!zero.empty()) zeroPass.push_back(passes[k]);
                passes.erase(passes.begin() + std::ptrdiff_t(k));
                break;
            }
        const uint32_t indexCount = uint32_t(list->second.indices.size());
        const bool interleave = plan.perPrimitive && passes.size() > 1;
        if (!interleave && zero.empty()) {
            recs.insert(recs.end(), passes.begin(), passes.end());
        } else {
            uint32_t run = 0;  // first index of the current run of triangles that are drawn by `passes`
            auto flush = [&](uint32_t end) {
                if (end > run)
                    for (Recorded r : passes) { r.first = run; r.count = end - run; recs.push_back(r); }
                run = end;
            };
            for (uint32_t t = 0; t + 3 <= indexCount; t += 3) {
                if (!zero.empty() && zero[t / 3]) {
                    flush(t);
                    for (Recorded r : passes)
                        if (r.geometryStage) { r.first = t; r.count = 3; recs.push_back(r); }
                    for (Recorded r : zeroPass) { r.first = t; r.count = 3; recs.push_back(r); }
                    run = t + 3;
                } else if (interleave) {
                    flush(t + 3);
                }
            }
            flush(indexCount - indexCount % 3);
        }
    }
    if (trace) trace->endNode();
    return {};
}

// Clear, then the recorded passes in order, in one submission or several: the last signals the
// fence.
//
// Several, because of how lavapipe runs them (Mesa 22.3): its queue thread replays a submission
// into llvmpipe, which shades the vertices and bins the triangles in that thread, and hands the
// binned scene to its raster threads only when the submission ends. In one submission the raster
// threads wait for all the binning, and the binning thread then waits for them. Cut in two, the
// second part is binned while the first is rasterised. The first part is small (kFirstShare of the
// indices, vk_backend.h): the raster threads wait only for its binning, and with the clear in its
// scene (the frame's first, usually large, draws) it still keeps them busy while the rest is
// binned. Equal halves kept them idle for half the binning. Each submission is its own render pass
// (the first clears, the others load), and nothing between them waits: lavapipe skips a
// submission's first and last barrier. The pixels are the same: the same triangles reach the same
// tiles in the same order. docs/performance.md measures what it gains.
Status VkBackend::Impl::record(const core::Frame& frame, std::vector<Recorded>& recs) {
    core::Trace* trace = vk.trace();
    std::uint64_t total = 0;
    for (const Recorded& r : recs) total += indexCount(r);
    // With LP_NUM_THREADS=0 llvmpipe rasterises in lavapipe's queue thread as it ends each
    // submission: nothing overlaps, and a second submission only reads every tile it touches back
    // from L3 once more. So then one (splitAt is UINT64_MAX).
    const std::size_t wanted = submissions > 0 ? std::size_t(submissions) : total >= splitAt ? kSubmissions : 1;
    const std::vector<std::size_t> ends = cut(recs, wanted, total, firstShare);
    VkClearValue clears[2];
    clears[0].color = {{frame.clearColor.r, frame.clearColor.g, frame.clearColor.b, frame.clearColor.a}};
    clears[1].depthStencil = {d24ClearDepth(frame.clearDepth), 0};
    const core::Viewport v = frame.effectiveViewport();
    const VkViewport viewport{float(v.x), float(v.y), float(v.width), float(v.height), float(frame.depthNear), float(frame.depthFar)};
    const VkRect2D scissor{{0, 0}, {uint32_t(width), uint32_t(height)}};
    const std::size_t n = ends.size();
    lastSubmissions = n;
    // Where the clear is rasterised (ClearScene, vk_backend.h). lavapipe starts every command
    // buffer with its framebuffer's sample count at 0 and sets it from the first pipeline bound
    // (lvp_execute.c update_samples); llvmpipe takes the new count for a new framebuffer and
    // flushes (lp_setup_bind_framebuffer). Bound inside the render pass, that flush sends the
    // pass's clear to the raster threads as a scene of its own: the threads clear every tile while
    // the queue thread bins the draws, and the fragment shader later reads the cleared tiles from
    // L3 (2 MB at 512x512 is more than a core's L2). Bound before the pass, the sample count is
    // already set, nothing flushes, and each tile is cleared just before it is shaded: less CPU
    // work, and the clear no longer overlaps the binning, which matters little with the first
    // submission a tenth of the frame. bench/performance-notes.md measures both.
    const bool clearWithDraws = clearScene != ClearScene::Apart;
    lastClear = clearWithDraws ? ClearScene::WithDraws : ClearScene::Apart;
    for (std::size_t k = 0, next = 0; k < n; ++k) {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        LOCKSTEP_TRY(res.beginFrameChunk(k, cmd));
        // What this command buffer has bound: a bind is recorded only when it changes (the
        // pipelines share one layout, so a new pipeline keeps the sets and the vertex buffers).
        VkPipeline bound = VK_NULL_HANDLE;
        if (k == 0 && clearWithDraws)
            for (std::size_t j = 0; j < ends[0]; ++j)
                if (!recs[j].list->second.indices.empty()) {
                    vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, recs[j].pipeline);
                    bound = recs[j].pipeline;
                    break;
                }
        VkRenderPassBeginInfo rbi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
        rbi.renderPass = n == 1 ? pipes.renderPass : k == 0 ? pipes.renderPassFirst : k + 1 == n ? pipes.renderPassLast : pipes.renderPassMiddle;
        rbi.framebuffer = framebuffer;
        rbi.renderArea = {{0, 0}, {uint32_t(width), uint32_t(height)}};
        rbi.clearValueCount = k == 0 ? 2 : 0;
        rbi.pClearValues = k == 0 ? clears : nullptr;
        vk.CmdBeginRenderPass(cmd, &rbi, VK_SUBPASS_CONTENTS_INLINE);
        vk.CmdSetViewport(cmd, 0, 1, &viewport);  // positive height: memory row 0 = GL window row 0
        vk.CmdSetScissor(cmd, 0, 1, &scissor);
        // Set 0 is bound with every draw, for its dynamic offset (the draw's FFUniforms); set 2
        // only when the fragment stage's 32 bytes differ from those bound. That matters to
        // llvmpipe (Mesa 22.3): any new fragment constant buffer makes it store its whole
        // fragment state again (lp_setup.c try_update_scene_state: 33 KB, compared and copied
        // into the scene), even when the bytes are the same.
        VkDescriptorSet boundTextures = VK_NULL_HANDLE;
        const char* boundFragment = nullptr;  // the fragment constants set 2 points at
        const void* boundGeometry = nullptr;  // the MeshGpu or EdgeFlagGeometry whose buffers are bound
        const Buffer* boundIndices = nullptr;
        for (; next < ends[k]; ++next) {
            const Recorded& r = recs[next];
            const core::Draw& d = frame.draws[r.draw];
            if (r.list->second.indices.empty()) continue;
            if (trace) trace->beginNode(d.name);
            if (r.pipeline != bound) {
                vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.pipeline);
                bound = r.pipeline;
            }
            if (r.dynamicBias)  // (only then: setting state a pipeline does not declare dynamic is invalid, VUID-vkCmdDrawIndexed-None-02859)
                // glPolygonOffset(factor, units): constant = units (lavapipe and llvmpipe scale units by
                // the same depth-format rule), slope = factor.
                vk.CmdSetDepthBias(cmd, r.biasUnits, 0.0f, r.biasFactor);
            const VkDescriptorSet sets[2] = {descriptorSet, r.textureSet};
            vk.CmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.layout, 0, r.textureSet != boundTextures ? 2 : 1, sets, 1,
                                     &r.offset);
            boundTextures = r.textureSet;
            const char* fragment = static_cast<const char*>(uniforms.mapped) + r.offset + core::kFFFragmentOffset;
            if (!boundFragment || std::memcmp(fragment, boundFragment, core::kFFFragmentSize) != 0) {
                vk.CmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.layout, 2, 1, &fragmentSet, 1, &r.offset);
                boundFragment = fragment;
            }
            const VkDeviceSize offs[6] = {0, 0, 0, 0, 0, 0};
            const Buffer& indices = r.edges ? r.edges->indices : r.list->first;
            const void* geometry = r.edges ? static_cast<const void*>(r.edges) : static_cast<const void*>(r.mesh);
            if (geometry != boundGeometry) {
                if (r.edges) {
                    const VkBuffer vbs[6] = {r.edges->positions.buffer, r.edges->normals.buffer, r.edges->colors.buffer,
                                             r.edges->texcoords.buffer, r.edges->corners.buffer, r.edges->internal.buffer};
                    vk.CmdBindVertexBuffers(cmd, 0, 6, vbs, offs);
                } else {
                    const VkBuffer vbs[4] = {r.mesh->positions.buffer, r.mesh->normals.buffer, r.mesh->colors.buffer, r.mesh->texcoords.buffer};
                    vk.CmdBindVertexBuffers(cmd, 0, 4, vbs, offs);
                }
                boundGeometry = geometry;
            }
            if (&indices != boundIndices) {
                vk.CmdBindIndexBuffer(cmd, indices.buffer, 0, VK_INDEX_TYPE_UINT32);
                boundIndices = &indices;
            }
            if (r.wideViewport) vk.CmdSetViewport(cmd, 0, 1, &r.viewport);  // wide points and lines: GL does not cut them at its viewport
            vk.CmdDrawIndexed(cmd, uint32_t(indexCount(r)), 1, r.first, 0, 0);
            if (r.wideViewport) vk.CmdSetViewport(cmd, 0, 1, &viewport);
        }
        if (trace) trace->endNode();
        vk.CmdEndRenderPass(cmd);
        VK_TRY(vk.EndCommandBuffer(cmd));
        LOCKSTEP_TRY(res.submit(cmd, k + 1 == n));
    }
    return {};
}

Status VkBackend::Impl::readback(core::Image& out) {
    if (!haveFrame) return Status::error("backend_vk: readback() before a successful draw()");
    // Copy colour and depth into host-visible buffers (second command buffer), then convert.
    LOCKSTEP_TRY(res.begin(res.readCmd));
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {uint32_t(width), uint32_t(height), 1};
    vk.CmdCopyImageToBuffer(res.readCmd, color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, colorReadback.buffer, 1, &region);
    region.imageSubresource.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
    vk.CmdCopyImageToBuffer(res.readCmd, depth.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, depthReadback.buffer, 1, &region);
    VkBufferMemoryBarrier toHost[2]{};
    for (int i = 0; i < 2; ++i) {
        toHost[i].sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
        toHost[i].srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        toHost[i].dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        toHost[i].srcQueueFamilyIndex = toHost[i].dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        toHost[i].buffer = i == 0 ? colorReadback.buffer : depthReadback.buffer;
        toHost[i].size = VK_WHOLE_SIZE;
    }
    vk.CmdPipelineBarrier(res.readCmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 2, toHost, 0, nullptr);
    VK_TRY(vk.EndCommandBuffer(res.readCmd));
    LOCKSTEP_TRY(res.submitAndWait(res.readCmd));
    const auto copied = std::chrono::steady_clock::now();

    // Vulkan memory row 0 is GL's bottom row (positive viewport height); depth words are X8_D24.
    core::imageFromBottomUp(width, height, static_cast<const std::uint8_t*>(colorReadback.mapped),
                            static_cast<const std::uint32_t*>(depthReadback.mapped), 0, out);
    timing.convertMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - copied).count();
    return {};
}

// ---------------------------------------------------------------------------------------------
VkBackend::VkBackend() : impl_(std::make_unique<Impl>()) {}
VkBackend::~VkBackend() = default;

core::DeviceInfo VkBackend::device() const {
    core::DeviceInfo info;
    const VkContext& c = impl_->ctx;
    const uint32_t v = c.props.apiVersion;
    info.api = "Vulkan " + std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
               std::to_string(VK_API_VERSION_PATCH(v));
    if (!c.driverInfo.empty()) info.api += " " + c.driverInfo;
    info.renderer = c.props.deviceName;
    const std::string& dn = c.driverName;
    info.driver = dn.find("llvmpipe") != std::string::npos || info.renderer.find("llvmpipe") != std::string::npos ? "lavapipe" : dn;
    return info;
}

void VkBackend::setTrace(core::Trace* trace) { impl_->vk.setTrace(trace); }

Status VkBackend::draw(const core::Frame& frame) {
    core::TracePhaseScope phase(impl_->vk.trace(), core::TracePhase::Frame);
    const auto t0 = std::chrono::steady_clock::now();
    impl_->timing = core::FrameTiming{};
    Status s = impl_->drawFrame(frame);
    // issue = everything before the fence wait (checks, plan, caches, recording, vkQueueSubmit)
    if (s) impl_->timing.issueMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() - impl_->timing.waitMs;
    return s;
}

Status VkBackend::readback(core::Image& out) {
    core::TracePhaseScope phase(impl_->vk.trace(), core::TracePhase::Frame);
    const auto t0 = std::chrono::steady_clock::now();
    Status s = impl_->readback(out);
    // copy = recording, submitting and waiting for the image -> buffer copies
    if (s) impl_->timing.copyMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() - impl_->timing.convertMs;
    return s;
}

bool VkBackend::lastTiming(core::FrameTiming& out) const {
    out = impl_->timing;
    return true;
}

void VkBackend::setSubmissions(int submissions) { impl_->submissions = submissions; }
void VkBackend::setFirstShare(double share) { impl_->firstShare = share; }
std::uint64_t VkBackend::splitIndices() const { return impl_->splitAt; }
void VkBackend::setClearScene(ClearScene where) { impl_->clearScene = where; }
ClearScene VkBackend::lastClearScene() const { return impl_->lastClear; }
std::size_t VkBackend::lastSubmissionCount() const { return impl_->lastSubmissions; }
std::size_t VkBackend::validationMessageCount() const { return impl_->ctx.messages.size(); }
const std::vector<std::string>& VkBackend::validationMessages() const { return impl_->ctx.messages; }
const std::vector<std::string>& VkBackend::validationAdvice() const { return impl_->ctx.advice; }
std::size_t VkBackend::expectedValidationNotes() const { return impl_->ctx.expectedNotes; }
const core::ff::DeviceLimits& VkBackend::limits() const { return impl_->ctx.limits; }

Status createVkBackend(const VkOptions& options, std::unique_ptr<VkBackend>& out) {
    std::unique_ptr<VkBackend> b(new VkBackend());
    b->impl_->vk.setTrace(options.trace);
    LOCKSTEP_TRY(b->impl_->init(options));
    out = std::move(b);
    return {};
}

}  // namespace lockstep::backend_vk
