// backend_vk/vk_api.cpp — loading the table, and the trace's formatting (see vk_api.h).
#include "backend_vk/vk_api.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "backend_vk/vk_util.h"

namespace lockstep::backend_vk {

using core::Status;

Status Vk::loadGlobal() {
#define LOCKSTEP_X(n)                                                                                  \
    fns_.n = reinterpret_cast<PFN_vk##n>(vkGetInstanceProcAddr(VK_NULL_HANDLE, "vk" #n));             \
    if (!fns_.n) return Status::error("backend_vk: the Vulkan loader has no vk" #n);
    LOCKSTEP_VK_GLOBAL_FUNCS(LOCKSTEP_X)
#undef LOCKSTEP_X
    return {};
}

Status Vk::loadInstance(VkInstance instance, bool debugUtils) {
#define LOCKSTEP_X(n)                                                                                  \
    fns_.n = reinterpret_cast<PFN_vk##n>(vkGetInstanceProcAddr(instance, "vk" #n));                   \
    if (!fns_.n) return Status::error("backend_vk: the instance has no vk" #n);
    LOCKSTEP_VK_INSTANCE_FUNCS(LOCKSTEP_X)
    if (debugUtils) { LOCKSTEP_VK_DEBUG_FUNCS(LOCKSTEP_X) }
#undef LOCKSTEP_X
#define LOCKSTEP_X(n) fns_.n = reinterpret_cast<PFN_vk##n>(vkGetInstanceProcAddr(instance, "vk" #n));  // optional
    LOCKSTEP_VK_WSI_INSTANCE_FUNCS(LOCKSTEP_X)
#undef LOCKSTEP_X
    return {};
}

Status Vk::loadDevice(VkDevice device) {
#define LOCKSTEP_X(n)                                                                                  \
    fns_.n = reinterpret_cast<PFN_vk##n>(fns_.GetDeviceProcAddr(device, "vk" #n));                    \
    if (!fns_.n) return Status::error("backend_vk: the device has no vk" #n);
    LOCKSTEP_VK_DEVICE_FUNCS(LOCKSTEP_X)
#undef LOCKSTEP_X
#define LOCKSTEP_X(n) fns_.n = reinterpret_cast<PFN_vk##n>(fns_.GetDeviceProcAddr(device, "vk" #n));  // optional
    LOCKSTEP_VK_WSI_DEVICE_FUNCS(LOCKSTEP_X)
#undef LOCKSTEP_X
    return {};
}

std::string Vk::num(double v) {
    char buf[32];
    for (int prec = 6; prec <= 17; ++prec) {  // the shortest form that reads back to the same value
        std::snprintf(buf, sizeof buf, "%.*g", prec, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

std::string Vk::numf(float v) {
    char buf[32];
    for (int prec = 6; prec <= 9; ++prec) {
        std::snprintf(buf, sizeof buf, "%.*g", prec, double(v));
        if (std::strtof(buf, nullptr) == v) break;
    }
    return buf;
}

std::string Vk::resultText(VkResult r) { return resultName(r); }

std::string Vk::describe(const VkBufferCreateInfo* p) {
    std::string u;
    const std::pair<VkBufferUsageFlags, const char*> bits[] = {
        {VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "TRANSFER_SRC"}, {VK_BUFFER_USAGE_TRANSFER_DST_BIT, "TRANSFER_DST"},
        {VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "UNIFORM_BUFFER"}, {VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "INDEX_BUFFER"},
        {VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "VERTEX_BUFFER"}};
    for (const auto& [b, n] : bits)
        if (p->usage & b) u += (u.empty() ? "" : "|") + std::string(n);
    return "{size " + std::to_string(p->size) + ", usage " + (u.empty() ? std::to_string(p->usage) : u) + "}";
}

std::string Vk::describe(const VkImageCreateInfo* p) {
    return "{" + std::to_string(p->extent.width) + "x" + std::to_string(p->extent.height) + ", format " + std::to_string(int(p->format)) +
           ", usage " + std::to_string(p->usage) + "}";
}

std::string Vk::describe(const VkMemoryAllocateInfo* p) {
    return "{size " + std::to_string(p->allocationSize) + ", type " + std::to_string(p->memoryTypeIndex) + "}";
}

std::string Vk::describe(const VkSubmitInfo* p) {
    std::string cbs;
    for (uint32_t i = 0; i < p->commandBufferCount; ++i) cbs += (i ? ", " : "") + handleName(p->pCommandBuffers[i]);
    return "{command buffers [" + cbs + "]}";
}

std::string Vk::describe(const VkViewport* p) {
    return "{" + numf(p->x) + ", " + numf(p->y) + ", " + numf(p->width) + ", " + numf(p->height) + ", " + numf(p->minDepth) + ", " +
           numf(p->maxDepth) + "}";
}

std::string Vk::describe(const VkRect2D* p) {
    return "{" + std::to_string(p->offset.x) + ", " + std::to_string(p->offset.y) + ", " + std::to_string(p->extent.width) + ", " +
           std::to_string(p->extent.height) + "}";
}

std::string Vk::describe(const VkRenderPassBeginInfo* p) {
    std::string out = "{" + handleName(p->renderPass) + ", " + handleName(p->framebuffer) + ", " + std::to_string(p->renderArea.extent.width) +
                      "x" + std::to_string(p->renderArea.extent.height);
    if (p->clearValueCount >= 2) {
        const VkClearValue* c = p->pClearValues;
        out += ", clear colour (" + numf(c[0].color.float32[0]) + ", " + numf(c[0].color.float32[1]) + ", " + numf(c[0].color.float32[2]) +
               ", " + numf(c[0].color.float32[3]) + "), depth " + numf(c[1].depthStencil.depth);
    }
    return out + "}";
}

std::string Vk::describe(const VkGraphicsPipelineCreateInfo* p) {
    static const char* const topologies[] = {"POINT_LIST", "LINE_LIST", "LINE_STRIP", "TRIANGLE_LIST", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    static const char* const modes[] = {"FILL", "LINE", "POINT"};
    static const char* const culls[] = {"NONE", "FRONT", "BACK", "FRONT_AND_BACK"};
    std::string out = "{";
    const unsigned t = p->pInputAssemblyState ? unsigned(p->pInputAssemblyState->topology) : 99;
    out += t < 6 ? topologies[t] : "?";
    if (const VkPipelineRasterizationStateCreateInfo* r = p->pRasterizationState) {
        out += std::string(", polygon mode ") + (unsigned(r->polygonMode) < 3 ? modes[r->polygonMode] : "?");
        out += std::string(", cull ") + (r->cullMode < 4 ? culls[r->cullMode] : "?");
        out += r->frontFace == VK_FRONT_FACE_COUNTER_CLOCKWISE ? ", front CCW" : ", front CW";
        out += ", line width " + numf(r->lineWidth);
        if (r->depthBiasEnable) out += ", depth bias";
        for (auto* n = static_cast<const VkBaseInStructure*>(r->pNext); n; n = n->pNext)
            if (n->sType == VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_LINE_STATE_CREATE_INFO_EXT &&
                reinterpret_cast<const VkPipelineRasterizationLineStateCreateInfoEXT*>(n)->stippledLineEnable)
                out += ", line stipple";
    }
    if (const VkPipelineDepthStencilStateCreateInfo* d = p->pDepthStencilState)
        out += std::string(", depth test ") + (d->depthTestEnable ? "on" : "off") + ", depth write " + (d->depthWriteEnable ? "on" : "off") +
               ", compare " + std::to_string(int(d->depthCompareOp));
    if (p->pColorBlendState && p->pColorBlendState->attachmentCount)
        out += std::string(", blend ") + (p->pColorBlendState->pAttachments[0].blendEnable ? "on" : "off");
    for (uint32_t s = 0; s < p->stageCount; ++s) {
        const VkPipelineShaderStageCreateInfo& st = p->pStages[s];
        out += std::string(", ") + (st.stage == VK_SHADER_STAGE_VERTEX_BIT ? "vertex " : "fragment ") + handleName(st.module);
        if (const VkSpecializationInfo* sp = st.pSpecializationInfo) {
            out += " [";
            for (uint32_t e = 0; e < sp->mapEntryCount; ++e) {
                int32_t v = 0;
                std::memcpy(&v, static_cast<const char*>(sp->pData) + sp->pMapEntries[e].offset, sizeof v);
                out += (e ? " " : "") + std::to_string(sp->pMapEntries[e].constantID) + "=" + std::to_string(v);
            }
            out += "]";
        }
    }
    return out + "}";
}

std::string Vk::describe(const VkShaderModuleCreateInfo* p) { return "{" + std::to_string(p->codeSize) + " bytes of SPIR-V}"; }

std::string Vk::describe(const VkSamplerCreateInfo* p) {
    return "{min " + std::to_string(int(p->minFilter)) + ", mag " + std::to_string(int(p->magFilter)) + ", wrap " +
           std::to_string(int(p->addressModeU)) + "/" + std::to_string(int(p->addressModeV)) + ", maxLod " + numf(p->maxLod) + "}";
}

std::string Vk::describe(const VkDeviceSize* p) { return "{" + std::to_string(*p) + "}"; }
std::string Vk::describe(const uint32_t* p) { return "{" + std::to_string(*p) + "}"; }
std::string Vk::describe(const char* p) { return std::string("\"") + p + "\""; }

void Vk::record(const char* name, std::vector<std::string> args, std::string result, std::string handle) {
    std::string text = name;
    text += "(";
    for (std::size_t i = 0; i < args.size(); ++i) text += (i ? ", " : "") + args[i];
    text += ")";
    if (!handle.empty()) result = result.empty() ? handle : result + ", " + handle;
    trace_->add(std::move(text), std::move(result), name);
}

}  // namespace lockstep::backend_vk
