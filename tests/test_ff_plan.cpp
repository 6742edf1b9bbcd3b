// core/ff/plan.cpp's polygon offset rules (CPU only): which passes of a draw get depth bias, with
// which factors, as llvmpipe decides it. The cases in tests/cases/polygon render the same rules on
// both backends; these pin the decisions that no single picture shows.
#include <gtest/gtest.h>

#include <memory>

#include "core/ff/plan.h"

using namespace lockstep::core;
using lockstep::core::ff::DeviceLimits;
using lockstep::core::ff::DrawPlan;
using lockstep::core::ff::planDraw;

namespace {

// Triangles given in clip space (identity matrices, w = 1), GL's window orientation.
const glm::vec4 kBack[3] = {{0, 0, 0, 1}, {0, 0.5f, 0, 1}, {0.5f, 0, 0, 1}};      // clockwise
const glm::vec4 kFront[3] = {{0, 0, 0, 1}, {0.5f, 0, 0, 1}, {0, 0.5f, 0, 1}};     // counter-clockwise
const glm::vec4 kOutside[3] = {{2, 2, 0, 1}, {2, 3, 0, 1}, {3, 2, 0, 1}};         // clockwise, past x = w

Frame frameOf(std::vector<glm::vec4> positions, const RenderState& st, std::vector<std::uint32_t> indices = {}) {
    auto m = std::make_shared<Mesh>();
    m->name = "tris";
    m->mode = Prim::Triangles;
    m->positions = std::move(positions);
    m->indices = std::move(indices);
    Frame f;
    f.width = f.height = 64;
    Draw d;
    d.name = "tris";
    d.mesh = m;
    d.state = st;
    d.state.lighting = false;
    f.draws.push_back(d);
    return f;
}

std::vector<glm::vec4> concat(std::initializer_list<const glm::vec4*> tris) {
    std::vector<glm::vec4> out;
    for (const glm::vec4* t : tris) out.insert(out.end(), t, t + 3);
    return out;
}

DeviceLimits limits() {
    DeviceLimits l;
    l.maxPointSize = 64;
    l.maxLineWidth = 64;
    l.perVertexOffset = true;
    l.maxViewport[0] = l.maxViewport[1] = 4096;  // lavapipe's
    l.viewportBounds[0] = -8192;
    l.viewportBounds[1] = 8191;
    return l;
}

RenderState fillFrontPointBack() {
    RenderState st;
    st.polygonFront = PolygonMode::Fill;
    st.polygonBack = PolygonMode::Point;
    st.polygonOffsetFill = true;  // the point enable stays off
    st.polygonOffsetFactor = 1.5f;
    st.polygonOffsetUnits = -200.0f;
    return st;
}

const ff::RasterPass& passOf(const DrawPlan& p, PolygonMode mode) {
    for (const ff::RasterPass& r : p.passes)
        if (r.mode == mode && !r.zeroArea) return r;
    ADD_FAILURE() << "no pass in that mode";
    return p.passes.front();
}

TEST(PlanOffset, FirstTriangleBackFaceInAModeWithoutOffsetLeavesTheWholeDrawUnoffset) {
    const DrawPlan p = planDraw(frameOf(concat({kBack, kFront}), fillFrontPointBack()), 0, limits());
    ASSERT_TRUE(p.perPrimitive);
    const ff::RasterPass& fill = passOf(p, PolygonMode::Fill);
    EXPECT_FALSE(fill.depthBias);  // GL_POLYGON_OFFSET_FILL is on, but the point mode decided
    EXPECT_FALSE(fill.perVertexOffset);
    // The offset stage still runs (zero factors): lavapipe's point pass gets it too.
    const ff::RasterPass& points = passOf(p, PolygonMode::Point);
    EXPECT_TRUE(points.depthBias);
    EXPECT_EQ(points.biasUnits, 0.0f);
    EXPECT_EQ(points.biasFactor, 0.0f);
}

TEST(PlanOffset, FirstTriangleFrontFaceOffsetsEveryPassPerVertex) {
    const DrawPlan p = planDraw(frameOf(concat({kFront, kBack}), fillFrontPointBack()), 0, limits());
    for (const ff::RasterPass& r : p.passes) {
        EXPECT_TRUE(r.depthBias) << r.name;
        EXPECT_EQ(r.biasUnits, -200.0f) << r.name;
        EXPECT_EQ(r.biasFactor, 1.5f) << r.name;
    }
    EXPECT_TRUE(passOf(p, PolygonMode::Fill).perVertexOffset);  // the draw module offsets the filled ones
    EXPECT_FALSE(passOf(p, PolygonMode::Point).perVertexOffset);
}

TEST(PlanOffset, ATriangleClippedAwayNeverReachesTheOffsetStage) {
    const DrawPlan p = planDraw(frameOf(concat({kOutside, kFront, kBack}), fillFrontPointBack()), 0, limits());
    EXPECT_TRUE(passOf(p, PolygonMode::Fill).depthBias);  // the front face is the first to arrive
    EXPECT_EQ(passOf(p, PolygonMode::Point).biasUnits, -200.0f);
}

TEST(PlanOffset, AZeroAreaFirstTriangleTakesTheFrontModeForCcwAndTheBackModeForCw) {
    const glm::vec4 zero[3] = {{0.1f, 0.1f, 0, 1}, {0.1f, 0.1f, 0, 1}, {0.4f, 0.2f, 0, 1}};
    RenderState st = fillFrontPointBack();
    EXPECT_TRUE(passOf(planDraw(frameOf(concat({zero, kBack}), st), 0, limits()), PolygonMode::Fill).depthBias);
    st.frontFace = FrontFace::CW;
    EXPECT_FALSE(passOf(planDraw(frameOf(concat({zero, kBack}), st), 0, limits()), PolygonMode::Fill).depthBias);
}

TEST(PlanOffset, FilledDrawsAreOffsetByAnyEnableInTheTriangleSetup) {
    RenderState st;
    st.polygonOffsetLine = true;
    st.polygonOffsetUnits = 3.0f;
    const DrawPlan p = planDraw(frameOf(concat({kFront}), st), 0, limits());
    ASSERT_EQ(p.passes.size(), 1u);
    EXPECT_TRUE(p.passes[0].depthBias);
    EXPECT_FALSE(p.passes[0].perVertexOffset);
}

TEST(PlanOffset, ACulledUnfilledFaceMakesTheDrawAFilledOne) {
    // st/mesa gives the culled front face the back face's mode: GL_FILL for both, so llvmpipe's
    // triangle setup offsets it by any enable, and quads split as in a filled draw.
    RenderState st;
    st.polygonFront = PolygonMode::Line;
    st.cull = CullMode::Front;
    st.polygonOffsetLine = true;
    st.polygonOffsetUnits = 3.0f;
    const DrawPlan p = planDraw(frameOf(concat({kFront, kBack}), st), 0, limits());
    EXPECT_FALSE(p.perPrimitive);
    ASSERT_EQ(p.passes.size(), 1u);
    EXPECT_EQ(p.passes[0].mode, PolygonMode::Fill);
    EXPECT_TRUE(p.passes[0].depthBias);
    EXPECT_FALSE(p.passes[0].perVertexOffset);
}

TEST(PlanOffset, ZeroAreaTrianglesGetTheOffsetStageInAnUnfilledDrawThatIsNotOffset) {
    RenderState st;
    st.polygonFront = st.polygonBack = PolygonMode::Line;
    st.polygonOffsetFill = true;  // not the line enable: the draw is not offset
    st.polygonOffsetUnits = 3.0f;
    const DrawPlan p = planDraw(frameOf(concat({kFront}), st, {0, 1, 1, 0, 1, 2}), 0, limits());
    ASSERT_TRUE(p.zeroArea);
    bool zeroPass = false;
    for (const ff::RasterPass& r : p.passes) {
        EXPECT_TRUE(r.depthBias) << r.name;  // the stage alone: zero factors
        EXPECT_EQ(r.biasUnits, 0.0f) << r.name;
        zeroPass = zeroPass || r.zeroArea;
    }
    EXPECT_TRUE(zeroPass);
}

TEST(PlanViewport, LinesThatReachPastASubViewportGetTheWiderVulkanViewport) {
    RenderState st;
    Frame f = frameOf(concat({kFront}), st);
    f.viewport = {16, 16, 32, 32};
    auto plan = [&](Prim mode, std::vector<glm::vec4> positions, float width, PolygonMode pm) {
        Frame g = f;
        auto m = std::make_shared<Mesh>(*g.draws[0].mesh);
        m->mode = mode;
        m->positions = std::move(positions);
        g.draws[0].mesh = m;
        g.draws[0].state.lineWidth = width;
        g.draws[0].state.polygonFront = g.draws[0].state.polygonBack = pm;
        return planDraw(g, 0, limits());
    };
    // A thin line that needs clipping: its last pixel may lie past the viewport edge.
    const DrawPlan thin = plan(Prim::Lines, {{0, 0, 0, 1}, {3, 0, 0, 1}}, 1.0f, PolygonMode::Fill);
    EXPECT_TRUE(thin.wideViewport);
    EXPECT_TRUE(thin.clipViewport);
    EXPECT_FALSE(plan(Prim::Lines, {{0, 0, 0, 1}, {0.5f, 0, 0, 1}}, 1.0f, PolygonMode::Fill).wideViewport);
    // Wide polygon-mode edges: only with every vertex inside (clip distances would add edges).
    EXPECT_TRUE(plan(Prim::Triangles, concat({kFront}), 3.0f, PolygonMode::Line).wideViewport);
    EXPECT_FALSE(plan(Prim::Triangles, concat({kOutside}), 3.0f, PolygonMode::Line).wideViewport);
    EXPECT_FALSE(plan(Prim::Triangles, concat({kFront}), 3.0f, PolygonMode::Fill).wideViewport);
}

// GL_LINE mode of triangles that need clipping under a viewport smaller than the target: the
// geometry stage's line form under [-S, S]^2, S a power of two covering the target and GL's
// viewport with a line's margin; not with the device's features off, not when the viewport covers
// the target, not for the fill pass of a draw whose other face is filled.
TEST(PlanViewport, ClippedLineModeEdgesPastASubViewportComeOutOfTheGeometryStage) {
    RenderState st;
    st.polygonFront = st.polygonBack = PolygonMode::Line;
    st.lineWidth = 3.0f;
    Frame f = frameOf(concat({kOutside, kFront}), st);
    f.viewport = {16, 16, 32, 32};
    DeviceLimits lim = limits();
    lim.clipPointsShader = lim.clipLinesShader = true;
    const DrawPlan p = planDraw(f, 0, lim);
    ASSERT_EQ(p.passes.size(), 1u);
    EXPECT_TRUE(p.passes[0].clipLines);
    EXPECT_FALSE(p.passes[0].clipPoints);
    EXPECT_FALSE(p.passes[0].depthBias);
    EXPECT_EQ(p.passes[0].cull, CullMode::None);
    EXPECT_EQ(p.passes[0].lineWidth, 3.0f);
    EXPECT_TRUE(p.rules.asList);
    EXPECT_FALSE(p.wideViewport);
    EXPECT_EQ(p.clipPointsViewport[0], -128.0f);  // 64 + 3 + 8 = 75 -> 128
    EXPECT_EQ(p.clipPointsViewport[2], 256.0f);
    EXPECT_EQ(p.uniforms.pointsViewport, glm::vec4(0.0f, 0.0f, 128.0f, 128.0f));
    EXPECT_EQ(p.passes[0].gsKey[1], 3);  // both faces in GL_LINE

    Frame far = f;  // a viewport far off the target widens S
    far.viewport = {-300, 10, 20, 20};
    EXPECT_EQ(planDraw(far, 0, lim).clipPointsViewport[0], -512.0f);
    Frame huge = f;  // past the device's viewport: lavapipe's own lines
    huge.viewport = {-5000, 10, 20, 20};
    EXPECT_FALSE(planDraw(huge, 0, lim).passes[0].clipLines);

    EXPECT_FALSE(planDraw(f, 0, limits()).passes[0].clipLines);  // no geometry shader
    Frame covers = f;
    covers.viewport = {0, 0, 64, 64};
    EXPECT_FALSE(planDraw(covers, 0, lim).passes[0].clipLines);
    Frame inside = frameOf(concat({kFront}), st);
    inside.viewport = f.viewport;
    const DrawPlan in = planDraw(inside, 0, lim);
    EXPECT_FALSE(in.passes[0].clipLines);
    EXPECT_TRUE(in.wideViewport);

    Frame mixed = f;  // front GL_LINE, back GL_FILL: one pass each, the line pass through the shader
    mixed.draws[0].state.polygonBack = PolygonMode::Fill;
    const DrawPlan m = planDraw(mixed, 0, lim);
    ASSERT_EQ(m.passes.size(), 2u);
    EXPECT_TRUE(m.passes[0].clipLines);
    EXPECT_EQ(m.passes[0].gsKey[1], 1);
    EXPECT_FALSE(m.passes[1].clipLines);
    EXPECT_EQ(m.passes[1].mode, PolygonMode::Fill);
}

}  // namespace
