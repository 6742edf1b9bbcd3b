// core/image.cpp — hashing, comparison and PNG output of backend images.
#include "core/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace lockstep::core {

namespace {

std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; i++) { h ^= p[i]; h *= 1099511628211ull; }
    return h;
}

void appendBytes(void* ctx, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(ctx);
    const auto* p = static_cast<const unsigned char*>(data);
    out->insert(out->end(), p, p + size);
}

// Writes bytes to path via a temporary file in the same folder and a rename: whole or not at all.
Status writeWhole(const std::string& path, const std::vector<unsigned char>& bytes) {
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return Status::error(path + ": cannot create (" + std::strerror(errno) + ")");
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    int err = ok ? 0 : errno;
    const bool flushed = std::fflush(f) == 0;
    if (!flushed && !err) err = errno;
    const bool closed = std::fclose(f) == 0;
    if (!closed && !err) err = errno;
    if (!ok || !flushed || !closed) {
        std::remove(tmp.c_str());
        return Status::error(path + ": write failed (" + std::strerror(err ? err : EIO) + ")");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        return Status::error(path + ": cannot rename into place (" + std::strerror(errno) + ")");
    }
    return {};
}

std::vector<std::uint8_t> encodePng(int w, int h, int comp, const std::uint8_t* pixels) {
    std::vector<unsigned char> bytes;
    if (w <= 0 || h <= 0 || !stbi_write_png_to_func(appendBytes, &bytes, w, h, comp, pixels, w * comp)) bytes.clear();
    return bytes;
}

Status writePng(const std::string& path, int w, int h, int comp, const std::uint8_t* pixels) {
    if (w <= 0 || h <= 0) return Status::error(path + ": empty image");
    const std::vector<unsigned char> bytes = encodePng(w, h, comp, pixels);
    if (bytes.empty()) return Status::error(path + ": PNG encoding failed");
    return writeWhole(path, bytes);
}

Status writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    if (bytes.empty()) return Status::error(path + ": nothing to write (empty or mismatched images)");
    return writeWhole(path, bytes);
}

bool sameSize(const Image& a, const Image& b) { return a.width == b.width && a.height == b.height; }

int channelDiff(const Image& a, const Image& b, std::size_t px, int c) {
    return std::abs(int(a.rgba[px * 4 + c]) - int(b.rgba[px * 4 + c]));
}

bool pixelWithin(const Image& a, const Image& b, std::size_t pa, std::size_t pb, int lsb) {
    for (int c = 0; c < 4; c++)
        if (std::abs(int(a.rgba[pa * 4 + c]) - int(b.rgba[pb * 4 + c])) > lsb) return false;
    return true;
}

// dEQP-style position tolerance: a's pixel matches some pixel of b within ±1 px, or vice versa.
bool edgeMatch(const Image& a, const Image& b, int x, int y, int lsb) {
    const std::size_t p = std::size_t(y) * a.width + x;
    bool ab = false, ba = false;
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= a.width || ny >= a.height) continue;
            const std::size_t q = std::size_t(ny) * a.width + nx;
            ab = ab || pixelWithin(a, b, p, q, lsb);
            ba = ba || pixelWithin(b, a, p, q, lsb);
        }
    return ab && ba;
}

bool pixelFails(const Image& a, const Image& b, int x, int y, const Tolerance& tol) {
    const std::size_t p = std::size_t(y) * a.width + x;
    if (pixelWithin(a, b, p, p, tol.channelLsb)) return false;
    return !(tol.edgeAware && edgeMatch(a, b, x, y, tol.channelLsb));
}

}  // namespace

std::uint64_t colorHash(const Image& im) { return fnv1a(im.rgba.data(), im.rgba.size()); }
std::uint64_t depthHash(const Image& im) { return fnv1a(im.depth.data(), im.depth.size() * sizeof(float)); }

std::string Tolerance::describe() const {
    std::string s;
    if (channelLsb == 0 && pixelBudget == 0 && !edgeAware) s = "colour exact";
    else {
        s = "colour <=" + std::to_string(channelLsb) + " LSB";
        if (pixelBudget) s += ", " + std::to_string(pixelBudget) + " px budget";
        if (edgeAware) s += ", edge-aware ±1 px";
    }
    if (depthAbs == 0.0f && depthBudget == 0) s += "; depth exact";
    else {
        char buf[64];
        std::snprintf(buf, sizeof buf, "; depth <=%g", double(depthAbs));
        s += buf;
        if (depthBudget) s += ", " + std::to_string(depthBudget) + " px budget";
    }
    return s;
}

Comparison compare(const Image& a, const Image& b, const Tolerance& tol) {
    Comparison r;
    if (!sameSize(a, b) || a.rgba.size() != b.rgba.size() || a.depth.size() != b.depth.size()) {
        r.sizeMismatch = true;
        return r;
    }
    for (int y = 0; y < a.height; y++)
        for (int x = 0; x < a.width; x++) {
            const std::size_t p = std::size_t(y) * a.width + x;
            bool differs = false;
            for (int c = 0; c < 4; c++) {
                const int d = channelDiff(a, b, p, c);
                r.maxChannelDiff[c] = std::max(r.maxChannelDiff[c], d);
                differs = differs || d != 0;
                if (d > r.worstDiff) { r.worstDiff = d; r.worstX = x; r.worstY = y; }
            }
            if (differs) {
                r.colorPixelsDiffering++;
                if (pixelFails(a, b, x, y, tol)) r.colorPixelsFailing++;
            }
            const float da = a.depth[p], db = b.depth[p];
            if (std::memcmp(&da, &db, sizeof da) != 0) {
                r.depthPixelsDiffering++;
                const float d = std::fabs(da - db);
                if (!(d <= r.maxDepthDiff) || r.worstDepthX < 0) { r.worstDepthX = x; r.worstDepthY = y; }
                if (!(d <= r.maxDepthDiff)) r.maxDepthDiff = std::isnan(d) ? INFINITY : d;
                if (!(d <= tol.depthAbs)) r.depthPixelsFailing++;
            }
        }
    r.colorPass = r.colorPixelsFailing <= tol.pixelBudget;
    r.depthPass = r.depthPixelsFailing <= tol.depthBudget;
    return r;
}

std::string Comparison::summary() const {
    if (sizeMismatch) return "images differ in size";
    char buf[256];
    std::string s;
    if (colorExact()) s = "colour: exact";
    else {
        std::snprintf(buf, sizeof buf, "colour: %zu px differ (max R%d G%d B%d A%d), %zu beyond tolerance",
                      colorPixelsDiffering, maxChannelDiff[0], maxChannelDiff[1], maxChannelDiff[2], maxChannelDiff[3],
                      colorPixelsFailing);
        s = buf;
    }
    s += colorPass ? " [pass]\n" : " [FAIL]\n";
    if (depthExact()) s += "depth:  exact";
    else {
        std::snprintf(buf, sizeof buf, "depth:  %zu px differ (max %.3g), %zu beyond tolerance",
                      depthPixelsDiffering, double(maxDepthDiff), depthPixelsFailing);
        s += buf;
    }
    s += depthPass ? " [pass]" : " [FAIL]";
    return s;
}

std::vector<std::uint8_t> encodeColorPng(const Image& im) { return encodePng(im.width, im.height, 4, im.rgba.data()); }

std::vector<std::uint8_t> encodeDepthPng(const Image& im) {
    std::vector<std::uint8_t> g(im.depth.size());
    for (std::size_t i = 0; i < g.size(); i++) {
        const float d = std::clamp(im.depth[i], 0.0f, 1.0f);
        g[i] = std::uint8_t(std::lround(d * 255.0f));
    }
    return encodePng(im.width, im.height, 1, g.data());
}

// A channel difference as a visible grey level: 0 stays black, 1 LSB is 96, then x16 on top.
static std::uint8_t amplified(int d) { return d == 0 ? 0 : std::uint8_t(std::min(255, 80 + d * 16)); }

std::vector<std::uint8_t> encodeDiffPng(const Image& a, const Image& b) {
    if (!sameSize(a, b)) return {};
    std::vector<std::uint8_t> out(a.rgba.size());
    for (std::size_t p = 0; p < a.rgba.size() / 4; p++) {
        for (int c = 0; c < 3; c++) out[p * 4 + c] = amplified(channelDiff(a, b, p, c));
        const int da = amplified(channelDiff(a, b, p, 3)) / 2;  // alpha differences show as grey
        for (int c = 0; c < 3; c++) out[p * 4 + c] = std::uint8_t(std::max<int>(out[p * 4 + c], std::min(255, da)));
        out[p * 4 + 3] = 255;
    }
    return encodePng(a.width, a.height, 4, out.data());
}

std::vector<std::uint8_t> encodeErrorMaskPng(const Image& a, const Image& b, const Tolerance& tol) {
    if (!sameSize(a, b)) return {};
    std::vector<std::uint8_t> out(a.rgba.size());
    for (int y = 0; y < a.height; y++)
        for (int x = 0; x < a.width; x++) {
            const std::size_t p = std::size_t(y) * a.width + x;
            std::uint8_t* o = &out[p * 4];
            const bool differs = !pixelWithin(a, b, p, p, 0);
            if (!differs) { o[0] = o[1] = o[2] = 0; }
            else if (pixelFails(a, b, x, y, tol)) { o[0] = 255; o[1] = 0; o[2] = 0; }
            else { o[0] = o[1] = o[2] = 128; }
            o[3] = 255;
        }
    return encodePng(a.width, a.height, 4, out.data());
}

Status writeFileWhole(const std::string& path, const std::string& bytes) {
    return writeWhole(path, std::vector<unsigned char>(bytes.begin(), bytes.end()));
}

Status writeColorPng(const Image& im, const std::string& path) { return writeBytes(path, encodeColorPng(im)); }
Status writeDepthPng(const Image& im, const std::string& path) { return writeBytes(path, encodeDepthPng(im)); }
Status writeDiffPng(const Image& a, const Image& b, const std::string& path) { return writeBytes(path, encodeDiffPng(a, b)); }
Status writeErrorMaskPng(const Image& a, const Image& b, const Tolerance& tol, const std::string& path) {
    return writeBytes(path, encodeErrorMaskPng(a, b, tol));
}

Status writeSideBySidePng(const Image& a, const Image& b, const std::string& path) {
    if (!sameSize(a, b)) return Status::error(path + ": images differ in size");
    const int gap = 4, w = a.width * 3 + gap * 2, h = a.height;
    std::vector<std::uint8_t> out(std::size_t(w) * h * 4, 255);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < a.width; x++) {
            const std::size_t p = std::size_t(y) * a.width + x;
            std::uint8_t* ra = &out[(std::size_t(y) * w + x) * 4];
            std::uint8_t* rb = &out[(std::size_t(y) * w + x + a.width + gap) * 4];
            std::uint8_t* rd = &out[(std::size_t(y) * w + x + 2 * (a.width + gap)) * 4];
            std::memcpy(ra, &a.rgba[p * 4], 4);
            std::memcpy(rb, &b.rgba[p * 4], 4);
            for (int c = 0; c < 3; c++) rd[c] = amplified(channelDiff(a, b, p, c));
            const int da = amplified(channelDiff(a, b, p, 3)) / 2;
            for (int c = 0; c < 3; c++) rd[c] = std::uint8_t(std::max<int>(rd[c], da));
            ra[3] = rb[3] = rd[3] = 255;
        }
    return writePng(path, w, h, 4, out.data());
}

Status readColorPng(const std::string& path, Image& out) {
    int w = 0, h = 0, comp = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &comp, 4);
    if (!data) return Status::error(path + ": cannot read PNG (" + stbi_failure_reason() + ")");
    out.resize(w, h);
    std::memcpy(out.rgba.data(), data, out.rgba.size());
    stbi_image_free(data);
    return {};
}

}  // namespace lockstep::core

namespace lockstep::core {

void imageFromBottomUp(int w, int h, const std::uint8_t* rgba, const std::uint32_t* depth, int depthShift, Image& out) {
    // Every pixel is written below, so an image of the right size is reused as it is (refilling it
    // first showed up in perf: bench/perf-profile.md).
    if (out.width != w || out.height != h || out.rgba.size() != std::size_t(w) * h * 4 || out.depth.size() != std::size_t(w) * h) out.resize(w, h);
    const std::size_t row = std::size_t(w) * 4;
    for (int y = 0; y < h; ++y) {
        const std::size_t src = std::size_t(h - 1 - y);
        std::memcpy(&out.rgba[std::size_t(y) * row], rgba + src * row, row);
        for (int x = 0; x < w; ++x) out.depth[std::size_t(y) * w + x] = depthFromUnorm24(depth[src * w + std::size_t(x)] >> depthShift);
    }
}

}  // namespace lockstep::core
