// core/io/gltf_lockstep_json.h — internal: Lockstep values <-> the JSON kept in glTF "extras".
//
// Shared by gltf_export.cpp (writes) and gltf_import.cpp (reads). Readers throw std::exception
// (nlohmann's type/range errors or std::runtime_error) on malformed input; the importer catches
// them and reports the place. Doubles are written with 17 significant digits and floats widened
// to double, so every value reads back bit-exactly.
#pragma once
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "core/scene.h"

namespace lockstep::core::io::lsjson {

using json = nlohmann::json;

inline json vec(const glm::vec4& v) { return json::array({double(v.x), double(v.y), double(v.z), double(v.w)}); }
inline json vec(const glm::vec3& v) { return json::array({double(v.x), double(v.y), double(v.z)}); }
inline json dvec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

inline double num(const json& j) {
    if (!j.is_number()) throw std::runtime_error("expected a number, got " + std::string(j.type_name()));
    return j.get<double>();
}
inline glm::vec4 vec4Of(const json& j) {
    if (!j.is_array() || j.size() != 4) throw std::runtime_error("expected an array of 4 numbers");
    return {float(num(j[0])), float(num(j[1])), float(num(j[2])), float(num(j[3]))};
}
inline glm::vec3 vec3Of(const json& j) {
    if (!j.is_array() || j.size() != 3) throw std::runtime_error("expected an array of 3 numbers");
    return {float(num(j[0])), float(num(j[1])), float(num(j[2]))};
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
    m.shininess = float(num(j.at("shininess")));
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
    s.alphaRef = float(num(j.at("alphaRef")));
    s.pointSize = float(num(j.at("pointSize")));
    s.lineWidth = float(num(j.at("lineWidth")));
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
    l.spotExponent = float(num(j.at("spotExponent")));
    l.spotCutoff = float(num(j.at("spotCutoff")));
    l.constantAttenuation = float(num(j.at("constantAttenuation")));
    l.linearAttenuation = float(num(j.at("linearAttenuation")));
    l.quadraticAttenuation = float(num(j.at("quadraticAttenuation")));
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
    return c;
}

}  // namespace lockstep::core::io::lsjson
