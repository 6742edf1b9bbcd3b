// app/cmd_explain.cpp — `lockstep explain CASE`: what one conformance case teaches.
//
// For one case file (docs/case-format.md) it prints, in this order:
//   1. the lab manual's section the case exercises (SEED.md numbering): the case's "section" gives
//      the main one, the Frame's content adds the others it touches, each with the reason;
//   2. the GL calls backend_gl issued for the frame (recorded through its one call table, runs of
//      the same call shortened);
//   3. what Vulkan does instead: one entry per feature the Frame actually uses (read off its
//      draws, lights and ops, and off core::ffUniforms, the constants backend_vk uploads), naming
//      the extension, pipeline state, shader path or specialisation constant backend_vk uses,
//      then the Vulkan calls backend_vk recorded;
//   4. the measured agreement: both images compared with the case's tolerance (or its entry in
//      expectations.json for this GL driver), differing pixels, largest difference, worst pixel,
//      and the case's probes on each side.
// Exit: 0 agreement within tolerance (or a known failure that still fails), 1 beyond it, 2 bad
// usage or a bad case file (the message names the file), 3 a backend failed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/ff/lighting.h"
#include "core/ff/plan.h"
#include "core/image.h"
#include "core/io/case_file.h"
#include "core/trace.h"

#ifndef LOCKSTEP_SOURCE_DIR
#define LOCKSTEP_SOURCE_DIR ""
#endif

namespace lockstep::app {

namespace {

struct ExplainArgs {
    std::string file;
    std::string glDriver = "osmesa";
    std::string format = "text";
    std::string expectations;  // default: expectations.json beside the case's section folder
};

// The manual's sections (SEED.md "## N. Title"); tests/test_seed_to_code.py checks these titles
// against SEED.md when it is there.
struct ManualSection { int number; const char* title; };
const ManualSection kSections[] = {
    {1, "Connecting and initialising the library"},
    {2, "Coordinate systems, projections, viewport"},
    {3, "Lighting and materials"},
    {4, "Buffers"},
    {5, "Matrices and basic transforms"},
    {6, "Drawing primitives"},
    {7, "The assignment"},
};
const char* sectionTitle(int n) { return kSections[n - 1].title; }

// A case's "section" (its folder under tests/cases) -> the manual's section, with a note where the
// case goes beyond what the manual covers.
struct SectionMap { const char* name; int number; const char* note; };
const SectionMap kSectionMap[] = {
    {"projections", 2, "projections, viewport and depth range"},
    {"camera", 2, "the camera [C]: gluLookAt, moving it about its own and the world axes"},
    {"lighting", 3, "lights, light model, normals"},
    {"materials", 3, "glMaterialfv, front and back"},
    {"shading", 3, "glShadeModel: smooth (Gouraud) or flat"},
    {"buffers", 4, "clear, depth test, face culling"},
    {"transforms", 5, "glTranslated / glRotated / glScaled / glMultMatrixd and the matrix stack"},
    {"textures", 5, "the manual names the texture matrix only; texturing itself goes beyond it"},
    {"primitives", 6, "glBegin modes, vertex arrays, buffer objects"},
    {"transparency", 6, "blending and the alpha test"},
    {"polygon", 6, "glPolygonMode and glPolygonOffset go beyond the manual; they draw its primitives"},
};

int fail(int code, const std::string& msg) {
    std::fprintf(stderr, "lockstep explain: %s\n", msg.c_str());
    return code;
}

std::string fmt(const char* f, double a) { char b[64]; std::snprintf(b, sizeof b, f, a); return b; }
std::string num(double v) { return fmt("%g", v); }
std::string vec(const glm::vec4& v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ", " + num(v.w) + ")"; }

const char* cullName(core::CullMode c) {
    switch (c) {
    case core::CullMode::None: return "off";
    case core::CullMode::Front: return "GL_FRONT";
    case core::CullMode::Back: return "GL_BACK";
    case core::CullMode::FrontAndBack: return "GL_FRONT_AND_BACK";
    }
    return "?";
}
const char* vkCullName(core::CullMode c) {
    switch (c) {
    case core::CullMode::None: return "VK_CULL_MODE_NONE";
    case core::CullMode::Front: return "VK_CULL_MODE_FRONT_BIT";
    case core::CullMode::Back: return "VK_CULL_MODE_BACK_BIT";
    case core::CullMode::FrontAndBack: return "VK_CULL_MODE_FRONT_AND_BACK";
    }
    return "?";
}
const char* vkCompareName(core::CompareFunc f) {
    static const char* const n[] = {"VK_COMPARE_OP_NEVER", "VK_COMPARE_OP_LESS", "VK_COMPARE_OP_EQUAL", "VK_COMPARE_OP_LESS_OR_EQUAL",
                                    "VK_COMPARE_OP_GREATER", "VK_COMPARE_OP_NOT_EQUAL", "VK_COMPARE_OP_GREATER_OR_EQUAL", "VK_COMPARE_OP_ALWAYS"};
    return n[int(f)];
}
const char* blendName(core::BlendFactor b) {
    static const char* const n[] = {"ZERO", "ONE", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA", "DST_ALPHA", "ONE_MINUS_DST_ALPHA",
                                    "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "DST_COLOR", "ONE_MINUS_DST_COLOR"};
    return n[int(b)];
}
const char* polygonModeName(core::PolygonMode m) { return m == core::PolygonMode::Fill ? "FILL" : m == core::PolygonMode::Line ? "LINE" : "POINT"; }
const char* texEnvName(core::TexEnv e) { return e == core::TexEnv::Modulate ? "GL_MODULATE" : e == core::TexEnv::Replace ? "GL_REPLACE" : "GL_DECAL"; }
const char* wrapName(core::Texture::Wrap w, bool vk) {
    switch (w) {
    case core::Texture::Wrap::Repeat: return vk ? "VK_SAMPLER_ADDRESS_MODE_REPEAT" : "GL_REPEAT";
    case core::Texture::Wrap::ClampToEdge: return vk ? "VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE" : "GL_CLAMP_TO_EDGE";
    case core::Texture::Wrap::MirroredRepeat: return vk ? "VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT" : "GL_MIRRORED_REPEAT";
    }
    return "?";
}
const char* filterName(core::Texture::Filter f, bool vk) {
    return f == core::Texture::Filter::Nearest ? (vk ? "VK_FILTER_NEAREST" : "GL_NEAREST") : (vk ? "VK_FILTER_LINEAR" : "GL_LINEAR");
}

bool isLineMode(core::Prim m) { return m == core::Prim::Lines || m == core::Prim::LineStrip || m == core::Prim::LineLoop; }
bool isPolygonMode(core::Prim m) { return m != core::Prim::Points && !isLineMode(m); }

// --- the manual's sections --------------------------------------------------------------------

struct SectionUse { int number; std::string why; };

// The main section from the case's "section", then every other one its Frame touches, with why.
std::vector<SectionUse> manualSections(const core::io::Case& c, bool& known) {
    std::vector<SectionUse> out;
    known = false;
    for (const SectionMap& m : kSectionMap)
        if (c.section == m.name) { out.push_back({m.number, std::string("the case's section '") + m.name + "': " + m.note}); known = true; }
    auto add = [&](int n, const std::string& why) {
        for (const SectionUse& s : out) if (s.number == n) return;
        out.push_back({n, why});
    };
    const core::Frame& f = c.frame;
    // §2: projection, camera, viewport, depth range
    std::string proj;
    for (const core::Op& op : f.projection) proj += (proj.empty() ? "" : ", ") + std::string(core::opName(op.kind));
    const core::Viewport v = f.effectiveViewport();
    const bool partialViewport = v.x != 0 || v.y != 0 || v.width != f.width || v.height != f.height;
    const bool depthRange = f.depthNear != 0.0 || f.depthFar != 1.0;
    if (!proj.empty() || !f.view.empty() || partialViewport || depthRange) {
        std::string why;
        if (!proj.empty()) why += "projection " + proj;
        if (!f.view.empty()) why += std::string(why.empty() ? "" : "; ") + "a camera of " + std::to_string(f.view.size()) + " view op(s)";
        if (partialViewport) why += std::string(why.empty() ? "" : "; ") + "glViewport(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " +
                                    std::to_string(v.width) + ", " + std::to_string(v.height) + ")";
        if (depthRange) why += std::string(why.empty() ? "" : "; ") + "glDepthRange(" + num(f.depthNear) + ", " + num(f.depthFar) + ")";
        add(2, why);
    }
    // §3: lighting, shading
    int lit = 0, flat = 0, lights = 0;
    for (const core::Draw& d : f.draws) { lit += d.state.lighting; flat += d.state.shadeModel == core::ShadeModel::Flat; }
    for (const core::Light& l : f.lights) lights += l.enabled;
    if (lit > 0) add(3, std::to_string(lit) + " lit draw(s), " + std::to_string(lights) + " light(s)" + (f.lightModel.twoSide ? ", two-sided lighting" : ""));
    else if (flat > 0) add(3, "glShadeModel(GL_FLAT) on unlit draws");
    // §4: buffers
    std::string buf;
    for (const core::Draw& d : f.draws) {
        const core::RenderState& s = d.state;
        if (s.cull != core::CullMode::None && buf.find("culling") == std::string::npos) buf += (buf.empty() ? "" : ", ") + std::string("face culling");
        if ((!s.depthTest || s.depthFunc != core::CompareFunc::Less || !s.depthMask) && buf.find("depth") == std::string::npos)
            buf += (buf.empty() ? "" : ", ") + std::string("depth test state");
    }
    if (f.clearDepth != 1.0) buf += (buf.empty() ? "" : ", ") + std::string("glClearDepth(") + num(f.clearDepth) + ")";
    if (!buf.empty()) add(4, buf);
    // §5: matrices
    std::size_t deepest = 0, nodeOps = 0;
    for (const core::Draw& d : f.draws) {
        deepest = std::max(deepest, d.chain.size());
        for (const core::NodeXform& x : d.chain) nodeOps += x.ops.size();
    }
    if (nodeOps > 0 || deepest > 1 || !f.textureMatrix.empty()) {
        std::string why;
        if (nodeOps > 0) why += std::to_string(nodeOps) + " node transform op(s)";
        if (deepest > 1) why += std::string(why.empty() ? "" : "; ") + "a matrix stack " + std::to_string(deepest) + " levels deep (glPushMatrix per level)";
        if (!f.textureMatrix.empty()) why += std::string(why.empty() ? "" : "; ") + "the GL_TEXTURE matrix";
        add(5, why);
    }
    // §6: primitives (every case draws some), transparency
    std::set<std::string> modes, paths;
    bool blend = false, alpha = false;
    for (const core::Draw& d : f.draws) {
        if (d.mesh) modes.insert(core::primName(d.mesh->mode));
        paths.insert(core::submissionName(d.submission));
        blend = blend || d.state.blend;
        alpha = alpha || d.state.alphaTest;
    }
    if (f.draws.empty()) {  // a clear-only case
        add(4, "glClearColor" + vec(f.clearColor) + ", glClearDepth(" + num(f.clearDepth) + "), glClear: the frame draws nothing");
        return out;
    }
    std::string why;
    for (const std::string& m : modes) why += (why.empty() ? "" : ", ") + m;
    why += " submitted by";
    for (const std::string& p : paths) why += " " + p;
    if (blend) why += "; blending";
    if (alpha) why += "; the alpha test";
    add(6, why);
    return out;
}

// --- what Vulkan does instead -----------------------------------------------------------------

struct Feature {
    std::string title;  // "Flat shading"
    std::string gl;     // what GL is told
    std::string vk;     // what backend_vk does
    std::string where;  // files
    std::vector<std::string> draws;  // which draws use it (empty: the frame)
};

class Features {
public:
    // Adds (or extends, by title + gl + vk) an entry; `draw` empty = frame-level.
    void add(const std::string& title, const std::string& gl, const std::string& vk, const std::string& where, const std::string& draw = {}) {
        for (Feature& f : list_)
            if (f.title == title && f.gl == gl && f.vk == vk) {
                if (!draw.empty() && std::find(f.draws.begin(), f.draws.end(), draw) == f.draws.end()) f.draws.push_back(draw);
                return;
            }
        list_.push_back({title, gl, vk, where, draw.empty() ? std::vector<std::string>{} : std::vector<std::string>{draw}});
    }
    const std::vector<Feature>& list() const { return list_; }
private:
    std::vector<Feature> list_;
};

// `submissions`: how many the Vulkan backend cut the frame into (VkBackend::lastSubmissionCount);
// `splitAt`: how many indices a frame needs to be cut (VkBackend::splitIndices).
void frameFeatures(const core::Frame& f, std::size_t submissions, std::uint64_t splitAt, Features& out) {
    const std::string cutRule = splitAt == UINT64_MAX ? std::string("with LP_NUM_THREADS=0 no frame is cut")
                                                      : "a frame of " + std::to_string(splitAt) + " indices or more is cut in two, a tenth of them first";
    out.add("Clip space and depth", "GL's clip z in [-w, w], window z = z_nd * (far - near) / 2 + (near + far) / 2",
            "VK_EXT_depth_clip_control: VkPipelineViewportDepthClipControlCreateInfoEXT.negativeOneToOne = VK_TRUE in every pipeline, so "
            "Vulkan takes GL's clip z and GL's window-z formula; depth is D24_UNORM_S8_UINT on both sides",
            "backend_vk/vk_context.cpp, backend_vk/vk_pipeline.cpp, docs/design-notes.md#depth");
    const core::Viewport v = f.effectiveViewport();
    out.add("Viewport and orientation",
            "glViewport(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.width) + ", " + std::to_string(v.height) +
                "), glDepthRange(" + num(f.depthNear) + ", " + num(f.depthFar) + ")",
            "vkCmdSetViewport with the same rectangle and a positive height (memory row 0 = GL's bottom row, read back flipped like "
            "glReadPixels), minDepth/maxDepth = glDepthRange; the positive height mirrors the winding, so GL_CCW becomes "
            "VK_FRONT_FACE_CLOCKWISE",
            "core/ff/plan.cpp (planDraw), backend_vk/vk_pipeline.cpp");
    out.add("Clear", "glClearColor" + vec(f.clearColor) + ", glClearDepth(" + num(f.clearDepth) + "), glClear(COLOR | DEPTH)",
            "the render pass clears: VkRenderPassBeginInfo.pClearValues (colour as floats, depth as the D24 value GL's clear stores). "
            "The frame's first pipeline is bound before the render pass begins: bound inside it, lavapipe would rasterise the clear "
            "as a scene of its own; this way each tile is cleared just before it is shaded, as on GL (backend_vk::ClearScene)",
            "core/ff/plan.cpp (planDraw), backend_vk/vk_backend.cpp (record)");
    if (f.draws.size() > 1)
        out.add("Between draws", "each draw sets its own state (glMaterialfv, the matrix stack, glEnable / glDisable, glColor4f); "
                                 "Mesa works out what changed",
                "vkCmdBindDescriptorSets for set 0 on every draw, its dynamic offset the draw's constants for the vertex stage; set 2 "
                "(the fragment stage's 32 bytes: alpha reference, current colour), set 1 (the texture), the pipeline and the vertex and "
                "index buffers only when they change. llvmpipe stores its 33 KB fragment state again whenever a fragment constant "
                "buffer is set, even to the same bytes",
                "backend_vk/vk_backend.cpp (record), docs/design-notes.md");
    out.add("End of frame", "glFinish: llvmpipe rasterises the whole frame's binned triangles, then returns",
            submissions > 1 ? std::to_string(submissions) +
                                  " submissions, each its own render pass (the first clears, the others load), only the last with the fence, "
                                  "then vkWaitForFences: lavapipe rasterises the first part while it bins the next (" + cutRule + ")"
                            : "one submission with the fence, then vkWaitForFences (" + cutRule +
                                  ", so that lavapipe can rasterise that tenth while it bins the rest; the size depends on whether "
                                  "LP_NUM_THREADS leaves a core free for the binning)",
            "backend_vk/vk_backend.cpp (record, cut), docs/design-notes.md");
    if (!f.projection.empty() || !f.view.empty()) {
        std::string ops;
        for (const core::Op& op : f.projection) ops += (ops.empty() ? "" : ", ") + std::string(core::opName(op.kind));
        for (const core::Op& op : f.view) ops += (ops.empty() ? "" : ", ") + std::string(core::opName(op.kind));
        out.add("Projection and camera", ops + " under glMatrixMode(GL_PROJECTION / GL_MODELVIEW); GL computes the matrices",
                "no matrix calls: core evaluates the same ops in Mesa's float arithmetic (core::matrixOf, core::drawMatrices on a "
                "MesaMatrix) and uploads mvp and modelview in the per-draw uniform block (FFBlock, one dynamic offset per draw)",
                "core/math.cpp, core/mesa_matrix.h, shaders/ff_common.glsl");
    }
    if (!f.textureMatrix.empty())
        out.add("Texture matrix", "glMatrixMode(GL_TEXTURE) + " + std::to_string(f.textureMatrix.size()) + " op(s)",
                "u.texMatrix in the uniform block and specialisation constant 21 (kTexMatrix) in ff.vert: the texture coordinate goes "
                "through MUL + 3 MAD like the position",
                "shaders/ff.vert, core/ff/lighting.cpp");
    int lit = 0;
    for (const core::Draw& d : f.draws) lit += d.state.lighting;
    if (lit == 0) return;
    int n = 0;
    std::string kinds;
    for (std::size_t i = 0; i < f.lights.size(); i++) {
        const core::Light& l = f.lights[i];
        if (!l.enabled) continue;
        n++;
        std::string k = l.position.w != 0.0f ? "positional" : "directional";
        if (l.spotCutoff != 180.0f) k += " spot";
        if (l.constantAttenuation != 1.0f || l.linearAttenuation != 0.0f || l.quadraticAttenuation != 0.0f) k += " attenuated";
        kinds += (kinds.empty() ? "" : ", ") + std::string("GL_LIGHT") + std::to_string(i) + " " + k;
    }
    out.add("Lights", std::to_string(n) + " glEnable(GL_LIGHTi) + glLightfv under the light's modelview" + (kinds.empty() ? "" : ": " + kinds),
            "core::eyeLight transforms each position as glLightfv does; core::ffUniforms precomputes Mesa's constants (light x material "
            "products, half vectors, cos cutoff) in float; ff.vert runs one unrolled light() call per enabled light, its kind "
            "(positional / spot / attenuated) a specialisation constant (ids 3-11)",
            "core/ff/lighting.cpp, shaders/ff.vert");
    if (f.lightModel.localViewer)
        out.add("Local viewer", "glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)",
                "specialisation constant 14 (kLocal): H = normalize(L - normalize(eye position)) per vertex, instead of L + (0, 0, 1)",
                "shaders/ff.vert");
    if (f.lightModel.twoSide)
        out.add("Two-sided lighting", "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)",
                "ff.vert computes a front and a back colour (spec constant 13 kTwo; the back with the negated normal and the back "
                "material), the FF_TWO_SIDE shader variant passes both, and ff.frag picks one with gl_FrontFacing",
                "shaders/ff.vert, shaders/ff.frag");
}

void drawFeatures(const core::Frame& f, const core::Draw& d, const core::ff::DeviceLimits& limits, Features& out) {
    if (!d.mesh) return;
    const core::RenderState& st = d.state;
    const core::Mesh& m = *d.mesh;
    const std::string who = d.name;
    const core::FFUniforms u = core::ffUniforms(f, d);
    const int fl = u.flags.x;
    // The rules backend_vk follows for this draw, from the same API-neutral plan (core/ff/plan.h).
    std::size_t index = 0;
    while (index < f.draws.size() && &f.draws[index] != &d) index++;
    const core::ff::DrawPlan plan = core::ff::planDraw(f, index, limits);
    const core::Prim mode = m.mode;
    const bool flat = st.shadeModel == core::ShadeModel::Flat;
    const bool unfilled = isPolygonMode(mode) && (st.polygonFront != core::PolygonMode::Fill || st.polygonBack != core::PolygonMode::Fill);

    // Matrix stack per draw
    if (d.chain.size() > 1 || (!d.chain.empty() && !d.chain.back().ops.empty()))
        out.add("Node transforms", "glPushMatrix + the node's glTranslated / glRotated / glScaled / glMultMatrixd per chain level, glPopMatrix",
                "core::drawMatrices follows the same sequence on a MesaMatrix (so the inverse and its flags are Mesa's) and the "
                "result goes into the draw's uniforms: mvp, modelview, normal-matrix rows",
                "core/frame.cpp, core/mesa_matrix.h", who);

    // Submission path and topology
    const bool indexedPath = plan.rules.indexedPath;
    const std::string path = std::string(core::submissionName(d.submission)) + (m.indices.empty() ? "" : " (indexed mesh)");
    out.add("Vertex submission", std::string(core::primName(mode)) + " via " + path,
            "the mesh is uploaded once into device buffers (positions, normals, colours, texcoords, 32-bit indices) and drawn with "
            "vkCmdBindVertexBuffers + vkCmdBindIndexBuffer + vkCmdDrawIndexed, whatever GL's path; the path only decides how quads "
            "are split",
            "backend_vk/vk_backend.cpp (ensureMesh, record)", who);
    const bool readsColour = !(d.texture && d.texEnv == core::TexEnv::Replace) && (st.lighting || !m.colors.empty());
    switch (mode) {
    case core::Prim::Quads:
    case core::Prim::QuadStrip: {
        const bool strip = mode == core::Prim::QuadStrip;
        const bool piped = std::find(plan.rules.pipelineChunks.begin(), plan.rules.pipelineChunks.end(), true) != plan.rules.pipelineChunks.end();
        const bool flatRule = plan.rules.flat;
        std::string rule;
        if (piped)
            rule = std::string(unfilled ? "an unfilled polygon mode" : "a vertex outside the clip volume") +
                   " sends the draw down the draw module's pipeline path: " + (strip ? "(2i+2, 2i, 2i+3), (2i, 2i+1, 2i+3)" : "(0,1,3), (1,2,3)");
        else if (!flatRule && !indexedPath)
            rule = std::string("smooth, non-indexed stream: ") + (strip ? "(2i+2, 2i, 2i+3), (2i, 2i+1, 2i+3)" : "(0,1,2), (0,2,3)");
        else
            rule = std::string(indexedPath ? "indexed path" : "flat with a colour input") + ": " +
                   (strip ? "(2i, 2i+1, 2i+3), (2i+2, 2i, 2i+3)" : "(0,1,3), (1,2,3)");
        if (flat && !readsColour) rule += " (GL_FLAT but the fragment program reads no colour, so it splits like smooth)";
        out.add(strip ? "Quad strip split" : "Quad split", std::string(strip ? "GL_QUAD_STRIP" : "GL_QUADS") + " (GL defines no diagonal)",
                "Vulkan has no quads: backend_vk rewrites them as a triangle list split the way llvmpipe splits them for this "
                "submission: " + rule + "; the provoking vertex stays last",
                "core/ff/primitives.cpp, DESIGN.md (GL_QUADS has no defined diagonal)", who);
        break;
    }
    case core::Prim::Polygon:
        out.add("Polygon", "GL_POLYGON (provoking vertex: the first)",
                "a triangle list (i+1, i+2, 0), so vertex 0 is last in every triangle and VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT "
                "picks it",
                "core/ff/primitives.cpp", who);
        break;
    case core::Prim::LineLoop:
        out.add("Line loop", "GL_LINE_LOOP", "VK_PRIMITIVE_TOPOLOGY_LINE_LIST with the pairs (i, i+1) and the closing (n-1, 0)",
                "core/ff/primitives.cpp", who);
        break;
    default: {
        static const char* const native[] = {"POINT_LIST", "LINE_LIST", "", "LINE_STRIP", "TRIANGLE_LIST", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
        const std::string topo = std::string("VK_PRIMITIVE_TOPOLOGY_") + native[int(mode)];
        out.add("Topology", core::primName(mode), topo + ": the same topology, so lavapipe decomposes it with the gallium code llvmpipe uses",
                "core/ff/primitives.cpp", who);
    }
    }

    // Flat shading
    if (flat)
        out.add("Flat shading", "glShadeModel(GL_FLAT): the primitive takes its last vertex's colour (the first for GL_POLYGON)",
                "VK_EXT_provoking_vertex: VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT in every pipeline, and the FF_FLAT shader variant "
                "(flat varyings)",
                "backend_vk/vk_pipeline.cpp, shaders/ff.vert, shaders/ff.frag", who);

    // Lines and points
    const bool lineRaster = isLineMode(mode) || (unfilled && (st.polygonFront == core::PolygonMode::Line || st.polygonBack == core::PolygonMode::Line));
    const bool pointRaster = mode == core::Prim::Points || (unfilled && (st.polygonFront == core::PolygonMode::Point || st.polygonBack == core::PolygonMode::Point));
    if (lineRaster) {
        out.add("Lines", "glLineWidth(" + num(st.lineWidth) + ")",
                "VK_EXT_line_rasterization: VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT (lavapipe's default is rectangular lines), "
                "VkPipelineRasterizationStateCreateInfo.lineWidth = " + num(st.lineWidth),
                "backend_vk/vk_pipeline.cpp", who);
        if (isLineMode(mode) && plan.wideViewport)
            out.add("Wide lines past the viewport", "a wide line reaches past a glViewport smaller than the target (GL does not scissor)",
                    "the draw is recorded under a Vulkan viewport 2^k times GL's around the same centre; the FF_CLIP_VIEWPORT variant of "
                    "ff.vert scales x, y by 2^-k (exact) and clips at GL's view volume with four gl_ClipDistance",
                    "core/ff/plan.cpp (planDraw), backend_vk/vk_backend.cpp (record), shaders/ff.vert", who);
        else if (isLineMode(mode) && plan.clipViewport)
            out.add("Clipped lines", "a line GL clips against its view volume",
                    "FF_CLIP_VIEWPORT variant of ff.vert: gl_ClipDistance at GL's view volume (w - x, w + x, w - y, w + y), so the "
                    "clipped endpoints are GL's and not lavapipe's guard-band ones",
                    "core/ff/plan.cpp (planDraw), backend_vk/vk_backend.cpp (record), shaders/ff.vert", who);
    }
    if (pointRaster) {
        out.add("Points", "glPointSize(" + num(st.pointSize) + "): legacy GL points (integer size " + std::to_string(core::ffLegacyPointSize(st.pointSize)) +
                              ", centre snapped to 1/256 pixel)",
                mode == core::Prim::Points
                    ? "specialisation constant 22 (kPointSize): ff.vert's legacyPoint() moves the vertex to the centre of GL's pixel "
                      "square and sets gl_PointSize; a point whose vertex is outside the clip volume is moved beyond the far plane, as GL "
                      "drops it however wide"
                    : "specialisation constants 22, 23 (kPointSize, kPolygonPoints): ff.vert's nudgedPoint() keeps the vertex (it "
                      "still decides facing and offset) and nudges it by 1/256 pixel only where Vulkan's square would land one pixel off",
                "shaders/ff.vert", who);
        if (mode == core::Prim::Points && plan.wideViewport)
            out.add("Wide points past the viewport", "a wide point reaches past a glViewport smaller than the target",
                    "recorded under a Vulkan viewport covering GL's viewport and the target (u.rasterViewport), which legacyPoint() "
                    "places the square through",
                    "core/ff/plan.cpp (planDraw), backend_vk/vk_backend.cpp (record), shaders/ff.vert", who);
    }

    // Polygon mode, edge flags, offset
    if (unfilled) {
        std::string vk = std::string("VkPipelineRasterizationStateCreateInfo.polygonMode = VK_POLYGON_MODE_") + polygonModeName(st.polygonFront);
        if (st.polygonFront != st.polygonBack)
            vk = std::string("one pipeline has one polygon mode: each primitive is recorded twice, VK_POLYGON_MODE_") + polygonModeName(st.polygonFront) +
                 " with the back faces culled, then VK_POLYGON_MODE_" + polygonModeName(st.polygonBack) + " with the front faces culled";
        out.add("Polygon mode", std::string("glPolygonMode(GL_FRONT, GL_") + polygonModeName(st.polygonFront) + "), glPolygonMode(GL_BACK, GL_" +
                                    polygonModeName(st.polygonBack) + ")",
                vk, "core/ff/plan.cpp (planDraw), backend_vk/vk_backend.cpp (record)", who);
        if (mode == core::Prim::Quads || mode == core::Prim::QuadStrip || mode == core::Prim::Polygon)
            out.add("Edge flags", "GL draws a split quad or polygon in GL_LINE / GL_POINT mode as its own edges and vertices, not the diagonals",
                    "Vulkan has no edge flags: the FF_EDGE_FLAGS variant gives each triangle its own corners (a one-hot corner coordinate) "
                    "and its internal-edge mask; ff.frag discards line fragments along split diagonals (GL_LINE) and repeated corners "
                    "(GL_POINT); spec constant 33 kEdgePass",
                    "core/ff/primitives.cpp (internalEdges), shaders/ff.frag, docs/design-notes.md", who);
    }
    if (st.polygonOffsetFill || st.polygonOffsetLine || st.polygonOffsetPoint)
        out.add("Polygon offset",
                std::string("glEnable(GL_POLYGON_OFFSET_") + (st.polygonOffsetFill ? "FILL" : st.polygonOffsetLine ? "LINE" : "POINT") +
                    "), glPolygonOffset(" + num(st.polygonOffsetFactor) + ", " + num(st.polygonOffsetUnits) + ")",
                "depthBiasEnable in the pipeline and vkCmdSetDepthBias(units, 0, factor) per draw, following llvmpipe (which offsets "
                "every filled triangle once any of the three enables is on)",
                "core/ff/plan.cpp (planDraw), backend_vk/vk_backend.cpp (record)", who);

    // Fixed state
    if (st.cull != core::CullMode::None || st.frontFace == core::FrontFace::CW)
        out.add("Face culling", std::string("glCullFace(") + cullName(st.cull) + "), glFrontFace(" + (st.frontFace == core::FrontFace::CCW ? "GL_CCW" : "GL_CW") + ")",
                std::string("cullMode = ") + vkCullName(st.cull) + ", frontFace = " +
                    (st.frontFace == core::FrontFace::CCW ? "VK_FRONT_FACE_CLOCKWISE" : "VK_FRONT_FACE_COUNTER_CLOCKWISE") +
                    " (the positive viewport height mirrors the winding)",
                "backend_vk/vk_pipeline.cpp", who);
    if (!st.depthTest || st.depthFunc != core::CompareFunc::Less || !st.depthMask)
        out.add("Depth test", std::string(st.depthTest ? "glEnable" : "glDisable") + "(GL_DEPTH_TEST), glDepthFunc(" + core::compareFuncName(st.depthFunc) +
                                  "), glDepthMask(" + (st.depthMask ? "GL_TRUE" : "GL_FALSE") + ")",
                std::string("VkPipelineDepthStencilStateCreateInfo: depthTestEnable ") + (st.depthTest ? "TRUE" : "FALSE") + ", depthCompareOp " +
                    vkCompareName(st.depthTest ? st.depthFunc : core::CompareFunc::Always) + ", depthWriteEnable " +
                    (st.depthTest && st.depthMask ? "TRUE" : "FALSE") + (st.depthTest ? "" : " (GL writes no depth with the test off)"),
                "backend_vk/vk_pipeline.cpp", who);
    if (st.blend)
        out.add("Blending", std::string("glEnable(GL_BLEND), glBlendFunc(GL_") + blendName(st.blendSrc) + ", GL_" + blendName(st.blendDst) + ")",
                std::string("VkPipelineColorBlendAttachmentState: blendEnable, VK_BLEND_FACTOR_") + blendName(st.blendSrc) + " / VK_BLEND_FACTOR_" +
                    blendName(st.blendDst) + " for colour and alpha, VK_BLEND_OP_ADD",
                "backend_vk/vk_pipeline.cpp", who);
    if (st.alphaTest)
        out.add("Alpha test", std::string("glEnable(GL_ALPHA_TEST), glAlphaFunc(") + core::compareFuncName(st.alphaFunc) + ", " + num(st.alphaRef) + ")",
                "Vulkan has no alpha test: ff.frag compares roundEven(clamp(alpha) * 255) with the 8-bit reference (" +
                    std::to_string(core::ffAlphaRef8(st.alphaRef)) + ") as llvmpipe does and discards; the function is specialisation "
                    "constant 31 (kAlphaFunc)",
                "shaders/ff.frag", who);

    // Lighting and colour
    if (fl & core::kFFLighting) {
        std::string key = std::to_string(u.flags.y) + " light(s)";
        key += (fl & core::kFFEyeSpace) ? ", eye space" : ", object space (directional lights, no local viewer, a length-preserving modelview: Mesa lights in object space)";
        if (fl & core::kFFNormalize) key += ", GL_NORMALIZE";
        if ((fl & core::kFFRescale) && u.params.z != 1.0f) key += ", normals scaled by " + num(u.params.z);
        if (fl & core::kFFShininessZero) key += ", shininess 0";
        out.add("Per-vertex lighting", "glEnable(GL_LIGHTING), glMaterialfv: ambient " + vec(d.front.ambient) + ", diffuse " + vec(d.front.diffuse) + ", specular " +
                                           vec(d.front.specular) + ", emission " + vec(d.front.emission) + ", shininess " + num(d.front.shininess),
                "ff.vert replays Mesa's fixed-function vertex program (ffvertex_prog.c) instruction by instruction, `precise`, no FMA; "
                "the state key is specialisation constants: " + key,
                "shaders/ff.vert, core/ff/lighting.cpp, docs/design-notes.md", who);
        if (st.normalize || st.rescaleNormal)
            out.add("Normals", st.normalize ? "glEnable(GL_NORMALIZE)" : "glEnable(GL_RESCALE_NORMAL)",
                    st.normalize ? "specialisation constant 15 (kNorm): n * inversesqrt(dp3(n, n)) in ff.vert"
                                 : "specialisation constant 16 (kResc): n * u.params.z (Mesa's normal scale) in ff.vert",
                    "shaders/ff.vert", who);
    } else {
        out.add("Unlit colour", m.colors.empty() ? "glDisable(GL_LIGHTING), glColor4f" + vec(st.color) : "glDisable(GL_LIGHTING), per-vertex glColor4f",
                m.colors.empty() ? "the current colour is a uniform, as in Mesa's fragment program, not an interpolated varying "
                                   "(spec constant 30 kCurrentColor): ff.vert hands it to ff.frag as one flat input (ff_frag_current); "
                                   "the passes drawn through the geometry stage or the wide-points viewport read it from the fragment stage's own uniform block (set 2)"
                                 : "ff.vert passes the vertex colour (spec constant 18 kVertColor), clamped to [0, 1]",
                "shaders/ff.vert, shaders/ff.frag", who);
    }

    // Texture
    if (d.texture) {
        const core::Texture& t = *d.texture;
        out.add("Texture", "glTexImage2D(" + std::to_string(t.width) + "x" + std::to_string(t.height) + " GL_RGBA8), min " + filterName(t.minFilter, false) +
                               ", mag " + filterName(t.magFilter, false) + ", wrap " + wrapName(t.wrapS, false) + " / " + wrapName(t.wrapT, false),
                std::string("a VkImage R8G8B8A8_UNORM filled through a staging buffer, a VkSampler (") + filterName(t.minFilter, true) + " / " +
                    filterName(t.magFilter, true) + ", " + wrapName(t.wrapS, true) + " / " + wrapName(t.wrapT, true) +
                    ", maxLod = VK_LOD_CLAMP_NONE as GL's GL_TEXTURE_MAX_LOD 1000) in descriptor set 1; the FF_TEXTURED variant",
                "backend_vk/vk_backend.cpp (textureSet), shaders/ff.frag", who);
        out.add("Texture environment", std::string("glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, ") + texEnvName(d.texEnv) + ")",
                std::string("ff.frag, specialisation constant 32 (kTexEnv = ") + std::to_string(int(d.texEnv)) + "): " +
                    (d.texEnv == core::TexEnv::Modulate ? "texel * colour"
                     : d.texEnv == core::TexEnv::Replace ? "the texel"
                                                         : "rgb = texel.rgb * texel.a + colour.rgb * (1 - texel.a), alpha = colour.a"),
                "shaders/ff.frag", who);
    }

    out.add("Pipeline per state", "the state calls above, set one by one on GL's state machine",
            "one VkPipeline per distinct state key (topology, cull, depth, blend, polygon mode, line width, depth bias, interface variant, "
            "specialisation constants), created lazily and cached, as Mesa compiles one program per fixed-function key",
            "core/ff/plan.cpp (keyFor), backend_vk/vk_pipeline.cpp, docs/design-notes.md", who);
}

// --- listing calls ----------------------------------------------------------------------------

// The calls in order; runs of more than four calls with the same name keep their first two and
// their last, with a line saying how many were left out. Driver-received calls (depth 1) are
// indented under their parent.
std::vector<std::string> shortened(const core::Trace& t, std::size_t& total) {
    std::vector<std::string> out;
    total = t.calls.size();
    std::size_t i = 0;
    while (i < t.calls.size()) {
        std::size_t j = i;
        while (j < t.calls.size() && t.calls[j].name == t.calls[i].name && t.calls[j].depth == t.calls[i].depth) j++;
        auto line = [&](std::size_t k) {
            const core::TraceCall& c = t.calls[k];
            std::string s = std::string(c.depth > 0 ? "    -> " : "") + c.text;
            if (!c.result.empty()) s += " = " + c.result;
            if (c.redundant) s += "   [redundant]";
            return s;
        };
        if (j - i > 4) {
            out.push_back(line(i));
            out.push_back(line(i + 1));
            out.push_back(std::string(t.calls[i].depth > 0 ? "    " : "") + "... " + std::to_string(j - i - 3) + " more " + t.calls[i].name);
            out.push_back(line(j - 1));
        } else {
            for (std::size_t k = i; k < j; k++) out.push_back(line(k));
        }
        i = j;
    }
    return out;
}

// --- agreement --------------------------------------------------------------------------------

struct Agreement {
    core::Tolerance tol;
    std::string tolSource = "the case";
    std::string knownFailure;
    core::Comparison cmp;
    std::vector<std::string> worst;   // lines about the worst pixel / depth
    std::vector<std::string> probes;  // one line per probe
    bool probesPass = true;
};

std::string rgba(const std::uint8_t* p) { char b[48]; std::snprintf(b, sizeof b, "(%d, %d, %d, %d)", p[0], p[1], p[2], p[3]); return b; }

Agreement measure(const core::io::Case& c, const std::vector<core::io::Expectation>& ex, const std::string& driver, const core::Image& gl, const core::Image& vk) {
    Agreement a;
    a.tol = c.tolerance;
    for (const auto& e : ex)
        if (e.caseName == c.name && (e.driver == "*" || e.driver == driver)) {
            if (e.knownFailure) { a.knownFailure = e.why + " (measured: " + e.measured + ")"; continue; }
            a.tol = e.tolerance;
            a.tolSource = "expectations.json: " + e.why;
        }
    a.cmp = core::compare(gl, vk, a.tol);
    const core::Comparison& m = a.cmp;
    if (m.worstX >= 0)
        a.worst.push_back("worst pixel (" + std::to_string(m.worstX) + ", " + std::to_string(m.worstY) + ") from the top: GL " + rgba(gl.pixel(m.worstX, m.worstY)) +
                          ", VK " + rgba(vk.pixel(m.worstX, m.worstY)) + ", " + std::to_string(m.worstDiff) + " LSB");
    else
        a.worst.push_back("worst pixel: none (every colour channel of every pixel is equal)");
    if (m.worstDepthX >= 0) {
        char b[200];
        std::snprintf(b, sizeof b, "worst depth (%d, %d) from the top: GL %.9g, VK %.9g", m.worstDepthX, m.worstDepthY, double(gl.depthAt(m.worstDepthX, m.worstDepthY)),
                      double(vk.depthAt(m.worstDepthX, m.worstDepthY)));
        a.worst.push_back(b);
    }
    for (const auto& p : c.pixelProbes) {
        std::string line = "pixel (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") expected (" + std::to_string(p.rgba[0]) + ", " +
                           std::to_string(p.rgba[1]) + ", " + std::to_string(p.rgba[2]) + ", " + std::to_string(p.rgba[3]) + ") +-" + std::to_string(p.tolerance);
        for (const core::Image* im : {&gl, &vk}) {
            const bool inside = p.x >= 0 && p.y >= 0 && p.x < im->width && p.y < im->height;
            bool ok = inside;
            if (inside)
                for (int ch = 0; ch < 4; ch++) ok = ok && std::abs(int(im->pixel(p.x, p.y)[ch]) - p.rgba[ch]) <= p.tolerance;
            line += std::string(im == &gl ? ": GL " : ", VK ") + (inside ? rgba(im->pixel(p.x, p.y)) : std::string("outside")) + (ok ? " ok" : " FAIL");
            a.probesPass = a.probesPass && ok;
        }
        a.probes.push_back(line);
    }
    for (const auto& p : c.depthProbes) {
        char b[200];
        const bool in = p.x >= 0 && p.y >= 0 && p.x < gl.width && p.y < gl.height && p.x < vk.width && p.y < vk.height;
        const float g = in ? gl.depthAt(p.x, p.y) : -1.0f, v = in ? vk.depthAt(p.x, p.y) : -1.0f;
        const bool okG = in && std::fabs(g - p.value) <= p.tolerance, okV = in && std::fabs(v - p.value) <= p.tolerance;
        std::snprintf(b, sizeof b, "depth (%d, %d) expected %.9g +-%g: GL %.9g%s, VK %.9g%s", p.x, p.y, double(p.value), double(p.tolerance), double(g),
                      okG ? " ok" : " FAIL", double(v), okV ? " ok" : " FAIL");
        a.probes.push_back(b);
        a.probesPass = a.probesPass && okG && okV;
    }
    return a;
}

// --- output -----------------------------------------------------------------------------------

struct Report {
    const core::io::Case* c = nullptr;
    std::vector<SectionUse> sections;
    bool sectionKnown = true;
    std::string glDevice, vkDevice;
    std::vector<std::string> glCalls, vkCalls;
    std::size_t glTotal = 0, vkTotal = 0;
    Features features;
    Agreement agreement;
};

std::string textReport(const Report& r) {
    std::ostringstream o;
    const core::io::Case& c = *r.c;
    o << "case     " << c.name << "  (" << c.file << ")\n";
    if (!c.description.empty()) o << "         " << c.description << "\n";
    o << "\n== The manual (SEED.md) ==\n";
    for (std::size_t i = 0; i < r.sections.size(); i++) {
        const SectionUse& s = r.sections[i];
        o << (i == 0 && r.sectionKnown ? "section  " : "also     ") << "§" << s.number << " " << sectionTitle(s.number) << " — " << s.why << "\n";
    }
    if (!r.sectionKnown) o << "         (the case's section '" << c.section << "' is not one of the manual's; the sections above come from its content)\n";
    o << "\n== GL calls (backend_gl, " << r.glDevice << "): " << r.glTotal << " calls ==\n";
    for (const std::string& l : r.glCalls) o << "  " << l << "\n";
    o << "\n== What Vulkan does instead (backend_vk) ==\n";
    for (const Feature& f : r.features.list()) {
        o << "* " << f.title;
        if (!f.draws.empty()) {
            o << "  [";
            for (std::size_t i = 0; i < f.draws.size(); i++) o << (i ? ", " : "") << f.draws[i];
            o << "]";
        }
        o << "\n    GL:     " << f.gl << "\n    Vulkan: " << f.vk << "\n    code:   " << f.where << "\n";
    }
    o << "\n== Vulkan calls (backend_vk, " << r.vkDevice << "): " << r.vkTotal << " calls ==\n";
    for (const std::string& l : r.vkCalls) o << "  " << l << "\n";
    const Agreement& a = r.agreement;
    const core::Comparison& m = a.cmp;
    o << "\n== Measured agreement ==\n";
    o << "tolerance " << a.tol.describe() << " (from " << a.tolSource << ")\n";
    o << "colour   " << (m.colorPass ? "pass" : "FAIL") << ": " << m.colorPixelsDiffering << " pixel(s) differ, " << m.colorPixelsFailing
      << " beyond tolerance, max diff R " << m.maxChannelDiff[0] << " G " << m.maxChannelDiff[1] << " B " << m.maxChannelDiff[2] << " A " << m.maxChannelDiff[3] << " LSB\n";
    o << "depth    " << (m.depthPass ? "pass" : "FAIL") << ": " << m.depthPixelsDiffering << " sample(s) differ, " << m.depthPixelsFailing
      << " beyond tolerance, max diff " << fmt("%.3g", m.maxDepthDiff) << "\n";
    for (const std::string& w : a.worst) o << "         " << w << "\n";
    for (const std::string& p : a.probes) o << "probe    " << p << "\n";
    if (!a.knownFailure.empty()) o << "known    expectations.json lists a known failure: " << a.knownFailure << "\n";
    o << "result   " << (m.pass() && a.probesPass ? "pass" : !a.knownFailure.empty() ? "known failure" : "FAIL") << "\n";
    return o.str();
}

std::string mdEscape(const std::string& s) {
    std::string o;
    for (char ch : s) { if (ch == '|') o += "\\|"; else o += ch; }
    return o;
}

std::string mdReport(const Report& r) {
    std::ostringstream o;
    const core::io::Case& c = *r.c;
    o << "# `" << c.name << "`\n\n`" << c.file << "`";
    if (!c.description.empty()) o << ": " << c.description;
    o << "\n\n## The manual (SEED.md)\n\n";
    for (std::size_t i = 0; i < r.sections.size(); i++) {
        const SectionUse& s = r.sections[i];
        o << "- " << (i == 0 && r.sectionKnown ? "**" : "") << "§" << s.number << " " << sectionTitle(s.number) << (i == 0 && r.sectionKnown ? "**" : "")
          << " — " << s.why << "\n";
    }
    o << "\n## GL calls\n\nbackend_gl on " << r.glDevice << ", " << r.glTotal << " calls:\n\n```\n";
    for (const std::string& l : r.glCalls) o << l << "\n";
    o << "```\n\n## What Vulkan does instead\n\n| feature | GL | Vulkan (backend_vk) | code |\n| --- | --- | --- | --- |\n";
    for (const Feature& f : r.features.list()) {
        std::string t = f.title;
        if (!f.draws.empty()) {
            t += " (";
            for (std::size_t i = 0; i < f.draws.size(); i++) t += (i ? ", " : "") + f.draws[i];
            t += ")";
        }
        o << "| " << mdEscape(t) << " | " << mdEscape(f.gl) << " | " << mdEscape(f.vk) << " | " << mdEscape(f.where) << " |\n";
    }
    o << "\nbackend_vk on " << r.vkDevice << ", " << r.vkTotal << " calls recorded:\n\n```\n";
    for (const std::string& l : r.vkCalls) o << l << "\n";
    const Agreement& a = r.agreement;
    const core::Comparison& m = a.cmp;
    o << "```\n\n## Measured agreement\n\n";
    o << "- tolerance: " << a.tol.describe() << " (from " << mdEscape(a.tolSource) << ")\n";
    o << "- colour: **" << (m.colorPass ? "pass" : "fail") << "**, " << m.colorPixelsDiffering << " pixel(s) differ, " << m.colorPixelsFailing
      << " beyond tolerance, max diff R " << m.maxChannelDiff[0] << " G " << m.maxChannelDiff[1] << " B " << m.maxChannelDiff[2] << " A " << m.maxChannelDiff[3] << " LSB\n";
    o << "- depth: **" << (m.depthPass ? "pass" : "fail") << "**, " << m.depthPixelsDiffering << " sample(s) differ, " << m.depthPixelsFailing
      << " beyond tolerance, max diff " << fmt("%.3g", m.maxDepthDiff) << "\n";
    for (const std::string& w : a.worst) o << "- " << w << "\n";
    for (const std::string& p : a.probes) o << "- probe: " << p << "\n";
    if (!a.knownFailure.empty()) o << "- known failure (expectations.json): " << mdEscape(a.knownFailure) << "\n";
    o << "- result: **" << (m.pass() && a.probesPass ? "pass" : !a.knownFailure.empty() ? "known failure" : "fail") << "**\n";
    return o.str();
}

// CASE as given, with ".json" added, or as a case name under the source tree's tests/cases.
std::string resolveCase(const std::string& arg) {
    std::error_code ec;
    if (std::filesystem::exists(arg, ec)) return arg;
    if (std::filesystem::path(arg).extension() != ".json") {
        if (std::filesystem::is_regular_file(arg + ".json", ec)) return arg + ".json";
        const std::string dir = LOCKSTEP_SOURCE_DIR;
        if (!dir.empty() && std::filesystem::is_regular_file(dir + "/tests/cases/" + arg + ".json", ec)) return dir + "/tests/cases/" + arg + ".json";
    }
    return arg;
}

int run(const ExplainArgs& args) {
    if (args.format != "text" && args.format != "md") return fail(kBadInput, "--format '" + args.format + "': expected text or md");
    backend_gl::GlDriver driver;
    if (!backend_gl::parseGlDriver(args.glDriver, driver))
        return fail(kBadInput, "--gl-driver '" + args.glDriver + "': expected osmesa, softpipe, egl or zink");
    const std::string file = resolveCase(args.file);
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        return fail(kBadInput, args.file + ": no such case file (give a path, or a case name such as lighting/two_side_on)");
    if (std::filesystem::is_directory(file, ec)) return fail(kBadInput, file + ": is a folder; explain takes one case file");
    core::io::Case c;
    if (core::Status s = core::io::loadCase(file, c); !s) return fail(kBadInput, s.message());

    std::string exFile = args.expectations;
    if (exFile.empty()) {
        const std::filesystem::path dir = std::filesystem::path(file).parent_path();
        for (const std::filesystem::path& p : {dir / "expectations.json", dir.parent_path() / "expectations.json"})
            if (std::filesystem::is_regular_file(p, ec)) { exFile = p.string(); break; }
    }
    std::vector<core::io::Expectation> ex;
    if (!exFile.empty()) {
        core::Status s;
        try { s = core::io::loadExpectations(exFile, ex); } catch (const std::exception& e) { s = core::Status::error(exFile + ": " + e.what()); }
        if (!s) return fail(kBadInput, "expectations: " + s.message());
    }

    Report r;
    r.c = &c;
    r.sections = manualSections(c, r.sectionKnown);

    core::Image gl, vk;
    core::Trace glTrace, vkTrace;
    core::ff::DeviceLimits limits;  // the Vulkan device's, which backend_vk plans with
    std::size_t submissions = 0;
    std::uint64_t splitAt = backend_vk::kSplitIndices;
    {
        std::unique_ptr<backend_gl::GlBackend> b;
        core::Status s = backend_gl::createGlBackend(driver, b);
        if (s) b->setTrace(&glTrace);
        if (s) s = b->render(c.frame, gl);
        if (!s) return fail(kFailure, "GL backend: " + s.message());
        b->setTrace(nullptr);
        const auto d = b->device();
        r.glDevice = d.driver + " | " + d.renderer;
    }
    {
        std::unique_ptr<backend_vk::VkBackend> b;
        core::Status s = backend_vk::createVkBackend(backend_vk::VkOptions{}, b);
        if (s) b->setTrace(&vkTrace);
        if (s) s = b->render(c.frame, vk);
        if (!s) return fail(kFailure, "Vulkan backend: " + s.message());
        b->setTrace(nullptr);
        const auto d = b->device();
        r.vkDevice = d.driver + " | " + d.renderer;
        limits = b->limits();
        submissions = b->lastSubmissionCount();
        splitAt = b->splitIndices();
    }
    r.glCalls = shortened(glTrace, r.glTotal);
    r.vkCalls = shortened(vkTrace, r.vkTotal);
    frameFeatures(c.frame, submissions, splitAt, r.features);
    for (const core::Draw& d : c.frame.draws) drawFeatures(c.frame, d, limits, r.features);
    r.agreement = measure(c, ex, args.glDriver, gl, vk);

    const std::string out = args.format == "md" ? mdReport(r) : textReport(r);
    std::fwrite(out.data(), 1, out.size(), stdout);
    const bool pass = r.agreement.cmp.pass() && r.agreement.probesPass;
    if (!pass && !r.agreement.knownFailure.empty()) return kOk;
    return pass ? kOk : kMismatch;
}

}  // namespace

void addExplain(CLI::App& app, int& result) {
    auto args = std::make_shared<ExplainArgs>();
    CLI::App* cmd = app.add_subcommand("explain",
                                       "What a conformance case teaches: its manual section, its GL calls, what Vulkan does instead, "
                                       "and how well the two agree");
    cmd->add_option("CASE", args->file, "a case file (tests/cases/SECTION/NAME.json) or a case name such as lighting/two_side_on")->required();
    cmd->add_option("--gl-driver", args->glDriver, "osmesa (llvmpipe), softpipe, egl (llvmpipe) or zink")->capture_default_str();
    cmd->add_option("--format", args->format, "text or md (Markdown)")->capture_default_str();
    cmd->add_option("--expectations", args->expectations, "tolerance overrides and known failures (default: expectations.json beside the cases)");
    cmd->callback([args, &result] { result = run(*args); });
}

}  // namespace lockstep::app
