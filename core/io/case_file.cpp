// core/io/case_file.cpp — JSON case files into Frames, with every key checked.
#include "core/io/case_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/geometry.h"
#include "core/models.h"
#include "core/scene.h"

namespace lockstep::core::io {

namespace {

using Json = nlohmann::json;

// Thrown inside the parser only; turned into a Status at the entry points.
struct CaseError {
    std::string path, what;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw CaseError{path, what}; }

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}

// Checks that `j` is an object whose keys are all in `allowed`.
void keys(const Json& j, const std::string& path, const std::vector<std::string>& allowed) {
    if (!j.is_object()) fail(path, "expected an object");
    for (auto it = j.begin(); it != j.end(); ++it)
        if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
            fail(path.empty() ? it.key() : path + "." + it.key(), "unknown key (expected one of: " + join(allowed) + ")");
}

std::string sub(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string idx(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

double number(const Json& j, const std::string& path) {
    if (!j.is_number()) fail(path, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "expected a finite number");
    return v;
}

double numberIn(const Json& j, const std::string& path, double lo, double hi) {
    const double v = number(j, path);
    if (v < lo || v > hi) {
        std::ostringstream os;
        os << "expected a number in [" << lo << ", " << hi << "], got " << v;
        fail(path, os.str());
    }
    return v;
}

int integer(const Json& j, const std::string& path, int lo, int hi) {
    if (!j.is_number_integer()) fail(path, "expected an integer");
    const long long v = j.get<long long>();
    if (v < lo || v > hi) fail(path, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
    return int(v);
}

bool boolean(const Json& j, const std::string& path) {
    if (!j.is_boolean()) fail(path, "expected true or false");
    return j.get<bool>();
}

std::string text(const Json& j, const std::string& path) {
    if (!j.is_string()) fail(path, "expected a string");
    return j.get<std::string>();
}

std::vector<double> numbers(const Json& j, const std::string& path, std::size_t lo, std::size_t hi) {
    if (!j.is_array()) fail(path, "expected an array of numbers");
    if (j.size() < lo || j.size() > hi)
        fail(path, "expected " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi)) + " numbers, got " + std::to_string(j.size()));
    std::vector<double> v;
    for (std::size_t i = 0; i < j.size(); i++) v.push_back(number(j[i], idx(path, i)));
    return v;
}

glm::vec4 vec4(const Json& j, const std::string& path, float w = 1.0f) {
    const auto v = numbers(j, path, 3, 4);
    return {float(v[0]), float(v[1]), float(v[2]), v.size() == 4 ? float(v[3]) : w};
}
glm::vec3 vec3(const Json& j, const std::string& path) {
    const auto v = numbers(j, path, 3, 3);
    return {float(v[0]), float(v[1]), float(v[2])};
}

template <typename E>
E choice(const Json& j, const std::string& path, const std::vector<std::pair<std::string, E>>& options) {
    const std::string s = text(j, path);
    std::vector<std::string> names;
    for (const auto& [n, e] : options) {
        if (n == s) return e;
        names.push_back(n);
    }
    fail(path, "expected one of " + join(names) + ", got '" + s + "'");
}

const std::vector<std::pair<std::string, CompareFunc>> kCompare = {
    {"GL_NEVER", CompareFunc::Never}, {"GL_LESS", CompareFunc::Less}, {"GL_EQUAL", CompareFunc::Equal},
    {"GL_LEQUAL", CompareFunc::LessEqual}, {"GL_GREATER", CompareFunc::Greater}, {"GL_NOTEQUAL", CompareFunc::NotEqual},
    {"GL_GEQUAL", CompareFunc::GreaterEqual}, {"GL_ALWAYS", CompareFunc::Always}};
const std::vector<std::pair<std::string, BlendFactor>> kBlend = {
    {"GL_ZERO", BlendFactor::Zero}, {"GL_ONE", BlendFactor::One}, {"GL_SRC_ALPHA", BlendFactor::SrcAlpha},
    {"GL_ONE_MINUS_SRC_ALPHA", BlendFactor::OneMinusSrcAlpha}, {"GL_DST_ALPHA", BlendFactor::DstAlpha},
    {"GL_ONE_MINUS_DST_ALPHA", BlendFactor::OneMinusDstAlpha}, {"GL_SRC_COLOR", BlendFactor::SrcColor},
    {"GL_ONE_MINUS_SRC_COLOR", BlendFactor::OneMinusSrcColor}, {"GL_DST_COLOR", BlendFactor::DstColor},
    {"GL_ONE_MINUS_DST_COLOR", BlendFactor::OneMinusDstColor}};
const std::vector<std::pair<std::string, PolygonMode>> kPolygonMode = {
    {"GL_FILL", PolygonMode::Fill}, {"GL_LINE", PolygonMode::Line}, {"GL_POINT", PolygonMode::Point}};
const std::vector<std::pair<std::string, Prim>> kPrims = {
    {"GL_POINTS", Prim::Points}, {"GL_LINES", Prim::Lines}, {"GL_LINE_LOOP", Prim::LineLoop}, {"GL_LINE_STRIP", Prim::LineStrip},
    {"GL_TRIANGLES", Prim::Triangles}, {"GL_TRIANGLE_STRIP", Prim::TriangleStrip}, {"GL_TRIANGLE_FAN", Prim::TriangleFan},
    {"GL_QUADS", Prim::Quads}, {"GL_QUAD_STRIP", Prim::QuadStrip}, {"GL_POLYGON", Prim::Polygon}};

Op parseOp(const Json& j, const std::string& path) {
    if (!j.is_array() || j.empty() || !j[0].is_string()) fail(path, "expected an op such as [\"glRotated\", 30, 0, 1, 0]");
    const std::string name = j[0].get<std::string>();
    static const OpKind kinds[] = {OpKind::LoadIdentity, OpKind::Frustum, OpKind::Perspective, OpKind::Ortho, OpKind::Ortho2D, OpKind::LookAt,
                                   OpKind::Translate, OpKind::Rotate, OpKind::Scale, OpKind::LoadMatrix, OpKind::MultMatrix};
    std::vector<std::string> names;
    for (OpKind k : kinds) {
        names.push_back(opName(k));
        if (name != opName(k)) continue;
        const int n = opArgCount(k);
        if (int(j.size()) - 1 != n) fail(path, name + " takes " + std::to_string(n) + " numbers, got " + std::to_string(j.size() - 1));
        Op op;
        op.kind = k;
        for (int i = 0; i < n; i++) op.v[i] = number(j[i + 1], idx(path, i + 1));
        return op;
    }
    fail(idx(path, 0), "unknown op '" + name + "' (expected one of " + join(names) + ")");
}

Ops parseOps(const Json& j, const std::string& path) {
    if (!j.is_array()) fail(path, "expected an array of ops");
    Ops ops;
    for (std::size_t i = 0; i < j.size(); i++) ops.push_back(parseOp(j[i], idx(path, i)));
    return ops;
}

Material parseMaterial(const Json& j, const std::string& path) {
    keys(j, path, {"ambient", "diffuse", "specular", "emission", "shininess", "ambientAndDiffuse"});
    Material m;
    if (j.contains("ambientAndDiffuse")) {
        if (j.contains("ambient") || j.contains("diffuse")) fail(sub(path, "ambientAndDiffuse"), "cannot be combined with ambient or diffuse");
        m.ambient = m.diffuse = vec4(j["ambientAndDiffuse"], sub(path, "ambientAndDiffuse"));
    }
    if (j.contains("ambient")) m.ambient = vec4(j["ambient"], sub(path, "ambient"));
    if (j.contains("diffuse")) m.diffuse = vec4(j["diffuse"], sub(path, "diffuse"));
    if (j.contains("specular")) m.specular = vec4(j["specular"], sub(path, "specular"));
    if (j.contains("emission")) m.emission = vec4(j["emission"], sub(path, "emission"));
    if (j.contains("shininess")) m.shininess = float(numberIn(j["shininess"], sub(path, "shininess"), 0, 128));
    return m;
}

struct Parser {
    std::string file;
    Frame frame;
    std::map<std::string, Material> materials;
    double time = 0.0;

    Material material(const Json& j, const std::string& path) {
        if (j.is_string()) {
            auto it = materials.find(j.get<std::string>());
            if (it == materials.end()) {
                std::vector<std::string> names;
                for (const auto& [n, m] : materials) names.push_back(n);
                fail(path, "no material named '" + j.get<std::string>() + "' in \"materials\"" + (names.empty() ? "" : " (have: " + join(names) + ")"));
            }
            return it->second;
        }
        return parseMaterial(j, path);
    }

    Light light(const Json& j, const std::string& path, int index) {
        keys(j, path, {"index", "enabled", "ambient", "diffuse", "specular", "position", "spotDirection", "spotExponent", "spotCutoff",
                       "attenuation", "modelview"});
        Light l = index == 0 ? gl0() : Light{};
        l.enabled = j.contains("enabled") ? boolean(j["enabled"], sub(path, "enabled")) : true;
        if (j.contains("ambient")) l.ambient = vec4(j["ambient"], sub(path, "ambient"));
        if (j.contains("diffuse")) l.diffuse = vec4(j["diffuse"], sub(path, "diffuse"));
        if (j.contains("specular")) l.specular = vec4(j["specular"], sub(path, "specular"));
        if (j.contains("position")) {
            const auto v = numbers(j["position"], sub(path, "position"), 4, 4);
            l.position = {float(v[0]), float(v[1]), float(v[2]), float(v[3])};
        }
        if (j.contains("spotDirection")) l.spotDirection = vec3(j["spotDirection"], sub(path, "spotDirection"));
        if (j.contains("spotExponent")) l.spotExponent = float(numberIn(j["spotExponent"], sub(path, "spotExponent"), 0, 128));
        if (j.contains("spotCutoff")) {
            l.spotCutoff = float(number(j["spotCutoff"], sub(path, "spotCutoff")));
            if (!(l.spotCutoff == 180.0f || (l.spotCutoff >= 0.0f && l.spotCutoff <= 90.0f)))
                fail(sub(path, "spotCutoff"), "GL accepts 0..90 or 180");
        }
        if (j.contains("attenuation")) {
            const auto a = numbers(j["attenuation"], sub(path, "attenuation"), 3, 3);
            for (std::size_t i = 0; i < 3; i++)
                if (a[i] < 0) fail(idx(sub(path, "attenuation"), i), "attenuation factors must not be negative");
            l.constantAttenuation = float(a[0]);
            l.linearAttenuation = float(a[1]);
            l.quadraticAttenuation = float(a[2]);
        }
        // Where the light is specified: "eye" (identity modelview), "view" (after the camera), or ops.
        if (!j.contains("modelview") || (j["modelview"].is_string() && j["modelview"] == "view")) l.modelview = frame.view;
        else if (j["modelview"].is_string()) {
            if (j["modelview"] != "eye") fail(sub(path, "modelview"), "expected \"eye\", \"view\" or an array of ops");
            l.modelview = {};
        } else {
            l.modelview = parseOps(j["modelview"], sub(path, "modelview"));
        }
        return l;
    }

    RenderState state(const Json& j, const std::string& path) {
        keys(j, path, {"depthTest", "depthFunc", "depthMask", "cull", "frontFace", "shadeModel", "lighting", "normalize", "rescaleNormal",
                       "blend", "blendFunc", "alphaTest", "alphaFunc", "pointSize", "lineWidth", "polygonMode", "polygonOffset", "color"});
        RenderState s;
        if (j.contains("depthTest")) s.depthTest = boolean(j["depthTest"], sub(path, "depthTest"));
        if (j.contains("depthFunc")) s.depthFunc = choice(j["depthFunc"], sub(path, "depthFunc"), kCompare);
        if (j.contains("depthMask")) s.depthMask = boolean(j["depthMask"], sub(path, "depthMask"));
        if (j.contains("cull"))
            s.cull = choice(j["cull"], sub(path, "cull"), std::vector<std::pair<std::string, CullMode>>{
                {"none", CullMode::None}, {"GL_FRONT", CullMode::Front}, {"GL_BACK", CullMode::Back}, {"GL_FRONT_AND_BACK", CullMode::FrontAndBack}});
        if (j.contains("frontFace"))
            s.frontFace = choice(j["frontFace"], sub(path, "frontFace"), std::vector<std::pair<std::string, FrontFace>>{{"GL_CCW", FrontFace::CCW}, {"GL_CW", FrontFace::CW}});
        if (j.contains("shadeModel"))
            s.shadeModel = choice(j["shadeModel"], sub(path, "shadeModel"), std::vector<std::pair<std::string, ShadeModel>>{{"GL_SMOOTH", ShadeModel::Smooth}, {"GL_FLAT", ShadeModel::Flat}});
        if (j.contains("lighting")) s.lighting = boolean(j["lighting"], sub(path, "lighting"));
        if (j.contains("normalize")) s.normalize = boolean(j["normalize"], sub(path, "normalize"));
        if (j.contains("rescaleNormal")) s.rescaleNormal = boolean(j["rescaleNormal"], sub(path, "rescaleNormal"));
        if (j.contains("blend")) s.blend = boolean(j["blend"], sub(path, "blend"));
        if (j.contains("blendFunc")) {
            const Json& b = j["blendFunc"];
            if (!b.is_array() || b.size() != 2) fail(sub(path, "blendFunc"), "expected [src, dst], e.g. [\"GL_SRC_ALPHA\", \"GL_ONE_MINUS_SRC_ALPHA\"]");
            s.blendSrc = choice(b[0], idx(sub(path, "blendFunc"), 0), kBlend);
            s.blendDst = choice(b[1], idx(sub(path, "blendFunc"), 1), kBlend);
        }
        if (j.contains("alphaTest")) s.alphaTest = boolean(j["alphaTest"], sub(path, "alphaTest"));
        if (j.contains("alphaFunc")) {
            const Json& a = j["alphaFunc"];
            if (!a.is_array() || a.size() != 2) fail(sub(path, "alphaFunc"), "expected [func, ref], e.g. [\"GL_EQUAL\", 1.0]");
            s.alphaFunc = choice(a[0], idx(sub(path, "alphaFunc"), 0), kCompare);
            s.alphaRef = float(numberIn(a[1], idx(sub(path, "alphaFunc"), 1), 0, 1));
        }
        if (j.contains("pointSize")) s.pointSize = float(numberIn(j["pointSize"], sub(path, "pointSize"), 1, 64));
        if (j.contains("lineWidth")) s.lineWidth = float(numberIn(j["lineWidth"], sub(path, "lineWidth"), 1, 64));
        if (j.contains("polygonMode")) {
            const Json& p = j["polygonMode"];
            if (p.is_string()) s.polygonFront = s.polygonBack = choice(p, sub(path, "polygonMode"), kPolygonMode);
            else {
                keys(p, sub(path, "polygonMode"), {"front", "back"});
                if (p.contains("front")) s.polygonFront = choice(p["front"], sub(path, "polygonMode.front"), kPolygonMode);
                if (p.contains("back")) s.polygonBack = choice(p["back"], sub(path, "polygonMode.back"), kPolygonMode);
            }
        }
        if (j.contains("polygonOffset")) {
            const Json& p = j["polygonOffset"];
            const std::string pp = sub(path, "polygonOffset");
            keys(p, pp, {"factor", "units", "fill", "line", "point"});
            if (p.contains("factor")) s.polygonOffsetFactor = float(number(p["factor"], sub(pp, "factor")));
            if (p.contains("units")) s.polygonOffsetUnits = float(number(p["units"], sub(pp, "units")));
            s.polygonOffsetFill = p.contains("fill") ? boolean(p["fill"], sub(pp, "fill")) : true;
            if (p.contains("line")) s.polygonOffsetLine = boolean(p["line"], sub(pp, "line"));
            if (p.contains("point")) s.polygonOffsetPoint = boolean(p["point"], sub(pp, "point"));
        }
        if (j.contains("color")) s.color = vec4(j["color"], sub(path, "color"));
        return s;
    }

    std::shared_ptr<const Texture> texture(const Json& j, const std::string& path, TexEnv& env) {
        keys(j, path, {"checker", "colors", "width", "height", "rgba", "minFilter", "magFilter", "wrapS", "wrapT", "env"});
        Texture t;
        if (j.contains("checker")) {  // [cells x, cells y] of `colors` (2 colours), 8x8 texels per cell
            const auto c = numbers(j["checker"], sub(path, "checker"), 2, 2);
            const int cx = int(c[0]), cy = int(c[1]);
            if (cx < 1 || cy < 1 || cx > 64 || cy > 64) fail(sub(path, "checker"), "expected 1..64 cells each way");
            glm::vec4 colors[2] = {{1, 1, 1, 1}, {0, 0, 0, 1}};
            if (j.contains("colors")) {
                const Json& cs = j["colors"];
                if (!cs.is_array() || cs.size() != 2) fail(sub(path, "colors"), "expected two RGBA colours");
                for (int i = 0; i < 2; i++) colors[i] = vec4(cs[i], idx(sub(path, "colors"), i));
            }
            t.width = cx * 8;
            t.height = cy * 8;
            t.rgba.resize(std::size_t(t.width) * t.height * 4);
            for (int y = 0; y < t.height; y++)
                for (int x = 0; x < t.width; x++) {
                    const glm::vec4& col = colors[((x / 8) + (y / 8)) % 2];
                    for (int k = 0; k < 4; k++) t.rgba[(std::size_t(y) * t.width + x) * 4 + k] = std::uint8_t(std::lround(std::clamp(col[k], 0.0f, 1.0f) * 255));
                }
        } else if (j.contains("rgba")) {  // inline texels, row 0 = t = 0
            t.width = j.contains("width") ? integer(j["width"], sub(path, "width"), 1, 1024) : 0;
            t.height = j.contains("height") ? integer(j["height"], sub(path, "height"), 1, 1024) : 0;
            if (!t.width || !t.height) fail(path, "inline \"rgba\" needs \"width\" and \"height\"");
            const auto px = numbers(j["rgba"], sub(path, "rgba"), std::size_t(t.width) * t.height * 4, std::size_t(t.width) * t.height * 4);
            for (double v : px) t.rgba.push_back(std::uint8_t(std::clamp(v, 0.0, 255.0)));
        } else {
            fail(path, "expected \"checker\" or \"rgba\"");
        }
        const std::vector<std::pair<std::string, Texture::Filter>> filters = {{"GL_NEAREST", Texture::Filter::Nearest}, {"GL_LINEAR", Texture::Filter::Linear}};
        const std::vector<std::pair<std::string, Texture::Wrap>> wraps = {
            {"GL_REPEAT", Texture::Wrap::Repeat}, {"GL_CLAMP_TO_EDGE", Texture::Wrap::ClampToEdge}, {"GL_MIRRORED_REPEAT", Texture::Wrap::MirroredRepeat}};
        if (j.contains("minFilter")) t.minFilter = choice(j["minFilter"], sub(path, "minFilter"), filters);
        if (j.contains("magFilter")) t.magFilter = choice(j["magFilter"], sub(path, "magFilter"), filters);
        if (j.contains("wrapS")) t.wrapS = choice(j["wrapS"], sub(path, "wrapS"), wraps);
        if (j.contains("wrapT")) t.wrapT = choice(j["wrapT"], sub(path, "wrapT"), wraps);
        if (j.contains("env"))
            env = choice(j["env"], sub(path, "env"), std::vector<std::pair<std::string, TexEnv>>{
                {"GL_MODULATE", TexEnv::Modulate}, {"GL_REPLACE", TexEnv::Replace}, {"GL_DECAL", TexEnv::Decal}});
        return finishTexture(std::move(t));
    }

    Mesh inlineMesh(const Json& j, const std::string& path) {
        keys(j, path, {"mode", "positions", "normals", "colors", "texcoords", "indices"});
        Mesh m;
        m.mode = j.contains("mode") ? choice(j["mode"], sub(path, "mode"), kPrims) : Prim::Triangles;
        if (!j.contains("positions") || !j["positions"].is_array() || j["positions"].empty()) fail(sub(path, "positions"), "expected a non-empty array of [x, y, z] or [x, y, z, w]");
        const Json& p = j["positions"];
        if (p.size() > 1000000) fail(sub(path, "positions"), "too many vertices (limit 1,000,000)");
        for (std::size_t i = 0; i < p.size(); i++) m.positions.push_back(vec4(p[i], idx(sub(path, "positions"), i)));
        auto perVertex = [&](const char* key, auto&& read) {
            if (!j.contains(key)) return;
            const Json& a = j[key];
            const std::string kp = sub(path, key);
            if (!a.is_array() || a.size() != p.size()) fail(kp, "expected one entry per position (" + std::to_string(p.size()) + ")");
            for (std::size_t i = 0; i < a.size(); i++) read(a[i], idx(kp, i));
        };
        perVertex("normals", [&](const Json& v, const std::string& vp) { m.normals.push_back(vec3(v, vp)); });
        perVertex("colors", [&](const Json& v, const std::string& vp) { m.colors.push_back(vec4(v, vp)); });
        perVertex("texcoords", [&](const Json& v, const std::string& vp) {
            const auto t = numbers(v, vp, 2, 2);
            m.texcoords.push_back({float(t[0]), float(t[1])});
        });
        if (j.contains("indices")) {
            const Json& ix = j["indices"];
            if (!ix.is_array()) fail(sub(path, "indices"), "expected an array of vertex indices");
            for (std::size_t i = 0; i < ix.size(); i++)
                m.indices.push_back(std::uint32_t(integer(ix[i], idx(sub(path, "indices"), i), 0, int(p.size()) - 1)));
        }
        return m;
    }

    Mesh builtinMesh(const Json& j, const std::string& path) {
        const std::string kind = text(j["builtin"], sub(path, "builtin"));
        auto num = [&](const char* key, double def, double lo, double hi) {
            return j.contains(key) ? numberIn(j[key], sub(path, key), lo, hi) : def;
        };
        auto count = [&](const char* key, int def) { return j.contains(key) ? integer(j[key], sub(path, key), 3, 256) : def; };
        auto flag = [&](const char* key, bool def) { return j.contains(key) ? boolean(j[key], sub(path, key)) : def; };
        auto mode = [&](Prim def) { return j.contains("mode") ? choice(j["mode"], sub(path, "mode"), kPrims) : def; };
        if (kind == "box") {
            keys(j, path, {"builtin", "size", "mode"});
            const glm::vec3 size = j.contains("size") ? vec3(j["size"], sub(path, "size")) : glm::vec3(1.0f);
            return geometry::box(size, mode(Prim::Triangles));
        }
        if (kind == "cylinder") {
            keys(j, path, {"builtin", "radius", "height", "segments", "caps", "smooth", "mode"});
            return geometry::cylinder(float(num("radius", 0.5, 1e-4, 1e4)), float(num("height", 1, 1e-4, 1e4)), count("segments", 24), flag("caps", true),
                                      flag("smooth", true), mode(Prim::Triangles));
        }
        if (kind == "cone") {
            keys(j, path, {"builtin", "r0", "r1", "height", "segments", "caps", "smooth"});
            return geometry::cone(float(num("r0", 0.5, 0, 1e4)), float(num("r1", 0, 0, 1e4)), float(num("height", 1, 1e-4, 1e4)), count("segments", 24),
                                  flag("caps", true), flag("smooth", true));
        }
        if (kind == "sphere") {
            keys(j, path, {"builtin", "radius", "slices", "stacks", "smooth"});
            return geometry::sphere(float(num("radius", 1, 1e-4, 1e4)), count("slices", 24), count("stacks", 12), flag("smooth", true));
        }
        if (kind == "torus") {
            keys(j, path, {"builtin", "R", "r", "ring", "tube", "smooth"});
            return geometry::torus(float(num("R", 1, 1e-4, 1e4)), float(num("r", 0.25, 1e-4, 1e4)), count("ring", 32), count("tube", 12), flag("smooth", true));
        }
        if (kind == "disk") {
            keys(j, path, {"builtin", "inner", "outer", "segments", "down", "mode"});
            return geometry::disk(float(num("inner", 0, 0, 1e4)), float(num("outer", 1, 1e-4, 1e4)), count("segments", 24), flag("down", false), mode(Prim::Triangles));
        }
        if (kind == "wedge") {
            keys(j, path, {"builtin", "size"});
            const glm::vec3 size = j.contains("size") ? vec3(j["size"], sub(path, "size")) : glm::vec3(1.0f);
            return geometry::wedge(size.x, size.y, size.z);
        }
        fail(sub(path, "builtin"), "unknown builtin '" + kind + "' (expected box, cylinder, cone, sphere, torus, disk or wedge)");
    }

    void node(const Json& j, const std::string& path, std::vector<NodeXform>& chain) {
        keys(j, path, {"name", "ops", "mesh", "material", "backMaterial", "state", "submission", "texture", "children"});
        const std::string name = j.contains("name") ? text(j["name"], sub(path, "name")) : path;
        chain.push_back({name, j.contains("ops") ? parseOps(j["ops"], sub(path, "ops")) : Ops{}});
        if (chain.size() > 31) fail(path, "nodes nest deeper than GL's modelview stack (31 levels)");
        if (j.contains("mesh")) {
            const Json& mj = j["mesh"];
            const std::string mp = sub(path, "mesh");
            if (!mj.is_object()) fail(mp, "expected an object: inline data, {\"builtin\": ...} or {\"model\": ...}");
            if (mj.contains("model")) {
                keys(mj, mp, {"model", "time", "controls"});
                const std::string model = text(mj["model"], sub(mp, "model"));
                const ModelInfo* info = findModel(model);
                if (!info) fail(sub(mp, "model"), "no built-in model named '" + model + "'");
                ControlValues values;
                if (mj.contains("controls")) {
                    keys(mj["controls"], sub(mp, "controls"), [&] {
                        std::vector<std::string> names;
                        for (const Control& c : info->build().controls) names.push_back(c.name);
                        return names;
                    }());
                    for (auto it = mj["controls"].begin(); it != mj["controls"].end(); ++it)
                        values[it.key()] = number(it.value(), sub(sub(mp, "controls"), it.key()));
                }
                const double t = mj.contains("time") ? number(mj["time"], sub(mp, "time")) : time;
                const Frame sub_ = evaluate(info->build(), t, values, frame.width, frame.height);
                for (Draw d : sub_.draws) {
                    std::vector<NodeXform> full = chain;
                    full.insert(full.end(), d.chain.begin(), d.chain.end());
                    if (full.size() > 31) fail(path, "the model nests deeper than GL's modelview stack under this node");
                    d.chain = std::move(full);
                    frame.draws.push_back(std::move(d));
                }
            } else {
                Draw d;
                d.name = name;
                d.chain = chain;
                d.mesh = finish(mj.contains("builtin") ? builtinMesh(mj, mp) : inlineMesh(mj, mp));
                if (d.mesh->positions.empty()) fail(mp, "the mesh has no vertices (check its sizes)");
                d.front = j.contains("material") ? material(j["material"], sub(path, "material")) : Material{};
                d.back = j.contains("backMaterial") ? material(j["backMaterial"], sub(path, "backMaterial")) : d.front;
                if (j.contains("state")) d.state = state(j["state"], sub(path, "state"));
                if (j.contains("submission"))
                    d.submission = choice(j["submission"], sub(path, "submission"), std::vector<std::pair<std::string, Submission>>{
                        {"immediate", Submission::Immediate}, {"glArrayElement", Submission::ArrayElement}, {"glDrawArrays", Submission::DrawArrays},
                        {"glDrawElements", Submission::DrawElements}, {"bufferObject", Submission::BufferObject}});
                if (j.contains("texture")) {
                    d.texture = texture(j["texture"], sub(path, "texture"), d.texEnv);
                    if (d.mesh->texcoords.empty()) fail(sub(path, "texture"), "the mesh has no texcoords");
                }
                frame.draws.push_back(std::move(d));
            }
        } else {
            for (const char* k : {"material", "backMaterial", "state", "submission", "texture"})
                if (j.contains(k)) fail(sub(path, k), "only a node with a mesh can have this");
        }
        if (j.contains("children")) {
            const Json& c = j["children"];
            if (!c.is_array()) fail(sub(path, "children"), "expected an array of nodes");
            for (std::size_t i = 0; i < c.size(); i++) node(c[i], idx(sub(path, "children"), i), chain);
        }
        chain.pop_back();
    }

    // "scene": a built-in model's whole frame (its camera, lights and draws) at a time and control
    // values, optionally only some of its draws and lights (what `lockstep fuzz` shrinks to).
    void scene(const Json& root) {
        for (const char* k : {"time", "clear", "viewport", "depthRange", "projection", "view", "textureMatrix", "lightModel", "lights",
                              "materials", "nodes"})
            if (root.contains(k)) fail(k, "cannot be combined with \"scene\" (the model's frame gives it)");
        const Json& s = root["scene"];
        keys(s, "scene", {"model", "time", "controls", "draws", "lights"});
        if (!s.contains("model")) fail("scene.model", "missing (a built-in model, see `lockstep list`)");
        const std::string model = text(s["model"], "scene.model");
        const ModelInfo* info = findModel(model);
        if (!info) fail("scene.model", "no built-in model named '" + model + "'");
        const Scene built = info->build();
        ControlValues values;
        if (s.contains("controls")) {
            std::vector<std::string> names;
            for (const Control& c : built.controls) names.push_back(c.name);
            keys(s["controls"], "scene.controls", names);
            for (auto it = s["controls"].begin(); it != s["controls"].end(); ++it) values[it.key()] = number(it.value(), "scene.controls." + it.key());
        }
        const double t = s.contains("time") ? number(s["time"], "scene.time") : 0.0;
        Frame f = evaluate(built, t, values, frame.width, frame.height);
        if (s.contains("draws")) {
            const Json& d = s["draws"];
            if (!d.is_array()) fail("scene.draws", "expected an array of draw indices");
            std::vector<Draw> kept;
            int last = -1;
            for (std::size_t i = 0; i < d.size(); i++) {
                const int k = integer(d[i], idx("scene.draws", i), 0, int(f.draws.size()) - 1);
                if (k <= last) fail(idx("scene.draws", i), "draw indices must increase");
                last = k;
                kept.push_back(f.draws[std::size_t(k)]);
            }
            f.draws = std::move(kept);
        }
        if (s.contains("lights")) {
            const Json& l = s["lights"];
            if (!l.is_array()) fail("scene.lights", "expected an array of light indices 0..7 to keep");
            std::array<bool, 8> keep{};
            for (std::size_t i = 0; i < l.size(); i++) keep[std::size_t(integer(l[i], idx("scene.lights", i), 0, 7))] = true;
            for (std::size_t i = 0; i < 8; i++) if (!keep[i]) f.lights[i].enabled = false;
        }
        frame = std::move(f);
    }

    Tolerance tolerance(const Json& j, const std::string& path) {
        if (j.is_string()) {
            if (j != "exact") fail(path, "expected \"exact\" or an object with channelLsb, pixelBudget, edgeAware, depthAbs, depthBudget, why");
            return {};
        }
        keys(j, path, {"channelLsb", "pixelBudget", "edgeAware", "depthAbs", "depthBudget", "why"});
        Tolerance t;
        if (j.contains("channelLsb")) t.channelLsb = integer(j["channelLsb"], sub(path, "channelLsb"), 0, 255);
        if (j.contains("pixelBudget")) t.pixelBudget = std::size_t(integer(j["pixelBudget"], sub(path, "pixelBudget"), 0, 1 << 24));
        if (j.contains("edgeAware")) t.edgeAware = boolean(j["edgeAware"], sub(path, "edgeAware"));
        if (j.contains("depthAbs")) t.depthAbs = float(numberIn(j["depthAbs"], sub(path, "depthAbs"), 0, 1));
        if (j.contains("depthBudget")) t.depthBudget = std::size_t(integer(j["depthBudget"], sub(path, "depthBudget"), 0, 1 << 24));
        const bool exact = t.channelLsb == 0 && t.pixelBudget == 0 && !t.edgeAware && t.depthAbs == 0 && t.depthBudget == 0;
        if (!exact && (!j.contains("why") || text(j["why"], sub(path, "why")).empty()))
            fail(path, "a tolerance other than exact needs \"why\": the reason the backends may differ here");
        return t;
    }

    void parse(const Json& root, Case& c) {
        keys(root, "", {"name", "section", "description", "size", "time", "clear", "viewport", "depthRange", "projection", "view",
                        "textureMatrix", "lightModel", "lights", "materials", "nodes", "compare", "probes", "scene"});
        if (!root.contains("name")) fail("name", "missing (a unique case name, e.g. \"lighting/spot_cutoff\")");
        c.name = text(root["name"], "name");
        c.section = root.contains("section") ? text(root["section"], "section") : c.name.substr(0, c.name.find('/'));
        c.description = root.contains("description") ? text(root["description"], "description") : "";
        if (root.contains("size")) {
            const auto s = numbers(root["size"], "size", 2, 2);
            for (int i = 0; i < 2; i++)
                if (s[i] < 1 || s[i] > 2048 || s[i] != std::floor(s[i])) fail(idx("size", i), "expected a whole number of pixels in 1..2048");
            frame.width = int(s[0]);
            frame.height = int(s[1]);
        } else {
            frame.width = frame.height = 64;
        }
        if (root.contains("time")) time = number(root["time"], "time");
        if (root.contains("clear")) {
            keys(root["clear"], "clear", {"color", "depth"});
            if (root["clear"].contains("color")) frame.clearColor = vec4(root["clear"]["color"], "clear.color");
            if (root["clear"].contains("depth")) frame.clearDepth = numberIn(root["clear"]["depth"], "clear.depth", 0, 1);
        }
        if (root.contains("viewport")) {
            const auto v = numbers(root["viewport"], "viewport", 4, 4);
            if (v[2] < 1 || v[3] < 1) fail("viewport", "width and height must be at least 1");
            frame.viewport = {int(v[0]), int(v[1]), int(v[2]), int(v[3])};
        }
        if (root.contains("depthRange")) {
            const auto d = numbers(root["depthRange"], "depthRange", 2, 2);
            frame.depthNear = std::clamp(d[0], 0.0, 1.0);
            frame.depthFar = std::clamp(d[1], 0.0, 1.0);
        }
        frame.projection = root.contains("projection") ? parseOps(root["projection"], "projection") : Ops{};
        frame.view = root.contains("view") ? parseOps(root["view"], "view") : Ops{};
        if (root.contains("textureMatrix")) frame.textureMatrix = parseOps(root["textureMatrix"], "textureMatrix");
        if (root.contains("lightModel")) {
            const Json& lm = root["lightModel"];
            keys(lm, "lightModel", {"ambient", "localViewer", "twoSide"});
            if (lm.contains("ambient")) frame.lightModel.ambient = vec4(lm["ambient"], "lightModel.ambient");
            if (lm.contains("localViewer")) frame.lightModel.localViewer = boolean(lm["localViewer"], "lightModel.localViewer");
            if (lm.contains("twoSide")) frame.lightModel.twoSide = boolean(lm["twoSide"], "lightModel.twoSide");
        }
        if (root.contains("lights")) {
            const Json& ls = root["lights"];
            if (!ls.is_array() || ls.size() > 8) fail("lights", "expected an array of at most 8 lights");
            std::set<int> used;
            for (std::size_t i = 0; i < ls.size(); i++) {
                const std::string lp = idx("lights", i);
                const int index = ls[i].is_object() && ls[i].contains("index") ? integer(ls[i]["index"], sub(lp, "index"), 0, 7) : int(i);
                if (!used.insert(index).second) fail(lp, "GL_LIGHT" + std::to_string(index) + " is given twice");
                frame.lights[std::size_t(index)] = light(ls[i], lp, index);
            }
        }
        if (root.contains("materials")) {
            const Json& ms = root["materials"];
            if (!ms.is_object()) fail("materials", "expected an object of named materials");
            for (auto it = ms.begin(); it != ms.end(); ++it) materials[it.key()] = parseMaterial(it.value(), "materials." + it.key());
        }
        if (root.contains("scene")) scene(root);
        else if (!root.contains("nodes") && !root.contains("clear")) fail("nodes", "missing (a case draws nodes, or at least clears)");
        if (root.contains("nodes")) {
            const Json& ns = root["nodes"];
            if (!ns.is_array()) fail("nodes", "expected an array of nodes");
            std::vector<NodeXform> chain;
            for (std::size_t i = 0; i < ns.size(); i++) node(ns[i], idx("nodes", i), chain);
        }
        if (root.contains("compare")) c.tolerance = tolerance(root["compare"], "compare");
        if (root.contains("probes")) {
            const Json& ps = root["probes"];
            if (!ps.is_array()) fail("probes", "expected an array");
            for (std::size_t i = 0; i < ps.size(); i++) {
                const std::string pp = idx("probes", i);
                const Json& p = ps[i];
                keys(p, pp, {"pixel", "rgba", "depth", "value", "tolerance"});
                auto at = [&](const char* key) {
                    const auto xy = numbers(p[key], sub(pp, key), 2, 2);
                    const int x = int(xy[0]), y = int(xy[1]);
                    if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) fail(sub(pp, key), "outside the " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + " target");
                    return glm::ivec2(x, y);
                };
                if (p.contains("pixel")) {
                    if (!p.contains("rgba")) fail(pp, "a pixel probe needs \"rgba\"");
                    const glm::ivec2 xy = at("pixel");
                    const auto v = numbers(p["rgba"], sub(pp, "rgba"), 4, 4);
                    PixelProbe probe{xy.x, xy.y, {int(v[0]), int(v[1]), int(v[2]), int(v[3])}, 0};
                    if (p.contains("tolerance")) probe.tolerance = integer(p["tolerance"], sub(pp, "tolerance"), 0, 255);
                    c.pixelProbes.push_back(probe);
                } else if (p.contains("depth")) {
                    if (!p.contains("value")) fail(pp, "a depth probe needs \"value\"");
                    const glm::ivec2 xy = at("depth");
                    DepthProbe probe{xy.x, xy.y, float(numberIn(p["value"], sub(pp, "value"), 0, 1)), 0.0f};
                    if (p.contains("tolerance")) probe.tolerance = float(numberIn(p["tolerance"], sub(pp, "tolerance"), 0, 1));
                    c.depthProbes.push_back(probe);
                } else {
                    fail(pp, "expected \"pixel\" + \"rgba\" or \"depth\" + \"value\"");
                }
            }
        }
        c.frame = std::move(frame);
    }
};

}  // namespace

Status parseCase(const std::string& textIn, const std::string& file, Case& out) {
    Json root;
    try {
        root = Json::parse(textIn);
    } catch (const Json::parse_error& e) {
        return Status::error(file + ": not valid JSON at byte " + std::to_string(e.byte) + ": " + e.what());
    }
    try {
        Case c;
        c.file = file;
        Parser p{file, {}, {}, 0.0};
        p.parse(root, c);
        out = std::move(c);
        return {};
    } catch (const CaseError& e) {
        return Status::error(file + ": " + (e.path.empty() ? "" : e.path + ": ") + e.what);
    } catch (const std::exception& e) {
        return Status::error(file + ": " + e.what());
    }
}

Status loadCase(const std::string& path, Case& out) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return Status::error(path + ": not a readable file");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec || size > (16u << 20)) return Status::error(path + ": too large for a case file (limit 16 MiB)");
    std::ifstream in(path, std::ios::binary);
    if (!in) return Status::error(path + ": cannot open");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parseCase(ss.str(), path, out);
}

Status findCaseFiles(const std::vector<std::string>& paths, std::vector<std::string>& files) {
    std::vector<std::string> found;
    for (const std::string& p : paths) {
        std::error_code ec;
        if (std::filesystem::is_directory(p, ec)) {
            for (auto it = std::filesystem::recursive_directory_iterator(p, ec); !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
                if (it->is_regular_file() && it->path().extension() == ".json" && it->path().filename() != "expectations.json")
                    found.push_back(it->path().string());
            if (ec) return Status::error(p + ": cannot list (" + ec.message() + ")");
        } else if (std::filesystem::is_regular_file(p, ec)) {
            found.push_back(p);
        } else {
            return Status::error(p + ": no such file or folder");
        }
    }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    files = std::move(found);
    return {};
}

Status loadExpectations(const std::string& path, std::vector<Expectation>& out) {
    std::ifstream in(path);
    if (!in) return Status::error(path + ": cannot open");
    Json root;
    try {
        root = Json::parse(in);
    } catch (const Json::parse_error& e) {
        return Status::error(path + ": not valid JSON at byte " + std::to_string(e.byte));
    }
    try {
        if (!root.is_array()) fail("", "expected an array of {case, driver, tolerance, measured, why}");
        std::vector<Expectation> list;
        Parser p{path, {}, {}, 0.0};
        for (std::size_t i = 0; i < root.size(); i++) {
            const std::string ep = idx("", i);
            keys(root[i], ep, {"case", "driver", "tolerance", "measured", "why", "status"});
            Expectation e;
            if (root[i].contains("status")) {
                const std::string st = text(root[i]["status"], sub(ep, "status"));
                if (st != "known-failure") fail(sub(ep, "status"), "expected \"known-failure\" (or no status: a tolerance)");
                e.knownFailure = true;
            }
            for (const char* k : {"case", "measured", "why"})
                if (!root[i].contains(k)) fail(sub(ep, k), "missing");
            if (!e.knownFailure && !root[i].contains("tolerance")) fail(sub(ep, "tolerance"), "missing");
            e.caseName = text(root[i]["case"], sub(ep, "case"));
            e.driver = root[i].contains("driver") ? text(root[i]["driver"], sub(ep, "driver")) : "*";
            if (root[i].contains("tolerance")) {
                Json tol = root[i]["tolerance"];
                if (tol.is_object() && !tol.contains("why")) tol["why"] = root[i]["why"];
                e.tolerance = p.tolerance(tol, sub(ep, "tolerance"));
            }
            e.measured = text(root[i]["measured"], sub(ep, "measured"));
            e.why = text(root[i]["why"], sub(ep, "why"));
            if (e.why.empty() || e.measured.empty()) fail(ep, "\"measured\" and \"why\" must say what differs and why");
            list.push_back(std::move(e));
        }
        out = std::move(list);
        return {};
    } catch (const CaseError& e) {
        return Status::error(path + ": " + e.path + ": " + e.what);
    }
}

}  // namespace lockstep::core::io
