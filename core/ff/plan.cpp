// core/ff/plan.cpp — see plan.h. The rules were measured on llvmpipe and read from Mesa 22.3's
// source (draw module, llvmpipe setup, st/mesa); each names where it comes from.
#include "core/ff/plan.h"

#include <algorithm>
#include <cmath>

namespace lockstep::core::ff {

const std::array<std::uint32_t, kSpecCount> kSpecIds = {
    FF_SPEC_POSITION_FORM, FF_SPEC_LIT, FF_SPEC_NUM_LIGHTS,
    FF_SPEC_KIND0 + 0, FF_SPEC_KIND0 + 1, FF_SPEC_KIND0 + 2, FF_SPEC_KIND0 + 3,
    FF_SPEC_KIND0 + 4, FF_SPEC_KIND0 + 5, FF_SPEC_KIND0 + 6, FF_SPEC_KIND0 + 7,
    FF_SPEC_EYE, FF_SPEC_TWO_SIDE, FF_SPEC_LOCAL_VIEWER, FF_SPEC_NORMALIZE, FF_SPEC_RESCALE,
    FF_SPEC_SHININESS_ZERO, FF_SPEC_VERTEX_COLOR, FF_SPEC_TEX_MATRIX, FF_SPEC_POINT_SIZE, FF_SPEC_POLYGON_POINTS,
    FF_SPEC_CURRENT_COLOR, FF_SPEC_ALPHA_FUNC, FF_SPEC_TEX_ENV, FF_SPEC_EDGE_PASS, FF_SPEC_FRONT_ONLY,
};
static_assert(kSpecCount == 26 && kSpecEye == 11 && kSpecVertexCount == 21, "kSpecIds lists every slot in order");

std::string drawLabel(std::size_t index, const Draw& d) { return "draw " + std::to_string(index) + " '" + d.name + "'"; }

Status checkMesh(const Mesh& m) {
    const std::size_t n = m.positions.size();
    auto sized = [&](std::size_t k, const char* what) -> Status {
        if (k != 0 && k != n)
            return Status::error("mesh '" + m.name + "' has " + std::to_string(k) + " " + what + " for " + std::to_string(n) + " positions");
        return {};
    };
    LOCKSTEP_TRY(sized(m.normals.size(), "normals"));
    LOCKSTEP_TRY(sized(m.colors.size(), "colours"));
    LOCKSTEP_TRY(sized(m.texcoords.size(), "texcoords"));
    for (std::size_t k = 0; k < m.indices.size(); ++k)
        if (m.indices[k] >= n)
            return Status::error("mesh '" + m.name + "' index " + std::to_string(k) + " = " + std::to_string(m.indices[k]) +
                                 " is out of range (" + std::to_string(n) + " positions)");
    if (m.vertexCount() > std::size_t(0x7fffffff)) return Status::error("mesh '" + m.name + "' is too large for GLsizei");
    return {};
}

Status checkTexture(const Texture& t) {
    if (t.width <= 0 || t.height <= 0)
        return Status::error("texture '" + t.name + "' is " + std::to_string(t.width) + "x" + std::to_string(t.height));
    if (t.rgba.size() != std::size_t(t.width) * std::size_t(t.height) * 4)
        return Status::error("texture '" + t.name + "' has " + std::to_string(t.rgba.size()) + " bytes for " + std::to_string(t.width) +
                             "x" + std::to_string(t.height) + " RGBA8 texels");
    return {};
}

Status checkFrame(const Frame& frame, const DeviceLimits& lim) {
    for (std::size_t i = 0; i < frame.draws.size(); ++i) {
        const Draw& d = frame.draws[i];
        const RenderState& s = d.state;
        auto label = [&] { return drawLabel(i, d); };  // built only for a message (checked every frame)
        if (!d.mesh) return Status::error(label() + " has no mesh");
        if (!(s.pointSize >= 1.0f) || float(ffLegacyPointSize(s.pointSize)) > lim.maxPointSize)
            return Status::error(label() + ": point size " + std::to_string(s.pointSize) + " outside 1.." + std::to_string(lim.maxPointSize) +
                                 " (pointSizeRange)");
        if (!(s.lineWidth >= lim.minLineWidth && s.lineWidth <= lim.maxLineWidth))
            return Status::error(label() + ": line width " + std::to_string(s.lineWidth) + " outside " + std::to_string(lim.minLineWidth) + ".." +
                                 std::to_string(lim.maxLineWidth) + " (lineWidthRange)");
        if (d.texture)
            if (Status st = checkTexture(*d.texture); !st) return Status::error(label() + ": " + st.message());
    }
    return {};
}

namespace {

bool isLineMode(Prim m) { return m == Prim::Lines || m == Prim::LineStrip || m == Prim::LineLoop; }

// The draw module's clip mask (no guard band): x > w, x + w < 0, the same for y and z.
bool outsideClipVolume(const glm::vec4& t) {
    return t.x > t.w || t.x + t.w < 0.0f || t.y > t.w || t.y + t.w < 0.0f || t.z > t.w || t.z + t.w < 0.0f;
}

bool anyOutsideClipVolume(const Mesh& mesh, const FFUniforms& u) {
    for (std::size_t k = 0; k < mesh.vertexCount(); k++)
        if (outsideClipVolume(clipPosition(u, mesh.positions[mesh.indices.empty() ? k : mesh.indices[k]]))) return true;
    return false;
}

// The specialisation constants for one draw, read off the same FFUniforms the shaders get, so the
// key and the constants cannot disagree. State the shaders do not use is zeroed (fewer pipelines).
FFKey keyFor(const FFUniforms& u, const Draw& d, int positionForm, bool textureMatrix, int pointSize, bool polygonPoints) {
    FFKey k{};
    const int fl = u.flags.x;
    const bool lit = (fl & kFFLighting) != 0;
    k[kSpecPositionForm] = positionForm;
    k[kSpecLit] = lit;
    if (lit) {
        k[kSpecNumLights] = u.flags.y;
        for (int i = 0; i < u.flags.y && i < kFFMaxLights; ++i) k[kSpecKind0 + i] = u.lights[i].kind.x;
        k[kSpecEye] = (fl & kFFEyeSpace) != 0;
        k[kSpecTwoSide] = (fl & kFFTwoSide) != 0;
        k[kSpecLocalViewer] = (fl & kFFLocalViewer) != 0;
        k[kSpecNormalize] = (fl & kFFNormalize) != 0;
        k[kSpecRescale] = (fl & kFFRescale) != 0;
        k[kSpecShininessZero] = (fl & kFFShininessZero) != 0;
    } else {
        k[kSpecVertexColor] = (fl & kFFVertexColor) != 0;
        k[kSpecCurrentColor] = !k[kSpecVertexColor];
    }
    k[kSpecTexMatrix] = d.texture != nullptr && textureMatrix;
    k[kSpecPointSize] = pointSize;
    k[kSpecPolygonPoints] = pointSize > 0 && polygonPoints;
    k[kSpecAlphaFunc] = d.state.alphaTest ? int(d.state.alphaFunc) : -1;
    k[kSpecTexEnv] = d.texture ? int(d.texEnv) : 0;
    return k;
}

// The interface variant: flat colours, a back colour (two-sided lighting), a texture coordinate.
unsigned variantFor(const FFUniforms& u, const Draw& d) {
    unsigned v = 0;
    if (d.state.shadeModel == ShadeModel::Flat) v |= FF_VARIANT_FLAT;
    if ((u.flags.x & kFFLighting) && (u.flags.x & kFFTwoSide)) v |= FF_VARIANT_TWO_SIDE;
    if (d.texture) v |= FF_VARIANT_TEXTURED;
    return v;
}

// Wide GL points and lines reach past a viewport smaller than the target (GL's viewport does not
// scissor; a point is clipped by its centre only, a wide line as a segment). lavapipe cuts every
// primitive at the Vulkan viewport (llvmpipe's setup clips to it whenever point_size_per_vertex is
// set, as lavapipe always sets it), so such draws get a wider viewport and ff.vert places the
// point square or line through it (rasterViewport). A line that GL clips gets clip distances at
// GL's view volume (lavapipe would clip it against its guard band: other endpoints, other pixels).
void planViewport(const Frame& frame, const Draw& d, const DeviceLimits& lim, bool polygonLines, DrawPlan& p) {
    const Viewport v = frame.effectiveViewport();
    const RenderState& st = d.state;
    const Prim mode = d.mesh->mode;
    const bool covers = v.x <= 0 && v.y <= 0 && v.x + v.width >= frame.width && v.y + v.height >= frame.height;
    const bool wideLines = isLineMode(mode) && st.lineWidth > 1.0f;
    // A line GL clips at a viewport edge that is not the target's may light the pixel just past
    // it (its last pixel by the diamond rule), which lavapipe's viewport would cut: the same wider
    // viewport, however thin the line.
    const bool clippedLines = isLineMode(mode) && anyOutsideClipVolume(*d.mesh, p.uniforms);
    // Wide glPolygonMode(GL_LINE) edges reach past the viewport too. Only where no vertex needs
    // clipping: Mesa's clipper draws an edge along a user clip plane where it cuts a polygon, and
    // none along the view volume, so the clip distances would add edges GL does not draw; with
    // every vertex inside they clip nothing.
    const bool wideEdges = polygonLines && st.lineWidth > 1.0f && !anyOutsideClipVolume(*d.mesh, p.uniforms);
    if ((wideLines || clippedLines || wideEdges) && !covers) {
        // 2^k times GL's viewport around the same centre (k >= 1 per axis, the least that covers
        // the target): scaling clip x, y by 2^-k is exact, so are the window coordinates.
        const float hw = float(v.width) * 0.5f, hh = float(v.height) * 0.5f;
        const float cx = float(v.x) + hw, cy = float(v.y) + hh;
        float sx = 2.0f, sy = 2.0f;
        while (sx < 65536.0f && (cx - sx * hw > 0.0f || cx + sx * hw < float(frame.width))) sx *= 2.0f;
        while (sy < 65536.0f && (cy - sy * hh > 0.0f || cy + sy * hh < float(frame.height))) sy *= 2.0f;
        const float w[4] = {cx - sx * hw, cy - sy * hh, 2.0f * sx * hw, 2.0f * sy * hh};
        if (w[2] <= lim.maxViewport[0] && w[3] <= lim.maxViewport[1] && w[0] >= lim.viewportBounds[0] && w[1] >= lim.viewportBounds[0] &&
            w[0] + w[2] <= lim.viewportBounds[1] && w[1] + w[3] <= lim.viewportBounds[1]) {
            std::copy(w, w + 4, p.viewport);
            p.uniforms.rasterViewport = glm::vec4(cx, cy, sx * hw, sy * hh);
            p.wideViewport = p.clipViewport = true;
        }
    } else if (mode == Prim::Points && ffLegacyPointSize(st.pointSize) > 1 && !covers) {
        const int x0 = std::min(v.x, 0), y0 = std::min(v.y, 0);
        const int x1 = std::max(v.x + v.width, frame.width), y1 = std::max(v.y + v.height, frame.height);
        p.viewport[0] = float(x0); p.viewport[1] = float(y0); p.viewport[2] = float(x1 - x0); p.viewport[3] = float(y1 - y0);
        const float hw = float(x1 - x0) * 0.5f, hh = float(y1 - y0) * 0.5f;
        p.uniforms.rasterViewport = glm::vec4(float(x0) + hw, float(y0) + hh, hw, hh);
        p.wideViewport = true;
    }
    if (clippedLines) p.clipViewport = true;
    p.viewport[4] = float(frame.depthNear);
    p.viewport[5] = float(frame.depthFar);
}

// The half size S of the Vulkan viewport [-S, S]^2 that RasterPass::clipLines draws under: a power
// of two, so that x / S and back are exact, covering the target and GL's viewport (where the
// clipped edges are) with a margin wider than a line; 0 where the device's viewport cannot.
float clipLinesScale(const Frame& frame, const DeviceLimits& lim, float lineWidth) {
    const Viewport v = frame.effectiveViewport();
    const double reach = std::max({double(frame.width), double(frame.height), std::abs(double(v.x)), std::abs(double(v.x) + v.width),
                                   std::abs(double(v.y)), std::abs(double(v.y) + v.height)}) + double(lineWidth) + 8.0;
    double s = 1.0;
    while (s < reach) s *= 2.0;
    if (2.0 * s > double(lim.maxViewport[0]) || 2.0 * s > double(lim.maxViewport[1]) || -s < double(lim.viewportBounds[0]) || s > double(lim.viewportBounds[1]))
        return 0.0f;
    return float(s);
}

// Which face the first triangle of `list` (GL's decomposition, in order) that reaches Mesa's offset
// stage has. The draw module runs clip -> cull -> offset: a triangle wholly outside the view
// volume, or clipped to nothing, never arrives. (Culling never decides: st/mesa gives a culled
// face the other face's mode, so a draw whose faces differ in mode culls neither.) offset_first_tri
// gives a zero-area triangle the mode of mode[det >= 0]: the front face for glFrontFace(GL_CCW),
// the back face for GL_CW (st/mesa's flipped front_ccw, as for zeroAreaTriangles). A clipped
// triangle's pieces keep its orientation, so its facing is read off the clipped polygon
// (Sutherland-Hodgman in double at the view volume).
enum class Face { None, Front, Back };
Face firstFaceAtOffsetStage(const Mesh& mesh, const std::vector<std::uint32_t>& list, const FFUniforms& u, FrontFace frontFace) {
    const Face zeroFace = frontFace == FrontFace::CW ? Face::Back : Face::Front;
    std::vector<glm::dvec4> poly, next;
    for (std::size_t t = 0; t + 3 <= list.size(); t += 3) {
        const glm::vec4 &a = mesh.positions[list[t]], &b = mesh.positions[list[t + 1]], &c = mesh.positions[list[t + 2]];
        poly.assign({glm::dvec4(clipPosition(u, a)), glm::dvec4(clipPosition(u, b)), glm::dvec4(clipPosition(u, c))});
        bool finite = true;
        for (const glm::dvec4& v : poly) finite = finite && std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
        if (!finite) continue;  // not modelled: Mesa's comparisons with NaN
        for (int plane = 0; plane < 6 && poly.size() >= 3; ++plane) {
            const int axis = plane / 2;
            const double sign = plane % 2 ? -1.0 : 1.0;
            auto dist = [&](const glm::dvec4& v) { return v.w + sign * v[axis]; };
            next.clear();
            for (std::size_t k = 0; k < poly.size(); ++k) {
                const glm::dvec4 &p0 = poly[k], &p1 = poly[(k + 1) % poly.size()];
                const double d0 = dist(p0), d1 = dist(p1);
                if (d0 >= 0.0) next.push_back(p0);
                if ((d0 >= 0.0) != (d1 >= 0.0)) next.push_back(p0 + (p1 - p0) * (d0 / (d0 - d1)));
            }
            poly.swap(next);
        }
        if (poly.size() < 3) continue;  // clipped away
        double area = 0.0;  // twice the signed area in NDC (GL's window orientation: y up)
        const bool sameCorner = a == b || b == c || a == c;
        for (std::size_t k = 1; !sameCorner && k + 1 < poly.size(); ++k) {
            const glm::dvec2 p0 = glm::dvec2(poly[0]) / poly[0].w, p1 = glm::dvec2(poly[k]) / poly[k].w, p2 = glm::dvec2(poly[k + 1]) / poly[k + 1].w;
            area += (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
        }
        if (area == 0.0) return zeroFace;
        return (area > 0.0) == (frontFace == FrontFace::CCW) ? Face::Front : Face::Back;
    }
    return Face::None;
}

}  // namespace

glm::vec4 clipPosition(const FFUniforms& u, const glm::vec4& v) {
    glm::vec4 t = u.mvp[0] * v.x;
    t = v.y * u.mvp[1] + t;
    t = v.z * u.mvp[2] + t;
    t = v.w * u.mvp[3] + t;
    return t;
}

// llvmpipe's draw module (draw_pt_fetch_shade_pipeline_llvm.c) sends a chunk down its pipeline
// path with an unfilled polygon mode, else when the chunk's vertices include one outside the clip
// volume (the vertex shader's clip mask; no guard band). An indexed draw splits quads along v1-v3
// on both paths, but its quad strips, like a plain stream's, come out of the pipeline path in the
// decomposition's triangle order and out of the emit path in the setup's (primitives.cpp), which
// differ where the two triangles of a folded quad overlap. For an indexed chunk the vertices are
// the ones its indices name (vsplit's fetch of a segment; a draw whose index range is no longer
// than its index count may be fetched as that whole range, run_linear_elts, which is not told
// apart here).
std::vector<bool> pipelineChunks(const Mesh& mesh, const FFUniforms& u, bool indexedPath, bool unfilled) {
    const std::size_t n = mesh.vertexCount();
    const bool strip = mesh.mode == Prim::QuadStrip;
    const std::size_t quads = strip ? (n >= 4 ? (n - 2) / 2 : 0) : n / 4;
    const std::size_t perChunk = strip ? kStripQuadsPerChunk : kQuadsPerChunk;
    std::vector<bool> chunks((quads + perChunk - 1) / perChunk, unfilled);
    if (unfilled || (indexedPath && !strip)) return chunks;
    auto outside = [&](std::size_t k) { return outsideClipVolume(clipPosition(u, mesh.positions[mesh.indices.empty() ? k : mesh.indices[k]])); };
    for (std::size_t c = 0; c < chunks.size(); c++) {
        // the chunk's vertices: quads c*perChunk .. ; a strip's chunks share their two edge vertices
        const std::size_t first = strip ? c * perChunk * 2 : c * perChunk * 4;
        const std::size_t last = std::min(n, strip ? first + perChunk * 2 + 2 : first + perChunk * 4);
        for (std::size_t k = first; k < last && !chunks[c]; k++) chunks[c] = outside(k);
    }
    return chunks;
}

std::vector<std::uint8_t> zeroAreaTriangles(const Mesh& mesh, const std::vector<std::uint32_t>& list, const FFUniforms& u) {
    std::vector<std::uint8_t> out;
    auto usable = [&](std::uint32_t k) {
        const glm::vec4 c = clipPosition(u, mesh.positions[k]);
        return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w);
    };
    for (std::size_t t = 0; t + 3 <= list.size(); t += 3) {
        const glm::vec4 &a = mesh.positions[list[t]], &b = mesh.positions[list[t + 1]], &c = mesh.positions[list[t + 2]];
        if (!(a == b || b == c || a == c)) continue;
        if (!usable(list[t]) || !usable(list[t + 1]) || !usable(list[t + 2])) continue;
        if (out.empty()) out.assign(list.size() / 3, 0);
        out[t / 3] = 1;
    }
    return out;
}

DrawPlan planDraw(const Frame& frame, std::size_t index, const DeviceLimits& limits, int positionForm) {
    const Draw& d = frame.draws[index];
    const RenderState& st = d.state;
    DrawPlan p;
    p.draw = index;
    p.uniforms = ffUniforms(frame, d);
    const Prim mode = d.mesh->mode;
    // GL reaches glDrawElements (llvmpipe's indexed split of quads) only for an indexed mesh drawn
    // by glDrawElements, glDrawArrays (which backend_gl turns into glDrawElements for indexed
    // meshes) or buffer objects; immediate mode and glArrayElement go through Mesa's immediate-mode
    // path as a plain vertex stream, and non-indexed meshes use glDrawArrays.
    const bool indexedPath = !d.mesh->indices.empty() && d.submission != Submission::Immediate && d.submission != Submission::ArrayElement;
    const bool points = mode == Prim::Points, lines = isLineMode(mode), polygons = !points && !lines;
    // The modes GL rasterises in: st/mesa gives a culled face the other face's mode
    // (st_atom_rasterizer.c), so a draw with its unfilled face culled is a filled draw for llvmpipe.
    const bool frontCulled = st.cull == CullMode::Front || st.cull == CullMode::FrontAndBack;
    const bool backCulled = st.cull == CullMode::Back || st.cull == CullMode::FrontAndBack;
    PolygonMode front = st.polygonFront, back = st.polygonBack;
    if (frontCulled) front = back;
    if (backCulled) back = front;
    const bool unfilled = polygons && (front != PolygonMode::Fill || back != PolygonMode::Fill);
    // Different front and back modes: GL rasterises the primitives in order, each in its facing's
    // mode; one pipeline has one mode, so each primitive is recorded on its own.
    p.perPrimitive = polygons && front != back;
    planViewport(frame, d, limits, polygons && (front == PolygonMode::Line || back == PolygonMode::Line), p);

    // llvmpipe's glDrawArrays quad split looks at whether the fragment shader has a constant (flat)
    // input, not at glShadeModel: Mesa's fixed-function fragment program reads no colour with
    // GL_REPLACE, nor with lighting off and no colour array (it takes the current colour as a
    // constant), so those flat draws split like smooth ones.
    const bool readsColour = !(d.texture && d.texEnv == TexEnv::Replace) && (st.lighting || !d.mesh->colors.empty());
    p.rules.flat = st.shadeModel == ShadeModel::Flat && readsColour;
    p.rules.indexedPath = indexedPath;
    // glPolygonMode(GL_POINT): Mesa's clip, cull, twoside, offset and unfilled stages replayed in a
    // geometry shader (shaders/ff_clip_points.geom), which needs the triangles in the draw module's
    // order. lavapipe's own point passes miss the points GL draws at vertices made by clipping (it
    // clips against its guard band), compute the offset slope from the positions ff.vert nudged
    // for its point rules, and give zero-area triangles the back mode; the shader does none of
    // that. (It was used only for draws that need clipping while its viewport mapping was not the
    // draw module's fused one: one D24 step at some points.)
    const bool pointMode = polygons && (front == PolygonMode::Point || back == PolygonMode::Point);
    const bool clipPoints = limits.clipPointsShader && pointMode;
    // glPolygonMode(GL_LINE) of a draw that needs clipping under a viewport smaller than the target:
    // GL clips at the view volume, then draws each edge at its width past the viewport's edge (a
    // thin one may light the pixel just past it), which lavapipe cuts at its viewport; and the
    // clip distances of the widened viewport cannot stand in for the view volume (Mesa's clipper
    // draws an edge along a user plane where it cuts a polygon, none along the view volume). So
    // those edges come out of the same geometry shader (RasterPass::clipLines).
    const Viewport gv = frame.effectiveViewport();
    const bool coversTarget = gv.x <= 0 && gv.y <= 0 && gv.x + gv.width >= frame.width && gv.y + gv.height >= frame.height;
    const bool lineMode = polygons && (front == PolygonMode::Line || back == PolygonMode::Line);
    const float linesScale = limits.clipLinesShader && lineMode && !coversTarget && anyOutsideClipVolume(*d.mesh, p.uniforms)
                                 ? clipLinesScale(frame, limits, st.lineWidth) : 0.0f;
    const bool clipLines = linesScale > 0.0f;
    // Zero-area triangles of unfilled draws. Mesa's cull stage computes the determinant of every
    // triangle (draw_pipe_cull.c) and passes one of zero area on unless back faces are culled; the
    // unfilled stage then draws it in mode[det >= 0] = the back mode for gallium's front_ccw, which
    // st/mesa sets for glFrontFace(GL_CW) (its window y points down), else the front mode; and the
    // twoside stage gives it the front colour (det * sign < 0 is false). st/mesa first makes the
    // modes one where a face is culled (st_atom_rasterizer.c). lavapipe sees a pass with one mode:
    // its cull stage culls the triangle in a pass that culls back faces and keeps it in one that
    // culls front faces, and its unfilled stage marks it back-facing (inject_front_face_info:
    // det > 0 is false), so it would get the back mode and the back colour. Only triangles that have
    // zero area whatever the arithmetic are told apart (two corners at one position, see
    // zeroAreaTriangles); a collinear one is left to the arithmetic. With any polygon offset enable
    // on, the draw module's offset stage is in the pipeline of an unfilled draw, and it divides by
    // the zero determinant whether the draw is offset or not (offset_tri with zero units and scale:
    // 0 * inf), so such triangles get a NaN depth, which its SATURATE keeps; lavapipe's offset stage
    // does the same in a pass with depth bias on, so the zero-area pass gets it. The clip-points geometry shader replays the
    // stages itself, so its passes keep these triangles (it draws their points when their mode is
    // GL_POINT) and the zero-area pass is only for the other modes.
    const bool twoSideLit = (p.uniforms.flags.x & kFFLighting) && (p.uniforms.flags.x & kFFTwoSide);
    const bool anyOffset = st.polygonOffsetFill || st.polygonOffsetLine || st.polygonOffsetPoint;
    const PolygonMode zeroMode = st.frontFace == FrontFace::CW ? back : front;
    p.zeroArea = unfilled && (p.perPrimitive || twoSideLit || anyOffset) && !backCulled;
    p.rules.asList = p.perPrimitive || clipPoints || clipLines || p.zeroArea;
    if (mode == Prim::Quads || mode == Prim::QuadStrip) p.rules.pipelineChunks = pipelineChunks(*d.mesh, p.uniforms, indexedPath, unfilled);

    // Polygon offset. A filled draw is offset by llvmpipe's triangle setup, and llvmpipe (Mesa
    // 22.3) offsets every triangle of it once any of the three enables is on: st/mesa hands it
    // offset_units/scale whenever one is, and the setup applies them without looking at offset_tri.
    // An unfilled draw is offset by the draw module's offset stage, per vertex, and that stage
    // decides once per draw (offset_first_tri, reset by the draw_flush that ends each
    // llvmpipe_draw_vbo): by the enable of the mode of the first triangle that reaches it, for
    // every triangle of the draw, filled or not.
    auto enabled = [&](PolygonMode m) {
        return m == PolygonMode::Fill ? st.polygonOffsetFill : m == PolygonMode::Line ? st.polygonOffsetLine : st.polygonOffsetPoint;
    };
    bool offsetDraw = anyOffset;
    if (unfilled) {
        offsetDraw = enabled(front);
        if (enabled(front) != enabled(back)) {
            SplitRules order = p.rules;
            order.asList = true;
            const PrimitiveList list = convertPrimitives(*d.mesh, order);
            offsetDraw = firstFaceAtOffsetStage(*d.mesh, list.indices, p.uniforms, st.frontFace) == Face::Back ? enabled(back) : enabled(front);
        }
    }

    if (!polygons || front == back) {
        p.passes.push_back({polygons ? front : PolygonMode::Fill, st.cull, ""});
    } else {
        if (!frontCulled) p.passes.push_back({front, CullMode::Back, " (front faces)"});
        if (!backCulled) p.passes.push_back({back, CullMode::Front, " (back faces)"});
    }
    if (p.zeroArea && zeroMode != PolygonMode::Fill && !(clipPoints && zeroMode == PolygonMode::Point) && !(clipLines && zeroMode == PolygonMode::Line)) {
        RasterPass z{zeroMode, CullMode::None, " (zero-area triangles)"};
        z.zeroArea = true;
        p.passes.push_back(z);
    }
    // Quads, quad strips and polygons are split into triangles whose diagonals carry GL's edge flags.
    const bool splitPolygons = mode == Prim::Quads || mode == Prim::QuadStrip || mode == Prim::Polygon;
    for (RasterPass& pass : p.passes) {
        const bool pointRaster = points || (polygons && pass.mode == PolygonMode::Point);
        const bool lineRaster = lines || (polygons && pass.mode == PolygonMode::Line);
        // An unfilled draw that is not offset still has the offset stage in its pipeline, with zero
        // units and scale: it leaves a vertex's depth alone (z + 0) except on a zero-area triangle
        // (NaN, above). lavapipe's passes in GL_LINE / GL_POINT mode run the same stage when depth
        // bias is on, so they get it with zero factors; a fill pass has nothing to draw there.
        const bool stageOnly = unfilled && anyOffset && !offsetDraw && (pass.zeroArea || pass.mode != PolygonMode::Fill);
        pass.depthBias = polygons && (offsetDraw || stageOnly);
        pass.biasUnits = offsetDraw ? st.polygonOffsetUnits : 0.0f;
        pass.biasFactor = offsetDraw ? st.polygonOffsetFactor : 0.0f;
        // The filled triangles of an unfilled draw are offset per vertex, by the draw module.
        pass.perVertexOffset = unfilled && pass.mode == PolygonMode::Fill && pass.depthBias && limits.perVertexOffset;
        // GL's edge flags: the diagonals of split quads and polygons are not drawn in GL_LINE and
        // GL_POINT modes (see ff.frag).
        pass.edgeFlags = polygons && pass.mode != PolygonMode::Fill && splitPolygons;
        pass.lineWidth = lineRaster ? st.lineWidth : 1.0f;
        pass.variant = variantFor(p.uniforms, d) | (pass.edgeFlags ? unsigned(FF_VARIANT_EDGE_FLAGS) : 0u);
        pass.key = keyFor(p.uniforms, d, positionForm, !frame.textureMatrix.empty(), pointRaster ? ffLegacyPointSize(st.pointSize) : 0, polygons);
        if (pass.edgeFlags) pass.key[kSpecEdgePass] = pass.mode == PolygonMode::Line ? 1 : 2;
        if (pass.zeroArea && (pass.variant & FF_VARIANT_TWO_SIDE)) pass.key[kSpecFrontOnly] = 1;
        // Offset points: the draw module's offset stage offsets each clipped fan triangle; whether
        // it does is offsetDraw (the first triangle's rule, above).
        if ((clipPoints && pass.mode == PolygonMode::Point) || (clipLines && pass.mode == PolygonMode::Line)) {
            (pass.mode == PolygonMode::Point ? pass.clipPoints : pass.clipLines) = true;
            const int cull = st.cull == CullMode::Front ? 1 : st.cull == CullMode::Back ? 2 : st.cull == CullMode::FrontAndBack ? 3 : 0;
            const int faces = (front == pass.mode ? 1 : 0) | (back == pass.mode ? 2 : 0);
            pass.gsKey = {cull, faces, st.frontFace == FrontFace::CW ? 1 : 0, (p.uniforms.flags.x & kFFLighting) && (p.uniforms.flags.x & kFFTwoSide) ? 1 : 0,
                          pass.depthBias ? 1 : 0, limits.fusedViewport ? 1 : 0};
            if (pass.depthBias) {  // offset_first_tri: units * mrd * 2 in double (D24: mrd = 1 / (2^24 - 1)), then float; or the stage alone
                p.uniforms.viewportDepth.z = float(double(pass.biasUnits) * (1.0 / double((1 << 24) - 1)) * 2.0);
                p.uniforms.viewportDepth.w = pass.biasFactor;
            }
            pass.depthBias = false;  // the geometry shader offsets the points and edges
            pass.perVertexOffset = false;
            pass.cull = CullMode::None;  // the geometry shader culls (a point or line has no facing)
        }
    }
    if (std::any_of(p.passes.begin(), p.passes.end(), [](const RasterPass& r) { return r.geometryStage(); })) {
        // The points are placed through a Vulkan viewport covering the target with a margin
        // wider than a point, at w = 1 and depth range [0, 1] (ff_clip_points.geom); the edges
        // through [-S, S]^2, which the points share when a draw has both.
        const float margin = float(ffLegacyPointSize(st.pointSize)) + 8.0f + 0.002f * float(std::max(frame.width, frame.height));
        const float w[4] = {-margin, -margin, float(frame.width) + 2.0f * margin, float(frame.height) + 2.0f * margin};
        const float wl[4] = {-linesScale, -linesScale, 2.0f * linesScale, 2.0f * linesScale};
        const float* vp = clipLines ? wl : w;  // (a pointer, not a conditional array: see shaders/shaders.cpp)
        std::copy(vp, vp + 4, p.clipPointsViewport);
        p.clipPointsViewport[4] = 0.0f;
        p.clipPointsViewport[5] = 1.0f;
        const float hw = p.clipPointsViewport[2] * 0.5f, hh = p.clipPointsViewport[3] * 0.5f;  // lavapipe's get_viewport_xform
        // not rasterViewport: a line pass of the draw may use that
        p.uniforms.pointsViewport = glm::vec4(hw + p.clipPointsViewport[0], hh + p.clipPointsViewport[1], hw, hh);
    }
    return p;
}

}  // namespace lockstep::core::ff
