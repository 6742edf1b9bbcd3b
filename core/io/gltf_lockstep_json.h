// core/io/gltf_lockstep_json.h — internal: Lockstep values <-> the JSON kept in glTF "extras".
//
// Shared by gltf_export.cpp (writes) and gltf_import.cpp (reads). Readers throw std::exception
// (nlohmann's type/range errors or std::runtime_error) on malformed input; the importer catches
// them and reports the place. Doubles are written with 17 significant digits and floats widened
// to double, so every value reads back bit-exactly.
#pragma once
#include <cfloat>
#include <cmath>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "core/io/op_check.h"
#include "core/scene.h"

namespace lockstep::core::io::lsjson {

using json = nlohmann::json;

inline json vec(const glm::vec4& v) { return json::array({double(v.x), double(v.y), double(v.z), double(v.w)}); }
inline json vec(const glm::vec3& v) { return json::array({double(v.x), double(v.y), double(v.z)}); }
inline json dvec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

inline double num(const json& j) {
    if (!j.is_number()) throw std::runtime_error("expected a number, got " + std::string(j.type_name()));
    const double v = j.get<double>();
    if (!std::isfinite(v)) throw std::runtime_error("expected a finite number");
    return v;
}
// A number stored as a float: it must fit (1e300 would become infinity).
inline float fnum(const json& j) {
    const double v = num(j);
    if (std::fabs(v) > double(FLT_MAX)) throw std::runtime_error("number " + j.dump() + " does not fit a float");
    return float(v);
}
// A float in [lo, hi]; `what` names it in the message.
inline float fnumIn(const json& j, const char* what, double lo, double hi) {
    const float v = fnum(j);
    if (!(v >= lo && v <= hi))
        throw std::runtime_error(std::string(what) + ": " + j.dump() + " is not in [" + json(lo).dump() + ", " + json(hi).dump() + "]");
    return v;
}
inline glm::vec4 vec4Of(const json& j) {
    if (!j.is_array() || j.size() != 4) throw std::runtime_error("expected an array of 4 numbers");
    return {fnum(j[0]), fnum(j[1]), fnum(j[2]), fnum(j[3])};
}
inline glm::vec3 vec3Of(const json& j) {
    if (!j.is_array() || j.size() != 3) throw std::runtime_error("expected an array of 3 numbers");
    return {fnum(j[0]), fnum(j[1]), fnum(j[2])};
}
inline glm::dvec3 dvec3Of(const json& j) {
    if (!j.is_array() || j.size() != 3) throw std::runtime_error("expected an array of 3 numbers");
    return {num(j[0]), num(j[1]), num(j[2])};
}
template <typename E>
E enumOf(const json& j, int count) {
    if (!j.is_number_integer()) throw std::runtime_error("expected an integer enum value");
    const int v = j.get<int>();
    if (v < 0 || v >= count) throw std::runtime_error("enum value " + std::to_string(v) + " out of range");
    return static_cast<E>(v);
}

// Ops: [[kind, arg0, arg1, ...], ...] with opArgCount(kind) arguments.
inline json ops(const Ops& ops) {
    json a = json::array();
    for (const Op& op : ops) {
        json o = json::array({int(op.kind)});
        for (int i = 0; i < opArgCount(op.kind); i++) o.push_back(op.v[std::size_t(i)]);
        a.push_back(std::move(o));
    }
    return a;
}
inline Ops opsOf(const json& j) {
    if (!j.is_array()) throw std::runtime_error("ops: expected an array");
    Ops out;
    for (const json& o : j) {
        if (!o.is_array() || o.empty()) throw std::runtime_error("ops: expected [kind, args...]");
        Op op;
        op.kind = enumOf<OpKind>(o[0], int(OpKind::MultMatrix) + 1);
        const int n = opArgCount(op.kind);
        if (int(o.size()) != n + 1) throw std::runtime_error(std::string("ops: ") + opName(op.kind) + " needs " + std::to_string(n) + " arguments");
        for (int i = 0; i < n; i++) op.v[std::size_t(i)] = num(o[std::size_t(i) + 1]);
        if (const std::string why = opProblem(op); !why.empty()) throw std::runtime_error(std::string("ops: ") + opName(op.kind) + ": " + why);
        out.push_back(op);
    }
    return out;
}

inline json material(const Material& m) {
    return {{"ambient", vec(m.ambient)}, {"diffuse", vec(m.diffuse)}, {"specular", vec(m.specular)},
            {"emission", vec(m.emission)}, {"shininess", double(m.shininess)}};
}
inline Material materialOf(const json& j) {
    Material m;
    m.ambient = vec4Of(j.at("ambient"));
    m.diffuse = vec4Of(j.at("diffuse"));
    m.specular = vec4Of(j.at("specular"));
    m.emission = vec4Of(j.at("emission"));
    m.shininess = fnumIn(j.at("shininess"), "shininess", 0, 128);
    return m;
}

inline json state(const RenderState& s) {
    return {{"depthTest", s.depthTest}, {"depthFunc", int(s.depthFunc)}, {"depthMask", s.depthMask},
            {"cull", int(s.cull)}, {"frontFace", int(s.frontFace)}, {"shadeModel", int(s.shadeModel)},
            {"lighting", s.lighting}, {"normalize", s.normalize}, {"rescaleNormal", s.rescaleNormal},
            {"blend", s.blend}, {"blendSrc", int(s.blendSrc)}, {"blendDst", int(s.blendDst)},
            {"alphaTest", s.alphaTest}, {"alphaFunc", int(s.alphaFunc)}, {"alphaRef", double(s.alphaRef)},
            {"pointSize", double(s.pointSize)}, {"lineWidth", double(s.lineWidth)},
            {"polygonFront", int(s.polygonFront)}, {"polygonBack", int(s.polygonBack)}, {"color", vec(s.color)}};
}
inline bool boolOf(const json& j) {
    if (!j.is_boolean()) throw std::runtime_error("expected true or false");
    return j.get<bool>();
}
inline RenderState stateOf(const json& j) {
    RenderState s;
    s.depthTest = boolOf(j.at("depthTest"));
    s.depthFunc = enumOf<CompareFunc>(j.at("depthFunc"), 8);
    s.depthMask = boolOf(j.at("depthMask"));
    s.cull = enumOf<CullMode>(j.at("cull"), 4);
    s.frontFace = enumOf<FrontFace>(j.at("frontFace"), 2);
    s.shadeModel = enumOf<ShadeModel>(j.at("shadeModel"), 2);
    s.lighting = boolOf(j.at("lighting"));
    s.normalize = boolOf(j.at("normalize"));
    s.rescaleNormal = boolOf(j.at("rescaleNormal"));
    s.blend = boolOf(j.at("blend"));
    s.blendSrc = enumOf<BlendFactor>(j.at("blendSrc"), 10);
    s.blendDst = enumOf<BlendFactor>(j.at("blendDst"), 10);
    s.alphaTest = boolOf(j.at("alphaTest"));
    s.alphaFunc = enumOf<CompareFunc>(j.at("alphaFunc"), 8);
    s.alphaRef = fnumIn(j.at("alphaRef"), "alphaRef", 0, 1);
    s.pointSize = fnumIn(j.at("pointSize"), "pointSize", 1, 64);
    s.lineWidth = fnumIn(j.at("lineWidth"), "lineWidth", 1, 64);
    s.polygonFront = enumOf<PolygonMode>(j.at("polygonFront"), 3);
    s.polygonBack = enumOf<PolygonMode>(j.at("polygonBack"), 3);
    s.color = vec4Of(j.at("color"));
    return s;
}

inline json light(const Light& l) {
    return {{"enabled", l.enabled}, {"ambient", vec(l.ambient)}, {"diffuse", vec(l.diffuse)}, {"specular", vec(l.specular)},
            {"position", vec(l.position)}, {"spotDirection", vec(l.spotDirection)}, {"spotExponent", double(l.spotExponent)},
            {"spotCutoff", double(l.spotCutoff)}, {"constantAttenuation", double(l.constantAttenuation)},
            {"linearAttenuation", double(l.linearAttenuation)}, {"quadraticAttenuation", double(l.quadraticAttenuation)},
            {"modelview", ops(l.modelview)}};
}
inline Light lightOf(const json& j) {
    Light l;
    l.enabled = boolOf(j.at("enabled"));
    l.ambient = vec4Of(j.at("ambient"));
    l.diffuse = vec4Of(j.at("diffuse"));
    l.specular = vec4Of(j.at("specular"));
    l.position = vec4Of(j.at("position"));
    l.spotDirection = vec3Of(j.at("spotDirection"));
    l.spotExponent = fnumIn(j.at("spotExponent"), "spotExponent", 0, 128);
    l.spotCutoff = fnum(j.at("spotCutoff"));
    if (!(l.spotCutoff == 180.0f || (l.spotCutoff >= 0.0f && l.spotCutoff <= 90.0f)))
        throw std::runtime_error("spotCutoff: " + j.at("spotCutoff").dump() + " is not in [0, 90] or 180 (GL_INVALID_VALUE)");
    l.constantAttenuation = fnumIn(j.at("constantAttenuation"), "constantAttenuation", 0, FLT_MAX);
    l.linearAttenuation = fnumIn(j.at("linearAttenuation"), "linearAttenuation", 0, FLT_MAX);
    l.quadraticAttenuation = fnumIn(j.at("quadraticAttenuation"), "quadraticAttenuation", 0, FLT_MAX);
    l.modelview = opsOf(j.at("modelview"));
    return l;
}

inline json camera(const Camera& c) {
    return {{"fovy", c.fovy}, {"zNear", c.zNear}, {"zFar", c.zFar}, {"eye", dvec(c.eye)}, {"center", dvec(c.center)}, {"up", dvec(c.up)}};
}
inline Camera cameraOf(const json& j) {
    Camera c;
    c.fovy = num(j.at("fovy"));
    c.zNear = num(j.at("zNear"));
    c.zFar = num(j.at("zFar"));
    c.eye = dvec3Of(j.at("eye"));
    c.center = dvec3Of(j.at("center"));
    c.up = dvec3Of(j.at("up"));
    if (!(c.fovy > 0 && c.fovy < 180)) throw std::runtime_error("camera.fovy: " + j.at("fovy").dump() + " is not in (0, 180) degrees");
    if (!(c.zNear > 0 && c.zFar > c.zNear)) throw std::runtime_error("camera: zNear must be positive and zFar greater than zNear");
    if (c.eye == c.center) throw std::runtime_error("camera: eye = center");
    return c;
}

inline json control(const Control& c) {
    return {{"name", c.name}, {"description", c.description}, {"unit", c.unit}, {"min", c.min}, {"max", c.max},
            {"initial", c.initial}, {"rate", c.rate}, {"keyDown", c.keyDown}, {"keyUp", c.keyUp}};
}
inline Control controlOf(const json& j) {
    Control c;
    c.name = j.at("name").get<std::string>();
    c.description = j.at("description").get<std::string>();
    c.unit = j.at("unit").get<std::string>();
    c.min = num(j.at("min"));
    c.max = num(j.at("max"));
    c.initial = num(j.at("initial"));
    c.rate = num(j.at("rate"));
    c.keyDown = j.at("keyDown").get<std::string>();
    c.keyUp = j.at("keyUp").get<std::string>();
    if (!(c.min <= c.max) || !(c.initial >= c.min && c.initial <= c.max))
        throw std::runtime_error("control '" + c.name + "': needs min <= initial <= max");
    return c;
}

}  // namespace lockstep::core::io::lsjson
