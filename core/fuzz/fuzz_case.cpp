// core/fuzz/fuzz_case.cpp — the generator and the shrinker of `lockstep fuzz`.
#include "core/fuzz/fuzz_case.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/models.h"

namespace lockstep::core::fuzz {

using Json = nlohmann::json;

namespace {

// SplitMix64: small, fast, the same on every platform (std distributions are not).
struct Rng {
    std::uint64_t s;
    std::uint64_t next() {
        std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uni() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }       // [0, 1)
    double uni(double lo, double hi) { return lo + (hi - lo) * uni(); }
    int range(int lo, int hi) { return lo + int(next() % std::uint64_t(hi - lo + 1)); }  // [lo, hi]
    bool chance(double p) { return uni() < p; }
    template <typename T>
    const T& pick(const std::vector<T>& v) { return v[next() % v.size()]; }
};

// Short decimals keep the written cases readable; the parser reads exactly these values.
double r4(double v) { return std::round(v * 1e4) / 1e4; }

Json vec(std::initializer_list<double> v) {
    Json a = Json::array();
    for (double x : v) a.push_back(r4(x));
    return a;
}

Json color(Rng& r, double lo = 0.0, double hi = 1.0, bool alpha = true) {
    Json c = vec({r.uni(lo, hi), r.uni(lo, hi), r.uni(lo, hi)});
    if (alpha) c.push_back(r4(r.uni(std::max(lo, 0.0), std::min(hi, 1.0))));
    return c;
}

const std::vector<std::string> kModes = {"GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES", "GL_TRIANGLE_STRIP",
                                         "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"};
const std::vector<std::string> kSubmissions = {"immediate", "glArrayElement", "glDrawArrays", "glDrawElements", "bufferObject"};
const std::vector<std::string> kCompare = {"GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS"};
const std::vector<std::string> kBlend = {"GL_ZERO", "GL_ONE", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
                                         "GL_ONE_MINUS_DST_ALPHA", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR", "GL_ONE_MINUS_DST_COLOR"};
const std::vector<std::string> kPolygonModes = {"GL_FILL", "GL_LINE", "GL_POINT"};
const std::vector<std::string> kCull = {"none", "GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"};
const std::vector<std::string> kFilters = {"GL_NEAREST", "GL_LINEAR"};
const std::vector<std::string> kWraps = {"GL_REPEAT", "GL_CLAMP_TO_EDGE", "GL_MIRRORED_REPEAT"};
const std::vector<std::string> kEnvs = {"GL_MODULATE", "GL_REPLACE", "GL_DECAL"};

struct Gen {
    Rng r;
    std::set<std::string> features;
    void feature(const std::string& f) { features.insert(f); }

    // A point of the geometry; `far` pushes it outside the view now and then, `w` near 0 too.
    Json position(double spread, bool homogeneous) {
        double x = r.uni(-spread, spread), y = r.uni(-spread, spread), z = r.uni(-spread, spread);
        if (homogeneous && r.chance(0.25)) {
            const double w = r.chance(0.5) ? r.uni(0.002, 0.08) * (r.chance(0.2) ? -1 : 1) : r.uni(0.3, 2.5);
            feature(std::fabs(w) < 0.1 ? "w:near-zero" : "w:not-one");
            return vec({x * w, y * w, z * w, w});
        }
        return vec({x, y, z});
    }

    // A convex polygon of n corners in a random plane (quads, polygons): points on an ellipse at
    // increasing angles, so GL's result is defined.
    std::vector<Json> convex(int n, double spread) {
        const double cx = r.uni(-0.6, 0.6) * spread, cy = r.uni(-0.6, 0.6) * spread, cz = r.uni(-0.6, 0.6) * spread;
        const double ax = r.uni(0.2, 1.0) * spread, ay = r.uni(0.2, 1.0) * spread;
        // plane basis from two random rotations
        const double a = r.uni(0, 6.2832), b = r.uni(0, 3.1416);
        const double ux[3] = {std::cos(a), std::sin(a), 0.0};
        const double vx[3] = {-std::sin(a) * std::cos(b), std::cos(a) * std::cos(b), std::sin(b)};
        std::vector<double> angles;
        for (int i = 0; i < n; i++) angles.push_back(r.uni(0, 6.2832));
        std::sort(angles.begin(), angles.end());
        if (r.chance(0.5)) std::reverse(angles.begin(), angles.end());  // either winding
        std::vector<Json> out;
        for (double t : angles) {
            const double p = ax * std::cos(t), q = ay * std::sin(t);
            out.push_back(vec({cx + p * ux[0] + q * vx[0], cy + p * ux[1] + q * vx[1], cz + p * ux[2] + q * vx[2]}));
        }
        return out;
    }

    Json inlineMesh(const std::string& mode, bool textured, bool& hasColors) {
        Json m;
        m["mode"] = mode;
        const double spread = r.chance(0.15) ? r.uni(2.0, 6.0) : r.uni(0.4, 1.4);
        if (spread > 2.0) feature("clip:reaches-outside");
        std::vector<Json> pos;
        auto plain = [&](int n) { for (int i = 0; i < n; i++) pos.push_back(position(spread, true)); };
        if (mode == "GL_POINTS") plain(r.range(1, 12));
        else if (mode == "GL_LINES") plain(2 * r.range(1, 6) + (r.chance(0.1) ? 1 : 0));
        else if (mode == "GL_LINE_LOOP" || mode == "GL_LINE_STRIP") plain(r.range(2, 9));
        else if (mode == "GL_TRIANGLES") plain(3 * r.range(1, 5) + (r.chance(0.1) ? r.range(1, 2) : 0));
        else if (mode == "GL_TRIANGLE_STRIP" || mode == "GL_TRIANGLE_FAN") {
            if (mode == "GL_TRIANGLE_FAN" && r.chance(0.6)) pos = convex(r.range(3, 8), spread);
            else plain(r.range(3, 9));
        } else if (mode == "GL_QUADS") {
            const int quads = r.range(1, 4);
            for (int q = 0; q < quads; q++) for (Json& p : convex(4, spread)) pos.push_back(p);
        } else if (mode == "GL_QUAD_STRIP") {
            // A ribbon: pairs across a strip that bends gently, so each quad stays convex.
            const int quads = r.range(1, 4);
            const double y0 = r.uni(-0.8, 0.8) * spread, z0 = r.uni(-0.5, 0.5), dz = r.uni(-0.3, 0.3), h = r.uni(0.2, 1.0) * spread;
            const bool flip = r.chance(0.5);
            for (int i = 0; i <= quads; i++) {
                const double x = -spread + 2 * spread * i / quads;
                Json a = vec({x, y0, z0 + dz * i}), b = vec({x, y0 + h, z0 + dz * i + r.uni(-0.1, 0.1)});
                pos.push_back(flip ? b : a);
                pos.push_back(flip ? a : b);
            }
        } else {  // GL_POLYGON
            pos = convex(r.range(3, 8), spread);
        }
        const std::size_t n = pos.size();
        m["positions"] = pos;
        if (r.chance(0.7)) {
            Json normals = Json::array();
            const bool unit = r.chance(0.6);
            if (!unit) feature("normals:not-unit");
            for (std::size_t i = 0; i < n; i++) {
                double x = r.uni(-1, 1), y = r.uni(-1, 1), z = r.uni(-1, 1);
                const double len = std::sqrt(x * x + y * y + z * z) + 1e-3;
                const double s = unit ? 1.0 / len : r.uni(0.3, 2.0) / len;
                normals.push_back(vec({x * s, y * s, z * s}));
            }
            m["normals"] = normals;
        }
        hasColors = r.chance(0.45);
        if (hasColors) {
            const bool wide = r.chance(0.3);
            if (wide) feature("color:vertex-outside-0-1");
            feature("color:per-vertex");
            Json colors = Json::array();
            for (std::size_t i = 0; i < n; i++) colors.push_back(wide ? color(r, -0.5, 1.5) : color(r));
            m["colors"] = colors;
        }
        if (textured || r.chance(0.1)) {
            Json tc = Json::array();
            const double lo = r.chance(0.5) ? 0.0 : -1.5, hi = r.chance(0.5) ? 1.0 : 2.5;
            for (std::size_t i = 0; i < n; i++) tc.push_back(vec({r.uni(lo, hi), r.uni(lo, hi)}));
            m["texcoords"] = tc;
        }
        return m;
    }

    Json material() {
        Json m = Json::object();
        if (r.chance(0.3)) m["ambientAndDiffuse"] = color(r);
        else {
            if (r.chance(0.8)) m["ambient"] = color(r);
            if (r.chance(0.9)) m["diffuse"] = color(r);
        }
        if (r.chance(0.7)) m["specular"] = color(r);
        if (r.chance(0.3)) m["emission"] = color(r, 0.0, 0.6);
        if (r.chance(0.85)) {
            const double s = r.chance(0.15) ? 0.0 : r.chance(0.1) ? 128.0 : r.uni(0, 128);
            m["shininess"] = r4(s);
            feature(s == 0 ? "material:shininess-0" : s >= 100 ? "material:shininess-high" : "material:shininess");
        }
        return m;
    }

    Json ops(int maxOps) {
        Json o = Json::array();
        const int n = r.range(0, maxOps);
        for (int i = 0; i < n; i++) {
            const int k = r.range(0, 9);
            if (k < 4) o.push_back(Json::array({"glTranslated", r4(r.uni(-1, 1)), r4(r.uni(-1, 1)), r4(r.uni(-1, 1))}));
            else if (k < 7) o.push_back(Json::array({"glRotated", r4(r.uni(-360, 360)), r4(r.uni(-1, 1)), r4(r.uni(-1, 1)), r4(r.uni(-1, 1)) + 0.01}));
            else if (k < 8) {
                const double s = r.uni(0.3, 1.8);
                const bool mirror = r.chance(0.3);
                if (mirror) feature("xform:mirror");
                o.push_back(Json::array({"glScaled", r4(mirror ? -s : s), r4(s), r4(s)}));
                feature("xform:uniform-scale");
            } else if (k < 9) {
                double sx = r.uni(0.2, 2.0), sy = r.uni(0.2, 2.0), sz = r.uni(0.2, 2.0);
                if (r.chance(0.3)) { sx = -sx; feature("xform:mirror"); }
                o.push_back(Json::array({"glScaled", r4(sx), r4(sy), r4(sz)}));
                feature("xform:non-uniform-scale");
            } else {
                Json m = Json::array({"glMultMatrixd"});
                for (int c = 0; c < 4; c++)
                    for (int rr = 0; rr < 4; rr++) m.push_back(rr == 3 ? (c == 3 ? 1.0 : 0.0) : r4((c == rr ? 1.0 : 0.0) + r.uni(-0.4, 0.4)));
                o.push_back(m);
                feature("xform:multmatrix");
            }
        }
        return o;
    }

    Json state(const std::string& mode, bool lit) {
        Json s = Json::object();
        if (!lit) s["lighting"] = false;
        if (r.chance(0.15)) { s["depthTest"] = false; feature("depth:test-off"); }
        if (r.chance(0.2)) { s["depthFunc"] = r.pick(kCompare); feature("depth:func-" + s["depthFunc"].get<std::string>()); }
        if (r.chance(0.12)) { s["depthMask"] = false; feature("depth:mask-off"); }
        if (r.chance(0.35)) { s["cull"] = r.pick(kCull); feature("cull:" + s["cull"].get<std::string>()); }
        if (r.chance(0.3)) { s["frontFace"] = "GL_CW"; feature("frontface:cw"); }
        if (r.chance(0.35)) { s["shadeModel"] = "GL_FLAT"; feature("shade:flat"); } else feature("shade:smooth");
        if (r.chance(0.2)) { s["normalize"] = true; feature("normalize"); }
        if (r.chance(0.15)) { s["rescaleNormal"] = true; feature("rescale-normal"); }
        if (r.chance(0.3)) {
            s["blend"] = true;
            s["blendFunc"] = Json::array({r.pick(kBlend), r.pick(kBlend)});
            feature("blend");
        }
        if (r.chance(0.2)) {
            s["alphaTest"] = true;
            s["alphaFunc"] = Json::array({r.pick(kCompare), r4(r.chance(0.2) ? double(r.range(0, 255)) / 255.0 : r.uni(0, 1))});
            feature("alpha-test");
        }
        if (mode == "GL_POINTS" || r.chance(0.2)) {
            if (r.chance(0.6)) { s["pointSize"] = r4(r.chance(0.5) ? double(r.range(1, 9)) : r.uni(1, 9)); feature("point-size>1"); }
        }
        const bool lines = mode == "GL_LINES" || mode == "GL_LINE_LOOP" || mode == "GL_LINE_STRIP";
        if (lines || r.chance(0.2)) {
            if (r.chance(0.5)) { s["lineWidth"] = r4(r.chance(0.5) ? double(r.range(1, 6)) : r.uni(1, 6)); feature("line-width>1"); }
        }
        if (r.chance(0.35)) {
            const std::string f = r.pick(kPolygonModes), b = r.chance(0.5) ? f : r.pick(kPolygonModes);
            if (f == b) s["polygonMode"] = f;
            else s["polygonMode"] = {{"front", f}, {"back", b}};
            feature("polygon-mode:" + f);
            if (f != b) feature("polygon-mode:front-back-differ");
        }
        if (r.chance(0.2)) {
            Json po = {{"factor", r4(r.uni(-3, 3))}, {"units", r4(r.uni(-8, 8))}};
            if (r.chance(0.7)) po["fill"] = true; else po["fill"] = false;
            if (r.chance(0.4)) po["line"] = true;
            if (r.chance(0.3)) po["point"] = true;
            s["polygonOffset"] = po;
            feature("polygon-offset");
        }
        if (r.chance(0.5)) {
            const bool wide = r.chance(0.4);
            s["color"] = wide ? color(r, -0.6, 1.6) : color(r);
            if (wide) feature("color:current-outside-0-1");
        }
        return s;
    }

    Json texture() {
        Json t;
        if (r.chance(0.4)) {
            t["checker"] = Json::array({r.range(1, 4), r.range(1, 4)});
            t["colors"] = Json::array({color(r), color(r)});
            feature("texture:checker");
        } else {
            const int w = r.range(1, 8), h = r.range(1, 8);
            t["width"] = w;
            t["height"] = h;
            Json px = Json::array();
            for (int i = 0; i < w * h * 4; i++) px.push_back(r.range(0, 255));
            t["rgba"] = px;
            feature("texture:inline");
        }
        t["minFilter"] = r.pick(kFilters);
        t["magFilter"] = r.pick(kFilters);
        t["wrapS"] = r.pick(kWraps);
        t["wrapT"] = r.pick(kWraps);
        t["env"] = r.pick(kEnvs);
        for (const char* k : {"minFilter", "magFilter"}) feature(std::string("texture:") + k + "-" + t[k].get<std::string>());
        for (const char* k : {"wrapS", "wrapT"}) feature("texture:wrap-" + t[k].get<std::string>());
        feature("texture:env-" + t["env"].get<std::string>());
        return t;
    }

    Json light(int index) {
        Json l;
        l["index"] = index;
        if (r.chance(0.1)) l["enabled"] = false;
        l["ambient"] = color(r, 0.0, 0.5);
        l["diffuse"] = color(r);
        l["specular"] = color(r);
        const bool positional = r.chance(0.6);
        if (positional) l["position"] = vec({r.uni(-4, 4), r.uni(-4, 4), r.uni(-4, 4), 1.0});
        else {
            double x = r.uni(-1, 1), y = r.uni(-1, 1), z = r.uni(-1, 1);
            if (std::fabs(x) + std::fabs(y) + std::fabs(z) < 0.1) z = 1;
            l["position"] = vec({x, y, z, 0.0});
        }
        feature(positional ? "light:positional" : "light:directional");
        if (positional && r.chance(0.4)) {
            l["spotDirection"] = vec({r.uni(-1, 1), r.uni(-1, 1), r.uni(-1, 1) - 0.05});
            l["spotCutoff"] = r4(r.chance(0.1) ? 90.0 : r.uni(0, 90));
            l["spotExponent"] = r4(r.chance(0.2) ? 0.0 : r.uni(0, 128));
            feature("light:spot");
        }
        if (positional && r.chance(0.4)) {
            l["attenuation"] = vec({r.uni(0, 2), r.uni(0, 1), r.uni(0, 0.5)});
            if (l["attenuation"] == vec({0, 0, 0})) l["attenuation"][0] = 1.0;
            feature("light:attenuated");
        }
        const int where = r.range(0, 2);
        if (where == 1) { l["modelview"] = "eye"; feature("light:eye-space"); }
        else if (where == 2) { l["modelview"] = ops(2); feature("light:own-modelview"); }
        return l;
    }

    void camera(Json& c) {
        const int p = r.range(0, 9);
        const double aspect = c["size"][0].get<double>() / c["size"][1].get<double>();
        if (p < 4) {
            c["projection"] = Json::array({Json::array({"gluPerspective", r4(r.uni(20, 90)), r4(aspect * r.uni(0.7, 1.4)), r4(r.uni(0.3, 2.5)), r4(r.uni(6, 30))})});
            feature("projection:perspective");
        } else if (p < 6) {
            const double n = r.uni(0.3, 2.0), w = r.uni(0.2, 1.0) * n;
            c["projection"] = Json::array({Json::array({"glFrustum", r4(-w * r.uni(0.5, 1.5)), r4(w * r.uni(0.5, 1.5)), r4(-w * r.uni(0.5, 1.5)), r4(w * r.uni(0.5, 1.5)), r4(n), r4(n + r.uni(3, 30))})});
            feature("projection:frustum");
        } else if (p < 8) {
            const double s = r.uni(1.0, 3.5);
            c["projection"] = Json::array({Json::array({"glOrtho", r4(-s * aspect), r4(s * aspect * r.uni(0.6, 1.2)), r4(-s), r4(s * r.uni(0.6, 1.2)), r4(r.uni(-2, 2)), r4(r.uni(6, 20))})});
            feature("projection:ortho");
        } else if (p < 9) {
            // The manual's Zs perspective: glOrtho then glMultMatrixd(P) with P[2][3] = -1/zs.
            const double zs = r.uni(3, 12), s = r.uni(1.5, 3.0);
            Json m = Json::array({"glMultMatrixd", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, r4(-1.0 / zs), 0, 0, 0, 1});
            c["projection"] = Json::array({Json::array({"glOrtho", r4(-s), r4(s), r4(-s), r4(s), r4(-8), r4(8)}), m});
            feature("projection:zs-perspective");
        } else {
            c["projection"] = Json::array({Json::array({"gluOrtho2D", r4(-r.uni(1, 3)), r4(r.uni(1, 3)), r4(-r.uni(1, 3)), r4(r.uni(1, 3))})});
            feature("projection:ortho2d");
        }
        const double d = r.uni(2.5, 7.0), az = r.uni(0, 6.2832), el = r.uni(-1.2, 1.2);
        if (r.chance(0.75)) {
            c["view"] = Json::array({Json::array({"gluLookAt", r4(d * std::cos(el) * std::sin(az)), r4(d * std::sin(el)), r4(d * std::cos(el) * std::cos(az)),
                                                  r4(r.uni(-0.3, 0.3)), r4(r.uni(-0.3, 0.3)), r4(r.uni(-0.3, 0.3)), r4(r.uni(-0.3, 0.3)), 1, r4(r.uni(-0.3, 0.3))})});
            feature("view:lookat");
        } else {
            c["view"] = Json::array({Json::array({"glTranslated", r4(r.uni(-0.5, 0.5)), r4(r.uni(-0.5, 0.5)), r4(-d)}),
                                     Json::array({"glRotated", r4(r.uni(-90, 90)), 1, 0, 0}), Json::array({"glRotated", r4(r.uni(-180, 180)), 0, 1, 0})});
            feature("view:translate-rotate");
        }
    }

    Json node(int depth, bool& anyTextured) {
        Json n;
        n["name"] = "n" + std::to_string(r.range(0, 999));
        Json o = ops(3);
        if (!o.empty()) n["ops"] = o;
        const bool builtin = r.chance(0.2);
        const bool lit = r.chance(0.65);
        const bool textured = r.chance(0.25);
        bool hasColors = false;
        std::string mode;
        if (builtin) {
            static const std::vector<std::string> kinds = {"box", "sphere", "cylinder", "cone", "torus", "disk", "wedge"};
            const std::string k = r.pick(kinds);
            Json m = {{"builtin", k}};
            if (k == "box") m["size"] = vec({r.uni(0.3, 1.5), r.uni(0.3, 1.5), r.uni(0.3, 1.5)});
            if (k == "box" && r.chance(0.4)) m["mode"] = "GL_QUADS";
            if (k == "sphere") { m["radius"] = r4(r.uni(0.3, 1.2)); m["slices"] = r.range(3, 14); m["stacks"] = r.range(3, 8); }
            if (k == "cylinder") { m["radius"] = r4(r.uni(0.2, 0.8)); m["height"] = r4(r.uni(0.3, 1.5)); m["segments"] = r.range(3, 16); if (r.chance(0.4)) m["mode"] = "GL_QUAD_STRIP"; }
            if (k == "disk" && r.chance(0.4)) m["mode"] = "GL_TRIANGLE_FAN";
            n["mesh"] = m;
            mode = m.contains("mode") ? m["mode"].get<std::string>() : "GL_TRIANGLES";
            feature("mesh:builtin-" + k);
        } else {
            mode = r.pick(kModes);
            n["mesh"] = inlineMesh(mode, textured, hasColors);
            const std::size_t count = n["mesh"]["positions"].size();
            if (r.chance(0.35)) {  // indexed: a permutation with repeats, or the identity
                Json ix = Json::array();
                for (std::size_t i = 0; i < count; i++) ix.push_back(r.chance(0.7) ? int(i) : r.range(0, int(count) - 1));
                if (r.chance(0.3)) std::reverse(ix.begin(), ix.end());
                n["mesh"]["indices"] = ix;
                feature("indexed");
            } else {
                feature("non-indexed");
            }
        }
        feature("prim:" + mode);
        const std::string sub = r.pick(kSubmissions);
        n["submission"] = sub;
        feature("submission:" + sub);
        if (r.chance(0.75)) n["material"] = material();
        if (r.chance(0.25)) { n["backMaterial"] = material(); feature("material:back"); }
        n["state"] = state(mode, lit);
        if (n["state"].empty()) n.erase("state");
        if (textured && !builtin && n["mesh"].contains("texcoords")) {
            n["texture"] = texture();
            anyTextured = true;
        }
        (void)hasColors;
        if (depth < 2 && r.chance(0.25)) {
            Json kids = Json::array();
            for (int i = r.range(1, 2); i > 0; i--) kids.push_back(node(depth + 1, anyTextured));
            n["children"] = kids;
            feature("node:children");
        }
        return n;
    }

    Json generated() {
        Json c;
        int w = r.range(1, 72), h = r.range(1, 72);
        if (r.chance(0.6)) { w = r.range(16, 72); h = r.range(16, 72); }
        c["size"] = Json::array({w, h});
        if ((w | h) & 1) feature("size:odd");
        if (r.chance(0.6)) c["clear"] = {{"color", color(r)}, {"depth", r4(r.chance(0.7) ? 1.0 : r.uni(0.2, 1.0))}};
        if (r.chance(0.3)) {
            const int vw = r.range(1, w + w / 2), vh = r.range(1, h + h / 2);
            c["viewport"] = Json::array({r.range(-w / 4, w - 1), r.range(-h / 4, h - 1), vw, vh});
            feature("viewport:sub-rectangle");
        }
        if (r.chance(0.25)) {
            c["depthRange"] = vec({r.uni(0, 0.6), r.uni(0.4, 1.0)});
            if (r.chance(0.2)) c["depthRange"] = vec({r.uni(0.5, 1), r.uni(0, 0.5)});
            feature("depth-range");
        }
        camera(c);
        if (r.chance(0.5)) {
            c["lightModel"] = Json::object();
            if (r.chance(0.6)) c["lightModel"]["ambient"] = color(r, 0, 0.6);
            if (r.chance(0.4)) { c["lightModel"]["localViewer"] = true; feature("light-model:local-viewer"); }
            if (r.chance(0.4)) { c["lightModel"]["twoSide"] = true; feature("light-model:two-side"); }
        }
        const int lights = r.chance(0.1) ? 0 : r.range(1, 8);
        feature("lights:" + std::to_string(lights));
        if (lights > 0) {
            std::vector<int> idx = {0, 1, 2, 3, 4, 5, 6, 7};
            for (int i = 7; i > 0; i--) std::swap(idx[std::size_t(i)], idx[std::size_t(r.range(0, i))]);
            Json ls = Json::array();
            for (int i = 0; i < lights; i++) ls.push_back(light(idx[std::size_t(i)]));
            c["lights"] = ls;
        }
        bool anyTextured = false;
        Json nodes = Json::array();
        for (int i = r.range(1, 5); i > 0; i--) nodes.push_back(node(0, anyTextured));
        c["nodes"] = nodes;
        if (anyTextured && r.chance(0.3)) {
            c["textureMatrix"] = Json::array({Json::array({"glTranslated", r4(r.uni(-0.5, 0.5)), r4(r.uni(-0.5, 0.5)), 0}),
                                              Json::array({"glRotated", r4(r.uni(-90, 90)), 0, 0, 1}), Json::array({"glScaled", r4(r.uni(0.5, 2)), r4(r.uni(0.5, 2)), 1})});
            feature("texture:matrix");
        }
        return c;
    }

    Json model() {
        const auto& models = builtinModels();
        const ModelInfo& m = models[r.next() % models.size()];
        const Scene scene = m.build();
        Json c;
        const int s = r.chance(0.35) ? 512 : r.range(40, 300);
        c["size"] = Json::array({s, r.chance(0.7) ? s : r.range(40, 300)});
        Json sc = {{"model", m.name}, {"time", r4(r.uni(0, std::max(scene.duration, 1.0) * 1.5))}};
        if (!scene.controls.empty() && r.chance(0.6)) {
            Json ctl = Json::object();
            for (const Control& k : scene.controls) {
                if (r.chance(0.5)) continue;
                const int x = r.range(0, 4);
                ctl[k.name] = r4(x == 0 ? k.min : x == 1 ? k.max : r.uni(k.min, k.max));
            }
            if (!ctl.empty()) sc["controls"] = ctl;
            feature("model:controls");
        }
        c["scene"] = sc;
        feature("model:" + m.name);
        return c;
    }
};

}  // namespace

const std::vector<std::string>& featureNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& m : kModes) n.push_back("prim:" + m);
        for (const auto& s : kSubmissions) n.push_back("submission:" + s);
        for (const char* f : {"indexed", "non-indexed", "polygon-mode:GL_FILL", "polygon-mode:GL_LINE", "polygon-mode:GL_POINT",
                              "polygon-mode:front-back-differ", "cull:none", "cull:GL_FRONT", "cull:GL_BACK", "cull:GL_FRONT_AND_BACK",
                              "frontface:cw", "shade:flat", "shade:smooth", "viewport:sub-rectangle", "depth-range", "clip:reaches-outside",
                              "w:near-zero", "w:not-one", "xform:mirror", "xform:uniform-scale", "xform:non-uniform-scale", "xform:multmatrix",
                              "light:directional", "light:positional", "light:spot", "light:attenuated", "light:eye-space", "light:own-modelview",
                              "light-model:local-viewer", "light-model:two-side", "material:back", "material:shininess-0", "material:shininess",
                              "material:shininess-high", "color:per-vertex", "color:vertex-outside-0-1", "color:current-outside-0-1",
                              "normals:not-unit", "normalize", "rescale-normal", "texture:checker", "texture:inline", "texture:minFilter-GL_NEAREST",
                              "texture:minFilter-GL_LINEAR", "texture:magFilter-GL_NEAREST", "texture:magFilter-GL_LINEAR", "texture:wrap-GL_REPEAT",
                              "texture:wrap-GL_CLAMP_TO_EDGE", "texture:wrap-GL_MIRRORED_REPEAT", "texture:env-GL_MODULATE", "texture:env-GL_REPLACE",
                              "texture:env-GL_DECAL", "texture:matrix", "blend", "alpha-test", "depth:test-off", "depth:mask-off",
                              "point-size>1", "line-width>1", "polygon-offset", "size:odd", "projection:perspective", "projection:frustum",
                              "projection:ortho", "projection:ortho2d", "projection:zs-perspective", "view:lookat", "view:translate-rotate",
                              "node:children", "model:controls"})
            n.push_back(f);
        for (const auto& c : kCompare) n.push_back("depth:func-" + c);
        for (int i = 0; i <= 8; i++) n.push_back("lights:" + std::to_string(i));
        for (const auto& m : builtinModels()) n.push_back("model:" + m.name);
        return n;
    }();
    return names;
}

Generated generateCase(std::uint64_t seed, std::uint64_t index, double modelShare) {
    Gen g{Rng{seed * 0x9E3779B97F4A7C15ull ^ (index + 1) * 0xD1B54A32D192ED03ull}, {}};
    g.r.next();
    Generated out;
    out.doc = g.r.chance(modelShare) ? g.model() : g.generated();
    out.doc["name"] = "fuzz/s" + std::to_string(seed) + "_" + std::to_string(index);
    out.doc["section"] = "fuzz";
    out.features.assign(g.features.begin(), g.features.end());
    return out;
}

// ---------------------------------------------------------------------------------------------
// Shrinking

namespace {

// Vertices per primitive for modes whose primitives are independent (0: a connected mode).
int primSize(const std::string& mode) {
    if (mode == "GL_POINTS") return 1;
    if (mode == "GL_LINES") return 2;
    if (mode == "GL_TRIANGLES") return 3;
    if (mode == "GL_QUADS") return 4;
    return 0;
}
int minVertices(const std::string& mode) {
    if (mode == "GL_POINTS") return 1;
    if (mode == "GL_LINES" || mode == "GL_LINE_STRIP" || mode == "GL_LINE_LOOP") return 2;
    if (mode == "GL_QUADS" || mode == "GL_QUAD_STRIP") return 4;
    return 3;
}

// Removes vertices [first, first + count) from an inline mesh (every per-vertex array; indices
// that point at them are dropped, the others renumbered).
Json dropVertices(const Json& mesh, std::size_t first, std::size_t count) {
    Json m = mesh;
    for (const char* k : {"positions", "normals", "colors", "texcoords"}) {
        if (!m.contains(k)) continue;
        Json a = Json::array();
        for (std::size_t i = 0; i < m[k].size(); i++)
            if (i < first || i >= first + count) a.push_back(m[k][i]);
        m[k] = a;
    }
    return m;
}

// All nodes of the tree (pointers into `doc`), depth first.
void collectNodes(Json& nodes, std::vector<Json*>& out) {
    for (Json& n : nodes) {
        out.push_back(&n);
        if (n.contains("children")) collectNodes(n["children"], out);
    }
}

void erasePath(Json& nodes, const std::vector<std::size_t>& path, std::size_t level = 0) {
    if (level + 1 == path.size()) { nodes.erase(path[level]); return; }
    Json& n = nodes[path[level]];
    erasePath(n["children"], path, level + 1);
    if (n["children"].empty()) n.erase("children");
}

void nodePaths(const Json& nodes, std::vector<std::size_t>& prefix, std::vector<std::vector<std::size_t>>& out) {
    for (std::size_t i = 0; i < nodes.size(); i++) {
        prefix.push_back(i);
        out.push_back(prefix);
        if (nodes[i].contains("children")) nodePaths(nodes[i]["children"], prefix, out);
        prefix.pop_back();
    }
}

}  // namespace

namespace {

Json opsJson(const Ops& ops) {
    Json a = Json::array();
    for (const Op& op : ops) {
        Json o = Json::array({opName(op.kind)});
        for (int i = 0; i < opArgCount(op.kind); i++) o.push_back(op.v[std::size_t(i)]);
        a.push_back(o);
    }
    return a;
}
Json v4(const glm::vec4& v) { return Json::array({v.x, v.y, v.z, v.w}); }
Json v3(const glm::vec3& v) { return Json::array({v.x, v.y, v.z}); }
const char* compareName(CompareFunc f) { return kCompare[std::size_t(f)].c_str(); }

Json materialJson(const Material& m) {
    return {{"ambient", v4(m.ambient)}, {"diffuse", v4(m.diffuse)}, {"specular", v4(m.specular)}, {"emission", v4(m.emission)}, {"shininess", m.shininess}};
}

Json stateJson(const RenderState& s) {
    static const char* const cull[] = {"none", "GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"};
    Json j = {{"depthTest", s.depthTest}, {"depthFunc", compareName(s.depthFunc)}, {"depthMask", s.depthMask}, {"cull", cull[int(s.cull)]},
              {"frontFace", s.frontFace == FrontFace::CCW ? "GL_CCW" : "GL_CW"}, {"shadeModel", s.shadeModel == ShadeModel::Smooth ? "GL_SMOOTH" : "GL_FLAT"},
              {"lighting", s.lighting}, {"normalize", s.normalize}, {"rescaleNormal", s.rescaleNormal}, {"blend", s.blend},
              {"blendFunc", Json::array({kBlend[std::size_t(s.blendSrc)], kBlend[std::size_t(s.blendDst)]})}, {"alphaTest", s.alphaTest},
              {"alphaFunc", Json::array({compareName(s.alphaFunc), s.alphaRef})}, {"pointSize", s.pointSize}, {"lineWidth", s.lineWidth},
              {"polygonMode", {{"front", kPolygonModes[std::size_t(s.polygonFront)]}, {"back", kPolygonModes[std::size_t(s.polygonBack)]}}},
              {"color", v4(s.color)}};
    if (s.polygonOffsetFill || s.polygonOffsetLine || s.polygonOffsetPoint || s.polygonOffsetFactor != 0 || s.polygonOffsetUnits != 0)
        j["polygonOffset"] = {{"factor", s.polygonOffsetFactor}, {"units", s.polygonOffsetUnits}, {"fill", s.polygonOffsetFill},
                              {"line", s.polygonOffsetLine}, {"point", s.polygonOffsetPoint}};
    return j;
}

Json meshJson(const Mesh& m) {
    Json j;
    j["mode"] = kModes[std::size_t(m.mode)];
    Json p = Json::array();
    for (const glm::vec4& v : m.positions) p.push_back(v.w == 1.0f ? v3(glm::vec3(v)) : v4(v));
    j["positions"] = p;
    if (!m.normals.empty()) { Json a = Json::array(); for (const auto& n : m.normals) a.push_back(v3(n)); j["normals"] = a; }
    if (!m.colors.empty()) { Json a = Json::array(); for (const auto& c : m.colors) a.push_back(v4(c)); j["colors"] = a; }
    if (!m.texcoords.empty()) { Json a = Json::array(); for (const auto& t : m.texcoords) a.push_back(Json::array({t.x, t.y})); j["texcoords"] = a; }
    if (!m.indices.empty()) j["indices"] = m.indices;
    return j;
}

Json textureJson(const Texture& t, TexEnv env) {
    static const char* const filters[] = {"GL_NEAREST", "GL_LINEAR"};
    return {{"width", t.width}, {"height", t.height}, {"rgba", t.rgba}, {"minFilter", filters[int(t.minFilter)]}, {"magFilter", filters[int(t.magFilter)]},
            {"wrapS", kWraps[std::size_t(t.wrapS)]}, {"wrapT", kWraps[std::size_t(t.wrapT)]}, {"env", kEnvs[std::size_t(env)]}};
}

}  // namespace

Json frameToCase(const Frame& f, const std::string& name) {
    Json c;
    c["name"] = name;
    c["size"] = Json::array({f.width, f.height});
    c["clear"] = {{"color", v4(f.clearColor)}, {"depth", f.clearDepth}};
    if (f.viewport.width > 0 && f.viewport.height > 0) c["viewport"] = Json::array({f.viewport.x, f.viewport.y, f.viewport.width, f.viewport.height});
    c["depthRange"] = Json::array({f.depthNear, f.depthFar});
    c["projection"] = opsJson(f.projection);
    c["view"] = opsJson(f.view);
    if (!f.textureMatrix.empty()) c["textureMatrix"] = opsJson(f.textureMatrix);
    c["lightModel"] = {{"ambient", v4(f.lightModel.ambient)}, {"localViewer", f.lightModel.localViewer}, {"twoSide", f.lightModel.twoSide}};
    Json lights = Json::array();
    for (std::size_t i = 0; i < f.lights.size(); i++) {
        const Light& l = f.lights[i];
        if (!l.enabled) continue;
        lights.push_back({{"index", i}, {"ambient", v4(l.ambient)}, {"diffuse", v4(l.diffuse)}, {"specular", v4(l.specular)},
                          {"position", v4(l.position)}, {"spotDirection", v3(l.spotDirection)}, {"spotExponent", l.spotExponent},
                          {"spotCutoff", l.spotCutoff}, {"attenuation", Json::array({l.constantAttenuation, l.linearAttenuation, l.quadraticAttenuation})},
                          {"modelview", opsJson(l.modelview)}});
    }
    if (!lights.empty()) c["lights"] = lights;
    Json nodes = Json::array();
    for (const Draw& d : f.draws) {
        Json leaf;
        leaf["name"] = d.name;
        leaf["mesh"] = meshJson(*d.mesh);
        leaf["material"] = materialJson(d.front);
        leaf["backMaterial"] = materialJson(d.back);
        leaf["state"] = stateJson(d.state);
        leaf["submission"] = kSubmissions[std::size_t(d.submission)];
        if (d.texture) leaf["texture"] = textureJson(*d.texture, d.texEnv);
        // The chain: one node per level (glPushMatrix + its ops), the mesh on the last.
        Json node = leaf;
        for (std::size_t k = d.chain.size(); k-- > 0;) {
            Json level = k + 1 == d.chain.size() ? node : Json{{"name", d.chain[k].node}, {"children", Json::array({node})}};
            if (!d.chain[k].ops.empty()) level["ops"] = opsJson(d.chain[k].ops);
            node = level;
        }
        nodes.push_back(node);
    }
    c["nodes"] = nodes;
    if (nodes.empty()) c.erase("nodes");
    return c;
}

std::size_t caseWeight(const Json& doc) {
    if (doc.is_array() || doc.is_object()) {
        std::size_t n = 1;
        for (const Json& v : doc) n += caseWeight(v);
        return n;
    }
    return 1;
}

std::vector<Json> shrinkCandidates(const Json& doc) {
    std::vector<Json> out;
    auto push = [&](Json j) { if (j != doc) out.push_back(std::move(j)); };

    if (doc.contains("scene")) {  // a built-in model: keep fewer of its draws and lights
        const Json& sc = doc["scene"];
        for (const char* key : {"draws", "lights"}) {
            if (!sc.contains(key)) continue;
            const Json& keep = sc[key];
            const std::size_t n = keep.size();
            if (n > 1) {
                for (std::size_t half : {n / 2, n - n / 2}) {
                    Json a = doc, b = doc;
                    a["scene"][key] = Json(std::vector<Json>(keep.begin(), keep.begin() + std::ptrdiff_t(half)));
                    b["scene"][key] = Json(std::vector<Json>(keep.begin() + std::ptrdiff_t(half), keep.end()));
                    push(a);
                    push(b);
                }
            }
            for (std::size_t i = 0; i < n; i++) {
                Json a = doc;
                a["scene"][key].erase(i);
                push(a);
            }
        }
        if (sc.contains("controls")) { Json a = doc; a["scene"].erase("controls"); push(a); }
        return out;
    }

    // Nodes: half of the top level, then each node (children go with their parent).
    if (doc.contains("nodes")) {
        const Json& nodes = doc["nodes"];
        const std::size_t n = nodes.size();
        if (n > 2) {
            Json a = doc, b = doc;
            a["nodes"] = Json(std::vector<Json>(nodes.begin(), nodes.begin() + std::ptrdiff_t(n / 2)));
            b["nodes"] = Json(std::vector<Json>(nodes.begin() + std::ptrdiff_t(n / 2), nodes.end()));
            push(a);
            push(b);
        }
        std::vector<std::vector<std::size_t>> paths;
        std::vector<std::size_t> prefix;
        nodePaths(nodes, prefix, paths);
        if (paths.size() > 1)
            for (const auto& p : paths) {
                Json a = doc;
                erasePath(a["nodes"], p);
                if (!a["nodes"].empty()) push(a);
            }
    }
    // Lights: all, then each.
    if (doc.contains("lights")) {
        Json a = doc;
        a.erase("lights");
        push(a);
        for (std::size_t i = 0; i < doc["lights"].size() && doc["lights"].size() > 1; i++) {
            Json b = doc;
            b["lights"].erase(i);
            push(b);
        }
    }
    // Frame-level state back to GL's defaults.
    for (const char* k : {"textureMatrix", "viewport", "depthRange", "lightModel", "clear"}) {
        if (!doc.contains(k)) continue;
        Json a = doc;
        a.erase(k);
        push(a);
    }
    if (doc.contains("lightModel"))
        for (auto it = doc["lightModel"].begin(); it != doc["lightModel"].end(); ++it) {
            Json a = doc;
            a["lightModel"].erase(it.key());
            push(a);
        }
    // Per node: primitives, arrays, state keys, texture, materials, ops.
    Json base = doc;
    std::vector<Json*> all;
    if (base.contains("nodes")) collectNodes(base["nodes"], all);
    for (std::size_t ni = 0; ni < all.size(); ni++) {
        auto variant = [&](auto&& edit) {
            Json a = doc;
            std::vector<Json*> nodes;
            collectNodes(a["nodes"], nodes);
            if (edit(*nodes[ni])) push(a);
        };
        const Json& node = *all[ni];
        if (node.contains("mesh") && node["mesh"].contains("positions")) {
            const Json& mesh = node["mesh"];
            const std::string mode = mesh.contains("mode") ? mesh["mode"].get<std::string>() : "GL_TRIANGLES";
            const std::size_t count = mesh["positions"].size();
            const bool indexed = mesh.contains("indices");
            if (indexed) {
                const Json& ix = mesh["indices"];
                const int ps = std::max(primSize(mode), 1);
                if (primSize(mode) > 0 && ix.size() >= 4 * std::size_t(ps)) {  // halves first
                    const std::size_t half = ix.size() / std::size_t(ps) / 2 * std::size_t(ps);
                    variant([&](Json& n) { auto& a = n["mesh"]["indices"]; a.erase(a.begin(), a.begin() + std::ptrdiff_t(half)); return true; });
                    variant([&](Json& n) { auto& a = n["mesh"]["indices"]; a.erase(a.begin() + std::ptrdiff_t(half), a.end()); return true; });
                }
                for (std::size_t i = 0; i + std::size_t(ps) <= ix.size() && ix.size() > std::size_t(minVertices(mode)); i += std::size_t(ps))
                    variant([&](Json& n) { auto& a = n["mesh"]["indices"]; a.erase(a.begin() + std::ptrdiff_t(i), a.begin() + std::ptrdiff_t(i + std::size_t(ps))); return true; });
                variant([&](Json& n) { n["mesh"].erase("indices"); return true; });
            } else {
                const int ps = primSize(mode);
                if (ps > 0 && count >= 4 * std::size_t(ps)) {  // halves first (large meshes)
                    const std::size_t prims = count / std::size_t(ps), half = prims / 2 * std::size_t(ps);
                    variant([&](Json& n) { n["mesh"] = dropVertices(n["mesh"], 0, half); return true; });
                    variant([&](Json& n) { n["mesh"] = dropVertices(n["mesh"], half, count - half); return true; });
                }
                if (ps > 0) {
                    for (std::size_t i = 0; i + std::size_t(ps) <= count && count > std::size_t(ps); i += std::size_t(ps))
                        variant([&](Json& n) { n["mesh"] = dropVertices(n["mesh"], i, std::size_t(ps)); return true; });
                    if (count % std::size_t(ps) != 0)
                        variant([&](Json& n) { n["mesh"] = dropVertices(n["mesh"], count - count % std::size_t(ps), count % std::size_t(ps)); return true; });
                } else if (count > std::size_t(minVertices(mode))) {
                    const std::size_t step = mode == "GL_QUAD_STRIP" ? 2 : 1;
                    variant([&](Json& n) { n["mesh"] = dropVertices(n["mesh"], count - step, step); return true; });
                    if (mode != "GL_POLYGON" && mode != "GL_TRIANGLE_FAN") variant([&](Json& n) { n["mesh"] = dropVertices(n["mesh"], 0, step); return true; });
                }
            }
            for (const char* k : {"normals", "colors"})
                if (mesh.contains(k)) variant([&](Json& n) { n["mesh"].erase(k); return true; });
            if (mesh.contains("texcoords") && !node.contains("texture")) variant([&](Json& n) { n["mesh"].erase("texcoords"); return true; });
        }
        if (node.contains("texture")) variant([&](Json& n) { n.erase("texture"); return true; });
        if (node.contains("texture"))
            for (const char* k : {"minFilter", "magFilter", "wrapS", "wrapT", "env"})
                if (node["texture"].contains(k)) variant([&](Json& n) { n["texture"].erase(k); return true; });
        if (node.contains("state"))
            for (auto it = node["state"].begin(); it != node["state"].end(); ++it) {
                const std::string key = it.key();
                variant([&](Json& n) { n["state"].erase(key); if (n["state"].empty()) n.erase("state"); return true; });
            }
        for (const char* k : {"backMaterial", "material", "submission"})
            if (node.contains(k)) variant([&](Json& n) { n.erase(k); return true; });
        if (node.contains("material") && node["material"].is_object())
            for (auto it = node["material"].begin(); it != node["material"].end(); ++it) {
                const std::string key = it.key();
                variant([&](Json& n) { n["material"].erase(key); return true; });
            }
        if (node.contains("ops"))
            for (std::size_t i = 0; i < node["ops"].size(); i++)
                variant([&](Json& n) { n["ops"].erase(i); if (n["ops"].empty()) n.erase("ops"); return true; });
    }
    // Light details back to defaults.
    if (doc.contains("lights"))
        for (std::size_t li = 0; li < doc["lights"].size(); li++)
            for (auto it = doc["lights"][li].begin(); it != doc["lights"][li].end(); ++it) {
                const std::string key = it.key();
                if (key == "index") continue;
                Json a = doc;
                a["lights"][li].erase(key);
                push(a);
            }
    return out;
}

}  // namespace lockstep::core::fuzz
