// tests/test_geometry.cpp — core/geometry builders checked by numbers: unit normals, CCW winding seen
// from outside, watertightness, signed volume, bounding boxes, areas; append/transform bookkeeping.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/geometry.h"

namespace g = lockstep::core::geometry;
using lockstep::core::Mesh;
using lockstep::core::Prim;

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- helpers (independent of the implementation) -------------------------------------------------

struct Tri {
    glm::vec3 p[3];
    glm::vec3 n[3];
    bool hasNormals = false;
    glm::vec3 cross() const { return glm::cross(p[1] - p[0], p[2] - p[0]); }
    double area() const { return 0.5 * glm::length(cross()); }
    glm::vec3 centroid() const { return (p[0] + p[1] + p[2]) / 3.0f; }
};

// Expands a mesh's GL primitive into triangles with GL's ordering rules (including zero-area ones).
std::vector<Tri> expand(const Mesh& m) {
    std::vector<std::size_t> v;
    if (m.indices.empty()) {
        for (std::size_t i = 0; i < m.positions.size(); ++i) v.push_back(i);
    } else {
        for (auto i : m.indices) v.push_back(i);
    }
    std::vector<Tri> out;
    auto emit = [&](std::size_t a, std::size_t b, std::size_t c) {
        Tri t;
        const std::size_t ids[3] = {a, b, c};
        for (int k = 0; k < 3; ++k) {
            const glm::vec4 p = m.positions.at(ids[k]);
            t.p[k] = glm::vec3(p) / p.w;
            if (!m.normals.empty()) t.n[k] = m.normals.at(ids[k]);
        }
        t.hasNormals = !m.normals.empty();
        out.push_back(t);
    };
    const std::size_t n = v.size();
    switch (m.mode) {
    case Prim::Triangles:
        for (std::size_t i = 0; i + 2 < n; i += 3) emit(v[i], v[i + 1], v[i + 2]);
        break;
    case Prim::TriangleStrip:
        for (std::size_t i = 0; i + 2 < n; ++i) {
            if (i % 2 == 0) emit(v[i], v[i + 1], v[i + 2]);
            else emit(v[i + 1], v[i], v[i + 2]);
        }
        break;
    case Prim::TriangleFan:
    case Prim::Polygon:
        for (std::size_t i = 1; i + 1 < n; ++i) emit(v[0], v[i], v[i + 1]);
        break;
    case Prim::Quads:
        for (std::size_t i = 0; i + 3 < n; i += 4) {
            emit(v[i], v[i + 1], v[i + 2]);
            emit(v[i], v[i + 2], v[i + 3]);
        }
        break;
    case Prim::QuadStrip:  // quad k is (2k, 2k+1, 2k+3, 2k+2)
        for (std::size_t i = 0; i + 3 < n; i += 2) {
            emit(v[i], v[i + 1], v[i + 3]);
            emit(v[i], v[i + 3], v[i + 2]);
        }
        break;
    default:
        break;
    }
    return out;
}

const double kDegenerate = 1e-9;

std::vector<Tri> nonDegenerate(const std::vector<Tri>& ts) {
    std::vector<Tri> out;
    for (const Tri& t : ts)
        if (t.area() > kDegenerate) out.push_back(t);
    return out;
}

std::size_t degenerateCount(const Mesh& m) {
    std::size_t k = 0;
    for (const Tri& t : expand(m))
        if (t.area() <= kDegenerate) ++k;
    return k;
}

void expectUnitNormals(const Mesh& m) {
    ASSERT_FALSE(m.positions.empty()) << m.name;
    ASSERT_EQ(m.normals.size(), m.positions.size()) << m.name;
    for (std::size_t i = 0; i < m.normals.size(); ++i) {
        ASSERT_NEAR(glm::length(m.normals[i]), 1.0, 1e-5) << m.name << " normal " << i;
    }
}

// Every non-degenerate triangle's geometric normal agrees with its vertex normals and points away
// from `inside(p)` (a point of the shape's interior near p; for convex shapes its centre).
void expectOutwardCCW(const Mesh& m, const std::function<glm::vec3(glm::vec3)>& inside) {
    const std::vector<Tri> ts = nonDegenerate(expand(m));
    ASSERT_FALSE(ts.empty()) << m.name;
    std::size_t bad = 0;
    for (const Tri& t : ts) {
        const glm::vec3 gn = glm::normalize(t.cross());
        bool ok = glm::dot(gn, t.centroid() - inside(t.centroid())) > 0.0f;
        for (int k = 0; k < 3 && t.hasNormals; ++k) ok = ok && glm::dot(gn, t.n[k]) > 0.0f;
        if (!ok) ++bad;
    }
    EXPECT_EQ(bad, 0u) << m.name << ": " << bad << " of " << ts.size() << " triangles wound or lit wrongly";
}

void expectOutwardCCW(const Mesh& m, glm::vec3 centre) {
    expectOutwardCCW(m, [centre](glm::vec3) { return centre; });
}

// Geometric normal agrees with vertex normals (for shapes with no single centre).
void expectNormalsAgree(const Mesh& m) {
    const std::vector<Tri> ts = nonDegenerate(expand(m));
    ASSERT_FALSE(ts.empty()) << m.name;
    ASSERT_TRUE(ts[0].hasNormals);
    std::size_t bad = 0;
    for (const Tri& t : ts) {
        const glm::vec3 gn = glm::normalize(t.cross());
        for (int k = 0; k < 3; ++k)
            if (!(glm::dot(gn, t.n[k]) > 0.0f)) { ++bad; break; }
    }
    EXPECT_EQ(bad, 0u) << m.name;
}

// Welds positions within eps and counts the uses of every undirected edge.
struct EdgeReport {
    std::size_t edges = 0, wrongUse = 0, misoriented = 0;
};

EdgeReport edgeReport(const Mesh& m, float eps = 1e-5f) {
    std::vector<glm::vec3> uniq;
    auto weld = [&](glm::vec3 p) {
        for (std::size_t i = 0; i < uniq.size(); ++i)
            if (glm::all(glm::lessThanEqual(glm::abs(uniq[i] - p), glm::vec3(eps)))) return i;
        uniq.push_back(p);
        return uniq.size() - 1;
    };
    std::map<std::pair<std::size_t, std::size_t>, int> directed;
    for (const Tri& t : nonDegenerate(expand(m))) {
        const std::size_t w[3] = {weld(t.p[0]), weld(t.p[1]), weld(t.p[2])};
        for (int k = 0; k < 3; ++k) directed[{w[k], w[(k + 1) % 3]}]++;
    }
    EdgeReport r;
    std::map<std::pair<std::size_t, std::size_t>, int> undirected;
    for (const auto& [e, c] : directed) undirected[{std::min(e.first, e.second), std::max(e.first, e.second)}] += c;
    r.edges = undirected.size();
    for (const auto& [e, c] : undirected) {
        if (c != 2) ++r.wrongUse;
        // In a consistently wound closed surface each edge is used once in each direction.
        auto f = directed.find(e);
        auto b = directed.find({e.second, e.first});
        const int fc = f == directed.end() ? 0 : f->second, bc = b == directed.end() ? 0 : b->second;
        if (fc != 1 || bc != 1) ++r.misoriented;
    }
    return r;
}

void expectWatertight(const Mesh& m) {
    const EdgeReport r = edgeReport(m);
    ASSERT_GT(r.edges, 0u) << m.name;
    EXPECT_EQ(r.wrongUse, 0u) << m.name << ": edges not used exactly twice";
    EXPECT_EQ(r.misoriented, 0u) << m.name << ": edges not used once each way";
}

double signedVolume(const Mesh& m) {
    double v = 0.0;
    for (const Tri& t : expand(m)) {
        const glm::dvec3 a(t.p[0]), b(t.p[1]), c(t.p[2]);
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

double totalArea(const Mesh& m) {
    double a = 0.0;
    for (const Tri& t : expand(m)) a += t.area();
    return a;
}

struct Box3 {
    glm::vec3 lo{1e30f}, hi{-1e30f};
};
Box3 bounds(const Mesh& m) {
    Box3 b;
    for (const glm::vec4& p : m.positions) {
        b.lo = glm::min(b.lo, glm::vec3(p));
        b.hi = glm::max(b.hi, glm::vec3(p));
    }
    return b;
}
void expectBounds(const Mesh& m, glm::vec3 lo, glm::vec3 hi, float eps = 1e-5f) {
    ASSERT_FALSE(m.positions.empty()) << m.name;
    const Box3 b = bounds(m);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(b.lo[k], lo[k], eps) << m.name << " axis " << k;
        EXPECT_NEAR(b.hi[k], hi[k], eps) << m.name << " axis " << k;
    }
}

// Area of a regular n-gon with circumradius r.
double ngonArea(int n, double r) { return 0.5 * n * r * r * std::sin(2.0 * kPi / n); }
// Exact volume of a polygonal profile (radius, y) revolved in n steps: each cross-section is a
// regular n-gon of the interpolated radius, so V = factor * sum dy (ra^2 + ra rb + rb^2) / 3.
double revolvedVolume(const std::vector<glm::dvec2>& prof, int n, bool closed) {
    const double factor = 0.5 * n * std::sin(2.0 * kPi / n);
    double v = 0.0;
    const std::size_t S = closed ? prof.size() : prof.size() - 1;
    for (std::size_t s = 0; s < S; ++s) {
        const glm::dvec2 a = prof[s], b = prof[(s + 1) % prof.size()];
        v += (b.y - a.y) * (a.x * a.x + a.x * b.x + b.x * b.x) / 3.0;
    }
    return factor * v;
}

// Shared checks for closed convex solids in Triangles mode.
void expectClosedConvex(const Mesh& m, glm::vec3 centre, double volume, double relTol) {
    EXPECT_EQ(m.mode, Prim::Triangles) << m.name;
    expectUnitNormals(m);
    expectOutwardCCW(m, centre);
    expectWatertight(m);
    EXPECT_EQ(degenerateCount(m), 0u) << m.name;
    EXPECT_NEAR(signedVolume(m), volume, relTol * volume) << m.name;
}

// ---- the helpers themselves catch broken meshes ---------------------------------------------

Mesh unitTetra() {
    Mesh m;
    m.name = "tetra";
    m.positions = {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    return m;
}

TEST(GeometryHelpers, TetraIsClosedAndPositive) {
    const Mesh m = unitTetra();
    expectWatertight(m);
    EXPECT_NEAR(signedVolume(m), 1.0 / 6.0, 1e-7);
    expectOutwardCCW(m, glm::vec3(0.25f));
}

TEST(GeometryHelpers, DetectFlippedAndMissingTriangles) {
    Mesh flipped = unitTetra();
    std::swap(flipped.indices[10], flipped.indices[11]);  // the face away from the origin
    EXPECT_GT(edgeReport(flipped).misoriented, 0u);
    EXPECT_LT(signedVolume(flipped), 1.0 / 6.0 - 0.01);
    Mesh holed = unitTetra();
    holed.indices.resize(9);
    EXPECT_GT(edgeReport(holed).wrongUse, 0u);
}

TEST(GeometryHelpers, StripExpansionFollowsGL) {
    Mesh strip;  // unit square as a strip: (0,1),(0,0),(1,1),(1,0) is CCW seen from +z
    strip.mode = Prim::TriangleStrip;
    strip.positions = {{0, 1, 0, 1}, {0, 0, 0, 1}, {1, 1, 0, 1}, {1, 0, 0, 1}};
    const auto ts = expand(strip);
    ASSERT_EQ(ts.size(), 2u);
    for (const Tri& t : ts) EXPECT_GT(t.cross().z, 0.0f);
    Mesh qs = strip;
    qs.mode = Prim::QuadStrip;
    const auto qt = expand(qs);
    ASSERT_EQ(qt.size(), 2u);
    for (const Tri& t : qt) EXPECT_GT(t.cross().z, 0.0f);
}

// ---- box ---------------------------------------------------------------------------------------

TEST(GeometryBox, TrianglesClosedExact) {
    const Mesh m = g::box({2.0f, 3.0f, 4.0f});
    EXPECT_EQ(m.positions.size(), 24u);
    EXPECT_EQ(m.vertexCount(), 36u);
    expectClosedConvex(m, glm::vec3(0.0f), 24.0, 1e-6);
    expectBounds(m, {-1.0f, -1.5f, -2.0f}, {1.0f, 1.5f, 2.0f});
    EXPECT_NEAR(totalArea(m), 2.0 * (6 + 8 + 12), 1e-4);
}

TEST(GeometryBox, QuadsClosedExact) {
    const Mesh m = g::box({1.0f, 0.5f, 2.0f}, Prim::Quads);
    EXPECT_EQ(m.mode, Prim::Quads);
    EXPECT_EQ(m.vertexCount(), 24u);
    expectUnitNormals(m);
    expectOutwardCCW(m, glm::vec3(0.0f));
    expectWatertight(m);
    EXPECT_EQ(degenerateCount(m), 0u);
    EXPECT_NEAR(signedVolume(m), 1.0, 1e-6);
    expectBounds(m, {-0.5f, -0.25f, -1.0f}, {0.5f, 0.25f, 1.0f});
}

TEST(GeometryBox, FaceNormalsAreAxes) {
    const Mesh m = g::box({1.0f, 1.0f, 1.0f});
    for (const glm::vec3& n : m.normals) EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f, 1e-6f);
}

TEST(GeometryBox, UnsupportedModeFallsBackToTriangles) {
    EXPECT_EQ(g::box({1, 1, 1}, Prim::TriangleStrip).mode, Prim::Triangles);
    EXPECT_EQ(g::box({1, 1, 1}, Prim::Polygon).vertexCount(), 36u);
}

TEST(GeometryBox, InvalidSizeIsEmpty) {
    EXPECT_TRUE(g::box({1, 0, 1}).positions.empty());
    EXPECT_TRUE(g::box({1, -1, 1}).positions.empty());
}

// ---- cylinder -----------------------------------------------------------------------------------

class CylinderTriangles : public ::testing::TestWithParam<bool> {};  // smooth?

TEST_P(CylinderTriangles, ClosedWithPolygonVolume) {
    const bool smooth = GetParam();
    const int n = 24;
    const float r = 1.5f, h = 2.0f;
    const Mesh m = g::cylinder(r, h, n, true, smooth);
    expectClosedConvex(m, glm::vec3(0, h / 2, 0), ngonArea(n, r) * h, 1e-5);
    expectBounds(m, {-r, 0.0f, -r}, {r, h, r}, 1e-4f);
    // ... and the polygon factor is the only difference from pi r^2 h at this tessellation.
    EXPECT_NEAR(signedVolume(m), kPi * r * r * h, 0.02 * kPi * r * r * h);
}

TEST_P(CylinderTriangles, OpenSideHasPolygonLateralArea) {
    const int n = 16;
    const Mesh m = g::cylinder(1.0f, 3.0f, n, false, GetParam());
    expectUnitNormals(m);
    expectOutwardCCW(m, [](glm::vec3 p) { return glm::vec3(0, p.y, 0); });
    EXPECT_NEAR(totalArea(m), n * 2.0 * std::sin(kPi / n) * 3.0, 1e-4);
    const EdgeReport e = edgeReport(m);
    EXPECT_EQ(e.wrongUse, 2u * n);  // the two open rims
}

INSTANTIATE_TEST_SUITE_P(SmoothAndFaceted, CylinderTriangles, ::testing::Bool());

TEST(GeometryCylinder, SmoothNormalsAreRadialFacetedAreFaceCentres) {
    const Mesh s = g::cylinder(2.0f, 1.0f, 8, false, true);
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
        const glm::vec3 radial = glm::normalize(glm::vec3(s.positions[i].x, 0, s.positions[i].z));
        EXPECT_NEAR(glm::dot(radial, s.normals[i]), 1.0f, 1e-5f);
    }
    const Mesh f = g::cylinder(2.0f, 1.0f, 8, false, false);
    for (std::size_t i = 0; i < f.positions.size(); ++i) {
        const glm::vec3 radial = glm::normalize(glm::vec3(f.positions[i].x, 0, f.positions[i].z));
        EXPECT_NEAR(glm::dot(radial, f.normals[i]), std::cos(kPi / 8), 1e-5f);
    }
}

struct SideCase {
    Prim mode;
    bool smooth;
};
class CylinderSideModes : public ::testing::TestWithParam<SideCase> {};

TEST_P(CylinderSideModes, SideOnlyWoundOutwardWithFullArea) {
    const SideCase c = GetParam();
    const int n = 12;
    const float r = 0.75f, h = 1.25f;
    const Mesh m = g::cylinder(r, h, n, /*caps=*/true, c.smooth, c.mode);  // caps ignored in these modes
    EXPECT_EQ(m.mode, c.mode);
    EXPECT_TRUE(m.indices.empty());
    expectUnitNormals(m);
    expectOutwardCCW(m, [](glm::vec3 p) { return glm::vec3(0, p.y, 0); });
    expectBounds(m, {-r, 0.0f, -r}, {r, h, r}, 1e-4f);
    // The same lateral surface as the Triangles side, no caps.
    EXPECT_NEAR(totalArea(m), n * 2.0 * r * std::sin(kPi / n) * h, 1e-4);
    for (const glm::vec3& nr : m.normals) EXPECT_NEAR(nr.y, 0.0f, 1e-6f);
    // Degenerate triangles only where a faceted strip must restart a face.
    const std::size_t degenerate = degenerateCount(m);
    if (c.mode == Prim::Quads || c.smooth) {
        EXPECT_EQ(degenerate, 0u);
    } else {
        EXPECT_EQ(degenerate, 2u * (n - 1));
    }
    // Closing the side with disks makes the solid watertight.
    Mesh solid;
    g::append(solid, m);
    g::append(solid, g::disk(0.0f, r, n, true));
    Mesh top = g::disk(0.0f, r, n);
    g::transform(top, glm::translate(glm::mat4(1.0f), glm::vec3(0, h, 0)));
    g::append(solid, top);
    expectWatertight(solid);
    EXPECT_NEAR(signedVolume(solid), ngonArea(n, r) * h, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Modes, CylinderSideModes,
                         ::testing::Values(SideCase{Prim::TriangleStrip, true}, SideCase{Prim::TriangleStrip, false},
                                           SideCase{Prim::QuadStrip, true}, SideCase{Prim::QuadStrip, false},
                                           SideCase{Prim::Quads, true}, SideCase{Prim::Quads, false}));

TEST(GeometryCylinder, StripVertexCounts) {
    EXPECT_EQ(g::cylinder(1, 1, 10, false, true, Prim::TriangleStrip).vertexCount(), 22u);
    EXPECT_EQ(g::cylinder(1, 1, 10, false, true, Prim::QuadStrip).vertexCount(), 22u);
    EXPECT_EQ(g::cylinder(1, 1, 10, false, false, Prim::TriangleStrip).vertexCount(), 40u);
    EXPECT_EQ(g::cylinder(1, 1, 10, false, true, Prim::Quads).vertexCount(), 40u);
    EXPECT_EQ(g::cylinder(1, 1, 10, false, true, Prim::TriangleFan).mode, Prim::Triangles);
}

TEST(GeometryCylinder, SeamIsBitExact) {
    // The header promises that rims built with the same count share positions exactly.
    for (Prim mode : {Prim::TriangleStrip, Prim::QuadStrip}) {
        const Mesh m = g::cylinder(1.3f, 2.0f, 7, false, true, mode);
        ASSERT_GE(m.positions.size(), 4u);
        EXPECT_EQ(m.positions[0], m.positions[m.positions.size() - 2]);
        EXPECT_EQ(m.positions[1], m.positions[m.positions.size() - 1]);
        EXPECT_EQ(m.normals[0], m.normals[m.normals.size() - 1]);
    }
    const Mesh c = g::cylinder(1.3f, 2.0f, 7, true, true);
    const Mesh d = g::disk(0.0f, 1.3f, 7, true);
    for (const glm::vec4& p : d.positions) {
        bool found = false;
        for (const glm::vec4& q : c.positions) found = found || p == q;
        EXPECT_TRUE(found);
    }
}

TEST(GeometryCylinder, TooFewSegmentsRaisedToThree) {
    const Mesh m = g::cylinder(1.0f, 1.0f, 1);
    expectClosedConvex(m, glm::vec3(0, 0.5f, 0), ngonArea(3, 1.0), 1e-5);
}

// ---- cone ----------------------------------------------------------------------------------------

struct ConeCase {
    float r0, r1;
    bool smooth;
};
class ConeShapes : public ::testing::TestWithParam<ConeCase> {};

TEST_P(ConeShapes, ClosedWithFrustumVolume) {
    const ConeCase c = GetParam();
    const int n = 32;
    const float h = 2.0f;
    const Mesh m = g::cone(c.r0, c.r1, h, n, true, c.smooth);
    const double factor = ngonArea(n, 1.0);
    const double exact = factor * h * (c.r0 * c.r0 + c.r0 * c.r1 + c.r1 * c.r1) / 3.0;
    expectClosedConvex(m, glm::vec3(0, h / 3, 0), exact, 1e-5);
    const double analytic = kPi * h * (c.r0 * c.r0 + c.r0 * c.r1 + c.r1 * c.r1) / 3.0;
    EXPECT_NEAR(signedVolume(m), analytic, 0.01 * analytic);
    const float rmax = std::max(c.r0, c.r1);
    expectBounds(m, {-rmax, 0.0f, -rmax}, {rmax, h, rmax}, 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ConeShapes,
                         ::testing::Values(ConeCase{1.0f, 0.0f, true}, ConeCase{1.0f, 0.0f, false},
                                           ConeCase{1.0f, 0.5f, true}, ConeCase{1.0f, 0.5f, false},
                                           ConeCase{0.0f, 0.8f, true}, ConeCase{0.3f, 1.2f, false}));

TEST(GeometryCone, SmoothNormalsFollowTheSlope) {
    const float r0 = 1.0f, h = 1.0f;  // 45 degree cone: side normals have y = 1/sqrt(2)
    const Mesh m = g::cone(r0, 0.0f, h, 16, false, true);
    expectUnitNormals(m);
    for (const glm::vec3& n : m.normals) EXPECT_NEAR(n.y, std::sqrt(0.5f), 1e-5f);
    // The tip is one vertex per face, not a shared degenerate ring.
    EXPECT_EQ(degenerateCount(m), 0u);
    EXPECT_EQ(m.vertexCount(), 16u * 3u);
}

TEST(GeometryCone, OpenCapsLeaveRims) {
    const Mesh m = g::cone(1.0f, 0.0f, 1.0f, 10, false, true);
    EXPECT_EQ(edgeReport(m).wrongUse, 10u);
}

// ---- sphere -------------------------------------------------------------------------------------

std::vector<glm::dvec2> sphereProfile(double r, int stacks) {
    std::vector<glm::dvec2> p;
    for (int j = 0; j <= stacks; ++j) {
        const double phi = kPi * j / stacks;
        p.push_back({j == 0 || j == stacks ? 0.0 : r * std::sin(phi), -r * std::cos(phi)});
    }
    return p;
}

class SphereSmooth : public ::testing::TestWithParam<bool> {};

TEST_P(SphereSmooth, ClosedWithInscribedVolume) {
    const float r = 1.25f;
    const int slices = 48, stacks = 24;
    const Mesh m = g::sphere(r, slices, stacks, GetParam());
    expectClosedConvex(m, glm::vec3(0.0f), revolvedVolume(sphereProfile(r, stacks), slices, false), 1e-5);
    const double analytic = 4.0 / 3.0 * kPi * r * r * r;
    EXPECT_NEAR(signedVolume(m), analytic, 0.01 * analytic);
    expectBounds(m, glm::vec3(-r), glm::vec3(r), 1e-4f);
    for (const glm::vec4& p : m.positions) EXPECT_NEAR(glm::length(glm::vec3(p)), r, 1e-5f);
}

INSTANTIATE_TEST_SUITE_P(SmoothAndFaceted, SphereSmooth, ::testing::Bool());

TEST(GeometrySphere, SmoothNormalsAreRadial) {
    const Mesh m = g::sphere(2.0f, 12, 7, true);
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        EXPECT_NEAR(glm::dot(glm::normalize(glm::vec3(m.positions[i])), m.normals[i]), 1.0f, 1e-5f);
}

TEST(GeometrySphere, MinimumTessellationStillClosed) {
    const Mesh m = g::sphere(1.0f, 2, 1);  // raised to 3 slices, 2 stacks: a triangular bipyramid
    expectClosedConvex(m, glm::vec3(0.0f), revolvedVolume(sphereProfile(1.0, 2), 3, false), 1e-5);
}

// ---- torus ------------------------------------------------------------------------------------

class TorusSmooth : public ::testing::TestWithParam<bool> {};

TEST_P(TorusSmooth, ClosedWithPappusVolume) {
    const float R = 2.0f, r = 0.5f;
    const int n = 48, m = 24;
    const Mesh t = g::torus(R, r, n, m, GetParam());
    EXPECT_EQ(t.mode, Prim::Triangles);
    expectUnitNormals(t);
    // The interior point nearest a surface point is on the tube's centre circle.
    expectOutwardCCW(t, [R](glm::vec3 p) { return R * glm::normalize(glm::vec3(p.x, 0.0f, p.z)); });
    expectWatertight(t);
    EXPECT_EQ(degenerateCount(t), 0u);
    std::vector<glm::dvec2> prof;
    for (int k = 0; k < m; ++k) prof.push_back({R + r * std::cos(2 * kPi * k / m), r * std::sin(2 * kPi * k / m)});
    EXPECT_NEAR(signedVolume(t), revolvedVolume(prof, n, true), 1e-5 * revolvedVolume(prof, n, true));
    const double analytic = 2.0 * kPi * kPi * R * r * r;
    EXPECT_NEAR(signedVolume(t), analytic, 0.02 * analytic);
    expectBounds(t, {-(R + r), -r, -(R + r)}, {R + r, r, R + r}, 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(SmoothAndFaceted, TorusSmooth, ::testing::Bool());

TEST(GeometryTorus, InvalidRadiiEmpty) {
    EXPECT_TRUE(g::torus(1.0f, 1.5f, 8, 8).positions.empty());
    EXPECT_TRUE(g::torus(1.0f, 0.0f, 8, 8).positions.empty());
}

// ---- disk ------------------------------------------------------------------------------------

struct DiskCase {
    float inner;
    bool down;
    Prim mode;
};
class DiskModes : public ::testing::TestWithParam<DiskCase> {};

TEST_P(DiskModes, FlatFacingTheRightWayWithPolygonArea) {
    const DiskCase c = GetParam();
    const int n = 20;
    const float outer = 1.5f;
    const Mesh m = g::disk(c.inner, outer, n, c.down, c.mode);
    EXPECT_EQ(m.mode, c.mode);
    expectUnitNormals(m);
    const glm::vec3 up(0.0f, c.down ? -1.0f : 1.0f, 0.0f);
    for (const glm::vec3& nr : m.normals) EXPECT_NEAR(glm::dot(nr, up), 1.0f, 1e-6f);
    for (const glm::vec4& p : m.positions) EXPECT_EQ(p.y, 0.0f);
    // Seen from the facing side, every triangle is CCW.
    expectOutwardCCW(m, [up](glm::vec3 p) { return p - up; });
    EXPECT_EQ(degenerateCount(m), 0u);
    EXPECT_NEAR(totalArea(m), ngonArea(n, outer) - ngonArea(n, c.inner), 1e-5);
    expectBounds(m, {-outer, 0.0f, -outer}, {outer, 0.0f, outer}, 1e-4f);
    // Only the rims are open.
    EXPECT_EQ(edgeReport(m).wrongUse, static_cast<std::size_t>(c.inner > 0 ? 2 * n : n));
}

INSTANTIATE_TEST_SUITE_P(Modes, DiskModes,
                         ::testing::Values(DiskCase{0.0f, false, Prim::Triangles}, DiskCase{0.0f, true, Prim::Triangles},
                                           DiskCase{0.5f, false, Prim::Triangles}, DiskCase{0.5f, true, Prim::Triangles},
                                           DiskCase{0.0f, false, Prim::TriangleFan}, DiskCase{0.0f, true, Prim::TriangleFan},
                                           DiskCase{0.0f, false, Prim::Polygon}, DiskCase{0.0f, true, Prim::Polygon}));

TEST(GeometryDisk, AnnulusRejectsFanAndPolygon) {
    EXPECT_EQ(g::disk(0.5f, 1.0f, 8, false, Prim::TriangleFan).mode, Prim::Triangles);
    EXPECT_EQ(g::disk(0.5f, 1.0f, 8, false, Prim::Polygon).mode, Prim::Triangles);
    EXPECT_TRUE(g::disk(1.0f, 0.5f, 8).positions.empty());
}

TEST(GeometryDisk, FanAndPolygonCounts) {
    EXPECT_EQ(g::disk(0.0f, 1.0f, 8, false, Prim::TriangleFan).vertexCount(), 10u);
    EXPECT_EQ(g::disk(0.0f, 1.0f, 8, false, Prim::Polygon).vertexCount(), 8u);
}

// ---- wedge -----------------------------------------------------------------------------------

TEST(GeometryWedge, ClosedPrism) {
    const float w = 2.0f, h = 1.0f, d = 3.0f;
    const Mesh m = g::wedge(w, h, d);
    expectClosedConvex(m, glm::vec3(w / 3, h / 3, 0.0f), 0.5 * w * h * d, 1e-6);
    expectBounds(m, {0.0f, 0.0f, -d / 2}, {w, h, d / 2});
    EXPECT_EQ(m.vertexCount(), 8u * 3u);  // 2 caps + 3 walls of 2 triangles
    // The sloped wall's normal is (h, w, 0) normalised.
    const glm::vec3 slope = glm::normalize(glm::vec3(h, w, 0.0f));
    std::size_t onSlope = 0;
    for (const glm::vec3& n : m.normals)
        if (glm::dot(n, slope) > 1.0f - 1e-5f) ++onSlope;
    EXPECT_EQ(onSlope, 4u);
}

// ---- extrude --------------------------------------------------------------------------------

double capArea(const Mesh& m, float z, float nz) {
    double a = 0.0;
    for (const Tri& t : expand(m)) {
        if (std::abs(t.p[0].z - z) < 1e-6f && std::abs(t.p[1].z - z) < 1e-6f && std::abs(t.p[2].z - z) < 1e-6f) {
            EXPECT_GT(t.cross().z * nz, 0.0f) << "cap triangle wound the wrong way";
            a += t.area();
        }
    }
    return a;
}

// Interior test for the L-shape used below (for the outward check of a non-convex solid).
const std::vector<glm::vec2> kL = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {0, 2}};  // area 3 + 1 = 4

TEST(GeometryExtrude, ConcaveLShape) {
    const float depth = 0.5f;
    const Mesh m = g::extrude(kL, depth);
    EXPECT_EQ(m.mode, Prim::Triangles);
    expectUnitNormals(m);
    expectNormalsAgree(m);
    expectWatertight(m);
    EXPECT_EQ(degenerateCount(m), 0u);
    EXPECT_NEAR(capArea(m, depth / 2, 1.0f), 4.0, 1e-5);
    EXPECT_NEAR(capArea(m, -depth / 2, -1.0f), 4.0, 1e-5);
    EXPECT_NEAR(signedVolume(m), 4.0 * depth, 1e-5);
    expectBounds(m, {0.0f, 0.0f, -depth / 2}, {3.0f, 2.0f, depth / 2});
    // Each cap is n-2 triangles; each wall is one quad.
    EXPECT_EQ(m.vertexCount(), 3u * (2u * (kL.size() - 2) + 2u * kL.size()));
}

TEST(GeometryExtrude, ClockwiseAndClosedOutlinesAreAccepted) {
    std::vector<glm::vec2> cw(kL.rbegin(), kL.rend());
    cw.push_back(cw.front());
    const Mesh m = g::extrude(cw, 1.0f);
    expectWatertight(m);
    EXPECT_NEAR(signedVolume(m), 4.0, 1e-5);
    expectNormalsAgree(m);
}

TEST(GeometryExtrude, CollinearPointsStayWatertight) {
    // A square with an extra point mid-way along every edge, and a deep notch (concave).
    const std::vector<glm::vec2> o = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1.5f, 2}, {1, 0.5f}, {0.5f, 2}, {0, 2}, {0, 1}};
    const Mesh m = g::extrude(o, 1.0f);
    expectWatertight(m);
    EXPECT_EQ(degenerateCount(m), 0u);
    expectNormalsAgree(m);
    EXPECT_NEAR(capArea(m, 0.5f, 1.0f), 4.0 - 0.5 * 1.0 * 1.5, 1e-5);
}

TEST(GeometryExtrude, EveryStartingPointGivesTheSameSolid) {
    // Ear clipping must not depend on where the outline starts (reflex or collinear first corner).
    const std::vector<glm::vec2> shapes[] = {
        kL,
        {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1.5f, 2}, {1, 0.5f}, {0.5f, 2}, {0, 2}, {0, 1}},
        {{0, 0}, {4, 0}, {4, 3}, {3, 3}, {3, 1}, {2, 1}, {2, 3}, {1, 3}, {1, 1}, {0, 1}},  // comb, area 4 + 4
    };
    const double areas[] = {4.0, 4.0 - 0.75, 8.0};
    for (int s = 0; s < 3; ++s) {
        for (std::size_t k = 0; k < shapes[s].size(); ++k) {
            std::vector<glm::vec2> o(shapes[s].begin() + static_cast<std::ptrdiff_t>(k), shapes[s].end());
            o.insert(o.end(), shapes[s].begin(), shapes[s].begin() + static_cast<std::ptrdiff_t>(k));
            const Mesh m = g::extrude(o, 1.0f);
            SCOPED_TRACE("shape " + std::to_string(s) + " start " + std::to_string(k));
            expectWatertight(m);
            EXPECT_EQ(degenerateCount(m), 0u);
            EXPECT_NEAR(capArea(m, 0.5f, 1.0f), areas[s], 1e-5);
            EXPECT_NEAR(signedVolume(m), areas[s], 1e-5);
        }
    }
}

TEST(GeometryExtrude, StarIsClosed) {
    std::vector<glm::vec2> star;
    for (int k = 0; k < 10; ++k) {
        const double a = 2 * kPi * k / 10;
        const float r = k % 2 ? 0.4f : 1.0f;
        star.push_back({r * static_cast<float>(std::cos(a)), r * static_cast<float>(std::sin(a))});
    }
    const Mesh m = g::extrude(star, 0.2f);
    expectWatertight(m);
    EXPECT_EQ(degenerateCount(m), 0u);
    // Ten triangles (centre, outer, inner), each of area r_out r_in sin(36 deg) / 2.
    EXPECT_NEAR(capArea(m, 0.1f, 1.0f), 10 * 0.5 * 0.4 * std::sin(kPi / 5), 1e-5);
}

TEST(GeometryExtrude, DegenerateOutlineEmpty) {
    EXPECT_TRUE(g::extrude({{0, 0}, {1, 0}}, 1.0f).positions.empty());
    EXPECT_TRUE(g::extrude({{0, 0}, {1, 0}, {2, 0}}, 1.0f).positions.empty());
    EXPECT_TRUE(g::extrude(kL, 0.0f).positions.empty());
}

// ---- revolve ---------------------------------------------------------------------------------

TEST(GeometryRevolve, ClosedVaseVolume) {
    // Bottom pole, out, up a slope, in to the top pole.
    const std::vector<glm::vec2> prof = {{0, 0}, {1, 0}, {1.2f, 0.5f}, {0.8f, 1.5f}, {0, 1.6f}};
    const int n = 40;
    for (bool smooth : {true, false}) {
        const Mesh m = g::revolve(prof, n, smooth);
        std::vector<glm::dvec2> dp(prof.begin(), prof.end());
        expectClosedConvex(m, glm::vec3(0, 0.7f, 0), revolvedVolume(dp, n, false), 1e-5);
        expectBounds(m, {-1.2f, 0.0f, -1.2f}, {1.2f, 1.6f, 1.2f}, 1e-4f);
    }
}

TEST(GeometryRevolve, PoleNormalsPointAlongTheAxis) {
    const std::vector<glm::vec2> prof = {{0, -1}, {0.7f, -0.7f}, {1, 0}, {0.7f, 0.7f}, {0, 1}};
    const Mesh m = g::revolve(prof, 16, true);
    expectUnitNormals(m);
    std::size_t poles = 0;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec4 p = m.positions[i];
        if (p.x == 0.0f && p.z == 0.0f) {
            ++poles;
            EXPECT_NEAR(m.normals[i].y, p.y > 0 ? 1.0f : -1.0f, 1e-6f);
        }
    }
    EXPECT_EQ(poles, 32u);  // one per face at each pole
    EXPECT_EQ(degenerateCount(m), 0u);
    expectWatertight(m);
}

TEST(GeometryRevolve, SmoothNormalsAverageTheSlopes) {
    // A 90 degree corner at (1, 0): the smooth normal there is the 45 degree bisector.
    const std::vector<glm::vec2> prof = {{0, 0}, {1, 0}, {1, 1}};
    const Mesh m = g::revolve(prof, 8, true);
    expectNormalsAgree(m);
    std::size_t corner = 0;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec4 p = m.positions[i];
        const float rad = std::hypot(p.x, p.z);
        if (std::abs(rad - 1.0f) < 1e-5f && std::abs(p.y) < 1e-6f) {
            ++corner;
            EXPECT_NEAR(m.normals[i].y, -std::sqrt(0.5f), 1e-5f);
        }
    }
    EXPECT_EQ(corner, 9u);  // one shared ring (seam duplicated)
    // Repeating the corner point makes a crease: the base stays flat, the wall stays vertical.
    const Mesh c = g::revolve({{0, 0}, {1, 0}, {1, 0}, {1, 1}}, 8, true);
    EXPECT_EQ(degenerateCount(c), 0u);
    for (std::size_t i = 0; i < c.positions.size(); ++i) {
        const float ny = c.normals[i].y;
        EXPECT_TRUE(std::abs(ny + 1.0f) < 1e-6f || std::abs(ny) < 1e-6f) << ny;
    }
}

TEST(GeometryRevolve, NegativeRadiusEmpty) {
    EXPECT_TRUE(g::revolve({{-1, 0}, {1, 1}}, 8).positions.empty());
    EXPECT_TRUE(g::revolve({{1, 0}}, 8).positions.empty());
}

// ---- append / transform -----------------------------------------------------------------

TEST(GeometryAppend, KeepsCountsAndOffsetsIndices) {
    Mesh a = g::box({1, 1, 1});
    const Mesh b = g::sphere(0.5f, 8, 4);
    const std::size_t na = a.positions.size(), ia = a.indices.size();
    g::append(a, b);
    EXPECT_EQ(a.positions.size(), na + b.positions.size());
    EXPECT_EQ(a.normals.size(), a.positions.size());
    EXPECT_EQ(a.indices.size(), ia + b.indices.size());
    for (std::size_t k = 0; k < b.indices.size(); ++k) EXPECT_EQ(a.indices[ia + k], b.indices[k] + na);
    EXPECT_EQ(a.mode, Prim::Triangles);
    EXPECT_NEAR(signedVolume(a), 1.0 + signedVolume(b), 1e-5);
}

TEST(GeometryAppend, MixedIndexingAndAttributes) {
    Mesh a;  // unindexed triangle with colours, no normals
    a.positions = {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}};
    a.colors = {glm::vec4(1, 0, 0, 1), glm::vec4(1, 0, 0, 1), glm::vec4(1, 0, 0, 1)};
    const Mesh b = g::box({1, 1, 1});  // indexed, normals, no colours
    g::append(a, b);
    EXPECT_EQ(a.positions.size(), 27u);
    ASSERT_EQ(a.indices.size(), 3u + 36u);
    EXPECT_EQ(a.indices[0], 0u);
    EXPECT_EQ(a.indices[2], 2u);
    EXPECT_EQ(a.indices[3], 3u + b.indices[0]);
    ASSERT_EQ(a.normals.size(), 27u);
    ASSERT_EQ(a.colors.size(), 27u);
    EXPECT_EQ(a.normals[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(a.colors[26], glm::vec4(1.0f));
    EXPECT_TRUE(a.texcoords.empty());
}

TEST(GeometryAppend, StripsAreExpandedToTriangles) {
    Mesh a = g::cylinder(1.0f, 1.0f, 6, false, false, Prim::TriangleStrip);
    const double area = totalArea(a);
    Mesh side;
    g::append(side, a);
    EXPECT_EQ(side.mode, Prim::Triangles);
    EXPECT_EQ(side.vertexCount(), 6u * 6u);  // joins dropped
    EXPECT_NEAR(totalArea(side), area, 1e-5);
    expectOutwardCCW(side, [](glm::vec3 p) { return glm::vec3(0, p.y, 0); });
}

TEST(GeometryTransform, NonUniformScaleKeepsNormalsPerpendicular) {
    Mesh m = g::sphere(1.0f, 24, 12, false);  // faceted: vertex normals are exact face normals
    const std::size_t count = m.vertexCount(), npos = m.positions.size();
    const glm::mat4 xf = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)), glm::vec3(3.0f, 1.0f, 0.5f));
    g::transform(m, xf);
    EXPECT_EQ(m.vertexCount(), count);
    EXPECT_EQ(m.positions.size(), npos);
    expectUnitNormals(m);
    expectOutwardCCW(m, glm::vec3(1, 2, 3));
    for (const Tri& t : nonDegenerate(expand(m))) {
        const glm::vec3 gn = glm::normalize(t.cross());
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(glm::dot(gn, t.n[k]), 1.0f, 1e-4f);
    }
    expectBounds(m, {-2.0f, 1.0f, 2.5f}, {4.0f, 3.0f, 3.5f}, 1e-4f);
}

TEST(GeometryTransform, NonUniformScaleSmoothNormalsMatchEllipsoid) {
    Mesh m = g::sphere(1.0f, 16, 8, true);
    const glm::vec3 s(2.0f, 1.0f, 0.25f);
    g::transform(m, glm::scale(glm::mat4(1.0f), s));
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3 p(m.positions[i]);
        const glm::vec3 expect = glm::normalize(p / (s * s));  // gradient of the ellipsoid
        ASSERT_NEAR(glm::dot(expect, m.normals[i]), 1.0f, 1e-5f) << i;
    }
    EXPECT_NEAR(signedVolume(m), signedVolume(g::sphere(1.0f, 16, 8, true)) * 0.5, 1e-5);
}

class TransformMirror : public ::testing::TestWithParam<Prim> {};

TEST_P(TransformMirror, MirrorKeepsFrontsOutside) {
    const Prim mode = GetParam();
    Mesh m = mode == Prim::Triangles || mode == Prim::Quads ? g::box({1, 2, 3}, mode)
             : mode == Prim::TriangleFan || mode == Prim::Polygon
                 ? g::disk(0.0f, 1.0f, 8, false, mode)
                 : g::cylinder(1.0f, 1.0f, 8, false, false, mode);
    ASSERT_EQ(m.mode, mode);
    const glm::mat4 xf = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 2.0f, 1.0f));
    const std::size_t before = m.vertexCount();
    g::transform(m, xf);
    EXPECT_EQ(m.vertexCount(), before + (mode == Prim::TriangleStrip ? 1u : 0u));
    expectNormalsAgree(m);
    if (mode == Prim::TriangleFan || mode == Prim::Polygon) {
        for (const glm::vec3& n : m.normals) EXPECT_NEAR(n.y, 1.0f, 1e-6f);
    } else if (mode == Prim::Triangles || mode == Prim::Quads) {
        expectWatertight(m);
        EXPECT_NEAR(signedVolume(m), 12.0, 1e-4);
    }
}

INSTANTIATE_TEST_SUITE_P(Modes, TransformMirror,
                         ::testing::Values(Prim::Triangles, Prim::Quads, Prim::TriangleStrip, Prim::QuadStrip,
                                           Prim::TriangleFan, Prim::Polygon));

TEST(GeometryTransform, RotationKeepsClosedSolid) {
    Mesh m = g::torus(1.0f, 0.25f, 16, 8);
    const double v = signedVolume(m);
    g::transform(m, glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 1, 0))));
    expectUnitNormals(m);
    expectNormalsAgree(m);
    expectWatertight(m);
    EXPECT_NEAR(signedVolume(m), v, 1e-5);
}

}  // namespace
