// core/io/import_3ds.cpp — 3D Studio (.3ds) files through assimp (Debian libassimp-dev 5.2.5).
//
// The mapping from the file to a core::Scene (materials, shininess, transparency, textures, the
// keyframer's hierarchy and animation, cameras, axes) is written down in docs/3ds-mapping.md; keep
// the two in step. Safety: the model is read into memory first (size-limited) and assimp only sees
// it through FolderIOSystem, which opens nothing outside the model's folder; a bounds-checked chunk
// scan runs before assimp (it also recovers the camera target track assimp drops); everything that
// assimp returns is validated again before it becomes a Scene.
#include "core/io/load.h"

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/animation.h"

namespace lockstep::core::io {

namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxFileBytes = 64u << 20;   // model and each texture
constexpr int kMaxTextureSide = 8192;
constexpr int kMaxDepth = 31;                         // the GL backend pushes one matrix per level (stack of 32)
constexpr std::size_t kMaxNodes = 100000;
constexpr double kDefaultFps = 30.0;                  // 3DS keyframer frames when assimp reports no rate
constexpr float kMaxCoord = 1e30f;                    // |coordinate| limit: beyond it framing overflows
const char* const kVirtualName = "model.3ds";         // what assimp is told the model is called

std::string hex4(unsigned v) { char b[8]; std::snprintf(b, sizeof b, "0x%04X", v & 0xFFFFu); return b; }

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

// Reads a regular file of at most kMaxFileBytes. `what` names it in errors.
Status readLimited(const fs::path& p, const std::string& what, std::vector<std::uint8_t>& out) {
    std::error_code ec;
    const fs::file_status st = fs::status(p, ec);
    if (ec || !fs::exists(st)) return Status::error(what + ": file not found");
    if (!fs::is_regular_file(st)) return Status::error(what + ": not a regular file");
    const std::uintmax_t size = fs::file_size(p, ec);
    if (ec) return Status::error(what + ": cannot read its size (" + ec.message() + ")");
    if (size > kMaxFileBytes)
        return Status::error(what + ": " + std::to_string(size) + " bytes, more than the " + std::to_string(kMaxFileBytes >> 20) + " MiB limit");
    std::ifstream in(p, std::ios::binary);
    if (!in) return Status::error(what + ": cannot open");
    out.resize(std::size_t(size));
    if (size && !in.read(reinterpret_cast<char*>(out.data()), std::streamsize(size)))
        return Status::error(what + ": read error");
    // The file may have changed size between stat and read: take what was read, never more than the limit.
    out.resize(std::size_t(in.gcount() > 0 ? in.gcount() : 0));
    return {};
}

// A canonical folder and a path: is the path's canonical form directly inside the folder?
bool insideFolder(const fs::path& folder, const fs::path& p) {
    std::error_code ec;
    const fs::path c = fs::canonical(p, ec);
    return !ec && c.parent_path() == folder;
}

// ------------------------------------------------------------------------------------------------
// The only file access assimp gets: the model itself (from memory) and plain file names in its folder.
class FolderIOSystem : public Assimp::IOSystem {
public:
    FolderIOSystem(fs::path folder, const std::vector<std::uint8_t>& model) : folder_(std::move(folder)), model_(model) {}

    bool Exists(const char* file) const override { return file && (isModel(file) || resolve(file).has_value()); }
    char getOsSeparator() const override { return '/'; }

    Assimp::IOStream* Open(const char* file, const char* mode) override {
        if (!file || !mode || std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+')) return nullptr;
        if (isModel(file)) return new Assimp::MemoryIOStream(model_.data(), model_.size(), false);
        const auto p = resolve(file);
        if (!p) return nullptr;
        std::vector<std::uint8_t> bytes;
        if (!readLimited(*p, p->string(), bytes)) return nullptr;
        auto* copy = new std::uint8_t[bytes.size() ? bytes.size() : 1];
        if (!bytes.empty()) std::memcpy(copy, bytes.data(), bytes.size());
        return new Assimp::MemoryIOStream(copy, bytes.size(), true);
    }
    void Close(Assimp::IOStream* s) override { delete s; }

private:
    static bool isModel(const char* f) {
        const std::string s(f);
        return s == kVirtualName || s == std::string("./") + kVirtualName;
    }
    // A plain name (no separators, not "." or ".."), a regular file whose canonical path is in the folder.
    std::optional<fs::path> resolve(const char* f) const {
        const std::string s(f);
        if (s.empty() || s == "." || s == ".." || s.find_first_of("/\\:") != std::string::npos) return std::nullopt;
        const fs::path p = folder_ / s;
        std::error_code ec;
        if (!fs::is_regular_file(p, ec) || !insideFolder(folder_, p)) return std::nullopt;
        return p;
    }
    fs::path folder_;
    const std::vector<std::uint8_t>& model_;
};

// ------------------------------------------------------------------------------------------------
// Bounds-checked chunk scan (before assimp). It checks that keyframe tracks fit in their chunks,
// records the first structural problem (for error messages) and collects what assimp 5.2.5 does
// not keep: the camera chunk's target and lens, the target node's position track and FOV keys.

struct Key3 { double frame; glm::vec3 v; };
struct Key1 { double frame; float v; };

struct CameraChunk {
    std::string name;
    glm::vec3 position{0}, target{0};
    float roll = 0, lens = 0;
};
struct KfNode {                  // a keyframer camera or target node (3DS world coordinates, z up)
    std::string name;
    int id = -1;                 // 0xB030, if the file gives one
    int parent = -1;
    std::vector<Key3> position;
    std::vector<Key1> roll, fov;
};
struct Scan {
    std::vector<CameraChunk> cameras;       // file order
    std::vector<KfNode> cameraNodes, targetNodes;
    std::string firstProblem;               // "" if none
    std::vector<std::string> warnings;      // chunks and key parameters that are not applied
};

// Chunks whose content the import does not apply (docs/3ds-mapping.md): one warning per id.
const char* unappliedChunk(unsigned id) {
    switch (id) {
        case 0x4600: return "light";
        case 0x4610: return "spotlight";
        case 0x2100: return "ambient light";
        case 0x1200: return "background colour";
        case 0x1100: return "background bitmap";
        case 0x1300: return "background gradient";
        case 0x2200: return "fog";
        case 0x2300: return "distance cue";
        case 0x2302: return "layered fog";
        case 0x4010: return "object hidden flag";
        case 0x4012: return "object shadow flag";
        case 0xB005: return "keyframer light node";
        case 0xB006: return "keyframer light target node";
        case 0xB007: return "keyframer spotlight node";
        case 0xB025: return "keyframer colour track";
        case 0xB026: return "keyframer morph track";
        case 0xB027: return "keyframer hotspot track";
        case 0xB028: return "keyframer falloff track";
        case 0xB029: return "keyframer hide track";
        case 0xA204: return "specular map";
        case 0xA210: return "opacity map";
        case 0xA220: return "reflection map";
        case 0xA230: return "bump map";
        case 0xA33A: return "second texture map";
        case 0xA33C: return "shininess map";
        case 0xA33D: return "self-illumination map";
        case 0xA084: return "self-illumination";   // warned about only when not 0 %
    }
    return nullptr;
}

class ChunkScanner {
public:
    ChunkScanner(const std::vector<std::uint8_t>& d, Scan& out) : d_(d), out_(out) {}

    Status run(const std::string& file) {
        file_ = file;
        if (d_.size() < 6) return Status::error(file + ": " + std::to_string(d_.size()) + " bytes, too short for a 3DS file (a chunk header is 6 bytes)");
        if (u16(0) != 0x4D4D)
            return Status::error(file + ": not a 3DS file (offset 0: chunk id " + hex4(u16(0)) + ", expected the main chunk 0x4D4D)");
        if (u32(2) > d_.size())
            return Status::error(file + ": truncated: the main chunk (0x4D4D) claims " + std::to_string(u32(2)) + " bytes, the file has " + std::to_string(d_.size()));
        walk(0, d_.size(), 0, 0);
        if (error_.ok()) checkKeyframerHierarchy();
        for (const auto& [id, first] : unapplied_)
            out_.warnings.push_back(std::string("chunk ") + hex4(id) + " (" + unappliedChunk(id) + ") is not applied (" + std::to_string(first.second) +
                                    (first.second == 1 ? " chunk, at offset " : " chunks, the first at offset ") + std::to_string(first.first) + ")");
        return error_;
    }

private:
    std::uint16_t u16(std::size_t o) const { return std::uint16_t(d_[o] | (d_[o + 1] << 8)); }
    std::uint32_t u32(std::size_t o) const { return std::uint32_t(d_[o]) | (std::uint32_t(d_[o + 1]) << 8) | (std::uint32_t(d_[o + 2]) << 16) | (std::uint32_t(d_[o + 3]) << 24); }
    float f32(std::size_t o) const { std::uint32_t u = u32(o); float f; std::memcpy(&f, &u, 4); return f; }
    void problem(const std::string& s) { if (out_.firstProblem.empty()) out_.firstProblem = s; }
    void refuse(const std::string& s) { if (error_.ok()) error_ = Status::error(file_ + ": " + s); }
    // A leaf chunk whose content has a fixed size: its length field must say exactly that.
    bool leaf(unsigned id, const char* what, std::size_t b, std::size_t e, std::uint64_t need, std::size_t at, bool atLeast = false) {
        if (atLeast ? e - b >= need : e - b == need) return true;
        refuse("chunk " + hex4(id) + " (" + what + ") at offset " + std::to_string(at) + " has " + std::to_string(e - b) + " bytes of content, but its " + what +
               " needs " + (atLeast ? "at least " : "") + std::to_string(need) + " (wrong chunk length)");
        return false;
    }

    // Keyframer nodes: ids (0xB030, else file order) and parents must form a forest.
    struct Kf { int id; int parent; std::string name; std::size_t at; unsigned chunk; };
    void checkKeyframerHierarchy() {
        std::map<int, std::size_t> byId;
        for (std::size_t i = 0; i < kf_.size(); i++) byId.emplace(kf_[i].id, i);
        for (std::size_t i = 0; i < kf_.size() && error_.ok(); i++) {
            std::vector<std::size_t> path{i};
            std::set<std::size_t> seen{i};
            for (std::size_t cur = i; kf_[cur].parent >= 0;) {
                auto it = byId.find(kf_[cur].parent);
                if (it == byId.end()) break;  // a parent that is not there: assimp attaches the node to the root
                cur = it->second;
                path.push_back(cur);
                if (!seen.insert(cur).second) {
                    std::string cyc;
                    for (std::size_t k : path) cyc += (cyc.empty() ? "" : " -> ") + std::string("'") + kf_[k].name + "' (id " + std::to_string(kf_[k].id) + ")";
                    refuse("keyframer node '" + kf_[i].name + "' (chunk " + hex4(kf_[i].chunk) + " at offset " + std::to_string(kf_[i].at) +
                           "): its parents form a cycle: " + cyc);
                    return;
                }
            }
        }
    }

    // The chunks in [begin, end) at nesting `depth`, children of chunk id `parent`.
    void walk(std::size_t begin, std::size_t end, int depth, unsigned parent) {
        if (depth > 32) { problem("chunks nested more than 32 deep at offset " + std::to_string(begin)); return; }
        std::size_t o = begin;
        while (o + 6 <= end && error_.ok()) {
            const unsigned id = u16(o);
            const std::uint32_t len = u32(o + 2);
            if (len < 6 || len > end - o) {
                // A length field that does not fit its parent: refused here (assimp would throw, and its
                // 3DS loader leaks what it had built on that path).
                refuse("chunk " + hex4(id) + " at offset " + std::to_string(o) + " claims " + std::to_string(len) +
                       " bytes, but " + (len < 6 ? std::string("a chunk header alone is 6") : std::to_string(end - o) + " remain in its parent") +
                       " (wrong chunk length)");
                return;
            }
            chunk(id, o + 6, o + len, depth, parent, o);
            o += len;
        }
        if (error_.ok() && o < end && o + 6 > end) problem(std::to_string(end - o) + " stray bytes at offset " + std::to_string(o) + " in chunk " + hex4(parent));
    }

    std::string cstring(std::size_t& o, std::size_t end) const {
        std::string s;
        while (o < end && d_[o] != 0 && s.size() < 256) s.push_back(char(d_[o++]));
        if (o < end) o++;  // the NUL
        return s;
    }

    void chunk(unsigned id, std::size_t b, std::size_t e, int depth, unsigned parent, std::size_t at) {
        if (unappliedChunk(id) && id != 0xA084) {
            auto [it, inserted] = unapplied_.emplace(id, std::pair<std::size_t, std::size_t>{at, 0});
            it->second.second++;
        }
        switch (id) {
            case 0x4100: {                             // triangle mesh: vertices, faces, ... (indices checked at its end)
                vertices_ = -1;
                faces_.clear();
                walk(b, e, depth + 1, id);
                if (error_.ok() && !faces_.empty()) {
                    if (vertices_ < 0) { refuse("mesh '" + objectName_ + "' (chunk 0x4100 at offset " + std::to_string(at) + ") has faces but no vertex list"); break; }
                    for (const auto& [face, index, where] : faces_)
                        if (index >= unsigned(vertices_)) {
                            refuse("mesh '" + objectName_ + "', face " + std::to_string(face) + " (face list at offset " + std::to_string(where) + "): vertex index " +
                                   std::to_string(index) + " is past the vertex list (" + std::to_string(vertices_) + " vertices)");
                            break;
                        }
                }
                break;
            }
            case 0xA084:                               // self-illumination percentage: not applied unless 0
                percent_ = 0;
                walk(b, e, depth + 1, id);
                if (percent_ != 0) unapplied_.emplace(id, std::pair<std::size_t, std::size_t>{at, 0}).first->second.second++;
                break;
            case 0xAFFF:                               // material: colours, percentages and maps are sub-chunks
            case 0xA010: case 0xA020: case 0xA030: case 0xA040: case 0xA041: case 0xA050: case 0xA052: case 0xA053:
            case 0xA200: case 0xA204: case 0xA210: case 0xA220: case 0xA230: case 0xA33A: case 0xA33C: case 0xA33D:
            case 0x2100:                               // ambient light: a colour sub-chunk
                walk(b, e, depth + 1, id);
                break;
            case 0x4600:                               // light: position, then sub-chunks (colour, spot)
                if (leaf(id, "light", b, e, 12, at, true)) walk(b + 12, e, depth + 1, id);
                break;
            case 0x4110: {                             // vertex list: count, then x y z floats
                if (!leaf(id, "vertex list", b, e, 2, at, true)) break;
                const unsigned n = u16(b);
                if (!leaf(id, "vertex list", b, e, 2 + 12ull * n, at)) break;
                vertices_ = int(n);
                break;
            }
            case 0x4120: {                             // face list: count, then a b c flags (u16), then sub-chunks
                if (!leaf(id, "face list", b, e, 2, at, true)) break;
                const unsigned n = u16(b);
                if (!leaf(id, "face list", b, e, 2 + 8ull * n, at, true)) break;
                for (unsigned f = 0; f < n && faces_.size() < 2000000; f++)
                    for (int k = 0; k < 3; k++) faces_.push_back({f, u16(b + 2 + 8ull * f + 2ull * unsigned(k)), at});
                facesInMesh_ = n;
                walk(b + 2 + 8ull * n, e, depth + 1, id);
                break;
            }
            case 0x4140: {                             // texture coordinates: count, then u v floats
                if (!leaf(id, "texture coordinate list", b, e, 2, at, true)) break;
                leaf(id, "texture coordinate list", b, e, 2 + 8ull * u16(b), at);
                break;
            }
            case 0x4150: leaf(id, "smoothing group list", b, e, 4ull * facesInMesh_, at); break;
            case 0x4160: leaf(id, "local axes matrix", b, e, 48, at); break;
            case 0x0010: case 0x0013: leaf(id, "float colour", b, e, 12, at); break;
            case 0x0011: case 0x0012: leaf(id, "24-bit colour", b, e, 3, at); break;
            case 0x0030: if (leaf(id, "integer percentage", b, e, 2, at)) percent_ = u16(b); break;
            case 0x0031: if (leaf(id, "float percentage", b, e, 4, at)) percent_ = f32(b); break;
            case 0xB030: leaf(id, "keyframer node id", b, e, 2, at); if (e - b == 2) node_.id = int(u16(b)); break;
            case 0xB013: leaf(id, "keyframer pivot", b, e, 12, at); break;
            case 0xB008: leaf(id, "keyframer frame range", b, e, 8, at); break;
            case 0x4D4D: case 0x3D3D: case 0xB000:   // main, editor, keyframer
                walk(b, e, depth + 1, id);
                break;
            case 0x4000: {                             // named object: name, then its chunks
                std::size_t o = b;
                objectName_ = cstring(o, e);
                walk(o, e, depth + 1, id);
                break;
            }
            case 0x4700:                               // camera: position, target, roll, lens
                if (!leaf(id, "camera", b, e, 32, at, true)) break;
                if (parent == 0x4000 && e - b >= 32) {
                    CameraChunk c;
                    c.name = objectName_;
                    c.position = {f32(b), f32(b + 4), f32(b + 8)};
                    c.target = {f32(b + 12), f32(b + 16), f32(b + 20)};
                    c.roll = f32(b + 24);
                    c.lens = f32(b + 28);
                    out_.cameras.push_back(c);
                }
                break;
            case 0xB002: case 0xB003: case 0xB004: case 0xB005: case 0xB006: case 0xB007: case 0xB001: {
                node_ = KfNode{};
                node_.id = -1;
                walk(b, e, depth + 1, id);
                if (id == 0xB003) out_.cameraNodes.push_back(node_);
                if (id == 0xB004) out_.targetNodes.push_back(node_);
                if (kf_.size() >= maxNodes_) { refuse("more than " + std::to_string(maxNodes_) + " keyframer nodes: the nodes limit (raise it with --limit nodes=N)"); break; }
                kf_.push_back({node_.id >= 0 ? node_.id : int(kf_.size()), node_.parent, node_.name, at, id});
                break;
            }
            case 0xB010: {                             // node header: name, flags1, flags2, parent
                std::size_t o = b;
                node_.name = cstring(o, e);
                if (o + 6 <= e) node_.parent = u16(o + 4) == 0xFFFF ? -1 : int(u16(o + 4));
                break;
            }
            case 0xB020: case 0xB021: case 0xB022: case 0xB023: case 0xB024: case 0xB025:
            case 0xB026: case 0xB027: case 0xB028: case 0xB029:
                track(id, b, e, at, parent);
                break;
            default:
                break;
        }
    }

    // Track header: flags (2), unknown (8), key count (4); key: frame (4), spline flags (2), one
    // float per set flag bit 0..4, then the value (3 floats, 1 float, or 4 for rotation).
    void track(unsigned id, std::size_t b, std::size_t e, std::size_t at, unsigned parent) {
        if (e - b < 14) { problem("track chunk " + hex4(id) + " at offset " + std::to_string(at) + " has no room for its 14-byte header"); return; }
        const std::uint32_t keys = u32(b + 10);
        const unsigned floats = id == 0xB021 ? 4 : (id == 0xB020 || id == 0xB022 ? 3 : (id == 0xB023 || id == 0xB024 ? 1 : 0));
        const std::uint64_t minKey = 6 + 4ull * floats;
        if (std::uint64_t(keys) * minKey > e - b - 14) {
            error_ = Status::error(file_ + ": chunk " + hex4(id) + " at offset " + std::to_string(at) + " says " + std::to_string(keys) +
                                   " keys, which cannot fit in its " + std::to_string(e - b - 14) + " bytes of keys");
            return;
        }
        if (id > 0xB024) return;  // colour, morph, hotspot, falloff, hide: not applied (warned about)
        const bool read = (parent == 0xB003 || parent == 0xB004) && (id == 0xB020 || id == 0xB023 || id == 0xB024);  // camera and target tracks
        std::size_t o = b + 14;
        for (std::uint32_t k = 0; k < keys; k++) {
            if (o + 6 > e) { problem("track chunk " + hex4(id) + " at offset " + std::to_string(at) + " ends inside key " + std::to_string(k)); return; }
            const double frame = double(u32(o));
            const unsigned flags = u16(o + 4);
            o += 6;
            for (int bit = 0; bit < 5; bit++) if (flags & (1u << bit)) o += 4;
            if ((flags & 0x1F) && splineWarned_.insert(node_.name + "/" + std::to_string(id)).second)
                out_.warnings.push_back("keyframer track " + hex4(id) + " of node '" + node_.name + "' (offset " + std::to_string(at) + "): spline parameters (tension, continuity, bias, ease) are not applied: keys are interpolated linearly");
            if (o + 4ull * floats > e) { problem("track chunk " + hex4(id) + " at offset " + std::to_string(at) + " ends inside key " + std::to_string(k)); return; }
            if (!read) { o += 4ull * floats; continue; }
            if (id == 0xB020) node_.position.push_back({frame, {f32(o), f32(o + 4), f32(o + 8)}});
            else if (id == 0xB023) node_.fov.push_back({frame, f32(o)});
            else node_.roll.push_back({frame, f32(o)});
            o += 4ull * floats;
        }
    }

    const std::vector<std::uint8_t>& d_;
    Scan& out_;
    std::string file_, objectName_;
    KfNode node_;
    Status error_;
    int vertices_ = -1;                   // vertex count of the current mesh (-1: no vertex list yet)
    float percent_ = 0;                   // the last percentage chunk's value
    unsigned facesInMesh_ = 0;
    struct FaceIndex { unsigned face, index; std::size_t at; };
    std::vector<FaceIndex> faces_;
    std::vector<Kf> kf_;
    std::map<unsigned, std::pair<std::size_t, std::size_t>> unapplied_;  // id -> first offset, count
    std::set<std::string> splineWarned_;
public:
    std::uint64_t maxNodes_ = 100000;
};

// ------------------------------------------------------------------------------------------------
// Textures: a plain file name, matched case-insensitively against the files of the model's folder.

class TextureFinder {
public:
    explicit TextureFinder(fs::path folder) : folder_(std::move(folder)) {}

    // nullptr and a note when the texture cannot be used.
    std::shared_ptr<const Texture> find(const std::string& name, Texture::Wrap wrap, std::string& note) {
        if (name.empty()) return nullptr;
        const std::string key = name + "|" + std::to_string(int(wrap));
        if (auto it = cache_.find(key); it != cache_.end()) { note = notes_[key]; return it->second; }
        auto t = load(name, wrap, note);
        cache_[key] = t;
        notes_[key] = note;
        return t;
    }

private:
    std::shared_ptr<const Texture> load(const std::string& name, Texture::Wrap wrap, std::string& note) {
        if (name.find_first_of("/\\:") != std::string::npos || name == "." || name == ".." || name[0] == '*') {
            note = "texture '" + name + "' is not a plain file name in the model's folder (refused): untextured";
            return nullptr;
        }
        listFolder();
        auto it = byLowerName_.find(lower(name));
        if (it == byLowerName_.end()) { note = "texture '" + name + "' not found in the model's folder: untextured"; return nullptr; }
        const fs::path p = folder_ / it->second;
        if (!insideFolder(folder_, p)) { note = "texture '" + name + "' resolves outside the model's folder (refused): untextured"; return nullptr; }
        std::vector<std::uint8_t> bytes;
        if (Status s = readLimited(p, it->second, bytes); !s) { note = "texture " + s.message() + ": untextured"; return nullptr; }
        int w = 0, h = 0, comp = 0;
        if (bytes.empty() || bytes.size() > std::size_t(INT32_MAX) || !stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &comp)) {
            note = "texture '" + it->second + "' is not a readable image (" + std::string(stbi_failure_reason() ? stbi_failure_reason() : "unknown format") + "): untextured";
            return nullptr;
        }
        if (w <= 0 || h <= 0 || w > kMaxTextureSide || h > kMaxTextureSide) {
            note = "texture '" + it->second + "' is " + std::to_string(w) + "x" + std::to_string(h) + ", beyond the " + std::to_string(kMaxTextureSide) + " px limit: untextured";
            return nullptr;
        }
        stbi_uc* px = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &comp, 4);
        if (!px) { note = "texture '" + it->second + "' cannot be decoded (" + std::string(stbi_failure_reason()) + "): untextured"; return nullptr; }
        Texture t;
        t.name = it->second;
        t.width = w;
        t.height = h;
        t.rgba.resize(std::size_t(w) * h * 4);
        // stb's row 0 is the top of the picture; 3DS's v = 0 is the bottom, GL's row 0 is t = 0.
        const std::size_t row = std::size_t(w) * 4;
        for (int y = 0; y < h; y++) std::memcpy(&t.rgba[std::size_t(y) * row], px + std::size_t(h - 1 - y) * row, row);
        stbi_image_free(px);
        t.wrapS = t.wrapT = wrap;
        return finishTexture(std::move(t));
    }

    void listFolder() {
        if (listed_) return;
        listed_ = true;
        std::error_code ec;
        std::size_t n = 0;
        for (fs::directory_iterator it(folder_, ec), end; !ec && it != end && n < 100000; it.increment(ec), n++) {
            std::error_code ec2;
            if (!it->is_regular_file(ec2)) continue;
            const std::string fn = it->path().filename().string();
            auto [pos, inserted] = byLowerName_.emplace(lower(fn), fn);
            if (!inserted && fn < pos->second) pos->second = fn;  // several case variants: the first in byte order
        }
    }

    fs::path folder_;
    bool listed_ = false;
    std::map<std::string, std::string> byLowerName_;
    std::map<std::string, std::shared_ptr<const Texture>> cache_;
    std::map<std::string, std::string> notes_;
};

// ------------------------------------------------------------------------------------------------

bool finite(const aiVector3D& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool sane(const aiVector3D& v) { return finite(v) && std::fabs(v.x) < kMaxCoord && std::fabs(v.y) < kMaxCoord && std::fabs(v.z) < kMaxCoord; }

std::array<double, 16> columnMajor(const aiMatrix4x4& m) {  // assimp is row-major (a1..a4 = first row)
    return {m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4};
}
bool finite(const aiMatrix4x4& m) {
    for (double v : columnMajor(m)) if (!std::isfinite(v) || std::fabs(v) > kMaxCoord) return false;
    return true;
}

glm::vec4 color(const aiMaterial& m, const char* key, unsigned type, unsigned idx, glm::vec4 fallback) {
    aiColor4D c;
    if (m.Get(key, type, idx, c) != AI_SUCCESS) return fallback;
    const auto clamp01 = [](float v) { return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f; };
    return {clamp01(c.r), clamp01(c.g), clamp01(c.b), 1.0f};
}

struct MaterialOut {
    Material material;
    RenderState state;
    std::shared_ptr<const Texture> texture;
    std::string name;
    bool twoSided = false;
};

MaterialOut convertMaterial(const aiMaterial& m, TextureFinder& textures, std::vector<std::string>& notes) {
    MaterialOut out;
    aiString name;
    if (m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();
    Material& mat = out.material;
    mat.ambient = color(m, AI_MATKEY_COLOR_AMBIENT, mat.ambient);
    mat.diffuse = color(m, AI_MATKEY_COLOR_DIFFUSE, mat.diffuse);
    mat.specular = color(m, AI_MATKEY_COLOR_SPECULAR, glm::vec4(0, 0, 0, 1));
    mat.emission = color(m, AI_MATKEY_COLOR_EMISSIVE, glm::vec4(0, 0, 0, 1));
    // 3DS shininess (assimp: AI_MATKEY_SHININESS = the file's percentage 0..100, present only for
    // Phong/Metal materials with shininess and strength both non-zero) -> GL exponent 0..128;
    // shininess strength (0..1) scales the specular colour. No shininess: no highlight.
    float shininess = 0.0f, strength = 0.0f;
    if (m.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS && std::isfinite(shininess) && shininess > 0.0f) {
        if (m.Get(AI_MATKEY_SHININESS_STRENGTH, strength) != AI_SUCCESS || !std::isfinite(strength)) strength = 1.0f;
        strength = std::clamp(strength, 0.0f, 1.0f);
        mat.shininess = std::clamp(shininess / 100.0f * 128.0f, 0.0f, 128.0f);
        mat.specular = glm::vec4(glm::vec3(mat.specular) * strength, 1.0f);
    } else {
        mat.specular = glm::vec4(0, 0, 0, 1);
        mat.shininess = 0.0f;
    }
    float opacity = 1.0f;
    if (m.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && std::isfinite(opacity) && opacity < 1.0f) {
        opacity = std::clamp(opacity, 0.0f, 1.0f);
        mat.diffuse.a = opacity;
        out.state.blend = true;
        out.state.depthMask = false;
    }
    int shading = 0;
    if (m.Get(AI_MATKEY_SHADING_MODEL, shading) == AI_SUCCESS && shading == aiShadingMode_Flat) out.state.shadeModel = ShadeModel::Flat;
    int two = 0;
    if (m.Get(AI_MATKEY_TWOSIDED, two) == AI_SUCCESS && two) out.twoSided = true;
    int wire = 0;
    if (m.Get(AI_MATKEY_ENABLE_WIREFRAME, wire) == AI_SUCCESS && wire) out.state.polygonFront = out.state.polygonBack = PolygonMode::Line;
    out.state.normalize = true;  // node matrices may scale (test1.3ds: 0.1): GL_NORMALIZE keeps lighting right
    aiString tex;
    if (m.GetTexture(aiTextureType_DIFFUSE, 0, &tex) == AI_SUCCESS && tex.length > 0) {
        int mode = aiTextureMapMode_Wrap;
        m.Get(AI_MATKEY_MAPPINGMODE_U(aiTextureType_DIFFUSE, 0), mode);
        const Texture::Wrap wrap = mode == aiTextureMapMode_Mirror ? Texture::Wrap::MirroredRepeat
                                   : (mode == aiTextureMapMode_Clamp || mode == aiTextureMapMode_Decal) ? Texture::Wrap::ClampToEdge
                                                                                                          : Texture::Wrap::Repeat;
        std::string note;
        out.texture = textures.find(tex.C_Str(), wrap, note);
        if (!note.empty()) notes.push_back("material '" + out.name + "': " + note);
    }
    return out;
}

struct Builder {
    const aiScene& ai;
    std::string file;
    std::vector<std::shared_ptr<const Mesh>> meshes;
    std::vector<MaterialOut> materials;
    std::vector<std::pair<std::string, anim::Trs>> rest;
    std::size_t nodes = 0;
    Status error;

    Status fail(const std::string& what) { if (error.ok()) error = Status::error(file + ": " + what); return error; }

    Status convertMeshes() {
        for (unsigned i = 0; i < ai.mNumMeshes; i++) {
            const aiMesh* am = ai.mMeshes[i];
            const std::string where = "mesh " + std::to_string(i) + (am && am->mName.length ? " ('" + std::string(am->mName.C_Str()) + "')" : "");
            if (!am || !am->mVertices || am->mNumVertices == 0 || am->mNumFaces == 0 || !am->mFaces) return fail(where + " has no vertices or faces");
            if (am->mMaterialIndex >= ai.mNumMaterials) return fail(where + " uses material " + std::to_string(am->mMaterialIndex) + " of " + std::to_string(ai.mNumMaterials));
            Mesh m;
            m.name = am->mName.C_Str();
            m.mode = Prim::Triangles;
            m.positions.reserve(am->mNumVertices);
            for (unsigned v = 0; v < am->mNumVertices; v++) {
                if (!sane(am->mVertices[v])) return fail(where + ", vertex " + std::to_string(v) + ": position is not a finite number (NaN, Inf or beyond 1e30)");
                m.positions.emplace_back(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z, 1.0f);
            }
            if (am->mNormals) {
                m.normals.reserve(am->mNumVertices);
                for (unsigned v = 0; v < am->mNumVertices; v++) {
                    const aiVector3D& n = am->mNormals[v];  // degenerate faces can give NaN normals: zero them
                    m.normals.push_back(finite(n) ? glm::vec3(n.x, n.y, n.z) : glm::vec3(0.0f));
                }
            }
            if (am->mTextureCoords[0]) {
                m.texcoords.reserve(am->mNumVertices);
                for (unsigned v = 0; v < am->mNumVertices; v++) {
                    const aiVector3D& t = am->mTextureCoords[0][v];
                    if (!sane(t)) return fail(where + ", vertex " + std::to_string(v) + ": texture coordinate is not a finite number");
                    m.texcoords.emplace_back(t.x, t.y);
                }
            }
            m.indices.reserve(std::size_t(am->mNumFaces) * 3);
            for (unsigned f = 0; f < am->mNumFaces; f++) {
                const aiFace& face = am->mFaces[f];
                if (face.mNumIndices != 3 || !face.mIndices) return fail(where + ", face " + std::to_string(f) + ": " + std::to_string(face.mNumIndices) + " corners, expected a triangle");
                for (int k = 0; k < 3; k++) {
                    if (face.mIndices[k] >= am->mNumVertices)
                        return fail(where + ", face " + std::to_string(f) + ": vertex index " + std::to_string(face.mIndices[k]) + " out of range (" + std::to_string(am->mNumVertices) + " vertices)");
                    m.indices.push_back(face.mIndices[k]);
                }
            }
            meshes.push_back(finish(std::move(m)));
        }
        return {};
    }

    Status convertNode(const aiNode* an, Node& out, int depth, std::set<const aiNode*>& seen) {
        if (!an) return fail("a node is missing");
        if (!seen.insert(an).second) return fail("node '" + std::string(an->mName.C_Str()) + "' appears twice in the hierarchy (cycle or shared node)");
        if (depth > kMaxDepth) return fail("node '" + std::string(an->mName.C_Str()) + "' is nested " + std::to_string(depth) + " deep; at most " + std::to_string(kMaxDepth) + " levels are drawable (the GL matrix stack)");
        if (++nodes > kMaxNodes) return fail("more than " + std::to_string(kMaxNodes) + " nodes");
        out.name = an->mName.C_Str();
        if (!finite(an->mTransformation)) return fail("node '" + out.name + "': transformation is not finite");
        if (!an->mTransformation.IsIdentity()) out.ops.push_back(Op::multMatrix(columnMajor(an->mTransformation)));
        {
            aiVector3D s, p;
            aiQuaternion r;
            an->mTransformation.Decompose(s, r, p);
            anim::Trs trs;
            trs.t = {p.x, p.y, p.z};
            trs.r = glm::quat(r.w, r.x, r.y, r.z);
            trs.s = {s.x, s.y, s.z};
            if (std::isfinite(trs.r.w) && std::isfinite(trs.s.x) && std::isfinite(trs.s.y) && std::isfinite(trs.s.z)) rest.emplace_back(out.name, trs);
        }
        if (an->mNumMeshes && !an->mMeshes) return fail("node '" + out.name + "': mesh list missing");
        for (unsigned k = 0; k < an->mNumMeshes; k++) {
            const unsigned mi = an->mMeshes[k];
            if (mi >= meshes.size()) return fail("node '" + out.name + "' uses mesh " + std::to_string(mi) + " of " + std::to_string(meshes.size()));
            const MaterialOut& mo = materials[ai.mMeshes[mi]->mMaterialIndex];
            Node* target = &out;
            if (an->mNumMeshes > 1) {   // assimp split the object by material: one child per part
                if (depth + 1 > kMaxDepth) return fail("node '" + out.name + "' is nested too deep for its material parts");
                target = &out.add(Node{});
                target->name = out.name + "#" + mo.name;
            }
            target->mesh = meshes[mi];
            target->front = target->back = mo.material;
            target->state = mo.state;
            if (mo.texture && !meshes[mi]->texcoords.empty()) target->texture = mo.texture;
        }
        if (an->mNumChildren && !an->mChildren) return fail("node '" + out.name + "': child list missing");
        out.children.reserve(out.children.size() + an->mNumChildren);
        for (unsigned c = 0; c < an->mNumChildren; c++) {
            Node child;
            LOCKSTEP_TRY(convertNode(an->mChildren[c], child, depth + 1, seen));
            out.children.push_back(std::move(child));
        }
        return {};
    }
};

// Strictly increasing times (duplicates: the later key wins), all finite.
template <class K, class F>
bool addKeys(const K* keys, unsigned n, double tps, anim::Channel& ch, F value) {
    for (unsigned k = 0; k < n; k++) {
        const double t = keys[k].mTime / tps;
        const glm::vec4 v = value(keys[k].mValue);
        if (!std::isfinite(t) || !std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) || !std::isfinite(v.w)) return false;
        if (!ch.times.empty() && float(t) <= ch.times.back()) {
            if (float(t) == ch.times.back()) { ch.values.back() = v; continue; }
            return false;  // out of order: assimp sorts 3DS keys, so this is a broken file
        }
        ch.times.push_back(float(t));
        ch.values.push_back(v);
    }
    return true;
}

Node* findNode(Node& n, const std::string& name) {
    if (n.name == name) return &n;
    for (Node& c : n.children)
        if (Node* f = findNode(c, name)) return f;
    return nullptr;
}

void bounds(const Node& n, const Mat4& parent, const EvalContext& ctx, glm::dvec3& lo, glm::dvec3& hi, bool& any) {
    Ops ops = n.ops;
    if (n.animate) { Ops more = n.animate(ctx); ops.insert(ops.end(), more.begin(), more.end()); }
    const Mat4 m = matrixOf(ops, parent);
    if (n.mesh)
        for (const glm::vec4& p : n.mesh->positions) {
            const glm::dvec3 w = glm::dvec3(glm::vec3(m * p));
            if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z)) continue;
            lo = any ? glm::min(lo, w) : w;
            hi = any ? glm::max(hi, w) : w;
            any = true;
        }
    for (const Node& c : n.children) bounds(c, m, ctx, lo, hi, any);
}

glm::dvec3 yUp(glm::vec3 z) { return {z.x, z.z, -z.y}; }  // 3DS world (z up) -> the scene's y-up world

// A 3DS camera's roll and FOV tracks (seconds, degrees; at least one key each).
struct CameraTracks {
    std::vector<Key1> roll, fov;
};

// Piecewise-linear in time, held before the first and after the last key (3D Studio's keys are TCB
// splines; Lockstep plays every 3DS track linearly, as it does assimp's position/rotation keys).
double sampleKeys(const std::vector<Key1>& keys, double time) {
    if (time <= keys.front().frame) return keys.front().v;
    for (std::size_t k = 1; k < keys.size(); k++)
        if (time < keys[k].frame) {
            const double a = keys[k - 1].frame, b = keys[k].frame;
            const double u = b > a ? (time - a) / (b - a) : 1.0;
            return keys[k - 1].v + (keys[k].v - keys[k - 1].v) * u;
        }
    return keys.back().v;
}

// Clip planes around the model's bounding sphere as seen from the camera's eye.
void clipPlanes(Camera& c, glm::dvec3 mid, double radius) {
    const double distToMid = glm::length(mid - c.eye);
    c.zFar = distToMid + radius * 1.5;
    c.zNear = std::max(distToMid - radius * 1.5, c.zFar / 1000.0);
}

// The gluLookAt/gluPerspective camera of a 3DS target camera at `time` (y-up eye and target).
// Up: world up (+z in the file, +y here), or -x when looking straight along it, made orthogonal to
// the view direction and turned by the roll angle, as lib3ds_matrix_camera does: its view matrix
// is rotate(roll, camera y = view direction) * look-at, so a positive roll turns the picture
// clockwise and the camera's up by -roll about the view direction (right-handed about the
// camera's backward axis, as 3ds Max rolls a camera about its local z).
Camera fileCamera(glm::dvec3 eye, glm::dvec3 center, const CameraTracks& tracks, double time, glm::dvec3 mid, double radius) {
    Camera c;
    c.eye = eye;
    c.center = center;
    c.fovy = sampleKeys(tracks.fov, time);
    c.horizontalFov = true;  // 3D Studio's FOV is across the image
    const glm::dvec3 d = glm::normalize(center - eye);
    glm::dvec3 u0 = std::fabs(d.x) > 0 || std::fabs(d.z) > 0 ? glm::dvec3(0, 1, 0) : glm::dvec3(-1, 0, 0);
    u0 = glm::normalize(u0 - d * glm::dot(u0, d));
    const double rr = sampleKeys(tracks.roll, time) * 3.14159265358979323846 / 180.0;
    c.up = std::cos(rr) * u0 - std::sin(rr) * glm::cross(d, u0);
    clipPlanes(c, mid, radius);
    return c;
}

Status importImpl(const std::string& path, Scene& out, const LoadOptions& options) {
    std::error_code ec;
    const fs::path file(path);
    std::vector<std::uint8_t> bytes;
    LOCKSTEP_TRY(readInputFile(path, options.limits.fileBytes, bytes));
    const fs::path folder = fs::canonical(fs::absolute(file, ec).parent_path(), ec);
    if (ec) return Status::error(path + ": cannot resolve the model's folder (" + ec.message() + ")");

    Scan scan;
    ChunkScanner scanner(bytes, scan);
    scanner.maxNodes_ = options.limits.nodes;
    LOCKSTEP_TRY(scanner.run(path));

    Assimp::Importer importer;
    importer.SetIOHandler(new FolderIOSystem(folder, bytes));  // the importer owns and deletes it
    // Triangulate: 3DS faces are triangles already (kept as they are). JoinIdenticalVertices re-shares
    // the corners assimp unshares; TransformUVCoords bakes the map's tiling/offset/rotation into the UVs.
    // No normals are generated: assimp's 3DS loader already computes them from the smoothing groups.
    const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_TransformUVCoords;
    const aiScene* ai = importer.ReadFile(kVirtualName, flags);
    if (!ai) {
        std::string why = importer.GetErrorString();
        if (why.empty()) why = "assimp could not read it";
        return Status::error(path + ": " + why + (scan.firstProblem.empty() ? "" : " (first structural problem: " + scan.firstProblem + ")"));
    }
    if ((ai->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !ai->mRootNode) return Status::error(path + ": the file has no complete scene");
    if (ai->mNumMeshes == 0 || !ai->mMeshes) return Status::error(path + ": no meshes");
    if (ai->mNumMaterials == 0 || !ai->mMaterials) return Status::error(path + ": no materials");

    Builder b{*ai, path, {}, {}, {}, 0, {}};
    std::vector<std::string> notes;
    TextureFinder textures(folder);
    for (unsigned i = 0; i < ai->mNumMaterials; i++) {
        if (!ai->mMaterials[i]) return Status::error(path + ": material " + std::to_string(i) + " is missing");
        b.materials.push_back(convertMaterial(*ai->mMaterials[i], textures, notes));
    }
    LOCKSTEP_TRY(b.convertMeshes());

    Scene s;
    s.name = file.stem().string();
    std::set<const aiNode*> seen;
    LOCKSTEP_TRY(b.convertNode(ai->mRootNode, s.root, 1, seen));
    for (const MaterialOut& m : b.materials) if (m.twoSided) s.lightModel.twoSide = true;

    // --- animation: the keyframer's tracks, LINEAR, frames -> seconds ---
    anim::Clip clip;
    clip.name = "3DS keyframer";
    double tps = kDefaultFps;
    if (ai->mNumAnimations && ai->mAnimations && ai->mAnimations[0]) {
        const aiAnimation& a = *ai->mAnimations[0];
        if (std::isfinite(a.mTicksPerSecond) && a.mTicksPerSecond > 0) tps = a.mTicksPerSecond;
        clip.name = a.mName.C_Str();
        for (unsigned c = 0; c < a.mNumChannels && a.mChannels; c++) {
            const aiNodeAnim* na = a.mChannels[c];
            if (!na) continue;
            const std::string node = na->mNodeName.C_Str();
            const std::string where = "animation channel of node '" + node + "'";
            anim::Channel t, r, sc;
            t.node = r.node = sc.node = node;
            t.path = anim::Path::Translation; r.path = anim::Path::Rotation; sc.path = anim::Path::Scale;
            auto vec = [](const aiVector3D& v) { return glm::vec4(v.x, v.y, v.z, 0.0f); };
            auto quat = [](const aiQuaternion& q) {
                const glm::quat g = glm::normalize(glm::quat(q.w, q.x, q.y, q.z));
                return glm::vec4(g.x, g.y, g.z, g.w);
            };
            if ((na->mNumPositionKeys && !na->mPositionKeys) || (na->mNumRotationKeys && !na->mRotationKeys) || (na->mNumScalingKeys && !na->mScalingKeys))
                return Status::error(path + ": " + where + " is missing its keys");
            if (!addKeys(na->mPositionKeys, na->mNumPositionKeys, tps, t, vec)) return Status::error(path + ": " + where + ": position keys are not finite or not in time order");
            if (!addKeys(na->mRotationKeys, na->mNumRotationKeys, tps, r, quat)) return Status::error(path + ": " + where + ": rotation keys are not finite (or a zero quaternion) or not in time order");
            if (!addKeys(na->mScalingKeys, na->mNumScalingKeys, tps, sc, vec)) return Status::error(path + ": " + where + ": scale keys are not finite or not in time order");
            for (anim::Channel* ch : {&t, &r, &sc}) if (!ch->times.empty()) clip.channels.push_back(std::move(*ch));
        }
    }

    // --- camera: the first camera chunk; eye/target from the keyframer at frame 0, roll and FOV
    // tracks sampled at every time by the camera driver ---
    bool haveCamera = false;
    glm::dvec3 eye{0}, center{0};
    CameraTracks tracks;
    if (!scan.cameras.empty()) {
        const CameraChunk& cam = scan.cameras.front();
        const KfNode* camNode = nullptr;
        const KfNode* tgtNode = nullptr;
        for (const KfNode& n : scan.cameraNodes) if (n.name == cam.name && !camNode) camNode = &n;
        for (const KfNode& n : scan.targetNodes) if (n.name == cam.name && !tgtNode) tgtNode = &n;
        glm::vec3 e = cam.position, t = cam.target;
        tracks.roll = {{0.0, cam.roll}};
        tracks.fov = {{0.0, cam.lens > 0.0f && std::isfinite(cam.lens) ? float(2400.0 / cam.lens) : 45.0f}};  // 3DS lens (mm) -> degrees, as assimp and lib3ds
        if (camNode && camNode->parent < 0 && !camNode->position.empty()) e = camNode->position.front().v;
        if (camNode && !camNode->roll.empty()) tracks.roll = camNode->roll;
        if (camNode && !camNode->fov.empty()) tracks.fov = camNode->fov;
        if (tgtNode && tgtNode->parent < 0 && !tgtNode->position.empty()) t = tgtNode->position.front().v;
        bool ok = std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.z) && std::isfinite(t.x) && std::isfinite(t.y) &&
                  std::isfinite(t.z) && glm::length(glm::dvec3(t - e)) > 1e-6;
        for (const std::vector<Key1>* keys : {&tracks.roll, &tracks.fov})
            for (std::size_t k = 0; k < keys->size(); k++)
                ok = ok && std::isfinite((*keys)[k].v) && (k == 0 || (*keys)[k].frame >= (*keys)[k - 1].frame);
        for (Key1& k : tracks.fov) k.v = std::clamp(k.v, 1.0f, 170.0f);
        for (std::vector<Key1>* keys : {&tracks.roll, &tracks.fov}) for (Key1& k : *keys) k.frame /= tps;  // frames -> seconds
        if (ok) {
            haveCamera = true;
            eye = yUp(e);
            center = yUp(t);
            // The target as a node (so its track is evaluated like the camera node's): under the root.
            if (tgtNode && tgtNode->parent < 0 && !tgtNode->position.empty()) {
                Node tn;
                tn.name = cam.name + ".Target";
                if (!findNode(s.root, tn.name)) {
                    anim::Channel ch;
                    ch.node = tn.name;
                    ch.path = anim::Path::Translation;
                    bool good = true;
                    for (const Key3& k : tgtNode->position) {
                        const double tt = k.frame / tps;
                        if (!std::isfinite(k.v.x) || !std::isfinite(k.v.y) || !std::isfinite(k.v.z)) { good = false; break; }
                        if (!ch.times.empty() && float(tt) <= ch.times.back()) { if (float(tt) == ch.times.back()) ch.values.back() = glm::vec4(k.v, 0); continue; }
                        ch.times.push_back(float(tt));
                        ch.values.emplace_back(k.v, 0.0f);
                    }
                    if (good) {
                        s.root.add(std::move(tn));
                        if (ch.times.size() > 1) clip.channels.push_back(std::move(ch));
                        else findNode(s.root, cam.name + ".Target")->ops.push_back(Op::translate(ch.values[0].x, ch.values[0].y, ch.values[0].z));
                    }
                }
            }
        } else {
            notes.push_back("camera '" + cam.name + "' is degenerate (eye = target, or not finite): default framing");
        }
    }

    if (!clip.channels.empty()) {
        const std::vector<std::string> missing = anim::bindClip(s, clip, b.rest, true);
        if (!missing.empty()) notes.push_back(std::to_string(missing.size()) + " animation channel(s) name no node (ignored)");
    }
    const double clipSeconds = std::max({clip.duration(), haveCamera ? tracks.roll.back().frame : 0.0, haveCamera ? tracks.fov.back().frame : 0.0});
    s.duration = clipSeconds > 0.0 ? clipSeconds : 1.0;

    // --- framing: the bounding box over the clip (9 samples) gives the default camera and the clip planes ---
    glm::dvec3 lo{0}, hi{0};
    bool any = false;
    const ControlValues none;
    const int samples = clip.channels.empty() ? 1 : 9;
    for (int k = 0; k < samples; k++) {
        EvalContext ctx{samples == 1 ? 0.0 : s.duration * k / (samples - 1) * 0.999, &s.controls, &none};
        bounds(s.root, Mat4(1.0f), ctx, lo, hi, any);
    }
    if (!any) return Status::error(path + ": no drawable vertices");
    const glm::dvec3 mid = (lo + hi) * 0.5;
    double radius = glm::length(hi - lo) * 0.5;
    if (!(radius > 1e-9)) radius = 1.0;
    if (!std::isfinite(radius)) return Status::error(path + ": the model's extent is not finite");
    Camera& c = s.camera;
    if (haveCamera) {
        c = fileCamera(eye, center, tracks, 0.0, mid, radius);
        // The keyframer moves the camera and its target, and turns and zooms it: follow both nodes'
        // world positions and sample the roll and FOV tracks.
        const std::string camName = scan.cameras.front().name;
        const bool camNodeExists = findNode(s.root, camName) != nullptr, targetExists = findNode(s.root, camName + ".Target") != nullptr;
        if ((!clip.channels.empty() && (camNodeExists || targetExists)) || tracks.roll.size() > 1 || tracks.fov.size() > 1) {
            const Camera rest = c;
            const double loop = s.duration;  // the roll/FOV tracks loop with the clip
            // The rest pose is frame 0; each node's motion since frame 0 moves the eye / centre, so
            // the driver keeps the offset from the node's frame-0 world position (3DS files have
            // no controls: that position is fixed).
            auto offsetFrom = [&s](const std::string& node, glm::dvec3 p) {
                Mat4 m0;
                return worldTransform(s, node, 0.0, {}, m0) ? p - glm::dvec3(transformPoint(m0, {0, 0, 0, 1})) : p;
            };
            const glm::dvec3 eyeOffset = camNodeExists ? offsetFrom(camName, eye) : eye;
            const glm::dvec3 centerOffset = targetExists ? offsetFrom(camName + ".Target", center) : center;
            s.cameraDriver = [rest, eyeOffset, centerOffset, tracks, mid, radius, camName, camNodeExists, targetExists, loop](const Scene& sc,
                                                                                                                          const EvalContext& ctx) {
                const ControlValues none;
                const ControlValues& v = ctx.values ? *ctx.values : none;
                auto at = [&](const std::string& node, glm::dvec3 offset) {
                    Mat4 m;
                    return worldTransform(sc, node, ctx.time, v, m) ? glm::dvec3(transformPoint(m, {0, 0, 0, 1})) + offset : offset;
                };
                const glm::dvec3 e = camNodeExists ? at(camName, eyeOffset) : eyeOffset;
                const glm::dvec3 t = targetExists ? at(camName + ".Target", centerOffset) : centerOffset;
                const glm::dvec3 d = t - e;
                if (!(glm::length(d) > 1e-9) || !std::isfinite(d.x + d.y + d.z)) return rest;
                return fileCamera(e, t, tracks, loop > 0.0 ? std::fmod(ctx.time, loop) : ctx.time, mid, radius);
            };
        }
    } else {
        c.fovy = 35.0;
        const double dist = radius / std::sin(c.fovy * 0.5 * 3.14159265358979323846 / 180.0) * 1.05;
        c.center = mid;
        c.eye = mid + glm::normalize(glm::dvec3(0.55, 0.45, 1.0)) * dist;
        c.up = {0, 1, 0};
        clipPlanes(c, mid, radius);
    }

    // --- default lights (the file's own lights are not imported): a directional key light above
    // and to the left of the camera and a dim fill from the lower right, both in eye space (they
    // move with the camera); GL's default global ambient 0.2 ---
    Light key;
    key.enabled = true;
    key.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
    key.diffuse = {0.85f, 0.85f, 0.85f, 1.0f};
    key.specular = {0.6f, 0.6f, 0.6f, 1.0f};
    key.position = {-0.3f, 0.45f, 1.0f, 0.0f};
    key.modelview = {Op::identity()};
    Light fill = key;
    fill.diffuse = {0.3f, 0.3f, 0.3f, 1.0f};
    fill.specular = {0.0f, 0.0f, 0.0f, 1.0f};
    fill.position = {0.6f, -0.2f, 0.5f, 0.0f};
    s.lights.push_back(key);
    s.lights.push_back(fill);
    s.clearColor = {0.18f, 0.2f, 0.24f, 1.0f};

    std::size_t textured = 0;
    for (const MaterialOut& m : b.materials) if (m.texture) textured++;
    s.description = "3DS file " + file.filename().string() + ": " + std::to_string(ai->mNumMeshes) + " meshes, " + std::to_string(ai->mNumMaterials) +
                    " materials (" + std::to_string(textured) + " textured)" + (clip.channels.empty() ? ", static" : ", animated " + std::to_string(s.duration) + " s") +
                    (haveCamera ? ", file camera" : ", default camera");
    for (const std::string& n : notes) s.description += "; " + n;
    if (options.warnings) {
        for (const std::string& w : scan.warnings) options.warnings->push_back(path + ": " + w);
        for (const std::string& n : notes) options.warnings->push_back(path + ": " + n);
    }
    out = std::move(s);
    return {};
}

}  // namespace

Status import3ds(const std::string& path, Scene& out) { return import3ds(path, out, LoadOptions{}); }

Status import3ds(const std::string& path, Scene& out, const LoadOptions& options) {
    try {
        return importImpl(path, out, options);
    } catch (const std::bad_alloc&) {
        return Status::error(path + ": out of memory while reading it (the file's counts are probably corrupt)");
    } catch (const std::exception& e) {
        return Status::error(path + ": " + e.what());
    } catch (...) {
        return Status::error(path + ": unexpected error while reading it");
    }
}

}  // namespace lockstep::core::io
