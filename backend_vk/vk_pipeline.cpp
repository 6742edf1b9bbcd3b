// backend_vk/vk_pipeline.cpp — see vk_pipeline.h.
#include <cstdlib>
#include "backend_vk/vk_pipeline.h"

#include <algorithm>
#include <array>

#include <glm/glm.hpp>

#include "backend_vk/vk_util.h"

namespace lockstep::backend_vk {

using core::Status;
using core::ff::Topology;

namespace {

using SamplerKey = std::tuple<core::Texture::Filter, core::Texture::Filter, core::Texture::Wrap, core::Texture::Wrap>;

VkPolygonMode vkPolygonMode(core::PolygonMode m) {
    switch (m) {
    case core::PolygonMode::Fill: return VK_POLYGON_MODE_FILL;
    case core::PolygonMode::Line: return VK_POLYGON_MODE_LINE;
    case core::PolygonMode::Point: return VK_POLYGON_MODE_POINT;
    }
    return VK_POLYGON_MODE_FILL;
}

VkCompareOp compareOp(core::CompareFunc f) {
    switch (f) {
    case core::CompareFunc::Never: return VK_COMPARE_OP_NEVER;
    case core::CompareFunc::Less: return VK_COMPARE_OP_LESS;
    case core::CompareFunc::Equal: return VK_COMPARE_OP_EQUAL;
    case core::CompareFunc::LessEqual: return VK_COMPARE_OP_LESS_OR_EQUAL;
    case core::CompareFunc::Greater: return VK_COMPARE_OP_GREATER;
    case core::CompareFunc::NotEqual: return VK_COMPARE_OP_NOT_EQUAL;
    case core::CompareFunc::GreaterEqual: return VK_COMPARE_OP_GREATER_OR_EQUAL;
    case core::CompareFunc::Always: return VK_COMPARE_OP_ALWAYS;
    }
    return VK_COMPARE_OP_ALWAYS;
}

VkBlendFactor blendFactor(core::BlendFactor f) {
    switch (f) {
    case core::BlendFactor::Zero: return VK_BLEND_FACTOR_ZERO;
    case core::BlendFactor::One: return VK_BLEND_FACTOR_ONE;
    case core::BlendFactor::SrcAlpha: return VK_BLEND_FACTOR_SRC_ALPHA;
    case core::BlendFactor::OneMinusSrcAlpha: return VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    case core::BlendFactor::DstAlpha: return VK_BLEND_FACTOR_DST_ALPHA;
    case core::BlendFactor::OneMinusDstAlpha: return VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA;
    case core::BlendFactor::SrcColor: return VK_BLEND_FACTOR_SRC_COLOR;
    case core::BlendFactor::OneMinusSrcColor: return VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR;
    case core::BlendFactor::DstColor: return VK_BLEND_FACTOR_DST_COLOR;
    case core::BlendFactor::OneMinusDstColor: return VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR;
    }
    return VK_BLEND_FACTOR_ONE;
}

VkPrimitiveTopology vkTopology(Topology t) {
    switch (t) {
    case Topology::PointList: return VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
    case Topology::LineList: return VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    case Topology::LineStrip: return VK_PRIMITIVE_TOPOLOGY_LINE_STRIP;
    case Topology::TriangleList: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    case Topology::TriangleStrip: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
    case Topology::TriangleFan: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN;
    }
    return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
}

VkCullModeFlags cullMode(core::CullMode c) {
    switch (c) {
    case core::CullMode::None: return VK_CULL_MODE_NONE;
    case core::CullMode::Front: return VK_CULL_MODE_FRONT_BIT;
    case core::CullMode::Back: return VK_CULL_MODE_BACK_BIT;
    case core::CullMode::FrontAndBack: return VK_CULL_MODE_FRONT_AND_BACK;
    }
    return VK_CULL_MODE_NONE;
}

// The fixed-function part of a pipeline: what GL keeps as rasteriser, depth and blend state.
// Filled in place (the structs point at each other).
struct FixedState {
    VkPipelineViewportDepthClipControlCreateInfoEXT clip{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_DEPTH_CLIP_CONTROL_CREATE_INFO_EXT};
    VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    VkPipelineRasterizationProvokingVertexStateCreateInfoEXT pv{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_PROVOKING_VERTEX_STATE_CREATE_INFO_EXT};
    VkPipelineRasterizationLineStateCreateInfoEXT line{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_LINE_STATE_CREATE_INFO_EXT};
    VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    VkPipelineColorBlendAttachmentState cb{};
    VkPipelineColorBlendStateCreateInfo cbs{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    VkDynamicState dyn[3] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_DEPTH_BIAS};
    VkPipelineDynamicStateCreateInfo dys{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
};

void fillFixedState(const PipelineKey& key, FixedState& s) {
    s.clip.negativeOneToOne = key.clipPoints ? VK_FALSE : VK_TRUE;  // GL clip-space z in [-w, w] (the clip-points stage writes window z)
    s.vp.pNext = &s.clip;
    s.vp.viewportCount = 1;
    s.vp.scissorCount = 1;

    s.pv.provokingVertexMode = VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT;
    s.line.lineRasterizationMode = VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT;
    if (key.perVertexOffset) {
        // llvmpipe hands a draw to its draw module's pipeline when line stipple is on
        // (lp_state_rasterizer.c need_pipeline), and the draw module then offsets triangles in its
        // offset stage, as GL's unfilled draws are. A pattern of all ones stipples nothing, and
        // this pipeline draws no lines.
        s.line.stippledLineEnable = VK_TRUE;
        s.line.lineStippleFactor = 1;
        s.line.lineStipplePattern = 0xFFFF;
    }
    s.pv.pNext = &s.line;
    s.rs.pNext = &s.pv;
    s.rs.polygonMode = vkPolygonMode(key.polygonMode);
    s.rs.cullMode = cullMode(key.cull);
    // Positive viewport height keeps GL's window orientation in memory, which flips the apparent winding.
    s.rs.frontFace = key.frontFace == core::FrontFace::CCW ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
    s.rs.lineWidth = key.lineWidth;
    s.rs.depthBiasEnable = key.depthBias ? VK_TRUE : VK_FALSE;  // factors: vkCmdSetDepthBias per draw
    // The clip-lines stage writes GL's window z, which its clipper may leave a rounding outside
    // [0, 1]: no depth clipping then (GL draws the edge as it is), and the fragment depth is
    // clamped to [0, 1] as llvmpipe clamps it for a D24 target.
    s.rs.depthClampEnable = key.clipLines ? VK_TRUE : VK_FALSE;

    s.ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    s.ds.depthTestEnable = key.depthTest ? VK_TRUE : VK_FALSE;
    s.ds.depthWriteEnable = key.depthTest && key.depthMask ? VK_TRUE : VK_FALSE;  // GL writes no depth with the test off
    s.ds.depthCompareOp = compareOp(key.depthFunc);
    s.cb.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    s.cb.blendEnable = key.blend ? VK_TRUE : VK_FALSE;
    s.cb.srcColorBlendFactor = s.cb.srcAlphaBlendFactor = blendFactor(key.src);
    s.cb.dstColorBlendFactor = s.cb.dstAlphaBlendFactor = blendFactor(key.dst);
    s.cb.colorBlendOp = s.cb.alphaBlendOp = VK_BLEND_OP_ADD;
    s.cbs.attachmentCount = 1;
    s.cbs.pAttachments = &s.cb;
    s.dys.dynamicStateCount = key.depthBias ? 3 : 2;
    s.dys.pDynamicStates = s.dyn;
}

}  // namespace

PipelineKey pipelineKey(const core::ff::DrawPlan& plan, const core::ff::RasterPass& pass, const core::Draw& d, Topology topology) {
    const core::RenderState& st = d.state;
    PipelineKey key{topology, pass.cull, st.frontFace, st.depthTest, st.depthMask, st.depthFunc, st.blend, st.blendSrc, st.blendDst,
                    pass.mode, pass.lineWidth, pass.depthBias, pass.variant, pass.key};
    key.clipViewport = plan.clipViewport;
    key.perVertexOffset = pass.perVertexOffset;
    if (pass.clipPoints || pass.clipLines) {  // triangles in, points or lines out: no polygon mode, culling or bias of Vulkan's
        key.clipPoints = true;
        key.clipLines = pass.clipLines;
        key.gsSpec = pass.gsKey;
        key.clipViewport = false;
        key.polygonMode = core::PolygonMode::Fill;
        key.cull = core::CullMode::None;
        key.depthBias = false;
        key.perVertexOffset = false;
        if (!pass.clipLines) key.lineWidth = 1.0f;
    }
    if (!key.depthTest) { key.depthMask = false; key.depthFunc = core::CompareFunc::Always; }
    if (!key.blend) { key.src = core::BlendFactor::One; key.dst = core::BlendFactor::Zero; }
    return key;
}

Status VkPipelines::create(Vk& vk, const VkContext& ctx, shaders::ShaderKind kind) {
    vk_ = &vk;
    ctx_ = &ctx;
    LOCKSTEP_TRY(createRenderPass());
    LOCKSTEP_TRY(createLayouts());
    return createModules(kind);
}

// The render passes of a frame. One pass: clear colour + depth, store both, end in transfer-source
// layout (for the readback copies). A frame cut into several submissions (see VkBackend's record())
// begins with `first` (clear, ends in attachment layouts), goes on with `middle` (load, keeps them)
// and ends with `last` (load, ends in transfer-source layout). All four are compatible: they differ
// only in load operations and layouts, so one pipeline serves them all.
Status VkPipelines::createRenderPass() {
    const VkImageLayout colorAtt = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, depthAtt = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    const VkImageLayout src = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, none = VK_IMAGE_LAYOUT_UNDEFINED;
    LOCKSTEP_TRY(createRenderPass(true, none, none, src, src, renderPass));
    LOCKSTEP_TRY(createRenderPass(true, none, none, colorAtt, depthAtt, renderPassFirst));
    LOCKSTEP_TRY(createRenderPass(false, colorAtt, depthAtt, colorAtt, depthAtt, renderPassMiddle));
    return createRenderPass(false, colorAtt, depthAtt, src, src, renderPassLast);
}

Status VkPipelines::createRenderPass(bool clear, VkImageLayout colorIn, VkImageLayout depthIn, VkImageLayout colorOut, VkImageLayout depthOut,
                                     VkRenderPass& out) {
    Vk& vk = *vk_;
    const VkAttachmentLoadOp load = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    VkAttachmentDescription att[2]{};
    att[0].format = kColorFormat;
    att[0].samples = VK_SAMPLE_COUNT_1_BIT;
    att[0].loadOp = load;
    att[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    att[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    att[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    att[0].initialLayout = colorIn;
    att[0].finalLayout = colorOut;
    att[1] = att[0];
    att[1].format = kDepthFormat;
    att[1].stencilLoadOp = load;
    att[1].stencilStoreOp = VK_ATTACHMENT_STORE_OP_STORE;
    att[1].initialLayout = depthIn;
    att[1].finalLayout = depthOut;
    VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription sub{};
    sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    sub.colorAttachmentCount = 1;
    sub.pColorAttachments = &colorRef;
    sub.pDepthStencilAttachment = &depthRef;
    // Before: the last frame's readback copies, or the frame's pass before this one. After: the
    // readback copies, or the next pass. The same dependencies in all four (compatible render
    // passes must not differ in them).
    const VkPipelineStageFlags attachmentStages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                  VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    const VkAccessFlags attachmentWrites = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    const VkAccessFlags attachmentAccess = attachmentWrites | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT;
    VkSubpassDependency deps[2]{};
    deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    deps[0].dstSubpass = 0;
    deps[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT | attachmentStages;
    deps[0].srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT | attachmentWrites;
    deps[0].dstStageMask = attachmentStages;
    deps[0].dstAccessMask = attachmentAccess;
    deps[1].srcSubpass = 0;
    deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    deps[1].srcAccessMask = attachmentWrites;
    deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT | attachmentStages;
    deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT | attachmentAccess;
    VkRenderPassCreateInfo rpi{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    rpi.attachmentCount = 2;
    rpi.pAttachments = att;
    rpi.subpassCount = 1;
    rpi.pSubpasses = &sub;
    rpi.dependencyCount = 2;
    rpi.pDependencies = deps;
    VK_TRY(vk.CreateRenderPass(ctx_->device, &rpi, nullptr, &out));
    return {};
}

// Set 0: the per-draw FFUniforms for the vertex (and geometry) stage, a dynamic uniform buffer;
// set 1: the texture (a combined image sampler per texture and sampler); set 2: the 32 bytes of
// the same FFUniforms the fragment stage reads (flags, color), a dynamic uniform buffer too. The
// fragment stage's constants have a set of their own so that a draw whose fragment constants are
// those of the draw before binds nothing for the fragment stage (see record()).
Status VkPipelines::createLayouts() {
    Vk& vk = *vk_;
    const VkDevice device = ctx_->device;
    VkDescriptorSetLayoutBinding bind{};
    bind.binding = 0;
    bind.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    bind.descriptorCount = 1;
    bind.stageFlags = VK_SHADER_STAGE_VERTEX_BIT | (ctx_->limits.clipPointsShader ? VK_SHADER_STAGE_GEOMETRY_BIT : 0);
    VkDescriptorSetLayoutCreateInfo dsl{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    dsl.bindingCount = 1;
    dsl.pBindings = &bind;
    VK_TRY(vk.CreateDescriptorSetLayout(device, &dsl, nullptr, &setLayout));
    bind.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
    VK_TRY(vk.CreateDescriptorSetLayout(device, &dsl, nullptr, &fragmentSetLayout));
    VkDescriptorSetLayoutBinding texBind{};
    texBind.binding = 0;
    texBind.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    texBind.descriptorCount = 1;
    texBind.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
    dsl.pBindings = &texBind;
    VK_TRY(vk.CreateDescriptorSetLayout(device, &dsl, nullptr, &textureSetLayout));
    const VkDescriptorSetLayout setLayouts[3] = {setLayout, textureSetLayout, fragmentSetLayout};
    VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pli.setLayoutCount = 3;
    pli.pSetLayouts = setLayouts;
    VK_TRY(vk.CreatePipelineLayout(device, &pli, nullptr, &layout));
    return {};
}

// Every interface variant of ff.vert and ff.frag, and the FF_CLIP_VIEWPORT ones of ff.vert.
Status VkPipelines::createModules(shaders::ShaderKind kind) {
    Vk& vk = *vk_;
    auto module = [&](shaders::SpirvBlob blob, VkShaderModule& out) -> Status {
        if (blob.bytes() == 0) return Status::error("backend_vk: a shader variant has no SPIR-V (shaders/shaders.cpp tables)");
        VkShaderModuleCreateInfo smi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        smi.codeSize = blob.bytes();
        smi.pCode = blob.words;
        VK_TRY(vk.CreateShaderModule(ctx_->device, &smi, nullptr, &out));
        return {};
    };
    for (unsigned v = 0; v < shaders::kFFVariantCount; ++v) {
        LOCKSTEP_TRY(module(shaders::ffVertSpirv(v, kind), vert_[v]));
        LOCKSTEP_TRY(module(shaders::ffFragSpirv(v), frag_[v]));
        LOCKSTEP_TRY(module(shaders::ffFragCurrentSpirv(v), fragCurrent_[v]));
        LOCKSTEP_TRY(module(shaders::ffVertCurrentSpirv(v, kind), vertCurrent_[v]));
    }
    for (unsigned v = 0; v < shaders::kFFClipVariantCount; ++v) LOCKSTEP_TRY(module(shaders::ffVertClipSpirv(v, kind), vertClip_[v]));
    if (ctx_->limits.clipPointsShader)
        for (unsigned v = 0; v < shaders::kFFVariantCount; ++v) {
            LOCKSTEP_TRY(module(shaders::ffClipPointsGeomSpirv(v), geomClipPoints_[v]));
            LOCKSTEP_TRY(module(shaders::ffClipLinesGeomSpirv(v), geomClipLines_[v]));
            if (v < shaders::kFFPerspVariantCount) LOCKSTEP_TRY(module(shaders::ffFragPerspSpirv(v), fragPersp_[v]));
        }
    return {};
}

void VkPipelines::destroy() {
    if (!vk_ || !ctx_->device) return;
    Vk& vk = *vk_;
    const VkDevice device = ctx_->device;
    for (auto& [key, p] : pipelines_) vk.DestroyPipeline(device, p, nullptr);
    pipelines_.clear();
    for (VkShaderModule m : vert_) if (m) vk.DestroyShaderModule(device, m, nullptr);
    for (VkShaderModule m : frag_) if (m) vk.DestroyShaderModule(device, m, nullptr);
    for (VkShaderModule m : fragCurrent_) if (m) vk.DestroyShaderModule(device, m, nullptr);
    for (VkShaderModule m : vertCurrent_) if (m) vk.DestroyShaderModule(device, m, nullptr);
    for (VkShaderModule m : vertClip_) if (m) vk.DestroyShaderModule(device, m, nullptr);
    for (VkShaderModule& m : geomClipPoints_) if (m) { vk.DestroyShaderModule(device, m, nullptr); m = VK_NULL_HANDLE; }
    for (VkShaderModule& m : geomClipLines_) if (m) { vk.DestroyShaderModule(device, m, nullptr); m = VK_NULL_HANDLE; }
    for (VkShaderModule& m : fragPersp_) if (m) { vk.DestroyShaderModule(device, m, nullptr); m = VK_NULL_HANDLE; }
    if (layout) vk.DestroyPipelineLayout(device, layout, nullptr);
    if (fragmentSetLayout) vk.DestroyDescriptorSetLayout(device, fragmentSetLayout, nullptr);
    if (textureSetLayout) vk.DestroyDescriptorSetLayout(device, textureSetLayout, nullptr);
    if (setLayout) vk.DestroyDescriptorSetLayout(device, setLayout, nullptr);
    for (VkRenderPass* rp : {&renderPass, &renderPassFirst, &renderPassMiddle, &renderPassLast}) {
        if (*rp) vk.DestroyRenderPass(device, *rp, nullptr);
        *rp = VK_NULL_HANDLE;
    }
    layout = VK_NULL_HANDLE; fragmentSetLayout = textureSetLayout = setLayout = VK_NULL_HANDLE;
}

Status VkPipelines::get(const PipelineKey& key, VkPipeline& out) {
    Vk& vk = *vk_;
    auto it = pipelines_.find(key);
    if (it != pipelines_.end()) { out = it->second; return {}; }
    // --- 9. graphics pipeline for one render-state key (created lazily, cached): fixed state plus
    //        the shaders' specialisation constants (Mesa's fixed-function program key) ---
    using namespace core::ff;
    // The vertex stage's constants: the key's, then whether the draw module's viewport mapping is
    // fused (a device property, not part of the key: ff.vert's legacy point placement replays it).
    VkSpecializationMapEntry vEntries[kSpecVertexCount + 1], fEntries[kSpecCount - kSpecVertexCount];
    for (int i = 0; i < kSpecVertexCount; ++i) vEntries[i] = {kSpecIds[i], uint32_t(i * sizeof(int32_t)), sizeof(int32_t)};
    vEntries[kSpecVertexCount] = {FF_SPEC_FUSED_VIEWPORT, uint32_t(kSpecCount * sizeof(int32_t)), sizeof(int32_t)};
    for (int i = kSpecVertexCount; i < kSpecCount; ++i)
        fEntries[i - kSpecVertexCount] = {kSpecIds[i], uint32_t(i * sizeof(int32_t)), sizeof(int32_t)};
    // The clip-points pipeline: the vertex stage passes the clip position on (no point placement),
    // the geometry stage gets the point size and its own key, the fragment stage has no edge flags.
    std::int32_t vKey[kSpecCount + 1];
    std::copy(key.spec.begin(), key.spec.end(), vKey);
    vKey[kSpecCount] = ctx_->limits.fusedViewport ? 1 : 0;
    if (key.clipPoints) { vKey[kSpecPointSize] = 0; vKey[kSpecPolygonPoints] = 0; }
    // The point size, then RasterPass::gsKey in FF_SPEC_GS_* order.
    constexpr uint32_t kG = 1 + uint32_t(std::tuple_size_v<decltype(key.gsSpec)>);
    std::int32_t gData[kG] = {key.spec[kSpecPointSize]};
    std::copy(key.gsSpec.begin(), key.gsSpec.end(), gData + 1);
    const uint32_t gIds[kG] = {FF_SPEC_POINT_SIZE, FF_SPEC_GS_CULL, FF_SPEC_GS_FACES, FF_SPEC_GS_FRONT_CCW, FF_SPEC_GS_TWO_SIDE, FF_SPEC_GS_OFFSET, FF_SPEC_GS_FUSED};
    VkSpecializationMapEntry gEntries[kG];
    for (uint32_t i = 0; i < kG; ++i) gEntries[i] = {gIds[i], uint32_t(i * sizeof(std::int32_t)), sizeof(std::int32_t)};
    VkSpecializationInfo vSpec{uint32_t(kSpecVertexCount + 1), vEntries, sizeof(vKey), vKey};
    VkSpecializationInfo fSpec{uint32_t(kSpecCount - kSpecVertexCount), fEntries, sizeof(FFKey), key.spec.data()};
    VkSpecializationInfo gSpec{kG, gEntries, sizeof(gData), gData};
    const unsigned fragVariant = key.clipPoints ? (key.variant & ~unsigned(shaders::kFFVariantEdgeFlags)) : key.variant;
    VkPipelineShaderStageCreateInfo stages[3]{};
    stages[0].sType = stages[1].sType = stages[2].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    // Lighting off without a colour array, and no geometry stage or widened viewport: the stages
    // without a colour varying (FF_CURRENT_COLOR).
    const bool current = key.spec[core::ff::kSpecCurrentColor] != 0 && !key.clipPoints && !key.clipLines && !key.clipViewport;
    stages[0].module = key.clipViewport ? vertClip_[key.variant % shaders::kFFClipVariantCount] : current ? vertCurrent_[key.variant] : vert_[key.variant];
    stages[0].pName = "main";
    stages[0].pSpecializationInfo = &vSpec;
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = key.clipLines ? fragPersp_[fragVariant % shaders::kFFPerspVariantCount] : current ? fragCurrent_[fragVariant] : frag_[fragVariant];
    stages[1].pName = "main";
    stages[1].pSpecializationInfo = &fSpec;
    stages[2].stage = VK_SHADER_STAGE_GEOMETRY_BIT;
    // (not `(cond ? a : b)[i]`, which GCC 12's UBSan build miscompiles: shaders/shaders.cpp)
    const VkShaderModule* geom = key.clipLines ? geomClipLines_ : geomClipPoints_;
    stages[2].module = geom[key.variant % shaders::kFFVariantCount];
    stages[2].pName = "main";
    stages[2].pSpecializationInfo = &gSpec;
    if (key.clipPoints && (!stages[2].module || !stages[1].module)) return Status::error("backend_vk: a clip-points or clip-lines pipeline without geometry shaders");

    VkVertexInputBindingDescription bindings[6] = {{0, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX},
                                                   {1, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX},
                                                   {2, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX},
                                                   {3, sizeof(glm::vec2), VK_VERTEX_INPUT_RATE_VERTEX},
                                                   {4, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX},
                                                   {5, sizeof(uint32_t), VK_VERTEX_INPUT_RATE_VERTEX}};
    VkVertexInputAttributeDescription attrs[6] = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
                                                  {1, 1, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                  {2, 2, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
                                                  {3, 3, VK_FORMAT_R32G32_SFLOAT, 0},
                                                  {4, 4, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                  {5, 5, VK_FORMAT_R32_UINT, 0}};
    const uint32_t inputs = (key.variant & shaders::kFFVariantEdgeFlags) ? 6 : 4;  // corner + internal mask
    VkPipelineVertexInputStateCreateInfo vin{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vin.vertexBindingDescriptionCount = inputs;
    vin.pVertexBindingDescriptions = bindings;
    vin.vertexAttributeDescriptionCount = inputs;
    vin.pVertexAttributeDescriptions = attrs;
    VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    ia.topology = vkTopology(key.topology);

    FixedState fs;
    fillFixedState(key, fs);
    VkGraphicsPipelineCreateInfo gpi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    gpi.stageCount = key.clipPoints ? 3 : 2;
    gpi.pStages = stages;
    gpi.pVertexInputState = &vin;
    gpi.pInputAssemblyState = &ia;
    gpi.pViewportState = &fs.vp;
    gpi.pRasterizationState = &fs.rs;
    gpi.pMultisampleState = &fs.ms;
    gpi.pDepthStencilState = &fs.ds;
    gpi.pColorBlendState = &fs.cbs;
    gpi.pDynamicState = &fs.dys;
    gpi.layout = layout;
    gpi.renderPass = renderPass;
    gpi.subpass = 0;
    VK_TRY(vk.CreateGraphicsPipelines(ctx_->device, VK_NULL_HANDLE, 1, &gpi, nullptr, &out));
    pipelines_.emplace(key, out);
    return {};
}

}  // namespace lockstep::backend_vk
