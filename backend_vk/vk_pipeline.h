// backend_vk/vk_pipeline.h — the render pass, descriptor and pipeline layouts, shader modules, and
// the graphics pipelines, one per fixed-function state key, created on first use and cached.
//
// A pipeline bakes what GL keeps as state: topology, polygon and cull mode, front face, depth test
// and write, blend factors, line width, depth-bias enable, and Mesa's fixed-function program key as
// specialisation constants (core::ff::FFKey, ids in core/ff/shader_interface.h). Every pipeline
// uses provoking vertex LAST, Bresenham lines and depth clip control negativeOneToOne (GL's z).
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <tuple>

#include <vulkan/vulkan.h>

#include "backend_vk/vk_api.h"
#include "backend_vk/vk_context.h"
#include "core/ff/plan.h"
#include "core/status.h"
#include "shaders/shaders.h"

namespace lockstep::backend_vk {

struct PipelineKey {
    core::ff::Topology topology;
    core::CullMode cull;
    core::FrontFace frontFace;
    bool depthTest, depthMask;
    core::CompareFunc depthFunc;
    bool blend;
    core::BlendFactor src, dst;
    core::PolygonMode polygonMode;
    float lineWidth;
    bool depthBias;
    unsigned variant;        // FF_VARIANT_* bits: which ff.vert / ff.frag modules
    core::ff::FFKey spec;
    bool clipViewport = false;  // ff.vert's FF_CLIP_VIEWPORT module (wide lines under a widened viewport)
    bool clipPoints = false;    // ff_clip_points.geom between the stages, clip z in [0, w] (RasterPass::clipPoints)
    bool clipLines = false;     // its FF_GS_LINES form and ff.frag's FF_PERSP_REPLAY (RasterPass::clipLines); clipPoints is set too
    std::array<std::int32_t, 6> gsSpec{};  // its specialisation constants (RasterPass::gsKey)
    bool perVertexOffset = false;  // RasterPass::perVertexOffset: line stipple on (all ones), so lavapipe offsets in its draw module
    auto tie() const { return std::tie(topology, cull, frontFace, depthTest, depthMask, depthFunc, blend, src, dst, polygonMode, lineWidth, depthBias, variant, spec, clipViewport, clipPoints, clipLines, gsSpec, perVertexOffset); }
    bool operator<(const PipelineKey& o) const { return tie() < o.tie(); }
};

// The key of one pass of a planned draw (state that does not matter is normalised: fewer pipelines).
PipelineKey pipelineKey(const core::ff::DrawPlan& plan, const core::ff::RasterPass& pass, const core::Draw& d, core::ff::Topology topology);

class VkPipelines {
public:
    VkRenderPass renderPass = VK_NULL_HANDLE;  // a frame in one submission
    VkRenderPass renderPassFirst = VK_NULL_HANDLE, renderPassMiddle = VK_NULL_HANDLE, renderPassLast = VK_NULL_HANDLE;  // in several
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;         // set 0: the per-draw FFUniforms (dynamic offset)
    VkDescriptorSetLayout textureSetLayout = VK_NULL_HANDLE;  // set 1: the combined image sampler
    VkDescriptorSetLayout fragmentSetLayout = VK_NULL_HANDLE; // set 2: the fragment stage's part of FFUniforms (dynamic offset)
    VkPipelineLayout layout = VK_NULL_HANDLE;

    // `kind`: the vertex stage, ff.vert (exact) or ff_textbook.vert.
    core::Status create(Vk& vk, const VkContext& ctx, shaders::ShaderKind kind = shaders::ShaderKind::Exact);
    void destroy();
    // The cached pipeline of `key`, created when new.
    core::Status get(const PipelineKey& key, VkPipeline& out);

private:
    core::Status createRenderPass();
    core::Status createRenderPass(bool clear, VkImageLayout colorIn, VkImageLayout depthIn, VkImageLayout colorOut, VkImageLayout depthOut, VkRenderPass& out);
    core::Status createLayouts();
    core::Status createModules(shaders::ShaderKind kind);

    Vk* vk_ = nullptr;
    const VkContext* ctx_ = nullptr;
    VkShaderModule vert_[shaders::kFFVariantCount] = {}, frag_[shaders::kFFVariantCount] = {};  // by variant bits
    VkShaderModule vertClip_[shaders::kFFClipVariantCount] = {};                              // FF_CLIP_VIEWPORT
    VkShaderModule geomClipPoints_[shaders::kFFVariantCount] = {};                            // ff_clip_points.geom (when supported)
    VkShaderModule geomClipLines_[shaders::kFFVariantCount] = {};                             // its FF_GS_LINES form (when supported)
    VkShaderModule fragPersp_[shaders::kFFPerspVariantCount] = {};                            // ff.frag FF_PERSP_REPLAY (when supported)
    VkShaderModule fragCurrent_[shaders::kFFVariantCount] = {}, vertCurrent_[shaders::kFFVariantCount] = {};  // FF_CURRENT_COLOR
    std::map<PipelineKey, VkPipeline> pipelines_;
};

}  // namespace lockstep::backend_vk
