// core/io/gltf_export.cpp — core::Scene -> glTF 2.0 (.gltf with embedded buffers, or .glb).
//
// Standard glTF carries what other viewers can show (hierarchy, meshes, PBR-ish materials,
// LINEAR TRS animation sampled from the procedural drivers, a camera). "extras": {"lockstep": ...}
// carries Lockstep's exact values so that importGltf reproduces the Frames (docs/gltf-mapping.md).
#include <stb_image_write.h>  // declarations only: libstb provides the implementation

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <glm/gtc/quaternion.hpp>

#include "core/io/gltf.h"
#include "core/io/gltf_lockstep_json.h"

namespace lockstep::core::io {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

std::string base64(const std::vector<std::uint8_t>& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((in.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const unsigned v = unsigned(in[i]) << 16 | unsigned(in[i + 1]) << 8 | in[i + 2];
        out += t[v >> 18]; out += t[(v >> 12) & 63]; out += t[(v >> 6) & 63]; out += t[v & 63];
    }
    if (i + 1 == in.size()) {
        const unsigned v = unsigned(in[i]) << 16;
        out += t[v >> 18]; out += t[(v >> 12) & 63]; out += "==";
    } else if (i + 2 == in.size()) {
        const unsigned v = unsigned(in[i]) << 16 | unsigned(in[i + 1]) << 8;
        out += t[v >> 18]; out += t[(v >> 12) & 63]; out += t[(v >> 6) & 63]; out += '=';
    }
    return out;
}

bool nativeMode(Prim p) { return p != Prim::Quads && p != Prim::QuadStrip && p != Prim::Polygon; }

// GL_QUADS / GL_QUAD_STRIP / GL_POLYGON as the triangles the Vulkan backend draws for them
// (core/ff/primitives.cpp: Mesa's llvmpipe order, depending on indexing and shading).
std::vector<std::uint32_t> triangulate(const Mesh& mesh, bool flat, bool indexedPath) {
    const std::size_t n = mesh.vertexCount();
    auto s = [&](std::size_t i) { return mesh.indices.empty() ? std::uint32_t(i) : mesh.indices[i]; };
    std::vector<std::uint32_t> o;
    auto tri = [&](std::size_t a, std::size_t b, std::size_t c) { o.push_back(s(a)); o.push_back(s(b)); o.push_back(s(c)); };
    auto quad = [&](std::size_t v0, std::size_t v1, std::size_t v2, std::size_t v3, bool stripQuad) {
        if (!flat && !indexedPath) { tri(v0, v1, v2); tri(v0, v2, v3); }
        else if (!stripQuad) { tri(v0, v1, v3); tri(v1, v2, v3); }
        else { tri(v0, v1, v2); tri(v3, v0, v2); }
    };
    if (mesh.mode == Prim::Quads)
        for (std::size_t i = 0; i + 3 < n; i += 4) quad(i, i + 1, i + 2, i + 3, false);
    else if (mesh.mode == Prim::QuadStrip)
        for (std::size_t i = 0; i + 3 < n; i += 2) quad(i, i + 1, i + 3, i + 2, true);
    else if (mesh.mode == Prim::Polygon)
        for (std::size_t i = 0; i + 2 < n; ++i) tri(i + 1, i + 2, 0);
    return o;
}

struct Writer {
    const Scene& scene;
    const ExportOptions& opt;
    std::vector<double> times;
    json doc = json::object();
    std::vector<std::uint8_t> bin;
    std::vector<json> nodes;
    std::map<std::string, int> materialIndex;  // dumped material JSON -> index
    std::map<std::pair<const Mesh*, int>, int> meshIndex;
    std::map<const Texture*, int> textureIndex;
    std::set<std::string> extensions;
    json animChannels = json::array(), animSamplers = json::array();
    int timeAccessor = -1;

    Writer(const Scene& s, const ExportOptions& o) : scene(s), opt(o) {
        for (const char* k : {"nodes", "meshes", "materials", "accessors", "bufferViews", "textures", "images", "samplers"}) doc[k] = json::array();
    }

    int view(const void* data, std::size_t bytes, int target = 0) {
        while (bin.size() % 4) bin.push_back(0);
        json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
        if (target) v["target"] = target;
        const auto* p = static_cast<const std::uint8_t*>(data);
        bin.insert(bin.end(), p, p + bytes);
        doc["bufferViews"].push_back(v);
        return int(doc["bufferViews"].size()) - 1;
    }
    int accessor(const void* data, std::size_t count, int comps, int componentType, int target, bool minmax = false) {
        static const char* types[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
        const std::size_t cs = componentType == 5126 || componentType == 5125 ? 4 : 2;
        json a = {{"bufferView", view(data, count * std::size_t(comps) * cs, target)}, {"componentType", componentType}, {"count", count}, {"type", types[comps]}};
        if (minmax && componentType == 5126) {
            const float* f = static_cast<const float*>(data);
            std::vector<double> lo(std::size_t(comps), 1e300), hi(std::size_t(comps), -1e300);
            for (std::size_t i = 0; i < count; i++)
                for (int c = 0; c < comps; c++) {
                    lo[std::size_t(c)] = std::min(lo[std::size_t(c)], double(f[i * std::size_t(comps) + std::size_t(c)]));
                    hi[std::size_t(c)] = std::max(hi[std::size_t(c)], double(f[i * std::size_t(comps) + std::size_t(c)]));
                }
            a["min"] = lo;
            a["max"] = hi;
        }
        doc["accessors"].push_back(a);
        return int(doc["accessors"].size()) - 1;
    }

    int texture(const Texture& t) {
        auto it = textureIndex.find(&t);
        if (it != textureIndex.end()) return it->second;
        std::vector<std::uint8_t> png;
        if (t.width > 0 && t.height > 0 && t.rgba.size() == std::size_t(t.width) * std::size_t(t.height) * 4)
            stbi_write_png_to_func([](void* ctx, void* data, int size) {
                auto* v = static_cast<std::vector<std::uint8_t>*>(ctx);
                v->insert(v->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
            }, &png, t.width, t.height, 4, t.rgba.data(), t.width * 4);
        if (png.empty()) throw std::runtime_error("texture '" + t.name + "': cannot encode it as PNG");
        doc["images"].push_back({{"name", t.name}, {"mimeType", "image/png"}, {"bufferView", view(png.data(), png.size())}});
        auto filter = [](Texture::Filter f) { return f == Texture::Filter::Nearest ? 9728 : 9729; };
        auto wrap = [](Texture::Wrap w) { return w == Texture::Wrap::Repeat ? 10497 : (w == Texture::Wrap::ClampToEdge ? 33071 : 33648); };
        doc["samplers"].push_back({{"magFilter", filter(t.magFilter)}, {"minFilter", filter(t.minFilter)}, {"wrapS", wrap(t.wrapS)}, {"wrapT", wrap(t.wrapT)}});
        const int index = int(doc["textures"].size());
        doc["textures"].push_back({{"source", int(doc["images"].size()) - 1}, {"sampler", int(doc["samplers"].size()) - 1}});
        textureIndex[&t] = index;
        return index;
    }

    int material(const Node& n) {
        const Material& f = n.front;
        auto c01 = [](float v) { return double(std::clamp(v, 0.0f, 1.0f)); };
        json pbr = {{"baseColorFactor", {c01(f.diffuse.r), c01(f.diffuse.g), c01(f.diffuse.b), c01(f.diffuse.a)}},
                    {"metallicFactor", 0.0},
                    // inverse of the import heuristic shininess = 2 / roughness^4 - 2
                    {"roughnessFactor", std::clamp(std::pow(2.0 / (double(f.shininess) + 2.0), 0.25), 0.0, 1.0)}};
        if (n.texture) pbr["baseColorTexture"] = {{"index", texture(*n.texture)}};
        json m = {{"pbrMetallicRoughness", pbr}, {"emissiveFactor", {c01(f.emission.r), c01(f.emission.g), c01(f.emission.b)}},
                  {"doubleSided", n.state.cull == CullMode::None}};
        if (n.state.blend) m["alphaMode"] = "BLEND";
        else if (n.state.alphaTest && (n.state.alphaFunc == CompareFunc::GreaterEqual || n.state.alphaFunc == CompareFunc::Greater)) {
            m["alphaMode"] = "MASK";
            m["alphaCutoff"] = double(n.state.alphaRef);
        }
        json ext = {{"KHR_materials_specular", {{"specularFactor", 1.0}, {"specularColorFactor", {std::max(0.0f, f.specular.r), std::max(0.0f, f.specular.g), std::max(0.0f, f.specular.b)}}}}};
        extensions.insert("KHR_materials_specular");
        if (!n.state.lighting) { ext["KHR_materials_unlit"] = json::object(); extensions.insert("KHR_materials_unlit"); }
        m["extensions"] = ext;
        m["extras"] = {{"lockstep", lsjson::material(f)}};
        const std::string key = m.dump();
        auto it = materialIndex.find(key);
        if (it != materialIndex.end()) return it->second;
        doc["materials"].push_back(m);
        return materialIndex[key] = int(doc["materials"].size()) - 1;
    }

    int mesh(const Node& n) {
        const Mesh& mesh = *n.mesh;
        const int mat = material(n);
        auto key = std::make_pair(&mesh, mat);
        if (auto it = meshIndex.find(key); it != meshIndex.end()) return it->second;
        const std::size_t nv = mesh.positions.size();
        json attrs = json::object();
        json lx = {{"mode", int(mesh.mode)}, {"name", mesh.name}, {"converted", !nativeMode(mesh.mode)}};
        bool homogeneous = false;
        std::vector<float> p3;
        for (const glm::vec4& p : mesh.positions) {
            const float w = p.w != 0.0f ? p.w : 1.0f;
            if (p.w != 1.0f) homogeneous = true;
            p3.insert(p3.end(), {p.x / w, p.y / w, p.z / w});
        }
        attrs["POSITION"] = accessor(p3.data(), nv, 3, 5126, 34962, true);
        if (homogeneous) lx["positions4"] = accessor(mesh.positions.data(), nv, 4, 5126, 34962);
        if (!mesh.normals.empty()) attrs["NORMAL"] = accessor(mesh.normals.data(), mesh.normals.size(), 3, 5126, 34962);
        if (!mesh.colors.empty()) attrs["COLOR_0"] = accessor(mesh.colors.data(), mesh.colors.size(), 4, 5126, 34962);
        if (!mesh.texcoords.empty()) attrs["TEXCOORD_0"] = accessor(mesh.texcoords.data(), mesh.texcoords.size(), 2, 5126, 34962);
        json prim = {{"attributes", attrs}, {"material", mat}};
        if (nativeMode(mesh.mode)) {
            prim["mode"] = int(mesh.mode);
            if (!mesh.indices.empty()) prim["indices"] = accessor(mesh.indices.data(), mesh.indices.size(), 1, 5125, 34963);
        } else {
            prim["mode"] = 4;
            const bool indexedPath = n.submission == Submission::DrawElements || n.submission == Submission::ArrayElement ||
                                     (n.submission == Submission::BufferObject && !mesh.indices.empty());
            const std::vector<std::uint32_t> tris = triangulate(mesh, n.state.shadeModel == ShadeModel::Flat, indexedPath);
            if (!tris.empty()) prim["indices"] = accessor(tris.data(), tris.size(), 1, 5125, 34963);
            if (!mesh.indices.empty()) lx["indices"] = accessor(mesh.indices.data(), mesh.indices.size(), 1, 5125, 0);
        }
        prim["extras"] = {{"lockstep", lx}};
        doc["meshes"].push_back({{"name", mesh.name}, {"primitives", json::array({prim})}});
        return meshIndex[key] = int(doc["meshes"].size()) - 1;
    }

    static void decompose(const Mat4& m, glm::vec3& t, glm::quat& r, glm::vec3& s) {
        t = glm::vec3(m[3]);
        glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
        s = {glm::length(c0), glm::length(c1), glm::length(c2)};
        if (glm::determinant(glm::mat3(m)) < 0.0f) s.x = -s.x;
        if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f) { r = glm::quat(1, 0, 0, 0); return; }
        r = glm::normalize(glm::quat_cast(glm::mat3(c0 / s.x, c1 / s.y, c2 / s.z)));
    }

    int addNode(const Node& n) {
        const int index = int(nodes.size());
        nodes.emplace_back();
        json jn = {{"name", n.name}};
        json lx = {{"ops", lsjson::ops(n.ops)}, {"state", lsjson::state(n.state)}, {"submission", int(n.submission)},
                   {"texEnv", int(n.texEnv)}, {"front", lsjson::material(n.front)}, {"separateBack", n.separateBack},
                   {"back", lsjson::material(n.back)}};
        if (n.animate) {
            json samples = json::array();
            std::vector<float> tr, ro, sc;
            glm::quat prev(1, 0, 0, 0);
            for (std::size_t k = 0; k < times.size(); k++) {
                const EvalContext ctx{times[k], &scene.controls, &opt.values};
                const Ops more = n.animate(ctx);
                samples.push_back(lsjson::ops(more));
                Ops all = n.ops;
                all.insert(all.end(), more.begin(), more.end());
                glm::vec3 t, s;
                glm::quat r;
                decompose(matrixOf(all), t, r, s);
                if (k > 0 && glm::dot(prev, r) < 0.0f) r = -r;  // keep LINEAR slerp on the short arc
                prev = r;
                tr.insert(tr.end(), {t.x, t.y, t.z});
                ro.insert(ro.end(), {r.x, r.y, r.z, r.w});
                sc.insert(sc.end(), {s.x, s.y, s.z});
                if (k == 0) {
                    jn["translation"] = {t.x, t.y, t.z};
                    jn["rotation"] = {r.x, r.y, r.z, r.w};
                    jn["scale"] = {s.x, s.y, s.z};
                }
            }
            lx["animOps"] = samples;
            if (timeAccessor < 0) {
                std::vector<float> ft(times.begin(), times.end());
                timeAccessor = accessor(ft.data(), ft.size(), 1, 5126, 0, true);
            }
            auto channel = [&](const char* path, const std::vector<float>& v, int comps) {
                animSamplers.push_back({{"input", timeAccessor}, {"output", accessor(v.data(), times.size(), comps, 5126, 0)}, {"interpolation", "LINEAR"}});
                animChannels.push_back({{"sampler", int(animSamplers.size()) - 1}, {"target", {{"node", index}, {"path", path}}}});
            };
            channel("translation", tr, 3);
            channel("rotation", ro, 4);
            channel("scale", sc, 3);
        } else {
            const Mat4 m = matrixOf(n.ops);
            if (m != Mat4(1.0f)) {
                json a = json::array();
                for (int c = 0; c < 4; c++) for (int r = 0; r < 4; r++) a.push_back(double(m[c][r]));
                jn["matrix"] = a;
            }
        }
        if (n.mesh) {
            if (n.mesh->positions.empty()) lx["emptyMesh"] = {{"name", n.mesh->name}, {"mode", int(n.mesh->mode)}};
            else jn["mesh"] = mesh(n);
        }
        json children = json::array();
        for (const Node& c : n.children) children.push_back(addNode(c));
        if (!children.empty()) jn["children"] = children;
        jn["extras"] = {{"lockstep", lx}};
        nodes[std::size_t(index)] = std::move(jn);
        return index;
    }

    void build() {
        doc["asset"] = {{"version", "2.0"}, {"generator", "Lockstep exportGltf"}};
        addNode(scene.root);
        // A standard camera for other viewers (Lockstep reads the exact one from the extras).
        const Camera& c = scene.camera;
        const glm::dvec3 f = glm::normalize(c.center - c.eye), s = glm::normalize(glm::cross(f, c.up)), u = glm::cross(s, f);
        json camNode = {{"name", "lockstep-camera"}, {"camera", 0},
                        {"matrix", {s.x, s.y, s.z, 0.0, u.x, u.y, u.z, 0.0, -f.x, -f.y, -f.z, 0.0, c.eye.x, c.eye.y, c.eye.z, 1.0}}};
        bool camOk = true;
        for (double v : camNode["matrix"]) camOk = camOk && std::isfinite(v);
        std::vector<int> roots{0};
        if (camOk) {
            doc["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", c.fovy * kPi / 180.0}, {"znear", c.zNear}, {"zfar", c.zFar}, {"aspectRatio", 1.0}}}}});
            nodes.push_back(camNode);
            roots.push_back(int(nodes.size()) - 1);
        }
        doc["nodes"] = nodes;
        json lights = json::array(), controls = json::array();
        for (const Light& l : scene.lights) lights.push_back(lsjson::light(l));
        for (const Control& k : scene.controls) controls.push_back(lsjson::control(k));
        json sx = {{"name", scene.name}, {"description", scene.description}, {"duration", scene.duration}, {"camera", lsjson::camera(scene.camera)},
                   {"lightModel", {{"ambient", lsjson::vec(scene.lightModel.ambient)}, {"localViewer", scene.lightModel.localViewer}, {"twoSide", scene.lightModel.twoSide}}},
                   {"clearColor", lsjson::vec(scene.clearColor)}, {"lights", lights}, {"controls", controls}, {"sampleTimes", times}, {"root", 0}};
        doc["scenes"] = json::array({{{"name", scene.name}, {"nodes", roots}, {"extras", {{"lockstep", sx}}}}});
        doc["scene"] = 0;
        if (!animChannels.empty()) doc["animations"] = json::array({{{"name", "lockstep-sampled"}, {"channels", animChannels}, {"samplers", animSamplers}}});
        if (!extensions.empty()) doc["extensionsUsed"] = std::vector<std::string>(extensions.begin(), extensions.end());
        for (const char* k : {"meshes", "materials", "accessors", "bufferViews", "textures", "images", "samplers"})
            if (doc[k].empty()) doc.erase(k);
    }
};

std::string lowerExt(const std::string& path) {
    std::string e = fs::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}

void put32(std::string& s, std::uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

}  // namespace

std::vector<double> exportSampleTimes(const Scene& scene, const ExportOptions& options) {
    const double d = scene.duration;
    if (!(d > 0.0) || !std::isfinite(d) || !(options.sampleRate > 0.0)) return {0.0};
    const double want = std::ceil(d * options.sampleRate);
    const std::size_t n = std::size_t(std::clamp(want, 1.0, 100000.0));
    std::vector<double> t;
    for (std::size_t k = 0; k <= n; k++) t.push_back(d * double(k) / double(n));
    return t;
}

Status exportGltf(const Scene& scene, const std::string& path, const ExportOptions& options) {
    bool writeError = false;
    return exportGltf(scene, path, options, writeError);
}

Status exportGltf(const Scene& scene, const std::string& path, const ExportOptions& options, bool& writeError) {
    writeError = false;
    const std::string ext = lowerExt(path);
    if (ext != ".gltf" && ext != ".glb") return Status::error(path + ": the file name must end in .gltf or .glb");
    std::string bytes;
    try {
        Writer w(scene, options);
        w.times = exportSampleTimes(scene, options);
        w.build();
        if (ext == ".gltf") {
            if (!w.bin.empty()) w.doc["buffers"] = json::array({{{"byteLength", w.bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(w.bin)}}});
            bytes = w.doc.dump(1) + "\n";
        } else {
            if (!w.bin.empty()) w.doc["buffers"] = json::array({{{"byteLength", w.bin.size()}}});
            std::string js = w.doc.dump();
            while (js.size() % 4) js += ' ';
            while (w.bin.size() % 4) w.bin.push_back(0);
            const std::size_t total = 12 + 8 + js.size() + (w.bin.empty() ? 0 : 8 + w.bin.size());
            if (total > 0xFFFFFFFFull) return Status::error(path + ": the scene needs " + std::to_string(total) + " bytes; GLB files hold at most 4 GiB");
            bytes = "glTF";
            put32(bytes, 2);
            put32(bytes, std::uint32_t(total));
            put32(bytes, std::uint32_t(js.size()));
            put32(bytes, 0x4E4F534Au);
            bytes += js;
            if (!w.bin.empty()) {
                put32(bytes, std::uint32_t(w.bin.size()));
                put32(bytes, 0x004E4942u);
                bytes.append(reinterpret_cast<const char*>(w.bin.data()), w.bin.size());
            }
        }
    } catch (const std::exception& e) {
        return Status::error(path + ": cannot export scene '" + scene.name + "': " + e.what());
    }
    const std::string tmp = path + ".partial";
    writeError = true;  // from here on, every failure is the output's
    {
        std::FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) return Status::error(path + ": cannot create " + tmp + " (" + std::strerror(errno) + ")");
        const bool wrote = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
        int err = wrote ? 0 : errno;
        const bool flushed = std::fflush(f) == 0;
        if (!flushed && !err) err = errno;
        const bool closed = std::fclose(f) == 0;
        if (!closed && !err) err = errno;
        if (!wrote || !flushed || !closed) {
            std::remove(tmp.c_str());
            return Status::error(path + ": cannot write " + tmp + " (" + std::strerror(err ? err : EIO) + ")");
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        return Status::error(path + ": cannot rename " + tmp + " to it (" + ec.message() + ")");
    }
    writeError = false;
    return {};
}

}  // namespace lockstep::core::io
