// core/io/gltf_import.cpp — glTF 2.0 (.gltf / .glb) -> core::Scene. Mapping: docs/gltf-mapping.md.
//
// tinygltf parses; everything it leaves unchecked is validated here before use (index ranges,
// accessor bounds, strides, type combinations, node cycles and depth, non-finite numbers,
// animation samplers). External URIs are checked to stay inside the model's folder, and
// tinygltf's file access goes through sandboxed callbacks as a second line of defence.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE        // images are decoded below with libstb's stb_image
#define TINYGLTF_NO_STB_IMAGE_WRITE  // tinygltf never writes here
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop

#include <stb_image.h>  // declarations only: libstb provides the implementation

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/animation.h"
#include "core/io/gltf.h"
#include "core/io/gltf_lockstep_json.h"
#include "core/io/load.h"

namespace lockstep::core::io {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr std::uint64_t kMaxElements = 1ull << 24;      // per accessor (16 M)
constexpr int kGlChainLimit = 31;                       // GL's modelview stack: 32 matrices
constexpr double kPi = 3.14159265358979323846;

std::string str(std::uint64_t v) { return std::to_string(v); }

class Fail : public std::runtime_error {  // an import error with its place; caught in importGltf
public:
    using std::runtime_error::runtime_error;
};
[[noreturn]] void fail(const std::string& where, const std::string& what) { throw Fail(where + ": " + what); }

// ---------------------------------------------------------------- files and the folder sandbox

// An external file (buffer or image URI): regular, within the file size limit, read without blocking.
bool readFile(const fs::path& p, std::uint64_t maxBytes, std::vector<unsigned char>& out, std::string& err) {
    const Status s = readInputFile(p.string(), maxBytes, out);
    if (s) return true;
    err = s.message().substr(std::min(s.message().size(), p.string().size() + 2));  // the reason, without "PATH: "
    return false;
}

struct Sandbox {
    fs::path base;  // canonical folder of the model file
    std::uint64_t maxBytes = 0;  // Limits::fileBytes
    // The canonical form of `p` if it lies inside `base`, else empty.
    fs::path inside(const fs::path& p) const {
        std::error_code ec;
        fs::path c = fs::weakly_canonical(p, ec);
        if (ec) return {};
        auto b = base.begin(), e = base.end();
        auto it = c.begin();
        for (; b != e; ++b, ++it)
            if (it == c.end() || *it != *b) return {};
        return c;
    }
};

bool sbFileExists(const std::string& file, void* user) {
    const fs::path c = static_cast<Sandbox*>(user)->inside(file);
    std::error_code ec;
    return !c.empty() && fs::is_regular_file(c, ec);
}
std::string sbExpand(const std::string& file, void*) { return file; }  // no wordexp / env expansion
bool sbRead(std::vector<unsigned char>* out, std::string* err, const std::string& file, void* user) {
    const fs::path c = static_cast<Sandbox*>(user)->inside(file);
    std::string why;
    if (c.empty()) why = "resolves outside the model's folder";
    else if (readFile(c, static_cast<Sandbox*>(user)->maxBytes, *out, why)) return true;
    if (err) *err += "'" + file + "' " + why + "\n";
    return false;
}
bool sbWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is not allowed\n";
    return false;
}

struct ImageContext {  // what the image callback charges against
    const Limits* limits;
    Budget* budget;
};

bool decodeImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                 const unsigned char* bytes, int size, void* user) {
    const ImageContext& ctx = *static_cast<ImageContext*>(user);
    const std::string where = "images[" + std::to_string(index) + "]";
    int w = 0, h = 0, comp = 0;
    if (!stbi_info_from_memory(bytes, size, &w, &h, &comp)) {
        if (err) *err += where + ": not a decodable image (" + (stbi_failure_reason() ? stbi_failure_reason() : "unknown") + ")\n";
        return false;
    }
    if (w <= 0 || h <= 0 || std::uint64_t(w) > ctx.limits->textureSide || std::uint64_t(h) > ctx.limits->textureSide) {
        if (err) *err += where + ": image size " + std::to_string(w) + "x" + std::to_string(h) + " exceeds the texture-side limit of " +
                         std::to_string(ctx.limits->textureSide) + " (raise it with --limit texture-side=N)\n";
        return false;
    }
    std::string why;
    if (!ctx.budget->charge(std::uint64_t(w) * std::uint64_t(h) * 4, where + ": decoding the " + std::to_string(w) + "x" + std::to_string(h) + " image", why)) {
        if (err) *err += why + "\n";
        return false;
    }
    unsigned char* px = stbi_load_from_memory(bytes, size, &w, &h, &comp, 4);
    if (!px) {
        if (err) *err += where + ": cannot decode the image (" + (stbi_failure_reason() ? stbi_failure_reason() : "unknown") + ")\n";
        return false;
    }
    image->width = w;
    image->height = h;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(px, px + std::size_t(w) * std::size_t(h) * 4);
    stbi_image_free(px);
    return true;
}

std::string urlDecode(const std::string& s) {  // as tinygltf's dlib::urldecode: %XX and '+'
    std::string out;
    for (std::size_t i = 0; i < s.size(); i++) {
        if (s[i] == '%' && i + 2 < s.size() && std::isxdigit((unsigned char)s[i + 1]) && std::isxdigit((unsigned char)s[i + 2])) {
            out += char(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else if (s[i] == '+') out += ' ';
        else out += s[i];
    }
    return out;
}

// Every external URI must name a regular file inside the model's folder.
void checkUris(const json& doc, const Sandbox& sb) {
    for (const char* section : {"buffers", "images"}) {
        auto it = doc.find(section);
        if (it == doc.end() || !it->is_array()) continue;
        for (std::size_t i = 0; i < it->size(); i++) {
            const json& e = (*it)[i];
            if (!e.is_object() || !e.contains("uri")) continue;
            const std::string where = std::string(section) + "[" + str(i) + "].uri";
            if (!e["uri"].is_string()) fail(where, "is not a string");
            const std::string uri = e["uri"].get<std::string>();
            if (uri.rfind("data:", 0) == 0) continue;
            if (uri.empty()) fail(where, "is empty");
            const std::size_t colon = uri.find(':'), slash = uri.find('/');
            if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
                fail(where, "'" + uri + "' has a URI scheme; only data: URIs and relative paths are allowed");
            const std::string dec = urlDecode(uri);
            if (dec.find('\0') != std::string::npos) fail(where, "'" + uri + "' contains a NUL character");
            if (!dec.empty() && (dec[0] == '/' || dec[0] == '\\')) fail(where, "'" + uri + "' is an absolute path; only paths relative to the model's folder are allowed");
            const fs::path c = sb.inside(sb.base / fs::path(dec));
            if (c.empty()) fail(where, "'" + uri + "' resolves outside the model's folder");
            std::error_code ec;
            if (fs::is_directory(c, ec)) fail(where, "'" + uri + "' names a directory, not a file");
            if (!fs::is_regular_file(c, ec)) fail(where, "'" + uri + "' does not exist (looked for " + c.string() + ")");
        }
    }
}

std::uint32_t rd32(const std::vector<unsigned char>& b, std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;  // little-endian hosts only (x86-64, aarch64)
}

// GLB container: header and chunk lengths against the file; returns the JSON chunk's byte range.
std::pair<std::size_t, std::size_t> glbJson(const std::vector<unsigned char>& b) {
    if (b.size() < 12) fail("GLB header", "truncated: the file has " + str(b.size()) + " bytes, the header needs 12");
    if (std::memcmp(b.data(), "glTF", 4) != 0) fail("GLB header", "magic is not 'glTF'");
    if (rd32(b, 4) != 2) fail("GLB header", "version " + str(rd32(b, 4)) + " is not 2");
    const std::uint64_t length = rd32(b, 8);
    if (length > b.size()) fail("GLB header", "truncated: the header says " + str(length) + " bytes, the file has " + str(b.size()));
    if (length < 20) fail("GLB header", "length " + str(length) + " leaves no room for the JSON chunk");
    const std::uint64_t jsonLen = rd32(b, 12);
    if (rd32(b, 16) != 0x4E4F534Au) fail("GLB chunk 0", "type is not JSON");
    if (20 + jsonLen > length) fail("GLB chunk 0", "truncated: JSON chunk of " + str(jsonLen) + " bytes ends past the file's " + str(length) + " bytes");
    std::uint64_t next = 20 + jsonLen;
    if (next + 8 <= length) {
        const std::uint64_t binLen = rd32(b, std::size_t(next));
        if (rd32(b, std::size_t(next + 4)) != 0x004E4942u) fail("GLB chunk 1", "type is not BIN");
        if (next + 8 + binLen > length) fail("GLB chunk 1", "truncated: BIN chunk of " + str(binLen) + " bytes ends past the file's " + str(length) + " bytes");
    } else if (next != length && next + 8 > length) {
        fail("GLB chunk 1", "truncated chunk header");
    }
    return {20, std::size_t(20 + jsonLen)};
}

// ---------------------------------------------------------------- the raw JSON, before tinygltf
//
// tinygltf silently drops a property of the wrong type ("bufferView": "x", "mesh": "0") or reads
// a negative byteOffset as a huge one, and it indexes an image's bufferView into its buffer
// without a bounds check. Every property the importer relies on is type-checked here first, with
// its JSON path; references needed before the converter runs (image bufferViews) are
// range-checked against the buffers' declared byteLength (tinygltf then makes each buffer exactly
// that long, or fails).

std::string shortDump(const json& j) {
    std::string d = j.dump();
    if (d.size() > 40) d = d.substr(0, 37) + "...";
    return std::string(j.type_name()) + " " + d;
}

struct RawCheck {
    const json& doc;
    const Limits& limits;

    static const json* member(const json& o, const char* key) {
        auto it = o.find(key);
        return it == o.end() ? nullptr : &*it;
    }
    // An index or count: an integer in [lo, hi] (hi within int32: tinygltf stores ints).
    void integer(const json& o, const char* key, const std::string& where, std::int64_t lo, std::int64_t hi = INT32_MAX, bool required = false) {
        const json* v = member(o, key);
        const std::string w = where + "." + key;
        if (!v) { if (required) fail(w, "is missing (required)"); return; }
        if (!v->is_number_integer()) fail(w, "expected an integer, got " + shortDump(*v));
        if (v->is_number_unsigned() ? v->get<std::uint64_t>() > std::uint64_t(hi) : (v->get<std::int64_t>() < lo || v->get<std::int64_t>() > hi)) {
            if (!v->is_number_unsigned() && v->get<std::int64_t>() < 0 && lo == 0) fail(w, v->dump() + " is negative");
            if (hi == INT64_MAX || (hi == INT32_MAX && !v->is_number_unsigned() && v->get<std::int64_t>() < lo))
                fail(w, v->dump() + " is less than " + std::to_string(lo));
            fail(w, v->dump() + " is not in " + std::to_string(lo) + ".." + std::to_string(hi));
        }
    }
    void index(const json& o, const char* key, const std::string& where, bool required = false) { integer(o, key, where, 0, INT32_MAX, required); }
    void number(const json& o, const char* key, const std::string& where) {
        const json* v = member(o, key);
        if (v && !v->is_number()) fail(where + "." + key, "expected a number, got " + shortDump(*v));
    }
    void numbers(const json& o, const char* key, const std::string& where) {
        const json* v = member(o, key);
        if (!v) return;
        if (!v->is_array()) fail(where + "." + key, "expected an array of numbers, got " + shortDump(*v));
        for (std::size_t i = 0; i < v->size(); i++)
            if (!(*v)[i].is_number()) fail(where + "." + key + "[" + str(i) + "]", "expected a number, got " + shortDump((*v)[i]));
    }
    void indices(const json& o, const char* key, const std::string& where) {
        const json* v = member(o, key);
        if (!v) return;
        if (!v->is_array()) fail(where + "." + key, "expected an array of indices, got " + shortDump(*v));
        for (std::size_t i = 0; i < v->size(); i++) {
            const json& e = (*v)[i];
            if (!e.is_number_integer() || (!e.is_number_unsigned() && e.get<std::int64_t>() < 0) || (e.is_number_unsigned() && e.get<std::uint64_t>() > INT32_MAX))
                fail(where + "." + key + "[" + str(i) + "]", "expected an index (a non-negative integer), got " + shortDump(e));
        }
    }
    void string(const json& o, const char* key, const std::string& where, bool required = false) {
        const json* v = member(o, key);
        if (!v) { if (required) fail(where + "." + key, "is missing (required)"); return; }
        if (!v->is_string()) fail(where + "." + key, "expected a string, got " + shortDump(*v));
    }
    void boolean(const json& o, const char* key, const std::string& where) {
        const json* v = member(o, key);
        if (v && !v->is_boolean()) fail(where + "." + key, "expected true or false, got " + shortDump(*v));
    }
    const json* object(const json& o, const char* key, const std::string& where) {
        const json* v = member(o, key);
        if (v && !v->is_object()) fail(where + "." + key, "expected an object, got " + shortDump(*v));
        return v;
    }
    // doc[key]: absent, or an array of objects; calls f(element, "key[i]").
    template <typename F>
    void each(const json& o, const char* key, const std::string& where, F&& f) {
        const json* v = member(o, key);
        if (!v) return;
        const std::string w = where.empty() ? key : where + "." + key;
        if (!v->is_array()) fail(w, "expected an array, got " + shortDump(*v));
        for (std::size_t i = 0; i < v->size(); i++) {
            const std::string ew = w + "[" + str(i) + "]";
            if (!(*v)[i].is_object()) fail(ew, "expected an object, got " + shortDump((*v)[i]));
            f((*v)[i], ew, i);
        }
    }
    void textureInfo(const json& m, const char* key, const std::string& where) {
        if (const json* t = object(m, key, where)) {
            index(*t, "index", where + "." + key, true);
            index(*t, "texCoord", where + "." + key);
            number(*t, "scale", where + "." + key);
            number(*t, "strength", where + "." + key);
        }
    }

    void run() {
        // asset.version: "2.x"; minVersion, if given, at most 2.0.
        const json* asset = object(doc, "asset", "");
        if (!asset) fail("asset", "is missing (a glTF 2.0 file has \"asset\": {\"version\": \"2.0\"})");
        string(*asset, "version", "asset", true);
        const std::string version = (*asset)["version"].get<std::string>();
        auto isTwo = [](const std::string& v, bool exactZero) {
            if (v.size() < 3 || v[0] != '2' || v[1] != '.') return false;
            for (std::size_t i = 2; i < v.size(); i++) if (!std::isdigit((unsigned char)v[i])) return false;
            return !exactZero || v.substr(2).find_first_not_of('0') == std::string::npos;
        };
        if (!isTwo(version, false)) fail("asset.version", "'" + version + "' is not 2.x (Lockstep reads glTF 2.0)");
        string(*asset, "minVersion", "asset");
        if (asset->contains("minVersion") && !isTwo((*asset)["minVersion"].get<std::string>(), true))
            fail("asset.minVersion", "'" + (*asset)["minVersion"].get<std::string>() + "' is newer than 2.0 (Lockstep reads glTF 2.0)");
        index(doc, "scene", "");
        if (const json* n = member(doc, "nodes"); n && n->is_array() && n->size() > limits.nodes)
            fail("nodes", str(n->size()) + " nodes exceed the nodes limit of " + str(limits.nodes) + " (raise it with --limit nodes=N)");

        std::vector<std::uint64_t> bufferLength;
        each(doc, "buffers", "", [&](const json& b, const std::string& w, std::size_t) {
            integer(b, "byteLength", w, 1, INT64_MAX, true);
            string(b, "uri", w);
            bufferLength.push_back(b["byteLength"].get<std::uint64_t>());
        });
        each(doc, "bufferViews", "", [&](const json& v, const std::string& w, std::size_t) {
            index(v, "buffer", w, true);
            integer(v, "byteOffset", w, 0, INT64_MAX);
            integer(v, "byteLength", w, 1, INT64_MAX, true);
            integer(v, "byteStride", w, 4, 252);
            integer(v, "target", w, 0);
        });
        each(doc, "accessors", "", [&](const json& a, const std::string& w, std::size_t) {
            index(a, "bufferView", w);
            integer(a, "byteOffset", w, 0, INT64_MAX);
            integer(a, "componentType", w, 0, INT32_MAX, true);
            integer(a, "count", w, 1, INT64_MAX, true);
            string(a, "type", w, true);
            boolean(a, "normalized", w);
            numbers(a, "min", w);
            numbers(a, "max", w);
            if (const json* sp = object(a, "sparse", w)) {
                const std::string sw = w + ".sparse";
                integer(*sp, "count", sw, 1, INT64_MAX, true);
                for (const char* part : {"indices", "values"}) {
                    const json* p = object(*sp, part, sw);
                    if (!p) fail(sw + "." + part, "is missing (required)");
                    index(*p, "bufferView", sw + "." + part, true);
                    integer(*p, "byteOffset", sw + "." + part, 0, INT32_MAX);
                    if (std::string(part) == "indices") integer(*p, "componentType", sw + "." + part, 0, INT32_MAX, true);
                }
            }
        });
        each(doc, "images", "", [&](const json& im, const std::string& w, std::size_t) {
            string(im, "uri", w);
            string(im, "mimeType", w);
            index(im, "bufferView", w);
            if (!im.contains("bufferView")) return;
            // tinygltf reads the image's bytes straight from the buffer: check the range here.
            const std::uint64_t bv = im["bufferView"].get<std::uint64_t>();
            const json* views = member(doc, "bufferViews");
            if (!views || bv >= views->size()) fail(w + ".bufferView", "bufferView " + str(bv) + " does not exist (" + str(views ? views->size() : 0) + " bufferViews)");
            const json& v = (*views)[std::size_t(bv)];
            const std::uint64_t b = v["buffer"].get<std::uint64_t>();
            const std::string vw = "bufferViews[" + str(bv) + "]";
            if (b >= bufferLength.size()) fail(vw + ".buffer", "buffer " + str(b) + " does not exist (" + str(bufferLength.size()) + " buffers)");
            const std::uint64_t off = v.value("byteOffset", std::uint64_t(0)), len = v["byteLength"].get<std::uint64_t>();
            if (off > bufferLength[b] || len > bufferLength[b] - off)
                fail(vw, "byteOffset " + str(off) + " + byteLength " + str(len) + " exceeds buffers[" + str(b) + "] (" + str(bufferLength[b]) + " bytes), used by " + w);
            if (len > std::uint64_t(INT32_MAX)) fail(vw + ".byteLength", str(len) + " bytes is too large for an image");
        });
        each(doc, "meshes", "", [&](const json& m, const std::string& w, std::size_t) {
            numbers(m, "weights", w);
            each(m, "primitives", w, [&](const json& p, const std::string& pw, std::size_t) {
                const json* at = object(p, "attributes", pw);
                if (!at) fail(pw + ".attributes", "is missing (required)");
                for (auto it = at->begin(); it != at->end(); ++it)
                    if (!it->is_number_integer() || (!it->is_number_unsigned() && it->get<std::int64_t>() < 0))
                        fail(pw + ".attributes." + it.key(), "expected an accessor index, got " + shortDump(*it));
                index(p, "indices", pw);
                index(p, "material", pw);
                integer(p, "mode", pw, 0, 6);
                each(p, "targets", pw, [&](const json& t, const std::string& tw, std::size_t) {
                    for (auto it = t.begin(); it != t.end(); ++it)
                        if (!it->is_number_integer() || (!it->is_number_unsigned() && it->get<std::int64_t>() < 0))
                            fail(tw + "." + it.key(), "expected an accessor index, got " + shortDump(*it));
                });
            });
        });
        each(doc, "nodes", "", [&](const json& n, const std::string& w, std::size_t) {
            index(n, "mesh", w);
            index(n, "camera", w);
            index(n, "skin", w);
            indices(n, "children", w);
            for (const char* k : {"matrix", "translation", "rotation", "scale", "weights"}) numbers(n, k, w);
            string(n, "name", w);
        });
        each(doc, "scenes", "", [&](const json& s, const std::string& w, std::size_t) { indices(s, "nodes", w); });
        each(doc, "textures", "", [&](const json& t, const std::string& w, std::size_t) {
            index(t, "source", w);
            index(t, "sampler", w);
        });
        each(doc, "samplers", "", [&](const json& s, const std::string& w, std::size_t) {
            for (const char* k : {"magFilter", "minFilter", "wrapS", "wrapT"}) integer(s, k, w, 0);
        });
        each(doc, "materials", "", [&](const json& m, const std::string& w, std::size_t) {
            if (const json* pbr = object(m, "pbrMetallicRoughness", w)) {
                const std::string pw = w + ".pbrMetallicRoughness";
                numbers(*pbr, "baseColorFactor", pw);
                number(*pbr, "metallicFactor", pw);
                number(*pbr, "roughnessFactor", pw);
                textureInfo(*pbr, "baseColorTexture", pw);
                textureInfo(*pbr, "metallicRoughnessTexture", pw);
            }
            for (const char* k : {"normalTexture", "occlusionTexture", "emissiveTexture"}) textureInfo(m, k, w);
            numbers(m, "emissiveFactor", w);
            string(m, "alphaMode", w);
            number(m, "alphaCutoff", w);
            boolean(m, "doubleSided", w);
        });
        each(doc, "cameras", "", [&](const json& c, const std::string& w, std::size_t) {
            string(c, "type", w, true);
            for (const char* k : {"perspective", "orthographic"})
                if (const json* p = object(c, k, w))
                    for (const char* f : {"yfov", "znear", "zfar", "aspectRatio", "xmag", "ymag"}) number(*p, f, w + "." + k);
        });
        each(doc, "animations", "", [&](const json& a, const std::string& w, std::size_t) {
            each(a, "channels", w, [&](const json& c, const std::string& cw, std::size_t) {
                index(c, "sampler", cw, true);
                const json* t = object(c, "target", cw);
                if (!t) fail(cw + ".target", "is missing (required)");
                index(*t, "node", cw + ".target");
                string(*t, "path", cw + ".target", true);
            });
            each(a, "samplers", w, [&](const json& s, const std::string& sw, std::size_t) {
                index(s, "input", sw, true);
                index(s, "output", sw, true);
                string(s, "interpolation", sw);
            });
        });
        each(doc, "skins", "", [&](const json& s, const std::string& w, std::size_t) {
            index(s, "inverseBindMatrices", w);
            index(s, "skeleton", w);
            indices(s, "joints", w);
        });
        for (const char* k : {"extensionsUsed", "extensionsRequired"}) {
            const json* v = member(doc, k);
            if (!v) continue;
            if (!v->is_array()) fail(k, "expected an array of extension names, got " + shortDump(*v));
            for (std::size_t i = 0; i < v->size(); i++)
                if (!(*v)[i].is_string()) fail(std::string(k) + "[" + str(i) + "]", "expected an extension name, got " + shortDump((*v)[i]));
        }
    }
};

// The extensions the importer applies (docs/gltf-mapping.md); others are warned about, and a
// required one that is not among them refuses the file (the glTF spec's rule).
const std::set<std::string>& supportedExtensions() {
    static const std::set<std::string> s = {"KHR_lights_punctual", "KHR_materials_unlit", "KHR_materials_emissive_strength", "KHR_materials_specular"};
    return s;
}

// ---------------------------------------------------------------- the converter

int compSize(int ct) {
    switch (ct) {
        case 5120: case 5121: return 1;
        case 5122: case 5123: return 2;
        case 5125: case 5126: return 4;
    }
    return 0;
}
const char* compName(int ct) {
    switch (ct) {
        case 5120: return "BYTE"; case 5121: return "UNSIGNED_BYTE"; case 5122: return "SHORT";
        case 5123: return "UNSIGNED_SHORT"; case 5125: return "UNSIGNED_INT"; case 5126: return "FLOAT";
    }
    return "?";
}
int numComps(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1; case TINYGLTF_TYPE_VEC2: return 2; case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4; case TINYGLTF_TYPE_MAT2: return 4; case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
    }
    return 0;
}
std::string typeName(int type, int ct) {
    std::string t;
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: t = "SCALAR"; break; case TINYGLTF_TYPE_VEC2: t = "VEC2"; break;
        case TINYGLTF_TYPE_VEC3: t = "VEC3"; break; case TINYGLTF_TYPE_VEC4: t = "VEC4"; break;
        case TINYGLTF_TYPE_MAT2: t = "MAT2"; break; case TINYGLTF_TYPE_MAT3: t = "MAT3"; break;
        case TINYGLTF_TYPE_MAT4: t = "MAT4"; break; default: t = "type " + std::to_string(type);
    }
    return t + " " + compName(ct);
}

double component(const unsigned char* p, int ct, bool normalized) {
    switch (ct) {
        case 5120: { std::int8_t v; std::memcpy(&v, p, 1); return normalized ? std::max(float(v) / 127.0f, -1.0f) : v; }
        case 5121: { std::uint8_t v; std::memcpy(&v, p, 1); return normalized ? float(v) / 255.0f : v; }
        case 5122: { std::int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(float(v) / 32767.0f, -1.0f) : v; }
        case 5123: { std::uint16_t v; std::memcpy(&v, p, 2); return normalized ? float(v) / 65535.0f : v; }
        case 5125: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
        case 5126: { float v; std::memcpy(&v, p, 4); return v; }
    }
    return 0.0;
}

struct Values {  // an accessor decoded (sparse substitution applied)
    std::size_t count = 0;
    int nc = 0;
    std::vector<double> v;  // count * nc
    double at(std::size_t i, int c) const { return v[i * std::size_t(nc) + std::size_t(c)]; }
};

struct Expect {
    std::vector<int> types;       // TINYGLTF_TYPE_*
    std::vector<int> comps;       // component types
    bool finite = true;           // reject NaN / Inf
    bool allowNormalized = true;
};

struct PrimInfo {  // one converted primitive
    std::shared_ptr<const Mesh> mesh;
    Material front;
    RenderState state;
    std::shared_ptr<const Texture> texture;
    bool doubleSidedLit = false;
};

struct Converter {
    const tinygltf::Model& m;
    const json& doc;
    const GltfImportOptions& opt;
    std::vector<std::string> names;          // unique node names
    std::vector<int> parent;                 // -1 = none
    std::map<std::pair<int, int>, PrimInfo> prims;
    std::map<int, std::shared_ptr<const Texture>> textures;
    std::vector<std::pair<std::string, anim::Trs>> rest;
    std::vector<bool> isMatrixNode;
    bool anyDoubleSided = false;
    bool extrasScene = false;                // the file was written by exportGltf
    std::vector<int> cameraNodes, lightNodes;  // in scene traversal order

    Budget& budget;
    std::vector<std::string> warnings;       // in the order found, each once
    std::set<std::string> warned;

    Converter(const tinygltf::Model& model, const json& d, const GltfImportOptions& o, Budget& b) : m(model), doc(d), opt(o), budget(b) {}

    // One warning per key (a feature of the file that is not applied).
    void warn(const std::string& key, const std::string& text) {
        if (warned.insert(key).second) warnings.push_back(text);
    }
    void charge(std::uint64_t bytes, const std::string& what) {
        std::string why;
        if (!budget.charge(bytes, what, why)) throw Fail(why);
    }

    const json* extras(const char* section, std::size_t i) const {  // doc[section][i].extras.lockstep
        if (!opt.useLockstepExtras) return nullptr;
        auto s = doc.find(section);
        if (s == doc.end() || !s->is_array() || i >= s->size()) return nullptr;
        const json& e = (*s)[i];
        if (!e.is_object()) return nullptr;
        auto x = e.find("extras");
        if (x == e.end() || !x->is_object()) return nullptr;
        auto l = x->find("lockstep");
        return l == x->end() || !l->is_object() ? nullptr : &*l;
    }

    // ---- what is not applied: one warning each (docs/gltf-mapping.md lists them)
    void warnUnapplied() {
        for (std::size_t i = 0; i < m.skins.size(); i++)
            warn("skin" + str(i), "skins[" + str(i) + "]" + (m.skins[i].name.empty() ? "" : " ('" + m.skins[i].name + "')") +
                                      " is not applied: skinned meshes are drawn in their bind pose at every time");
        for (std::size_t i = 0; i < m.meshes.size(); i++) {
            const tinygltf::Mesh& gm = m.meshes[i];
            for (std::size_t k = 0; k < gm.primitives.size(); k++)
                if (!gm.primitives[k].targets.empty())
                    warn("targets" + str(i) + "/" + str(k), "meshes[" + str(i) + "].primitives[" + str(k) + "].targets: " + str(gm.primitives[k].targets.size()) +
                                                            " morph targets are not applied (the base shape is drawn)");
            if (!gm.weights.empty()) warn("weights" + str(i), "meshes[" + str(i) + "].weights: default morph target weights are not applied (the base shape is drawn)");
        }
        for (std::size_t i = 0; i < m.nodes.size(); i++)
            if (!m.nodes[i].weights.empty()) warn("nodeweights" + str(i), "nodes[" + str(i) + "].weights: morph target weights are not applied");
        for (std::size_t a = 1; a < m.animations.size(); a++)
            warn("anim" + str(a), "animations[" + str(a) + "]" + (m.animations[a].name.empty() ? "" : " ('" + m.animations[a].name + "')") +
                                      " is not played: Lockstep plays the first animation only");
        std::set<std::string> exts;
        if (const json* used = RawCheck::member(doc, "extensionsUsed"))
            for (const json& e : *used) exts.insert(e.get<std::string>());
        auto scan = [&](const json& o) {
            if (!o.is_object() || !o.contains("extensions") || !o["extensions"].is_object()) return;
            for (auto it = o["extensions"].begin(); it != o["extensions"].end(); ++it) exts.insert(it.key());
        };
        scan(doc);
        for (auto it = doc.begin(); it != doc.end(); ++it)
            if (it->is_array())
                for (const json& e : *it) {
                    scan(e);
                    if (e.is_object() && e.contains("primitives") && e["primitives"].is_array())
                        for (const json& p : e["primitives"]) scan(p);
                }
        for (const std::string& e : exts)
            if (!supportedExtensions().count(e)) warn("ext" + e, "extension " + e + " is not supported: it is ignored");
        for (std::size_t i = 0; i < m.materials.size(); i++) {
            const tinygltf::Material& mt = m.materials[i];
            const std::string mw = "materials[" + str(i) + "]";
            if (mt.normalTexture.index >= 0) warn("normal" + str(i), mw + ".normalTexture is not applied (fixed-function lighting has no normal maps)");
            if (mt.occlusionTexture.index >= 0) warn("occlusion" + str(i), mw + ".occlusionTexture is not applied (fixed-function lighting has no occlusion maps)");
            if (mt.emissiveTexture.index >= 0) warn("emissive" + str(i), mw + ".emissiveTexture is not applied (only emissiveFactor is)");
            if (mt.pbrMetallicRoughness.metallicRoughnessTexture.index >= 0)
                warn("mr" + str(i), mw + ".pbrMetallicRoughness.metallicRoughnessTexture is not applied (only the metallic and roughness factors are)");
        }
    }

    // ---- accessors
    void viewRange(int bvIndex, const std::string& where, const tinygltf::BufferView*& bv, const std::string& field) {
        if (bvIndex < 0 || std::size_t(bvIndex) >= m.bufferViews.size())
            fail(where, field + " " + std::to_string(bvIndex) + " does not exist (" + str(m.bufferViews.size()) + " bufferViews)");
        bv = &m.bufferViews[std::size_t(bvIndex)];
        const std::string bw = "bufferViews[" + std::to_string(bvIndex) + "]";
        if (bv->buffer < 0 || std::size_t(bv->buffer) >= m.buffers.size())
            fail(bw + ".buffer", "buffer " + std::to_string(bv->buffer) + " does not exist (" + str(m.buffers.size()) + " buffers)");
        const std::uint64_t size = m.buffers[std::size_t(bv->buffer)].data.size();
        if (bv->byteOffset > size || bv->byteLength > size - bv->byteOffset)
            fail(bw, "byteOffset " + str(bv->byteOffset) + " + byteLength " + str(bv->byteLength) + " exceeds buffers[" +
                         std::to_string(bv->buffer) + "] (" + str(size) + " bytes)");
    }
    const unsigned char* viewData(const tinygltf::BufferView& bv) const {
        return m.buffers[std::size_t(bv.buffer)].data.data() + bv.byteOffset;
    }

    Values read(int index, const std::string& use, const Expect& ex) {
        if (index < 0 || std::size_t(index) >= m.accessors.size())
            fail(use, "accessor " + std::to_string(index) + " does not exist (" + str(m.accessors.size()) + " accessors)");
        const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
        const std::string where = "accessors[" + std::to_string(index) + "] (" + use + ")";
        const int cs = compSize(a.componentType), nc = numComps(a.type);
        if (cs == 0) fail(where, "componentType " + std::to_string(a.componentType) + " is not a glTF component type");
        if (nc == 0) fail(where, "type is not a glTF accessor type");
        if (std::find(ex.types.begin(), ex.types.end(), a.type) == ex.types.end() ||
            std::find(ex.comps.begin(), ex.comps.end(), a.componentType) == ex.comps.end())
            fail(where, typeName(a.type, a.componentType) + " is not allowed here");
        if (a.normalized && (!ex.allowNormalized || a.componentType == 5126 || a.componentType == 5125))
            fail(where, std::string("normalized ") + compName(a.componentType) + " is not allowed here");
        if (a.count == 0) fail(where + ".count", "is 0 (an accessor needs at least one element)");
        if (a.count > kMaxElements) fail(where + ".count", str(a.count) + " exceeds Lockstep's limit of " + str(kMaxElements) + " elements");
        Values out;
        out.count = a.count;
        out.nc = nc;
        charge(std::uint64_t(a.count) * std::uint64_t(nc) * sizeof(double), where + ": decoding " + str(a.count) + " elements");
        const std::uint64_t elem = std::uint64_t(cs) * std::uint64_t(nc);
        if (a.bufferView >= 0) {
            const tinygltf::BufferView* bv = nullptr;
            viewRange(a.bufferView, where + ".bufferView", bv, "bufferView");
            std::uint64_t stride = elem;
            if (bv->byteStride != 0) {
                stride = bv->byteStride;
                if (stride < elem) fail(where, "byteStride " + str(stride) + " of bufferViews[" + std::to_string(a.bufferView) + "] is smaller than the element size " + str(elem));
                if (stride > 252 || stride % std::uint64_t(cs) != 0) fail(where, "byteStride " + str(stride) + " of bufferViews[" + std::to_string(a.bufferView) + "] is not a multiple of " + std::to_string(cs) + " in 4..252");
            }
            if (a.byteOffset % std::uint64_t(cs) != 0) fail(where + ".byteOffset", str(a.byteOffset) + " is not a multiple of the component size " + std::to_string(cs));
            // byteOffset + (count - 1) * stride + elem <= byteLength, overflow-safe.
            const std::uint64_t len = bv->byteLength;
            const std::uint64_t n1 = a.count - 1;
            bool fits = a.byteOffset <= len && elem <= len - a.byteOffset;
            if (fits) fits = n1 == 0 || (len - a.byteOffset - elem) / stride >= n1;
            if (!fits)
                fail(where, str(a.count) + " elements of " + str(elem) + " bytes (stride " + str(stride) + ") from byteOffset " + str(a.byteOffset) +
                                " run past the end of bufferViews[" + std::to_string(a.bufferView) + "] (" + str(len) + " bytes)");
            out.v.assign(a.count * std::size_t(nc), 0.0);  // after the bounds check: the size is backed by data
            const unsigned char* base = viewData(*bv) + a.byteOffset;
            for (std::size_t i = 0; i < a.count; i++)
                for (int c = 0; c < nc; c++) out.v[i * std::size_t(nc) + std::size_t(c)] = component(base + i * stride + std::size_t(c * cs), a.componentType, a.normalized);
        }
        if (out.v.empty()) out.v.assign(a.count * std::size_t(nc), 0.0);  // no bufferView: zeros (+ sparse)
        if (a.sparse.isSparse) {
            const std::string sw = where + ".sparse";
            if (a.sparse.count <= 0 || std::uint64_t(a.sparse.count) > a.count)
                fail(sw + ".count", std::to_string(a.sparse.count) + " is not in 1.." + str(a.count));
            const std::uint64_t n = std::uint64_t(a.sparse.count);
            const int ict = a.sparse.indices.componentType;
            if (ict != 5121 && ict != 5123 && ict != 5125) fail(sw + ".indices.componentType", std::to_string(ict) + " is not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
            const tinygltf::BufferView *ibv = nullptr, *vbv = nullptr;
            viewRange(a.sparse.indices.bufferView, sw + ".indices.bufferView", ibv, "bufferView");
            viewRange(a.sparse.values.bufferView, sw + ".values.bufferView", vbv, "bufferView");
            const std::uint64_t ioff = std::uint64_t(std::max(0, a.sparse.indices.byteOffset)), voff = std::uint64_t(std::max(0, a.sparse.values.byteOffset));
            if (ioff > ibv->byteLength || (ibv->byteLength - ioff) / std::uint64_t(compSize(ict)) < n)
                fail(sw + ".indices", str(n) + " indices from byteOffset " + str(ioff) + " run past the end of bufferViews[" + std::to_string(a.sparse.indices.bufferView) + "]");
            if (voff > vbv->byteLength || (vbv->byteLength - voff) / elem < n)
                fail(sw + ".values", str(n) + " values from byteOffset " + str(voff) + " run past the end of bufferViews[" + std::to_string(a.sparse.values.bufferView) + "]");
            const unsigned char* ip = viewData(*ibv) + ioff;
            const unsigned char* vp = viewData(*vbv) + voff;
            std::uint64_t prev = 0;
            for (std::uint64_t k = 0; k < n; k++) {
                const std::uint64_t idx = std::uint64_t(component(ip + k * std::uint64_t(compSize(ict)), ict, false));
                if (idx >= a.count) fail(sw + ".indices", "index " + str(idx) + " at element " + str(k) + " is out of range (" + str(a.count) + " elements)");
                if (k > 0 && idx <= prev) fail(sw + ".indices", "indices are not strictly increasing at element " + str(k));
                prev = idx;
                for (int c = 0; c < nc; c++) out.v[idx * std::size_t(nc) + std::size_t(c)] = component(vp + k * elem + std::uint64_t(c * cs), a.componentType, a.normalized);
            }
        }
        if (ex.finite)
            for (std::size_t i = 0; i < out.v.size(); i++)
                if (!std::isfinite(out.v[i])) fail(where, "element " + str(i / std::size_t(nc)) + " component " + str(i % std::size_t(nc)) + " is " + (std::isnan(out.v[i]) ? "NaN" : "infinite"));
        return out;
    }

    // ---- nodes
    void checkNodes() {
        const std::size_t n = m.nodes.size();
        parent.assign(n, -1);
        for (std::size_t i = 0; i < n; i++) {
            const auto& ch = m.nodes[i].children;
            for (std::size_t k = 0; k < ch.size(); k++) {
                const std::string where = "nodes[" + str(i) + "].children[" + str(k) + "]";
                if (ch[k] < 0 || std::size_t(ch[k]) >= n) fail(where, "node " + std::to_string(ch[k]) + " does not exist (" + str(n) + " nodes)");
                if (std::size_t(ch[k]) == i) fail(where, "node " + str(i) + " is its own child (a cycle)");
            }
        }
        // Cycles: iterative depth-first search over the child graph.
        std::vector<int> state(n, 0);  // 0 new, 1 on the stack, 2 done
        for (std::size_t s = 0; s < n; s++) {
            if (state[s]) continue;
            std::vector<std::pair<int, std::size_t>> stack{{int(s), 0}};
            state[s] = 1;
            while (!stack.empty()) {
                auto& [v, k] = stack.back();
                const auto& ch = m.nodes[std::size_t(v)].children;
                if (k == ch.size()) { state[std::size_t(v)] = 2; stack.pop_back(); continue; }
                const int c = ch[k++];
                if (state[std::size_t(c)] == 1) {
                    std::string cyc;
                    bool on = false;
                    for (auto& fr : stack) {
                        if (fr.first == c) on = true;
                        if (on) cyc += "nodes[" + std::to_string(fr.first) + "] -> ";
                    }
                    fail("nodes[" + std::to_string(v) + "].children", "cycle " + cyc + "nodes[" + std::to_string(c) + "]");
                }
                if (state[std::size_t(c)] == 0) { state[std::size_t(c)] = 1; stack.push_back({c, 0}); }
            }
        }
        for (std::size_t i = 0; i < n; i++)
            for (int c : m.nodes[i].children) {
                if (parent[std::size_t(c)] >= 0)
                    fail("nodes[" + str(i) + "].children", "node " + std::to_string(c) + " already has the parent nodes[" + std::to_string(parent[std::size_t(c)]) + "] (nodes must form trees)");
                parent[std::size_t(c)] = int(i);
            }
        // Depth (parent chains are acyclic now).
        for (std::size_t i = 0; i < n; i++) {
            int d = 1;
            for (int p = parent[i]; p >= 0; p = parent[std::size_t(p)]) d++;
            if (d > opt.maxNodeDepth) fail("nodes[" + str(i) + "]", "the node hierarchy is " + std::to_string(d) + " levels deep here; the limit is " + std::to_string(opt.maxNodeDepth));
        }
        isMatrixNode.assign(n, false);
        for (std::size_t i = 0; i < n; i++) {
            const tinygltf::Node& nd = m.nodes[i];
            const std::string w = "nodes[" + str(i) + "]";
            auto finite = [&](const std::vector<double>& v, std::size_t size, const char* field) {
                if (!v.empty() && v.size() != size) fail(w + "." + field, "has " + str(v.size()) + " elements, not " + str(size));
                for (std::size_t k = 0; k < v.size(); k++)
                    if (!std::isfinite(v[k])) fail(w + "." + field, "element " + str(k) + " is " + (std::isnan(v[k]) ? "NaN" : "infinite"));
            };
            finite(nd.matrix, 16, "matrix");
            finite(nd.translation, 3, "translation");
            finite(nd.rotation, 4, "rotation");
            finite(nd.scale, 3, "scale");
            if (nd.rotation.size() == 4) {
                const double l = std::sqrt(nd.rotation[0] * nd.rotation[0] + nd.rotation[1] * nd.rotation[1] + nd.rotation[2] * nd.rotation[2] + nd.rotation[3] * nd.rotation[3]);
                if (!(l > 1e-6)) fail(w + ".rotation", "is a zero quaternion");
            }
            isMatrixNode[i] = nd.matrix.size() == 16;
            if (nd.mesh >= 0 && std::size_t(nd.mesh) >= m.meshes.size()) fail(w + ".mesh", "mesh " + std::to_string(nd.mesh) + " does not exist (" + str(m.meshes.size()) + " meshes)");
            if (nd.mesh < -1) fail(w + ".mesh", "is negative");
            if (nd.camera >= 0 && std::size_t(nd.camera) >= m.cameras.size()) fail(w + ".camera", "camera " + std::to_string(nd.camera) + " does not exist (" + str(m.cameras.size()) + " cameras)");
        }
    }

    void makeNames(const std::string& rootName) {
        std::set<std::string> used{rootName};
        names.resize(m.nodes.size());
        for (std::size_t i = 0; i < m.nodes.size(); i++) {
            std::string nm = m.nodes[i].name.empty() ? "node" + str(i) : m.nodes[i].name;
            if (used.count(nm)) nm += "#" + str(i);
            while (used.count(nm)) nm += "'";
            used.insert(nm);
            names[i] = nm;
        }
    }

    anim::Trs trsOf(const tinygltf::Node& nd) const {
        anim::Trs t;
        if (nd.translation.size() == 3) t.t = glm::vec3(float(nd.translation[0]), float(nd.translation[1]), float(nd.translation[2]));
        if (nd.rotation.size() == 4) t.r = glm::normalize(glm::quat(float(nd.rotation[3]), float(nd.rotation[0]), float(nd.rotation[1]), float(nd.rotation[2])));
        if (nd.scale.size() == 3) t.s = glm::vec3(float(nd.scale[0]), float(nd.scale[1]), float(nd.scale[2]));
        return t;
    }
    glm::dmat4 localMatrix(const tinygltf::Node& nd) const {
        if (nd.matrix.size() == 16) return glm::make_mat4(nd.matrix.data());
        glm::dmat4 r(1.0);
        if (nd.translation.size() == 3) r = glm::translate(r, glm::dvec3(nd.translation[0], nd.translation[1], nd.translation[2]));
        if (nd.rotation.size() == 4) r = r * glm::mat4_cast(glm::normalize(glm::dquat(nd.rotation[3], nd.rotation[0], nd.rotation[1], nd.rotation[2])));
        if (nd.scale.size() == 3) r = glm::scale(r, glm::dvec3(nd.scale[0], nd.scale[1], nd.scale[2]));
        return r;
    }

    // ---- textures and materials
    std::shared_ptr<const Texture> texture(int index, const std::string& where) {
        if (index < 0 || std::size_t(index) >= m.textures.size()) fail(where, "texture " + std::to_string(index) + " does not exist (" + str(m.textures.size()) + " textures)");
        auto it = textures.find(index);
        if (it != textures.end()) return it->second;
        const tinygltf::Texture& t = m.textures[std::size_t(index)];
        const std::string tw = "textures[" + std::to_string(index) + "]";
        if (t.source < 0 || std::size_t(t.source) >= m.images.size()) fail(tw + ".source", "image " + std::to_string(t.source) + " does not exist (" + str(m.images.size()) + " images)");
        const tinygltf::Image& im = m.images[std::size_t(t.source)];
        const std::string iw = "images[" + std::to_string(t.source) + "]";
        if (im.image.empty() || im.component != 4 || im.bits != 8 || std::size_t(im.width) * std::size_t(im.height) * 4 != im.image.size())
            fail(iw, "has no decoded RGBA8 pixels (missing or undecodable image data)");
        charge(im.image.size(), tw + ": the texture's copy of " + iw);
        Texture tex;
        tex.name = im.name.empty() ? (im.uri.rfind("data:", 0) == 0 ? iw : im.uri) : im.name;
        tex.width = im.width;
        tex.height = im.height;
        tex.rgba = im.image;  // row 0 = the image's top row = glTF's v = 0 = GL's t = 0
        if (t.sampler >= 0) {
            if (std::size_t(t.sampler) >= m.samplers.size()) fail(tw + ".sampler", "sampler " + std::to_string(t.sampler) + " does not exist");
            const tinygltf::Sampler& s = m.samplers[std::size_t(t.sampler)];
            const std::string sw = "samplers[" + std::to_string(t.sampler) + "]";
            auto filter = [&](int f, const char* field, bool min) {
                switch (f) {
                    case -1: return Texture::Filter::Linear;
                    case 9728: return Texture::Filter::Nearest;
                    case 9729: return Texture::Filter::Linear;
                    case 9984: case 9986:
                        if (!min) break;
                        warn("mip" + sw, sw + "." + field + " " + std::to_string(f) + ": mipmaps are not used (filtered as NEAREST)");
                        return Texture::Filter::Nearest;
                    case 9985: case 9987:
                        if (!min) break;
                        warn("mip" + sw, sw + "." + field + " " + std::to_string(f) + ": mipmaps are not used (filtered as LINEAR)");
                        return Texture::Filter::Linear;
                }
                fail(sw + "." + field, std::to_string(f) + " is not a glTF filter");
            };
            auto wrap = [&](int w, const char* field) {
                switch (w) {
                    case 10497: return Texture::Wrap::Repeat;
                    case 33071: return Texture::Wrap::ClampToEdge;
                    case 33648: return Texture::Wrap::MirroredRepeat;
                }
                fail(sw + "." + field, std::to_string(w) + " is not a glTF wrap mode");
            };
            tex.minFilter = filter(s.minFilter, "minFilter", true);
            tex.magFilter = filter(s.magFilter, "magFilter", false);
            tex.wrapS = wrap(s.wrapS, "wrapS");
            tex.wrapT = wrap(s.wrapT, "wrapT");
        }
        auto done = finishTexture(std::move(tex));
        textures[index] = done;
        return done;
    }

    struct MatInfo {
        Material front;
        glm::vec4 base{1.0f};
        bool doubleSided = false, blend = false, mask = false, unlit = false;
        float cutoff = 0.5f;
        int textureIndex = -1, texCoord = 0;
    };
    MatInfo material(int index, const std::string& where) {
        MatInfo r;
        double metallic = 1.0, roughness = 1.0;
        glm::dvec3 emissive(0.0);
        const json* lx = nullptr;
        const json* ext = nullptr;
        if (index >= 0) {
            if (std::size_t(index) >= m.materials.size()) fail(where, "material " + std::to_string(index) + " does not exist (" + str(m.materials.size()) + " materials)");
            const tinygltf::Material& mt = m.materials[std::size_t(index)];
            const std::string mw = "materials[" + std::to_string(index) + "]";
            const auto& bc = mt.pbrMetallicRoughness.baseColorFactor;
            if (bc.size() != 4) fail(mw + ".pbrMetallicRoughness.baseColorFactor", "needs 4 numbers");
            for (double v : bc) if (!std::isfinite(v)) fail(mw + ".pbrMetallicRoughness.baseColorFactor", "is not finite");
            r.base = glm::vec4(float(bc[0]), float(bc[1]), float(bc[2]), float(bc[3]));
            metallic = std::clamp(mt.pbrMetallicRoughness.metallicFactor, 0.0, 1.0);
            roughness = std::clamp(mt.pbrMetallicRoughness.roughnessFactor, 0.0, 1.0);
            if (mt.emissiveFactor.size() == 3) emissive = {mt.emissiveFactor[0], mt.emissiveFactor[1], mt.emissiveFactor[2]};
            if (!std::isfinite(metallic) || !std::isfinite(roughness) || !std::isfinite(emissive.x + emissive.y + emissive.z)) fail(mw, "has a non-finite factor");
            r.doubleSided = mt.doubleSided;
            if (mt.alphaMode == "BLEND") r.blend = true;
            else if (mt.alphaMode == "MASK") { r.mask = true; r.cutoff = float(mt.alphaCutoff); }
            else if (mt.alphaMode != "OPAQUE" && !mt.alphaMode.empty()) fail(mw + ".alphaMode", "'" + mt.alphaMode + "' is not OPAQUE, MASK or BLEND");
            r.textureIndex = mt.pbrMetallicRoughness.baseColorTexture.index;
            r.texCoord = mt.pbrMetallicRoughness.baseColorTexture.texCoord;
            if (r.texCoord < 0 || r.texCoord > 7) fail(mw + ".pbrMetallicRoughness.baseColorTexture.texCoord", "is not 0..7");
            const json& jm = doc["materials"][std::size_t(index)];
            if (jm.contains("extensions") && jm["extensions"].is_object()) ext = &jm["extensions"];
            lx = extras("materials", std::size_t(index));
        }
        Material& f = r.front;
        f.diffuse = glm::vec4(glm::vec3(r.base), r.blend || r.mask ? r.base.a : 1.0f);
        f.ambient = f.diffuse;  // ambient = diffuse x 1.0, like GL_AMBIENT_AND_DIFFUSE
        if (ext && ext->contains("KHR_materials_emissive_strength")) {
            const json& es = (*ext)["KHR_materials_emissive_strength"];
            if (es.contains("emissiveStrength") && es["emissiveStrength"].is_number()) emissive *= es["emissiveStrength"].get<double>();
        }
        f.emission = glm::vec4(glm::vec3(emissive), 1.0f);
        // Metallic/roughness heuristic (docs/gltf-mapping.md): F0 = mix(0.04, base, metallic),
        // specular = F0 * (1 - roughness), shininess = 2 / roughness^4 - 2 clamped to 0..128.
        const double rr = std::max(roughness, 0.05);
        f.shininess = float(std::clamp(2.0 / (rr * rr * rr * rr) - 2.0, 0.0, 128.0));
        const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), glm::vec3(r.base), float(metallic));
        f.specular = glm::vec4(f0 * float(1.0 - roughness), 1.0f);
        if (ext && ext->contains("KHR_materials_specular")) {
            const json& sp = (*ext)["KHR_materials_specular"];
            glm::vec3 col(1.0f);
            float factor = 1.0f;
            if (sp.contains("specularColorFactor")) col = lsjson::vec3Of(sp["specularColorFactor"]);
            if (sp.contains("specularFactor")) factor = float(lsjson::num(sp["specularFactor"]));
            f.specular = glm::vec4(col * factor, 1.0f);
        }
        if (ext && ext->contains("KHR_materials_unlit")) r.unlit = true;
        if (lx) {
            try {
                f = lsjson::materialOf(*lx);
            } catch (const std::exception& e) {
                fail("materials[" + std::to_string(index) + "].extras.lockstep", e.what());
            }
        }
        return r;
    }

    // ---- meshes
    static glm::vec3 faceNormal(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c) {
        const glm::vec3 n = glm::cross(glm::vec3(b) - glm::vec3(a), glm::vec3(c) - glm::vec3(a));
        const float l = glm::length(n);
        return l > 0.0f ? n / l : glm::vec3(0, 0, 0);
    }

    static void flatNormals(Mesh& mesh) {
        const std::size_t n = mesh.vertexCount();
        auto idx = [&](std::size_t i) { return mesh.indices.empty() ? i : std::size_t(mesh.indices[i]); };
        if (mesh.mode == Prim::Triangles) {  // de-index: each corner gets its triangle's normal
            Mesh out;
            out.name = mesh.name;
            out.mode = Prim::Triangles;
            for (std::size_t i = 0; i < n; i++) {
                const std::size_t v = idx(i);
                out.positions.push_back(mesh.positions[v]);
                if (!mesh.colors.empty()) out.colors.push_back(mesh.colors[v]);
                if (!mesh.texcoords.empty()) out.texcoords.push_back(mesh.texcoords[v]);
            }
            out.normals.assign(n, glm::vec3(0, 0, 1));
            for (std::size_t t = 0; t + 2 < n; t += 3) {
                glm::vec3 fn = faceNormal(out.positions[t], out.positions[t + 1], out.positions[t + 2]);
                if (fn == glm::vec3(0)) fn = {0, 0, 1};
                out.normals[t] = out.normals[t + 1] = out.normals[t + 2] = fn;
            }
            mesh = std::move(out);
            return;
        }
        // Strips and fans keep their vertices: the normal of a vertex is the normalised sum of the
        // face normals of the triangles that use it (exactly flat for planar strips and fans).
        std::vector<glm::vec3> sum(mesh.positions.size(), glm::vec3(0));
        for (std::size_t t = 0; t + 2 < n; t++) {
            std::size_t a, b, c;
            if (mesh.mode == Prim::TriangleStrip) {
                a = idx(t); b = idx(t + 1); c = idx(t + 2);
                if (t % 2) std::swap(a, b);
            } else {
                a = idx(0); b = idx(t + 1); c = idx(t + 2);
            }
            const glm::vec3 fn = faceNormal(mesh.positions[a], mesh.positions[b], mesh.positions[c]);
            sum[a] += fn; sum[b] += fn; sum[c] += fn;
        }
        mesh.normals.resize(sum.size());
        for (std::size_t i = 0; i < sum.size(); i++) {
            const float l = glm::length(sum[i]);
            mesh.normals[i] = l > 0.0f ? sum[i] / l : glm::vec3(0, 0, 1);
        }
    }

    const PrimInfo& primitive(int meshIndex, int primIndex) {
        auto key = std::make_pair(meshIndex, primIndex);
        auto it = prims.find(key);
        if (it != prims.end()) return it->second;
        const tinygltf::Mesh& gm = m.meshes[std::size_t(meshIndex)];
        const tinygltf::Primitive& p = gm.primitives[std::size_t(primIndex)];
        const std::string pw = "meshes[" + std::to_string(meshIndex) + "].primitives[" + std::to_string(primIndex) + "]";
        const json* lx = nullptr;
        if (opt.useLockstepExtras) {
            const json& jp = doc["meshes"][std::size_t(meshIndex)]["primitives"][std::size_t(primIndex)];
            if (jp.is_object() && jp.contains("extras") && jp["extras"].is_object() && jp["extras"].contains("lockstep") && jp["extras"]["lockstep"].is_object())
                lx = &jp["extras"]["lockstep"];
        }
        Mesh mesh;
        mesh.name = gm.primitives.size() > 1 ? gm.name + "/" + std::to_string(primIndex) : gm.name;
        const int mode = p.mode < 0 ? 4 : p.mode;
        if (mode > 6) fail(pw + ".mode", std::to_string(mode) + " is not a glTF primitive mode (0..6)");
        mesh.mode = Prim(mode);
        auto pos = p.attributes.find("POSITION");
        if (pos == p.attributes.end()) fail(pw + ".attributes", "has no POSITION");
        const std::vector<int> floatish{5126, 5120, 5121, 5122, 5123};
        const Values P = read(pos->second, pw + ".attributes.POSITION", {{TINYGLTF_TYPE_VEC3}, floatish});
        const std::size_t nv = P.count;
        charge(std::uint64_t(nv) * sizeof(glm::vec4), pw + ": " + str(nv) + " positions");
        mesh.positions.resize(nv);
        for (std::size_t i = 0; i < nv; i++) mesh.positions[i] = glm::vec4(float(P.at(i, 0)), float(P.at(i, 1)), float(P.at(i, 2)), 1.0f);
        auto sameCount = [&](const Values& v, const std::string& attr) {
            if (v.count != nv) fail(pw + ".attributes." + attr, "has " + str(v.count) + " elements, POSITION has " + str(nv));
        };
        if (auto a = p.attributes.find("NORMAL"); a != p.attributes.end()) {
            const Values N = read(a->second, pw + ".attributes.NORMAL", {{TINYGLTF_TYPE_VEC3}, {5126, 5120, 5122}});
            sameCount(N, "NORMAL");
            for (std::size_t i = 0; i < nv; i++) mesh.normals.push_back({float(N.at(i, 0)), float(N.at(i, 1)), float(N.at(i, 2))});
        }
        if (auto a = p.attributes.find("COLOR_0"); a != p.attributes.end()) {
            const Values C = read(a->second, pw + ".attributes.COLOR_0", {{TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, {5126, 5121, 5123}});
            if (m.accessors[std::size_t(a->second)].componentType != 5126 && !m.accessors[std::size_t(a->second)].normalized)
                fail("accessors[" + std::to_string(a->second) + "] (" + pw + ".attributes.COLOR_0)", "integer colours must be normalized");
            sameCount(C, "COLOR_0");
            for (std::size_t i = 0; i < nv; i++) mesh.colors.push_back({float(C.at(i, 0)), float(C.at(i, 1)), float(C.at(i, 2)), C.nc == 4 ? float(C.at(i, 3)) : 1.0f});
        }
        const MatInfo mat = material(p.material, pw + ".material");
        const int texSet = mat.textureIndex >= 0 ? mat.texCoord : 0;
        for (const auto& [attr, acc] : p.attributes)
            if (attr != "POSITION" && attr != "NORMAL" && attr != "COLOR_0" && attr != "TEXCOORD_" + std::to_string(texSet))
                warn("attr" + attr, pw + ".attributes." + attr + " is not applied (fixed-function GL draws with POSITION, NORMAL, COLOR_0 and one TEXCOORD)");
        bool haveUv = false;
        if (auto a = p.attributes.find("TEXCOORD_" + std::to_string(texSet)); a != p.attributes.end()) {
            const Values T = read(a->second, pw + ".attributes.TEXCOORD_" + std::to_string(texSet), {{TINYGLTF_TYPE_VEC2}, floatish});
            sameCount(T, "TEXCOORD_" + std::to_string(texSet));
            for (std::size_t i = 0; i < nv; i++) mesh.texcoords.push_back({float(T.at(i, 0)), float(T.at(i, 1))});
            haveUv = true;
        }
        auto readIndices = [&](int acc, const std::string& use) {
            const Values I = read(acc, use, {{TINYGLTF_TYPE_SCALAR}, {5121, 5123, 5125}, true, false});
            charge(std::uint64_t(I.count) * 4, use + ": " + str(I.count) + " indices");
            std::vector<std::uint32_t> out(I.count);
            for (std::size_t i = 0; i < I.count; i++) {
                const double v = I.v[i];
                if (v >= double(nv)) fail("accessors[" + std::to_string(acc) + "] (" + use + ")", "index " + str(std::uint64_t(v)) + " at element " + str(i) + " is out of range (" + str(nv) + " vertices)");
                out[i] = std::uint32_t(v);
            }
            return out;
        };
        bool fromExtras = false;
        if (lx) {
            try {
                const json& x = *lx;
                mesh.mode = lsjson::enumOf<Prim>(x.at("mode"), int(Prim::Polygon) + 1);
                if (x.contains("name")) mesh.name = x["name"].get<std::string>();
                if (x.contains("indices")) mesh.indices = readIndices(x["indices"].get<int>(), pw + ".extras.lockstep.indices");
                else if (!lsjson::boolOf(x.at("converted")) && p.indices >= 0) mesh.indices = readIndices(p.indices, pw + ".indices");
                if (x.contains("positions4")) {
                    const Values P4 = read(x["positions4"].get<int>(), pw + ".extras.lockstep.positions4", {{TINYGLTF_TYPE_VEC4}, {5126}, false});
                    sameCount(P4, "extras.lockstep.positions4");
                    for (std::size_t i = 0; i < nv; i++) mesh.positions[i] = glm::vec4(float(P4.at(i, 0)), float(P4.at(i, 1)), float(P4.at(i, 2)), float(P4.at(i, 3)));
                }
                fromExtras = true;
            } catch (const Fail&) {
                throw;
            } catch (const std::exception& e) {
                fail(pw + ".extras.lockstep", e.what());
            }
        } else if (p.indices >= 0) {
            mesh.indices = readIndices(p.indices, pw + ".indices");
        }
        PrimInfo info;
        info.front = mat.front;
        RenderState& st = info.state;
        const bool triangles = mesh.mode == Prim::Triangles || mesh.mode == Prim::TriangleStrip || mesh.mode == Prim::TriangleFan;
        if (!fromExtras) {
            if (mesh.normals.empty() && triangles && opt.computeFlatNormals) {
                charge(std::uint64_t(mesh.vertexCount()) * (sizeof(glm::vec4) * 2 + sizeof(glm::vec3) + sizeof(glm::vec2)), pw + ": flat normals for " + str(mesh.vertexCount()) + " corners");
                flatNormals(mesh);
            }
            st.cull = mat.doubleSided ? CullMode::None : CullMode::Back;
            if (mat.blend) { st.blend = true; st.depthMask = false; }
            if (mat.mask) { st.alphaTest = true; st.alphaFunc = CompareFunc::GreaterEqual; st.alphaRef = mat.cutoff; }
            if (!mesh.colors.empty() || mat.unlit || mesh.normals.empty()) {
                st.lighting = false;  // vertex colours, KHR_materials_unlit, points/lines without normals
                st.color = glm::vec4(glm::vec3(mat.base), mat.front.diffuse.a);
            }
            if (mesh.normals.empty() == false) st.normalize = true;  // node scales (Duck: 0.01) must not dim the lighting
            info.doubleSidedLit = mat.doubleSided && st.lighting && triangles;
        }
        if (mat.textureIndex >= 0 && (haveUv || fromExtras)) info.texture = texture(mat.textureIndex, "materials[" + std::to_string(p.material) + "].pbrMetallicRoughness.baseColorTexture.index");
        info.mesh = finish(std::move(mesh));
        return prims.emplace(key, std::move(info)).first->second;
    }

    // ---- the tree
    void build(int index, int level, const glm::dmat4& parentWorld, Node& out) {
        const tinygltf::Node& nd = m.nodes[std::size_t(index)];
        const std::string w = "nodes[" + std::to_string(index) + "]";
        if (level > kGlChainLimit)
            fail(w, "the node chain is " + std::to_string(level) + " levels deep here; the GL backend draws at most " + std::to_string(kGlChainLimit) + " (its modelview stack holds 32 matrices)");
        const json* lx = extras("nodes", std::size_t(index));
        out.name = lx ? nd.name : names[std::size_t(index)];
        const glm::dmat4 world = parentWorld * localMatrix(nd);
        if (nd.matrix.size() == 16) {
            if (glm::dmat4(1.0) != glm::make_mat4(nd.matrix.data())) {
                std::array<double, 16> a;
                std::copy(nd.matrix.begin(), nd.matrix.end(), a.begin());
                out.ops.push_back(Op::multMatrix(a));
            }
        } else {
            out.ops = anim::trsOps(trsOf(nd));
            rest.push_back({out.name, trsOf(nd)});
        }
        if (nd.camera >= 0) cameraNodes.push_back(index);
        if (const json& jn = doc["nodes"][std::size_t(index)]; jn.contains("extensions") && jn["extensions"].is_object() && jn["extensions"].contains("KHR_lights_punctual"))
            lightNodes.push_back(index);
        bool lockstepMesh = false;
        if (lx) {
            try {
                const json& x = *lx;
                out.ops = lsjson::opsOf(x.at("ops"));
                out.state = lsjson::stateOf(x.at("state"));
                out.submission = lsjson::enumOf<Submission>(x.at("submission"), 5);
                out.texEnv = lsjson::enumOf<TexEnv>(x.at("texEnv"), 3);
                out.front = lsjson::materialOf(x.at("front"));
                out.separateBack = lsjson::boolOf(x.at("separateBack"));
                out.back = lsjson::materialOf(x.at("back"));
                if (x.contains("animOps")) {
                    const json& samples = x["animOps"];
                    if (!samples.is_array() || samples.size() != sampleTimes.size()) throw std::runtime_error("animOps: needs one op list per scene sample time");
                    auto ops = std::make_shared<std::vector<Ops>>();
                    for (const json& s : samples) ops->push_back(lsjson::opsOf(s));
                    auto times = std::make_shared<const std::vector<double>>(sampleTimes);
                    const double dur = sampledDuration;
                    out.animate = [ops, times, dur](const EvalContext& c) {
                        double t = c.time;
                        if (dur > 0.0 && t > dur) t = std::fmod(t, dur);
                        std::size_t k = std::size_t(std::upper_bound(times->begin(), times->end(), t) - times->begin());
                        return (*ops)[k == 0 ? 0 : k - 1];
                    };
                }
                if (x.contains("emptyMesh")) {
                    Mesh e;
                    e.name = x["emptyMesh"].at("name").get<std::string>();
                    e.mode = lsjson::enumOf<Prim>(x["emptyMesh"].at("mode"), int(Prim::Polygon) + 1);
                    out.mesh = finish(std::move(e));
                }
                lockstepMesh = true;
            } catch (const Fail&) {
                throw;
            } catch (const std::exception& e) {
                fail(w + ".extras.lockstep", e.what());
            }
        }
        const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
        if (nd.mesh >= 0) {
            const tinygltf::Mesh& gm = m.meshes[std::size_t(nd.mesh)];
            if (gm.primitives.empty()) fail("meshes[" + std::to_string(nd.mesh) + "].primitives", "is empty (a mesh needs at least one primitive)");
            auto apply = [&](Node& n, const PrimInfo& pi) {
                n.mesh = pi.mesh;
                n.texture = pi.texture;
                if (lockstepMesh) return;
                n.front = n.back = pi.front;
                n.state = pi.state;
                if (mirrored) n.state.frontFace = FrontFace::CW;  // glTF: negative determinant flips the winding
                anyDoubleSided = anyDoubleSided || pi.doubleSidedLit;
            };
            if (gm.primitives.size() == 1) {
                apply(out, primitive(nd.mesh, 0));
            } else {
                if (level + 1 > kGlChainLimit) fail(w, "the primitives of its mesh would be drawn " + std::to_string(level + 1) + " levels deep; the GL backend draws at most " + std::to_string(kGlChainLimit));
                for (std::size_t k = 0; k < gm.primitives.size(); k++) {
                    Node c;
                    c.name = out.name + "/primitive" + str(k);
                    apply(c, primitive(nd.mesh, int(k)));
                    out.add(std::move(c));
                }
            }
        }
        for (int c : nd.children) {
            Node child;
            build(c, level + 1, world, child);
            out.add(std::move(child));
        }
    }

    std::vector<double> sampleTimes;
    double sampledDuration = 0.0;

    // ---- animations
    anim::Clip clip(std::size_t ai) {
        const tinygltf::Animation& a = m.animations[ai];
        const std::string aw = "animations[" + str(ai) + "]";
        anim::Clip c;
        c.name = a.name.empty() ? aw : a.name;
        if (a.channels.empty()) fail(aw + ".channels", "is empty");
        for (std::size_t k = 0; k < a.channels.size(); k++) {
            const tinygltf::AnimationChannel& ch = a.channels[k];
            const std::string cw = aw + ".channels[" + str(k) + "]";
            if (ch.sampler < 0 || std::size_t(ch.sampler) >= a.samplers.size()) fail(cw + ".sampler", "sampler " + std::to_string(ch.sampler) + " does not exist (" + str(a.samplers.size()) + " samplers)");
            if (ch.target_node < 0) continue;  // no node: ignored, as glTF allows
            if (std::size_t(ch.target_node) >= m.nodes.size()) fail(cw + ".target.node", "node " + std::to_string(ch.target_node) + " does not exist (" + str(m.nodes.size()) + " nodes)");
            anim::Channel out;
            if (ch.target_path == "translation") out.path = anim::Path::Translation;
            else if (ch.target_path == "rotation") out.path = anim::Path::Rotation;
            else if (ch.target_path == "scale") out.path = anim::Path::Scale;
            else if (ch.target_path == "weights") {  // morph targets are not supported
                warn("animweights" + str(ai) + "/" + str(k), cw + ": the morph target weights it animates are not applied");
                continue;
            }
            else fail(cw + ".target.path", "'" + ch.target_path + "' is not translation, rotation, scale or weights");
            if (isMatrixNode[std::size_t(ch.target_node)]) fail(cw + ".target.node", "nodes[" + std::to_string(ch.target_node) + "] has a matrix; glTF only animates TRS nodes");
            const tinygltf::AnimationSampler& s = a.samplers[std::size_t(ch.sampler)];
            const std::string sw = aw + ".samplers[" + std::to_string(ch.sampler) + "]";
            if (s.interpolation == "LINEAR" || s.interpolation.empty()) out.interp = anim::Interp::Linear;
            else if (s.interpolation == "STEP") out.interp = anim::Interp::Step;
            else if (s.interpolation == "CUBICSPLINE") out.interp = anim::Interp::CubicSpline;
            else fail(sw + ".interpolation", "'" + s.interpolation + "' is not LINEAR, STEP or CUBICSPLINE");
            const Values in = read(s.input, sw + ".input", {{TINYGLTF_TYPE_SCALAR}, {5126}, true, false});
            for (std::size_t i = 0; i < in.count; i++) {
                if (i > 0 && !(in.v[i] > in.v[i - 1]))
                    fail(sw + ".input (accessors[" + std::to_string(s.input) + "])", "time[" + str(i) + "] = " + std::to_string(in.v[i]) + " is not greater than time[" + str(i - 1) + "] = " + std::to_string(in.v[i - 1]));
                out.times.push_back(float(in.v[i]));
            }
            const bool rot = out.path == anim::Path::Rotation;
            const Values ov = read(s.output, sw + ".output", rot ? Expect{{TINYGLTF_TYPE_VEC4}, {5126, 5120, 5121, 5122, 5123}} : Expect{{TINYGLTF_TYPE_VEC3}, {5126}});
            if (rot && m.accessors[std::size_t(s.output)].componentType != 5126 && !m.accessors[std::size_t(s.output)].normalized)
                fail("accessors[" + std::to_string(s.output) + "] (" + sw + ".output)", "integer rotations must be normalized");
            const std::size_t per = out.interp == anim::Interp::CubicSpline ? 3 : 1;
            if (ov.count != in.count * per)
                fail(sw, "output has " + str(ov.count) + " values for " + str(in.count) + " input times (needs " + str(in.count * per) + ")");
            for (std::size_t i = 0; i < ov.count; i++)
                out.values.push_back(glm::vec4(float(ov.at(i, 0)), float(ov.at(i, 1)), float(ov.at(i, 2)), ov.nc == 4 ? float(ov.at(i, 3)) : 0.0f));
            out.node = names[std::size_t(ch.target_node)];
            c.channels.push_back(std::move(out));
        }
        return c;
    }
};

// World-space bounds of every draw at t = 0.
bool sceneBounds(const Scene& s, glm::dvec3& lo, glm::dvec3& hi) {
    const Frame f = evaluate(s, 0.0, {}, 1, 1);
    bool any = false;
    lo = glm::dvec3(std::numeric_limits<double>::max());
    hi = -lo;
    for (const Draw& d : f.draws) {
        Ops ops;
        for (const NodeXform& l : d.chain) ops.insert(ops.end(), l.ops.begin(), l.ops.end());
        const Mat4 mtx = matrixOf(ops);
        for (const glm::vec4& p : d.mesh->positions) {
            const glm::vec4 q = transformPoint(mtx, p);
            if (q.w == 0.0f) continue;
            const glm::dvec3 v = glm::dvec3(q) / double(q.w);
            if (!std::isfinite(v.x + v.y + v.z)) continue;
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
            any = true;
        }
    }
    return any;
}

Status convert(const std::string& path, const tinygltf::Model& model, const json& doc, const GltfImportOptions& opt, Budget& budget, Scene& out,
               std::vector<std::string>& warnings) {
    Converter cv(model, doc, opt, budget);
    Scene s;
    s.name = fs::path(path).stem().string();
    s.description = "glTF file " + s.name + ": " + str(model.nodes.size()) + " nodes, " + str(model.meshes.size()) + " meshes, " +
                    str(model.animations.size()) + " animations";
    s.clearColor = {0.18f, 0.2f, 0.23f, 1.0f};
    cv.checkNodes();
    cv.makeNames(s.name);
    s.root.name = s.name;

    int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (model.defaultScene >= 0 && std::size_t(model.defaultScene) >= model.scenes.size())
        fail("scene", "scene " + std::to_string(model.defaultScene) + " does not exist (" + str(model.scenes.size()) + " scenes)");
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        roots = model.scenes[std::size_t(sceneIndex)].nodes;
    } else {
        for (std::size_t i = 0; i < model.nodes.size(); i++) if (cv.parent[i] < 0) roots.push_back(int(i));
    }
    const std::string sw = "scenes[" + std::to_string(sceneIndex) + "].nodes";
    std::set<int> seen;
    for (std::size_t k = 0; k < roots.size(); k++) {
        const int r = roots[k];
        if (r < 0 || std::size_t(r) >= model.nodes.size()) fail(sw + "[" + str(k) + "]", "node " + std::to_string(r) + " does not exist (" + str(model.nodes.size()) + " nodes)");
        if (cv.parent[std::size_t(r)] >= 0) fail(sw + "[" + str(k) + "]", "node " + std::to_string(r) + " is a child of nodes[" + std::to_string(cv.parent[std::size_t(r)]) + "], not a root");
        if (!seen.insert(r).second) fail(sw + "[" + str(k) + "]", "node " + std::to_string(r) + " is listed twice");
    }

    // Files written by exportGltf: scene-level values and the sampled animation.
    const json* sx = nullptr;
    if (opt.useLockstepExtras && !model.scenes.empty()) sx = cv.extras("scenes", std::size_t(sceneIndex));
    int rootNode = -1;
    if (sx) {
        try {
            const json& x = *sx;
            s.name = x.at("name").get<std::string>();
            s.description = x.at("description").get<std::string>();
            s.duration = lsjson::num(x.at("duration"));
            s.camera = lsjson::cameraOf(x.at("camera"));
            s.lightModel.ambient = lsjson::vec4Of(x.at("lightModel").at("ambient"));
            s.lightModel.localViewer = lsjson::boolOf(x.at("lightModel").at("localViewer"));
            s.lightModel.twoSide = lsjson::boolOf(x.at("lightModel").at("twoSide"));
            s.clearColor = lsjson::vec4Of(x.at("clearColor"));
            for (const json& l : x.at("lights")) s.lights.push_back(lsjson::lightOf(l));
            if (s.lights.size() > 8) throw std::runtime_error("more than 8 lights");
            for (const json& c : x.at("controls")) s.controls.push_back(lsjson::controlOf(c));
            for (const json& t : x.at("sampleTimes")) cv.sampleTimes.push_back(lsjson::num(t));
            if (cv.sampleTimes.empty() || !std::is_sorted(cv.sampleTimes.begin(), cv.sampleTimes.end())) throw std::runtime_error("sampleTimes: must be a non-empty increasing list");
            cv.sampledDuration = cv.sampleTimes.back();
            rootNode = x.at("root").get<int>();
            if (std::find(roots.begin(), roots.end(), rootNode) == roots.end()) throw std::runtime_error("root: not a node of the scene");
        } catch (const Fail&) {
            throw;
        } catch (const std::exception& e) {
            fail("scenes[" + std::to_string(sceneIndex) + "].extras.lockstep", e.what());
        }
        cv.extrasScene = true;
    }

    if (rootNode >= 0) {
        cv.build(rootNode, 1, glm::dmat4(1.0), s.root);
    } else {
        for (int r : roots) {
            Node n;
            cv.build(r, 2, glm::dmat4(1.0), n);
            s.root.add(std::move(n));
        }
    }

    // Animations: all are validated; the first is bound (Scene has one timeline).
    std::vector<anim::Clip> clips;
    for (std::size_t a = 0; a < model.animations.size(); a++) clips.push_back(cv.clip(a));
    if (!cv.extrasScene) {
        s.duration = 1.0;
        if (!clips.empty()) {
            anim::bindClip(s, clips[0], cv.rest, true);
            if (clips[0].duration() > 0.0) s.duration = clips[0].duration();
        }
    }
    cv.warnUnapplied();
    if (cv.extrasScene) { out = std::move(s); warnings = cv.warnings; return {}; }

    s.lightModel.twoSide = cv.anyDoubleSided;
    glm::dvec3 lo, hi;
    if (!sceneBounds(s, lo, hi)) { lo = glm::dvec3(-1); hi = glm::dvec3(1); }
    const glm::dvec3 centre = (lo + hi) * 0.5;
    const double radius = std::max(glm::length(hi - lo) * 0.5, 1e-3);

    // Camera: the first camera node of the scene, else one that frames the bounds.
    auto worldOf = [&](int node) {
        Mat4 w(1.0f);
        worldTransform(s, cv.names[std::size_t(node)], 0.0, {}, w);
        return glm::dmat4(w);
    };
    if (!cv.cameraNodes.empty()) {
        const int cn = cv.cameraNodes.front();
        for (std::size_t k = 1; k < cv.cameraNodes.size(); k++)
            cv.warn("cam" + str(k), "nodes[" + std::to_string(cv.cameraNodes[k]) + "].camera is not used: the first camera of the scene (nodes[" + std::to_string(cn) + "]) is");
        const tinygltf::Camera& cam = model.cameras[std::size_t(model.nodes[std::size_t(cn)].camera)];
        const std::string cw = "cameras[" + std::to_string(model.nodes[std::size_t(cn)].camera) + "]";
        const glm::dmat4 w = worldOf(cn);
        const glm::dvec3 eye(w[3]);
        glm::dvec3 fwd = -glm::dvec3(w[2]), up = glm::dvec3(w[1]);
        if (!(glm::length(fwd) > 0) || !(glm::length(up) > 0)) fail("nodes[" + std::to_string(cn) + "]", "the camera's world transform is degenerate");
        fwd = glm::normalize(fwd);
        up = glm::normalize(up);
        s.camera.eye = eye;
        s.camera.center = eye + fwd;
        s.camera.up = up;
        const double dist = glm::length(centre - eye);
        if (cam.type == "perspective") {
            const auto& p = cam.perspective;
            if (!(p.yfov > 0 && p.yfov < kPi)) fail(cw + ".perspective.yfov", std::to_string(p.yfov) + " is not in (0, pi)");
            if (!(p.znear > 0) || !std::isfinite(p.znear)) fail(cw + ".perspective.znear", "must be positive");
            if (p.zfar != 0 && !(p.zfar > p.znear && std::isfinite(p.zfar))) fail(cw + ".perspective.zfar", "must be greater than znear");
            s.camera.fovy = p.yfov * 180.0 / kPi;
            s.camera.zNear = p.znear;
            s.camera.zFar = p.zfar > 0 ? p.zfar : std::max((dist + radius) * 2.0, p.znear * 1000.0);
        } else if (cam.type == "orthographic") {
            // Approximated: a perspective camera at the node whose view at the bounds' centre spans ymag.
            cv.warn("ortho", cw + ": orthographic camera approximated by a perspective camera that spans ymag at the model's centre");
            const auto& o = cam.orthographic;
            if (!(o.ymag != 0 && std::isfinite(o.ymag))) fail(cw + ".orthographic.ymag", "must be non-zero");
            const double d = std::max(glm::dot(centre - eye, fwd), radius);
            s.camera.fovy = std::clamp(2.0 * std::atan(std::abs(o.ymag) / d) * 180.0 / kPi, 1.0, 170.0);
            s.camera.zNear = std::max(o.znear, d * 1e-3);
            s.camera.zFar = std::max(o.zfar, s.camera.zNear * 2.0);
        } else {
            fail(cw + ".type", "'" + cam.type + "' is not perspective or orthographic");
        }
    } else {
        s.camera.fovy = 35.0;
        const double dist = radius / std::sin(s.camera.fovy * 0.5 * kPi / 180.0) * 1.1;
        const glm::dvec3 dir = glm::normalize(glm::dvec3(0.25, 0.3, 1.0));
        s.camera.eye = centre + dir * dist;
        s.camera.center = centre;
        s.camera.up = {0, 1, 0};
        s.camera.zNear = std::max(dist - radius * 1.5, dist * 0.01);
        s.camera.zFar = dist + radius * 1.5;
    }

    // KHR_lights_punctual, else one key light from the viewer's upper left.
    const json* lightDefs = nullptr;
    if (doc.contains("extensions") && doc["extensions"].is_object() && doc["extensions"].contains("KHR_lights_punctual")) {
        const json& e = doc["extensions"]["KHR_lights_punctual"];
        if (e.is_object() && e.contains("lights") && e["lights"].is_array()) lightDefs = &e["lights"];
    }
    for (int ln : cv.lightNodes) {
        const std::string nw = "nodes[" + std::to_string(ln) + "].extensions.KHR_lights_punctual";
        const json& ref = doc["nodes"][std::size_t(ln)]["extensions"]["KHR_lights_punctual"];
        if (!ref.is_object() || !ref.contains("light") || !ref["light"].is_number_integer()) fail(nw, "needs an integer 'light'");
        const int li = ref["light"].get<int>();
        if (!lightDefs || li < 0 || std::size_t(li) >= lightDefs->size()) fail(nw + ".light", "light " + std::to_string(li) + " does not exist");
        if (s.lights.size() == 8) {  // GL has 8 lights
            cv.warn("light" + std::to_string(ln), nw + ": GL has 8 lights; this light (nodes[" + std::to_string(ln) + "]) is not applied");
            continue;
        }
        const json& L = (*lightDefs)[std::size_t(li)];
        const std::string lw = "extensions.KHR_lights_punctual.lights[" + std::to_string(li) + "]";
        try {
            glm::vec3 colour(1.0f);
            if (L.contains("color")) colour = lsjson::vec3Of(L["color"]);
            const double intensity = L.contains("intensity") ? lsjson::num(L["intensity"]) : 1.0;
            const std::string type = L.at("type").get<std::string>();
            const glm::dmat4 w = worldOf(ln);
            Light l;
            l.enabled = true;
            l.diffuse = l.specular = glm::vec4(colour * float(intensity), 1.0f);  // intensity scale 1 (docs)
            const glm::dvec3 fwd = glm::normalize(-glm::dvec3(w[2])), pos(w[3]);
            if (type == "directional") {
                l.position = glm::vec4(glm::vec3(-fwd), 0.0f);
            } else if (type == "point" || type == "spot") {
                l.position = glm::vec4(glm::vec3(pos), 1.0f);
                l.quadraticAttenuation = 1.0f;  // inverse square, as glTF; constant 0 would divide by 0 at the light
                l.constantAttenuation = 0.0f;
                if (type == "spot") {
                    double outer = kPi / 4;
                    if (L.contains("spot") && L["spot"].contains("outerConeAngle")) outer = lsjson::num(L["spot"]["outerConeAngle"]);
                    l.spotDirection = glm::vec3(fwd);
                    l.spotCutoff = float(std::clamp(outer * 180.0 / kPi, 0.0, 90.0));
                }
            } else {
                throw std::runtime_error("type '" + type + "' is not directional, point or spot");
            }
            s.lights.push_back(l);
        } catch (const Fail&) {
            throw;
        } catch (const std::exception& e) {
            fail(lw, e.what());
        }
    }
    if (s.lights.empty()) {
        Light key = gl0();
        key.position = {-0.35f, 0.55f, 1.0f, 0.0f};
        key.diffuse = {0.9f, 0.9f, 0.9f, 1.0f};
        key.specular = {0.6f, 0.6f, 0.6f, 1.0f};
        key.modelview = {Op::identity()};  // eye space: a key light that moves with the camera
        s.lights.push_back(key);
    }
    warnings = cv.warnings;
    out = std::move(s);
    return {};
}

}  // namespace

Status importGltf(const std::string& path, Scene& out, const GltfImportOptions& opt) {
    try {
        std::vector<unsigned char> bytes;
        LOCKSTEP_TRY(readInputFile(path, opt.limits.fileBytes, bytes));
        Sandbox sb;
        sb.maxBytes = opt.limits.fileBytes;
        std::error_code ec;
        sb.base = fs::weakly_canonical(fs::absolute(fs::path(path)).parent_path(), ec);
        if (ec) return Status::error(path + ": cannot resolve its folder (" + ec.message() + ")");
        std::string ext = fs::path(path).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
        auto firstBytes = [&] {
            std::string h;
            char b[8];
            for (std::size_t i = 0; i < std::min<std::size_t>(bytes.size(), 4); i++) { std::snprintf(b, sizeof b, "%s%02X", i ? " " : "", bytes[i]); h += b; }
            const bool png = bytes.size() >= 4 && std::memcmp(bytes.data(), "\x89PNG", 4) == 0;
            const bool jpeg = bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
            return (h.empty() ? std::string("the file is empty") : "the file starts with " + h) + (png ? ": a PNG image" : jpeg ? ": a JPEG image" : bytes.size() && bytes[0] == '{' ? ": JSON, a .gltf file" : "");
        };
        if (ext == ".glb" && !glb) return Status::error(path + ": GLB header: magic is not 'glTF' (" + firstBytes() + ")");
        std::size_t jsonBegin = 0, jsonEnd = bytes.size();
        if (glb) {
            const auto [b, e] = glbJson(bytes);
            jsonBegin = b;
            jsonEnd = e;
        } else {
            std::size_t i = 0;
            if (bytes.size() >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF) i = 3;  // UTF-8 byte order mark
            while (i < bytes.size() && std::isspace(bytes[i])) i++;
            if (i == bytes.size() || bytes[i] != '{')
                return Status::error(path + ": JSON: not valid JSON: a glTF file is a JSON object starting with '{' (" + firstBytes() + ")");
        }
        const char* jtext = reinterpret_cast<const char*>(bytes.data()) + jsonBegin;
        const std::string jwhere = glb ? "GLB JSON chunk" : "JSON";
        if (std::size_t at = 0; !jsonDepthWithin(jtext, jsonEnd - jsonBegin, opt.limits.jsonDepth, at))
            return Status::error(path + ": " + jwhere + ": nesting deeper than the json-depth limit of " + str(opt.limits.jsonDepth) + " at byte " + str(at + jsonBegin) +
                                 " (raise it with --limit json-depth=N)");
        json doc;
        try {
            doc = json::parse(jtext, jtext + (jsonEnd - jsonBegin));
        } catch (const json::exception& e) {  // parse errors and number overflow (1e999)
            return Status::error(path + ": " + jwhere + ": not valid JSON (" + e.what() + ")");
        }
        if (!doc.is_object()) return Status::error(path + ": " + jwhere + ": the top level is not an object");
        RawCheck{doc, opt.limits}.run();
        checkUris(doc, sb);
        if (const json* req = RawCheck::member(doc, "extensionsRequired"))
            for (std::size_t i = 0; i < req->size(); i++)
                if (!supportedExtensions().count((*req)[i].get<std::string>()))
                    fail("extensionsRequired[" + str(i) + "]", "'" + (*req)[i].get<std::string>() + "' is required by the file but not supported by Lockstep");

        Budget budget(opt.limits.memoryBytes);
        ImageContext ictx{&opt.limits, &budget};
        tinygltf::TinyGLTF loader;
        tinygltf::FsCallbacks cb{sbFileExists, sbExpand, sbRead, sbWrite, &sb};
        loader.SetFsCallbacks(cb);
        loader.SetImageLoader(decodeImage, &ictx);
        tinygltf::Model model;
        std::string err, warn;
        const std::string baseDir = sb.base.string();
        const bool ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), baseDir)
                            : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()), unsigned(bytes.size()), baseDir);
        if (!ok) {
            while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
            for (char& c : err) if (c == '\n') c = ';';
            return Status::error(path + ": glTF parser (tinygltf): " + (err.empty() ? std::string("failed without a message") : err));
        }
        bytes = {};  // the file's bytes are no longer needed
        Scene s;
        std::vector<std::string> warnings;
        Status st = convert(path, model, doc, opt, budget, s, warnings);
        if (!st.ok()) return st;
        if (opt.warnings)
            for (const std::string& w : warnings) opt.warnings->push_back(path + ": " + w);
        out = std::move(s);
        return {};
    } catch (const Fail& e) {
        return Status::error(path + ": " + e.what());
    } catch (const std::bad_alloc&) {
        return Status::error(path + ": out of memory while loading (a size in the file is too large)");
    } catch (const std::exception& e) {
        return Status::error(path + ": " + e.what());
    }
}

Status importGltf(const std::string& path, Scene& out) { return importGltf(path, out, GltfImportOptions{}); }

}  // namespace lockstep::core::io
