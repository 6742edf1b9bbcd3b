// core/geometry.cpp — builders for the parts the manual's models are made of (see geometry.h).
//
// Layout decisions shared by every builder:
//  * Triangles meshes are indexed (shared vertices where the normal is shared). Every other mode
//    (Quads, TriangleStrip, QuadStrip, TriangleFan, Polygon) is emitted as plain vertex arrays in
//    draw order, the way glBegin/glEnd would feed them.
//  * Angles go counter-clockwise seen from +y: step i of n is (cos a, 0, -sin a), a = 2*pi*i/n,
//    with i taken modulo n so that seam vertices are bit-identical to the first column.
//  * Invalid sizes (non-positive, NaN) give an empty mesh (no exceptions cross core's interfaces);
//    too few segments are raised to the minimum that makes a solid (3 around, 2 stacks).
#include "core/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace lockstep::core::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool positive(float v) { return std::isfinite(v) && v > 0.0f; }
bool nonNegative(float v) { return std::isfinite(v) && v >= 0.0f; }

// Unit direction in the xz plane, counter-clockwise seen from +y, at angle 2*pi*t/n.
glm::vec3 aroundAt(double t, int n) {
    const double a = 2.0 * kPi * t / n;
    return glm::vec3(static_cast<float>(std::cos(a)), 0.0f, static_cast<float>(-std::sin(a)));
}
glm::vec3 around(int i, int n) { return aroundAt(static_cast<double>(i % n), n); }
glm::vec3 aroundMid(int i, int n) { return aroundAt(static_cast<double>(i % n) + 0.5, n); }

glm::vec3 safeNormalize(glm::vec3 v) {
    const float len = glm::length(v);
    return len > 0.0f ? v / len : v;
}

// Normal of a counter-clockwise quad (planar or nearly so): cross of the diagonals.
glm::vec3 quadNormal(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) { return safeNormalize(glm::cross(c - a, d - b)); }
glm::vec3 triNormal(glm::vec3 a, glm::vec3 b, glm::vec3 c) { return safeNormalize(glm::cross(b - a, c - a)); }

Mesh emptyMesh(const char* name, Prim mode = Prim::Triangles) {
    Mesh m;
    m.name = name;
    m.mode = mode;
    return m;
}

// Accumulates vertices (position + normal) and, for Triangles, indices.
struct Builder {
    Mesh m;
    explicit Builder(const char* name, Prim mode = Prim::Triangles) : m(emptyMesh(name, mode)) {}

    std::uint32_t vert(glm::vec3 p, glm::vec3 n) {
        m.positions.emplace_back(p, 1.0f);
        m.normals.push_back(safeNormalize(n));
        return static_cast<std::uint32_t>(m.positions.size() - 1);
    }
    void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c) { m.indices.insert(m.indices.end(), {a, b, c}); }
    void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) { tri(a, b, c); tri(a, c, d); }
    // Faceted faces: own vertices, one normal computed from the face itself.
    void flatTri(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        const glm::vec3 n = triNormal(a, b, c);
        tri(vert(a, n), vert(b, n), vert(c, n));
    }
    void flatQuad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
        const glm::vec3 n = quadNormal(a, b, c, d);
        quad(vert(a, n), vert(b, n), vert(c, n), vert(d, n));
    }
};

// Flat disk or annulus at height y into a Triangles builder (same rim positions as the sides).
void addDisk(Builder& b, float inner, float outer, int n, float y, bool down) {
    const glm::vec3 normal(0.0f, down ? -1.0f : 1.0f, 0.0f);
    if (inner <= 0.0f) {
        const std::uint32_t c = b.vert(glm::vec3(0.0f, y, 0.0f), normal);
        const std::uint32_t first = static_cast<std::uint32_t>(b.m.positions.size());
        for (int i = 0; i < n; ++i) {
            const glm::vec3 d = around(i, n);
            b.vert(glm::vec3(outer * d.x, y, outer * d.z), normal);
        }
        for (int i = 0; i < n; ++i) {
            const std::uint32_t r0 = first + static_cast<std::uint32_t>(i);
            const std::uint32_t r1 = first + static_cast<std::uint32_t>((i + 1) % n);
            if (down) b.tri(c, r1, r0); else b.tri(c, r0, r1);
        }
        return;
    }
    const std::uint32_t first = static_cast<std::uint32_t>(b.m.positions.size());
    for (int i = 0; i < n; ++i) {  // pairs: inner, outer
        const glm::vec3 d = around(i, n);
        b.vert(glm::vec3(inner * d.x, y, inner * d.z), normal);
        b.vert(glm::vec3(outer * d.x, y, outer * d.z), normal);
    }
    for (int i = 0; i < n; ++i) {
        const std::uint32_t in0 = first + 2u * static_cast<std::uint32_t>(i), out0 = in0 + 1;
        const std::uint32_t in1 = first + 2u * static_cast<std::uint32_t>((i + 1) % n), out1 = in1 + 1;
        if (down) b.quad(in0, in1, out1, out0); else b.quad(in0, out0, out1, in1);
    }
}

// ---- surfaces of revolution --------------------------------------------------------------------
//
// A profile is a list of (radius, y) points. Segment s joins point s to point s+1 (and, for a closed
// profile, the last point to the first). The outward normal of a segment with direction (dr, dy)
// is (dy, -dr): to the right of the direction of travel, so "bottom to top" at a positive radius
// faces away from the axis. Each band is emitted as quads (a_i, a_i+1, b_i+1, b_i), which are CCW
// seen from outside because the angle increases to the viewer's right.

struct RingEntry {
    std::size_t point;
    glm::vec2 normal;
    std::vector<std::uint32_t> ids;  // n + 1 columns (seam duplicated)
};

// exactNormals (optional, one per profile point): the analytic smooth normal in (radial, y), used
// instead of the averaged slopes (sphere, torus, cone). Ignored when faceted.
void revolveInto(Builder& b, const std::vector<glm::vec2>& prof, bool closed, int n, bool smooth,
                 const std::vector<glm::vec2>* exactNormals) {
    const std::size_t P = prof.size();
    const std::size_t S = closed ? P : P - 1;
    auto next = [&](std::size_t k) { return (k + 1) % P; };

    std::vector<glm::vec2> segN(S);
    std::vector<bool> segOk(S);
    for (std::size_t s = 0; s < S; ++s) {
        const glm::vec2 a = prof[s], c = prof[next(s)];
        const glm::vec2 d = c - a;
        const float len = glm::length(d);
        // Zero-length segments (a repeated point = a crease) and segments lying on the axis sweep no area.
        segOk[s] = len > 0.0f && !(a.x == 0.0f && c.x == 0.0f);
        segN[s] = segOk[s] ? glm::vec2(d.y, -d.x) / len : glm::vec2(0.0f);
    }

    // Smooth normal of profile point k as seen from segment s (k is s's start or end).
    auto pointNormal = [&](std::size_t s, std::size_t k, bool atStart) -> glm::vec2 {
        if (exactNormals) return (*exactNormals)[k];
        if (prof[k].x == 0.0f) {
            // On the axis a smooth surface of revolution can only face straight up or down. Entering
            // the axis (end of a segment) the normal's y is -dr > 0: up; leaving it: down.
            return glm::vec2(0.0f, segN[s].y >= 0.0f ? 1.0f : -1.0f);
        }
        // Neighbouring segment sharing point k, if any.
        bool has = false;
        std::size_t o = 0;
        if (atStart) {
            if (s > 0) { o = s - 1; has = true; } else if (closed) { o = S - 1; has = true; }
        } else {
            if (s + 1 < S) { o = s + 1; has = true; } else if (closed) { o = 0; has = true; }
        }
        if (!has || !segOk[o]) return segN[s];
        const glm::vec2 sum = segN[s] + segN[o];
        const float len = glm::length(sum);
        return len > 1e-6f ? sum / len : segN[s];
    };

    std::vector<RingEntry> rings;  // smooth rings shared between consecutive bands
    auto ring = [&](std::size_t k, glm::vec2 nrm) -> const std::vector<std::uint32_t>& {
        for (const RingEntry& e : rings)
            if (e.point == k && e.normal == nrm) return e.ids;
        RingEntry e{k, nrm, {}};
        const float r = prof[k].x, y = prof[k].y;
        for (int i = 0; i <= n; ++i) {
            const glm::vec3 d = around(i, n);
            e.ids.push_back(b.vert(glm::vec3(r * d.x, y, r * d.z), nrm.x * d + glm::vec3(0.0f, nrm.y, 0.0f)));
        }
        rings.push_back(std::move(e));
        return rings.back().ids;
    };
    // A pole gets one vertex per face (normal turned to the face's middle angle): no degenerate
    // triangles, and a cone's tip keeps its slope normal.
    auto pole = [&](std::size_t k, glm::vec2 nrm) {
        std::vector<std::uint32_t> ids;
        for (int i = 0; i < n; ++i) {
            const glm::vec3 d = aroundMid(i, n);
            ids.push_back(b.vert(glm::vec3(0.0f, prof[k].y, 0.0f), nrm.x * d + glm::vec3(0.0f, nrm.y, 0.0f)));
        }
        return ids;
    };

    for (std::size_t s = 0; s < S; ++s) {
        if (!segOk[s]) continue;
        const std::size_t ka = s, kb = next(s);
        const float ra = prof[ka].x, rb = prof[kb].x, ya = prof[ka].y, yb = prof[kb].y;
        if (!smooth) {
            for (int i = 0; i < n; ++i) {
                const glm::vec3 d0 = around(i, n), d1 = around(i + 1, n);
                const glm::vec3 a0(ra * d0.x, ya, ra * d0.z), a1(ra * d1.x, ya, ra * d1.z);
                const glm::vec3 b0(rb * d0.x, yb, rb * d0.z), b1(rb * d1.x, yb, rb * d1.z);
                if (ra == 0.0f) b.flatTri(a0, b1, b0);
                else if (rb == 0.0f) b.flatTri(a0, a1, b0);
                else b.flatQuad(a0, a1, b1, b0);
            }
            continue;
        }
        const glm::vec2 na = pointNormal(s, ka, true), nb = pointNormal(s, kb, false);
        if (ra == 0.0f) {
            const std::vector<std::uint32_t> p = pole(ka, na);
            const std::vector<std::uint32_t> B = ring(kb, nb);
            for (int i = 0; i < n; ++i) b.tri(p[i], B[i + 1], B[i]);
        } else if (rb == 0.0f) {
            const std::vector<std::uint32_t> A = ring(ka, na);
            const std::vector<std::uint32_t> p = pole(kb, nb);
            for (int i = 0; i < n; ++i) b.tri(A[i], A[i + 1], p[i]);
        } else {
            const std::vector<std::uint32_t> A = ring(ka, na);
            const std::vector<std::uint32_t> B = ring(kb, nb);
            for (int i = 0; i < n; ++i) b.quad(A[i], A[i + 1], B[i + 1], B[i]);
        }
    }
}

// ---- ear clipping ----------------------------------------------------------------------------

double cross2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

bool inTriangle(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {  // inclusive of the edges
    return cross2(a, b, p) >= 0.0 && cross2(b, c, p) >= 0.0 && cross2(c, a, p) >= 0.0;
}

// Triangulates a simple counter-clockwise polygon; returns CCW triangles as point indices.
// Collinear points are never clipped as ears (they would make zero-area triangles); they end up
// as corners of a neighbouring triangle, so the caps share every edge with the side walls.
std::vector<std::array<std::uint32_t, 3>> earClip(const std::vector<glm::dvec2>& p, double eps) {
    std::vector<std::array<std::uint32_t, 3>> out;
    std::vector<std::uint32_t> idx(p.size());
    std::iota(idx.begin(), idx.end(), 0u);
    while (idx.size() > 3) {
        const std::size_t m = idx.size();
        std::size_t best = m;
        for (std::size_t i = 0; i < m && best == m; ++i) {
            const std::uint32_t a = idx[(i + m - 1) % m], c = idx[i], d = idx[(i + 1) % m];
            if (cross2(p[a], p[c], p[d]) <= eps) continue;  // reflex or collinear
            bool empty = true;
            for (std::size_t j = 0; j < m && empty; ++j) {
                const std::uint32_t q = idx[j];
                if (q == a || q == c || q == d) continue;
                if (p[q] == p[a] || p[q] == p[c] || p[q] == p[d]) continue;  // touching copies
                if (inTriangle(p[q], p[a], p[c], p[d])) empty = false;
            }
            if (empty) best = i;
        }
        if (best == m) {  // not a simple polygon (or numerically degenerate): take the most convex corner
            double bestCross = -1e300;
            for (std::size_t i = 0; i < m; ++i) {
                const double cr = cross2(p[idx[(i + m - 1) % m]], p[idx[i]], p[idx[(i + 1) % m]]);
                if (cr > bestCross) { bestCross = cr; best = i; }
            }
        }
        const std::uint32_t a = idx[(best + m - 1) % m], c = idx[best], d = idx[(best + 1) % m];
        if (cross2(p[a], p[c], p[d]) > eps) out.push_back({a, c, d});
        idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(best));
    }
    if (cross2(p[idx[0]], p[idx[1]], p[idx[2]]) > eps) out.push_back({idx[0], idx[1], idx[2]});
    return out;
}

// ---- mode expansion / winding flips for append() and transform() -------------------------------

bool isPolygonMode(Prim p) {
    return p == Prim::Triangles || p == Prim::TriangleStrip || p == Prim::TriangleFan || p == Prim::Quads ||
           p == Prim::QuadStrip || p == Prim::Polygon;
}

// Vertex ids in draw order.
std::vector<std::uint32_t> drawOrder(const Mesh& m) {
    if (!m.indices.empty()) return m.indices;
    std::vector<std::uint32_t> ids(m.positions.size());
    std::iota(ids.begin(), ids.end(), 0u);
    return ids;
}

// Expands any polygon mode to Triangles indices by GL's rules, dropping the zero-area joins of
// strips (triangles with two identical positions).
void toTriangles(Mesh& m) {
    if (m.mode == Prim::Triangles) return;
    const std::vector<std::uint32_t> v = drawOrder(m);
    std::vector<std::uint32_t> out;
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const glm::vec4 &pa = m.positions[a], &pb = m.positions[b], &pc = m.positions[c];
        if (pa == pb || pb == pc || pa == pc) return;
        out.insert(out.end(), {a, b, c});
    };
    const std::size_t n = v.size();
    switch (m.mode) {
    case Prim::TriangleStrip:
        for (std::size_t i = 0; i + 2 < n; ++i) {
            if (i % 2 == 0) emit(v[i], v[i + 1], v[i + 2]); else emit(v[i + 1], v[i], v[i + 2]);
        }
        break;
    case Prim::TriangleFan:
    case Prim::Polygon:
        for (std::size_t i = 1; i + 1 < n; ++i) emit(v[0], v[i], v[i + 1]);
        break;
    case Prim::Quads:
        for (std::size_t i = 0; i + 3 < n; i += 4) { emit(v[i], v[i + 1], v[i + 2]); emit(v[i], v[i + 2], v[i + 3]); }
        break;
    case Prim::QuadStrip:
        for (std::size_t i = 0; i + 3 < n; i += 2) { emit(v[i], v[i + 1], v[i + 3]); emit(v[i], v[i + 3], v[i + 2]); }
        break;
    default:
        return;
    }
    m.indices = std::move(out);
    m.mode = Prim::Triangles;
}

// Reorders the draw sequence: new element k = old element order[k].
void reorder(Mesh& m, const std::vector<std::size_t>& order) {
    if (!m.indices.empty()) {
        std::vector<std::uint32_t> ids(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) ids[k] = m.indices[order[k]];
        m.indices = std::move(ids);
        return;
    }
    auto apply = [&](auto& arr) {
        if (arr.empty()) return;
        std::remove_reference_t<decltype(arr)> out(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) out[k] = arr[order[k]];
        arr = std::move(out);
    };
    apply(m.positions);
    apply(m.normals);
    apply(m.colors);
    apply(m.texcoords);
}

// Reverses the winding of every polygon, keeping GL's mode.
void flipWinding(Mesh& m) {
    const std::size_t n = m.vertexCount();
    std::vector<std::size_t> order;
    order.reserve(n + 1);
    switch (m.mode) {
    case Prim::Triangles:
        for (std::size_t i = 0; i + 2 < n; i += 3) order.insert(order.end(), {i, i + 2, i + 1});
        for (std::size_t i = n - n % 3; i < n; ++i) order.push_back(i);
        break;
    case Prim::TriangleStrip:  // a leading duplicate shifts every triangle's parity
        if (n == 0) return;
        order.push_back(0);
        for (std::size_t i = 0; i < n; ++i) order.push_back(i);
        break;
    case Prim::TriangleFan:
        if (n == 0) return;
        order.push_back(0);
        for (std::size_t i = n - 1; i >= 1; --i) order.push_back(i);
        break;
    case Prim::Polygon:
        for (std::size_t i = n; i-- > 0;) order.push_back(i);
        break;
    case Prim::Quads:
        for (std::size_t i = 0; i + 3 < n; i += 4) order.insert(order.end(), {i, i + 3, i + 2, i + 1});
        for (std::size_t i = n - n % 4; i < n; ++i) order.push_back(i);
        break;
    case Prim::QuadStrip:
        for (std::size_t i = 0; i + 1 < n; i += 2) order.insert(order.end(), {i + 1, i});
        if (n % 2) order.push_back(n - 1);
        break;
    default:
        return;  // points and lines have no winding
    }
    reorder(m, order);
}

template <typename T>
void padAttr(std::vector<T>& a, std::size_t aCount, const std::vector<T>& b, std::size_t bCount, T dflt) {
    if (a.empty() && b.empty()) return;
    if (a.empty()) a.assign(aCount, dflt);
    if (b.empty()) a.insert(a.end(), bCount, dflt);
    else a.insert(a.end(), b.begin(), b.end());
}

Mesh coneImpl(const char* name, float r0, float r1, float height, int segments, bool caps, bool smooth) {
    if (!nonNegative(r0) || !nonNegative(r1) || !(r0 > 0.0f || r1 > 0.0f) || !positive(height)) return emptyMesh(name);
    const int n = std::max(segments, 3);
    Builder b(name);
    const std::vector<glm::vec2> prof{{r0, 0.0f}, {r1, height}};
    const glm::vec2 slope = glm::normalize(glm::vec2(height, r0 - r1));
    const std::vector<glm::vec2> normals{slope, slope};
    revolveInto(b, prof, false, n, smooth, &normals);
    if (caps) {
        if (r0 > 0.0f) addDisk(b, 0.0f, r0, n, 0.0f, true);
        if (r1 > 0.0f) addDisk(b, 0.0f, r1, n, height, false);
    }
    return std::move(b.m);
}

}  // namespace

// ---- builders ----------------------------------------------------------------------------------

Mesh box(glm::vec3 size, Prim mode) {
    if (mode != Prim::Quads) mode = Prim::Triangles;
    if (!positive(size.x) || !positive(size.y) || !positive(size.z)) return emptyMesh("box", mode);
    const glm::vec3 h = size * 0.5f;
    struct Face { glm::vec3 n, u, v; };  // u x v = n, so (-u-v, +u-v, +u+v, -u+v) is CCW from outside
    static const Face faces[6] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    Builder b("box", mode);
    for (const Face& f : faces) {
        const std::uint32_t a = b.vert(h * (f.n - f.u - f.v), f.n);
        const std::uint32_t c = b.vert(h * (f.n + f.u - f.v), f.n);
        const std::uint32_t d = b.vert(h * (f.n + f.u + f.v), f.n);
        const std::uint32_t e = b.vert(h * (f.n - f.u + f.v), f.n);
        if (mode == Prim::Triangles) b.quad(a, c, d, e);
    }
    return std::move(b.m);
}

Mesh cylinder(float radius, float height, int segments, bool caps, bool smooth, Prim mode) {
    if (mode != Prim::TriangleStrip && mode != Prim::QuadStrip && mode != Prim::Quads) mode = Prim::Triangles;
    if (mode == Prim::Triangles) return coneImpl("cylinder", radius, radius, height, segments, caps, smooth);
    if (!positive(radius) || !positive(height)) return emptyMesh("cylinder", mode);
    const int n = std::max(segments, 3);
    Builder b("cylinder", mode);
    auto top = [&](int i) { const glm::vec3 d = around(i, n); return glm::vec3(radius * d.x, height, radius * d.z); };
    auto bottom = [&](int i) { const glm::vec3 d = around(i, n); return glm::vec3(radius * d.x, 0.0f, radius * d.z); };
    if (mode == Prim::Quads) {
        for (int i = 0; i < n; ++i) {
            const glm::vec3 n0 = smooth ? around(i, n) : aroundMid(i, n);
            const glm::vec3 n1 = smooth ? around(i + 1, n) : aroundMid(i, n);
            b.vert(bottom(i), n0);
            b.vert(bottom(i + 1), n1);
            b.vert(top(i + 1), n1);
            b.vert(top(i), n0);
        }
    } else if (smooth) {  // both strips: pairs (top_i, bottom_i), i = 0..n
        for (int i = 0; i <= n; ++i) {
            b.vert(top(i), around(i, n));
            b.vert(bottom(i), around(i, n));
        }
    } else {
        // Faceted strips: each face has its own two pairs; consecutive faces are joined by
        // zero-area triangles (TriangleStrip) or a zero-area quad (QuadStrip). Groups of 4 keep
        // the triangle strip's parity.
        for (int i = 0; i < n; ++i) {
            const glm::vec3 fn = aroundMid(i, n);
            b.vert(top(i), fn);
            b.vert(bottom(i), fn);
            b.vert(top(i + 1), fn);
            b.vert(bottom(i + 1), fn);
        }
    }
    return std::move(b.m);
}

Mesh cone(float r0, float r1, float height, int segments, bool caps, bool smooth) {
    return coneImpl("cone", r0, r1, height, segments, caps, smooth);
}

Mesh sphere(float radius, int slices, int stacks, bool smooth) {
    if (!positive(radius)) return emptyMesh("sphere");
    const int n = std::max(slices, 3), m = std::max(stacks, 2);
    std::vector<glm::vec2> prof, normals;
    for (int j = 0; j <= m; ++j) {  // bottom pole to top pole
        const double phi = kPi * j / m;
        glm::vec2 nrm(static_cast<float>(std::sin(phi)), static_cast<float>(-std::cos(phi)));
        if (j == 0 || j == m) nrm = glm::vec2(0.0f, j == 0 ? -1.0f : 1.0f);  // exactly on the axis
        normals.push_back(nrm);
        prof.push_back(radius * nrm);
    }
    Builder b("sphere");
    revolveInto(b, prof, false, n, smooth, &normals);
    return std::move(b.m);
}

Mesh torus(float R, float r, int ringSegments, int tubeSegments, bool smooth) {
    if (!positive(R) || !positive(r) || !(r < R)) return emptyMesh("torus");
    const int n = std::max(ringSegments, 3), m = std::max(tubeSegments, 3);
    std::vector<glm::vec2> prof, normals;
    for (int k = 0; k < m; ++k) {  // counter-clockwise in (radius, y), starting at the outer equator
        const double psi = 2.0 * kPi * k / m;
        const glm::vec2 nrm(static_cast<float>(std::cos(psi)), static_cast<float>(std::sin(psi)));
        normals.push_back(nrm);
        prof.push_back(glm::vec2(R, 0.0f) + r * nrm);
    }
    Builder b("torus");
    revolveInto(b, prof, true, n, smooth, &normals);
    return std::move(b.m);
}

Mesh disk(float inner, float outer, int segments, bool down, Prim mode) {
    if (!(inner == 0.0f && (mode == Prim::TriangleFan || mode == Prim::Polygon))) mode = Prim::Triangles;
    if (!nonNegative(inner) || !positive(outer) || !(inner < outer)) return emptyMesh("disk", mode);
    const int n = std::max(segments, 3);
    Builder b("disk", mode);
    if (mode == Prim::Triangles) {
        addDisk(b, inner, outer, n, 0.0f, down);
        return std::move(b.m);
    }
    const glm::vec3 normal(0.0f, down ? -1.0f : 1.0f, 0.0f);
    auto rim = [&](int i) { const glm::vec3 d = around(i, n); return glm::vec3(outer * d.x, 0.0f, outer * d.z); };
    if (mode == Prim::TriangleFan) {
        b.vert(glm::vec3(0.0f), normal);
        for (int k = 0; k <= n; ++k) b.vert(rim(down ? n - k : k), normal);  // rim closed by repeating its first point
    } else {
        for (int k = 0; k < n; ++k) b.vert(rim(down ? n - 1 - k : k), normal);
    }
    return std::move(b.m);
}

Mesh wedge(float w, float h, float d) {
    if (!positive(w) || !positive(h) || !positive(d)) return emptyMesh("wedge");
    Mesh m = extrude({{0.0f, 0.0f}, {w, 0.0f}, {0.0f, h}}, d);
    m.name = "wedge";
    return m;
}

Mesh extrude(const std::vector<glm::vec2>& outline, float depth) {
    if (!positive(depth)) return emptyMesh("extrude");
    std::vector<glm::dvec2> p;
    for (const glm::vec2& q : outline) {
        if (!std::isfinite(q.x) || !std::isfinite(q.y)) return emptyMesh("extrude");
        if (p.empty() || glm::dvec2(q) != p.back()) p.push_back(glm::dvec2(q));
    }
    while (p.size() > 1 && p.front() == p.back()) p.pop_back();  // explicitly closed outline
    if (p.size() < 3) return emptyMesh("extrude");
    double area2 = 0.0, extent = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const glm::dvec2 a = p[i], c = p[(i + 1) % p.size()];
        area2 += a.x * c.y - c.x * a.y;
        extent = std::max({extent, std::abs(a.x - p[0].x), std::abs(a.y - p[0].y)});
    }
    const double eps = 1e-12 * extent * extent;
    if (!(std::abs(area2) > eps)) return emptyMesh("extrude");
    if (area2 < 0.0) std::reverse(p.begin(), p.end());  // clockwise input: made counter-clockwise

    const auto tris = earClip(p, eps);
    const float z0 = -0.5f * depth, z1 = 0.5f * depth;
    const std::size_t n = p.size();
    auto at = [&](std::size_t i, float z) { return glm::vec3(static_cast<float>(p[i % n].x), static_cast<float>(p[i % n].y), z); };
    Builder b("extrude");
    const std::uint32_t front = static_cast<std::uint32_t>(b.m.positions.size());
    for (std::size_t i = 0; i < n; ++i) b.vert(at(i, z1), glm::vec3(0, 0, 1));
    const std::uint32_t back = static_cast<std::uint32_t>(b.m.positions.size());
    for (std::size_t i = 0; i < n; ++i) b.vert(at(i, z0), glm::vec3(0, 0, -1));
    for (const auto& t : tris) {
        b.tri(front + t[0], front + t[1], front + t[2]);
        b.tri(back + t[0], back + t[2], back + t[1]);
    }
    for (std::size_t i = 0; i < n; ++i) b.flatQuad(at(i, z0), at(i + 1, z0), at(i + 1, z1), at(i, z1));
    return std::move(b.m);
}

Mesh revolve(const std::vector<glm::vec2>& profile, int segments, bool smooth) {
    if (profile.size() < 2) return emptyMesh("revolve");
    for (const glm::vec2& q : profile)
        if (!std::isfinite(q.y) || !nonNegative(q.x)) return emptyMesh("revolve");
    Builder b("revolve");
    revolveInto(b, profile, false, std::max(segments, 3), smooth, nullptr);
    return std::move(b.m);
}

void append(Mesh& a, const Mesh& b) {
    if (!isPolygonMode(b.mode) || b.positions.empty()) return;
    if (a.positions.empty()) {
        std::string name = a.name.empty() ? b.name : a.name;
        a = b;
        a.name = std::move(name);
        a.id = 0;
        toTriangles(a);
        return;
    }
    if (!isPolygonMode(a.mode)) return;
    toTriangles(a);
    Mesh bt = b;
    toTriangles(bt);

    const std::size_t na = a.positions.size(), nb = bt.positions.size();
    if (!a.indices.empty() || !bt.indices.empty()) {
        if (a.indices.empty()) a.indices = drawOrder(a);
        const std::vector<std::uint32_t> ids = drawOrder(bt);
        for (std::uint32_t i : ids) a.indices.push_back(i + static_cast<std::uint32_t>(na));
    }
    // Attributes present on one side only are filled with GL's initial current values.
    padAttr(a.normals, na, bt.normals, nb, glm::vec3(0.0f, 0.0f, 1.0f));
    padAttr(a.colors, na, bt.colors, nb, glm::vec4(1.0f));
    padAttr(a.texcoords, na, bt.texcoords, nb, glm::vec2(0.0f));
    a.positions.insert(a.positions.end(), bt.positions.begin(), bt.positions.end());
    a.id = 0;
}

void transform(Mesh& m, const glm::mat4& xf) {
    for (glm::vec4& p : m.positions) p = xf * p;
    const glm::mat3 l(xf);
    const float det = glm::determinant(l);
    if (det != 0.0f) {
        const glm::mat3 nm = glm::transpose(glm::inverse(l));
        for (glm::vec3& n : m.normals) n = safeNormalize(nm * n);
    }
    if (det < 0.0f) flipWinding(m);  // a mirror turns CCW into CW: restore "CCW from outside"
    m.id = 0;
}

}  // namespace lockstep::core::geometry
