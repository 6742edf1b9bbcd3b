// app/bisect.cpp — see bisect.h.
#include "app/bisect.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "app/report.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/trace.h"

namespace lockstep::app {

using Json = nlohmann::json;

namespace {

Json vec(const glm::vec4& v) { return Json{v.x, v.y, v.z, v.w}; }

const char* cullName(core::CullMode m) {
    switch (m) { case core::CullMode::None: return "disabled"; case core::CullMode::Front: return "GL_FRONT"; case core::CullMode::Back: return "GL_BACK"; default: return "GL_FRONT_AND_BACK"; }
}
const char* polyName(core::PolygonMode m) { return m == core::PolygonMode::Fill ? "GL_FILL" : m == core::PolygonMode::Line ? "GL_LINE" : "GL_POINT"; }
int blendIdx(core::BlendFactor f) { return int(f); }

struct Rendered {
    core::Image gl, vk;
    core::Status status;
    std::string side;
};

Rendered renderBoth(const core::Frame& f, backend_gl::GlBackend& gl, backend_vk::VkBackend& vk) {
    Rendered r;
    r.status = gl.render(f, r.gl);
    if (!r.status) { r.side = "GL"; return r; }
    r.status = vk.render(f, r.vk);
    if (!r.status) r.side = "Vulkan";
    return r;
}

// The calls of `with` that are not in its common prefix and suffix with `without`: what one more
// draw added to a frame's call sequence (at most 300 lines).
std::vector<std::string> addedCalls(const core::Trace& without, const core::Trace& with) {
    const std::vector<std::string> a = without.lines();
    const std::vector<std::string> b = with.lines();
    std::size_t p = 0;
    while (p < a.size() && p < b.size() && a[p] == b[p]) p++;
    std::size_t s = 0;
    while (s < a.size() - p && s < b.size() - p && a[a.size() - 1 - s] == b[b.size() - 1 - s]) s++;
    std::vector<std::string> out(b.begin() + long(p), b.end() - long(s));
    if (out.size() > 300) { out.resize(300); out.push_back("… (more calls)"); }
    return out;
}

}  // namespace

std::uint32_t d24(float d) { return std::uint32_t(std::lround(double(std::clamp(d, 0.0f, 1.0f)) * 16777215.0)); }

// Depth difference in D24 steps, amplified so that a one-step difference is visible: black where
// equal, then a log ramp from dark red (1 step) to yellow-white (the largest difference).
std::vector<std::uint8_t> depthDiffPng(const core::Image& a, const core::Image& b, Json& worst, Json* steps) {
    worst = Json::array();
    if (steps) *steps = Json();
    if (a.width != b.width || a.height != b.height || a.depth.empty()) return {};
    std::vector<std::uint32_t> diff(a.depth.size());
    std::uint32_t maxDiff = 0;
    for (std::size_t i = 0; i < diff.size(); i++) {
        const std::uint32_t x = d24(a.depth[i]), y = d24(b.depth[i]);
        diff[i] = x > y ? x - y : y - x;
        maxDiff = std::max(maxDiff, diff[i]);
    }
    if (maxDiff == 0) return {};
    if (steps) {
        std::size_t pixels = 0, lower = 0, higher = 0;
        std::map<std::string, std::size_t> by;
        for (std::size_t i = 0; i < diff.size(); i++) {
            if (!diff[i]) continue;
            pixels++;
            (d24(a.depth[i]) < d24(b.depth[i]) ? lower : higher)++;
            by[diff[i] >= 9 ? "9+" : std::to_string(diff[i])]++;
        }
        *steps = Json{{"pixels", pixels}, {"aLower", lower}, {"aHigher", higher}, {"maxSteps", maxDiff}, {"bySteps", by}};
    }
    std::vector<std::size_t> order(diff.size());
    for (std::size_t i = 0; i < order.size(); i++) order[i] = i;
    const std::size_t k = std::min<std::size_t>(8, order.size());
    std::partial_sort(order.begin(), order.begin() + long(k), order.end(), [&](std::size_t p, std::size_t q) { return diff[p] > diff[q] || (diff[p] == diff[q] && p < q); });
    for (std::size_t i = 0; i < k && diff[order[i]] > 0; i++) {
        const std::size_t p = order[i];
        worst.push_back(Json{{"x", int(p % std::size_t(a.width))}, {"y", int(p / std::size_t(a.width))}, {"gl", d24(a.depth[p])}, {"vk", d24(b.depth[p])}, {"diff", diff[p]}});
    }
    core::Image v;
    v.resize(a.width, a.height);
    const double top = std::log2(1.0 + maxDiff);
    for (std::size_t i = 0; i < diff.size(); i++) {
        std::uint8_t* px = &v.rgba[i * 4];
        px[3] = 255;
        if (!diff[i]) continue;
        const double t = top > 0 ? std::log2(1.0 + diff[i]) / top : 1.0;  // (0, 1]
        px[0] = std::uint8_t(96 + 159 * std::min(1.0, t * 1.5));
        px[1] = std::uint8_t(255 * std::max(0.0, t * 1.5 - 0.5));
        px[2] = std::uint8_t(255 * std::max(0.0, t * 2.0 - 1.0));
    }
    return core::encodeColorPng(v);
}

// The draw as the Frame gives it to both backends, in GL's terms.
Json drawState(const core::Draw& d) {
    const core::RenderState& s = d.state;
    Json j{{"node", d.name}, {"mesh", d.mesh ? d.mesh->name : ""}, {"mode", d.mesh ? core::primName(d.mesh->mode) : ""},
           {"vertices", d.mesh ? d.mesh->vertexCount() : 0}, {"submission", core::submissionName(d.submission)},
           {"depthTest", s.depthTest}, {"depthFunc", core::compareFuncName(s.depthFunc)}, {"depthMask", s.depthMask}, {"cull", cullName(s.cull)},
           {"frontFace", s.frontFace == core::FrontFace::CCW ? "GL_CCW" : "GL_CW"}, {"shadeModel", s.shadeModel == core::ShadeModel::Smooth ? "GL_SMOOTH" : "GL_FLAT"},
           {"lighting", s.lighting}, {"normalize", s.normalize}, {"rescaleNormal", s.rescaleNormal}, {"blend", s.blend},
           {"blendFunc", Json{blendIdx(s.blendSrc), blendIdx(s.blendDst)}}, {"alphaTest", s.alphaTest}, {"alphaFunc", core::compareFuncName(s.alphaFunc)},
           {"alphaRef", s.alphaRef}, {"pointSize", s.pointSize}, {"lineWidth", s.lineWidth}, {"polygonMode", Json{polyName(s.polygonFront), polyName(s.polygonBack)}},
           {"polygonOffset", Json{s.polygonOffsetFill, s.polygonOffsetLine, s.polygonOffsetPoint, s.polygonOffsetFactor, s.polygonOffsetUnits}},
           {"color", vec(s.color)}, {"frontDiffuse", vec(d.front.diffuse)}, {"frontAmbient", vec(d.front.ambient)}, {"frontSpecular", vec(d.front.specular)},
           {"frontEmission", vec(d.front.emission)}, {"shininess", d.front.shininess}, {"texture", d.texture ? d.texture->name : ""}, {"chainLevels", d.chain.size()}};
    return j;
}

// The first draw after which the buffers are beyond tolerance, rendering prefixes of the draws;
// then that draw's state and the calls each backend made for it (traced: the frame with the
// draws before it, and with it).
Json bisect(const core::Frame& frame, const core::Tolerance& tol, backend_gl::GlBackend& gl, backend_vk::VkBackend& vk) {
    for (std::size_t k = 1; k <= frame.draws.size(); k++) {
        core::Frame f = frame;
        f.draws.resize(k);
        Rendered r = renderBoth(f, gl, vk);
        if (!r.status) return Json{{"error", r.side + ": " + r.status.message()}};
        const core::Comparison cmp = core::compare(r.gl, r.vk, tol);
        if (cmp.pass()) continue;
        const core::Draw& d = frame.draws[k - 1];
        Json worst;
        Json images{{"gl", base64(core::encodeColorPng(r.gl))}, {"vk", base64(core::encodeColorPng(r.vk))}, {"diff", base64(core::encodeDiffPng(r.gl, r.vk))}};
        if (auto dd = depthDiffPng(r.gl, r.vk, worst); !dd.empty()) images["depth-diff"] = base64(dd);
        core::Frame before = frame;
        before.draws.resize(k - 1);
        core::Trace gl0, vk0, gl1, vk1;
        gl.setTrace(&gl0); vk.setTrace(&vk0);
        Rendered r0 = renderBoth(before, gl, vk);
        gl.setTrace(&gl1); vk.setTrace(&vk1);
        Rendered r1 = renderBoth(f, gl, vk);
        gl.setTrace(nullptr); vk.setTrace(nullptr);
        Json out{{"draw", int(k - 1)}, {"draws", frame.draws.size()}, {"name", d.name}, {"state", drawState(d)},
                 {"colorPixelsFailing", cmp.colorPixelsFailing}, {"depthPixelsFailing", cmp.depthPixelsFailing},
                 {"maxChannelDiff", Json{cmp.maxChannelDiff[0], cmp.maxChannelDiff[1], cmp.maxChannelDiff[2], cmp.maxChannelDiff[3]}},
                 {"maxDepthDiff", cmp.maxDepthDiff}, {"worstDepth", worst}, {"images", images}};
        if (r0.status && r1.status) { out["glCalls"] = addedCalls(gl0, gl1); out["vkCalls"] = addedCalls(vk0, vk1); }
        return out;
    }
    return Json{{"note", "every prefix of the draws is within tolerance"}};
}

namespace {

// A value for people: numbers with 6 significant digits, arrays without the JSON quotes.
std::string text(const Json& v) {
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number_float()) { char b[32]; std::snprintf(b, sizeof b, "%.6g", v.get<double>()); return b; }
    if (v.is_array()) {
        std::string s = "(";
        for (std::size_t i = 0; i < v.size(); i++) s += (i ? ", " : "") + text(v[i]);
        return s + ")";
    }
    return v.dump();
}

std::string listOf(const Json& a) {
    std::string s;
    if (a.is_array()) for (const Json& v : a) s += (s.empty() ? "" : ", ") + (v.is_string() ? v.get<std::string>() : v.dump());
    return s;
}

}  // namespace

std::string describeBisect(const Json& b, std::size_t maxCalls) {
    if (!b.is_object()) return "";
    if (b.contains("error")) return "bisect  could not render a prefix: " + b.value("error", "") + "\n";
    if (!b.contains("draw")) return "bisect  " + b.value("note", std::string("nothing to say")) + "\n";
    const Json& st = b["state"];
    char line[512];
    std::snprintf(line, sizeof line, "bisect  draw %d of %d, '%s', is the first after which the buffers differ:\n", b.value("draw", -1), b.value("draws", 0),
                  b.value("name", "").c_str());
    std::string out = line;
    std::snprintf(line, sizeof line, "        %zu colour pixels beyond tolerance (max channel difference %s), %zu depth pixels (max %.9g)\n",
                  b.value("colorPixelsFailing", std::size_t(0)), listOf(b.value("maxChannelDiff", Json::array())).c_str(), b.value("depthPixelsFailing", std::size_t(0)),
                  b.value("maxDepthDiff", 0.0));
    out += line;
    if (const Json w = b.value("worstDepth", Json::array()); w.is_array() && !w.empty()) {
        std::snprintf(line, sizeof line, "        worst depth (%d, %d) from the top: GL D24 %u, VK D24 %u (%u steps)\n", w[0].value("x", 0), w[0].value("y", 0),
                      w[0].value("gl", 0u), w[0].value("vk", 0u), w[0].value("diff", 0u));
        out += line;
    }
    out += "  state (the same Frame draw on both sides):\n";
    std::string kv;
    for (auto it = st.begin(); it != st.end(); ++it) {
        if (it.value().is_string() && it.value().get<std::string>().empty()) continue;  // e.g. no texture
        const std::string item = it.key() + " " + text(it.value());
        if (kv.size() + item.size() > 100) { out += "    " + kv + "\n"; kv.clear(); }
        kv += (kv.empty() ? "" : "; ") + item;
    }
    if (!kv.empty()) out += "    " + kv + "\n";
    for (const auto& [key, title] : {std::pair{"glCalls", "GL calls for this draw"}, std::pair{"vkCalls", "Vulkan commands for this draw"}}) {
        const Json calls = b.value(key, Json::array());
        if (!calls.is_array()) continue;
        out += "  " + std::string(title) + " (" + std::to_string(calls.size()) + "):\n";
        for (std::size_t i = 0; i < calls.size() && i < maxCalls; i++) out += "    " + calls[i].get<std::string>() + "\n";
        if (calls.size() > maxCalls) out += "    … " + std::to_string(calls.size() - maxCalls) + " more (all in bisect.json)\n";
    }
    return out;
}

}  // namespace lockstep::app
