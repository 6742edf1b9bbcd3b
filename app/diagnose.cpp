// app/diagnose.cpp — see diagnose.h.
#include "app/diagnose.h"

#include <cstdio>
#include <cstring>

namespace lockstep::app {

namespace {

bool samePixel(const core::Image& a, const core::Image& b, int x, int y) {
    return std::memcmp(a.pixel(x, y), b.pixel(x, y), 4) == 0 && a.depthAt(x, y) == b.depthAt(x, y);
}

std::string pixelText(const core::Image& im, int x, int y) {
    const std::uint8_t* p = im.pixel(x, y);
    char buf[96];
    std::snprintf(buf, sizeof buf, "rgba(%d, %d, %d, %d) depth %.9g", p[0], p[1], p[2], p[3], double(im.depthAt(x, y)));
    return buf;
}

std::string drawText(const core::Frame& f, int k) {
    if (k == -1) return "the clear (no draw)";
    if (k < 0) return "(unknown: a prefix failed to render)";
    return "draw " + std::to_string(k) + " '" + f.draws[std::size_t(k)].name + "'";
}

}  // namespace

int lastWriter(const core::Frame& frame, core::Backend& backend, const core::Image& final, int x, int y) {
    core::Image after = final, before;
    for (int k = int(frame.draws.size()) - 1; k >= 0; k--) {
        core::Frame prefix = frame;
        prefix.draws.resize(std::size_t(k));
        if (!backend.render(prefix, before)) return -2;
        if (!samePixel(before, after, x, y)) return k;
        after = before;
    }
    return -1;
}

std::string describeDisagreement(const core::Frame& frame, const core::Image& glImage, const core::Image& vkImage,
                                 const core::Comparison& cmp, core::Backend* gl, core::Backend* vk) {
    if (cmp.sizeMismatch || (cmp.colorExact() && cmp.depthExact())) return "";
    std::string out;
    auto one = [&](const char* what, int x, int y) {
        char head[128];
        std::snprintf(head, sizeof head, "%s (%d, %d) from the top:\n", what, x, y);
        out += head;
        out += "  gl " + pixelText(glImage, x, y);
        if (gl) out += ", last written by " + drawText(frame, lastWriter(frame, *gl, glImage, x, y));
        out += "\n  vk " + pixelText(vkImage, x, y);
        if (vk) out += ", last written by " + drawText(frame, lastWriter(frame, *vk, vkImage, x, y));
        out += "\n";
    };
    if (!cmp.colorExact()) {
        char what[64];
        std::snprintf(what, sizeof what, "worst pixel (%d LSB)", cmp.worstDiff);
        one(what, cmp.worstX, cmp.worstY);
    }
    if (!cmp.depthExact() && (cmp.colorExact() || cmp.worstDepthX != cmp.worstX || cmp.worstDepthY != cmp.worstY))
        one("worst depth", cmp.worstDepthX, cmp.worstDepthY);
    // The prefixes left the backends holding another frame: draw the whole frame again so that a
    // later readback() sees what the caller rendered.
    core::Image scratch;
    if (gl) (void)gl->render(frame, scratch);
    if (vk) (void)vk->render(frame, scratch);
    return out;
}

}  // namespace lockstep::app
