// app/conform_worker.cpp — renders cases on both backends; see conform_worker.h.
#include "app/conform_worker.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

#include "app/commands.h"
#include "app/report.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/image.h"
#include "core/io/case_file.h"
#include "core/trace.h"

namespace lockstep::app {

namespace {

using Json = nlohmann::json;

int gProtocolFd = -1;

void sendLine(const Json& j) {
    const std::string s = j.dump() + "\n";
    std::size_t done = 0;
    while (done < s.size()) {
        const ssize_t n = ::write(gProtocolFd, s.data() + done, s.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) std::_Exit(kFailure);  // the runner is gone
        done += std::size_t(n);
    }
}

std::string hookFor(const std::string& caseName) {
    const char* v = std::getenv("LOCKSTEP_CONFORM_TEST_HOOK");
    if (!v) return "";
    std::stringstream ss(v);
    for (std::string item; std::getline(ss, item, ',');) {
        const auto colon = item.find(':');
        if (colon != std::string::npos && item.substr(colon + 1) == caseName) return item.substr(0, colon);
    }
    return "";
}

std::string flatName(const std::string& name) {
    std::string n = name;
    for (char& ch : n) if (ch == '/') ch = '~';
    return n;
}

core::Status saveGlImage(const std::string& dir, const std::string& name, const core::Image& im) {
    const std::string base = dir + "/" + flatName(name);
    LOCKSTEP_TRY(core::writeColorPng(im, base + ".png"));
    std::FILE* f = std::fopen((base + ".depth").c_str(), "wb");
    if (!f) return core::Status::error(base + ".depth: cannot create");
    const std::int32_t wh[2] = {im.width, im.height};
    const bool ok = std::fwrite(wh, sizeof wh, 1, f) == 1 && std::fwrite(im.depth.data(), sizeof(float), im.depth.size(), f) == im.depth.size();
    return std::fclose(f) == 0 && ok ? core::Status{} : core::Status::error(base + ".depth: write failed");
}

std::uint32_t d24(float d) { return std::uint32_t(std::lround(double(std::clamp(d, 0.0f, 1.0f)) * 16777215.0)); }

// Depth difference in D24 steps, amplified so that a one-step difference is visible: black where
// equal, then a log ramp from dark red (1 step) to yellow-white (the largest difference).
std::vector<std::uint8_t> depthDiffPng(const core::Image& a, const core::Image& b, Json& worst) {
    worst = Json::array();
    if (a.width != b.width || a.height != b.height || a.depth.empty()) return {};
    std::vector<std::uint32_t> diff(a.depth.size());
    std::uint32_t maxDiff = 0;
    for (std::size_t i = 0; i < diff.size(); i++) {
        const std::uint32_t x = d24(a.depth[i]), y = d24(b.depth[i]);
        diff[i] = x > y ? x - y : y - x;
        maxDiff = std::max(maxDiff, diff[i]);
    }
    if (maxDiff == 0) return {};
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

Json vec(const glm::vec4& v) { return Json{v.x, v.y, v.z, v.w}; }

const char* cullName(core::CullMode m) {
    switch (m) { case core::CullMode::None: return "disabled"; case core::CullMode::Front: return "GL_FRONT"; case core::CullMode::Back: return "GL_BACK"; default: return "GL_FRONT_AND_BACK"; }
}
const char* polyName(core::PolygonMode m) { return m == core::PolygonMode::Fill ? "GL_FILL" : m == core::PolygonMode::Line ? "GL_LINE" : "GL_POINT"; }
int blendIdx(core::BlendFactor f) { return int(f); }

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

struct Outcome {
    std::string outcome;  // pass, fail, crash
    std::string knownFailure;
    CaseResult r;
};

Outcome runCase(const core::io::Case& c, const std::vector<core::io::Expectation>& expectations, const WorkerOptions& o, int attempt,
                backend_gl::GlBackend& gl, backend_vk::VkBackend& vk) {
    Outcome out;
    CaseResult& r = out.r;
    r.name = c.name;
    r.section = c.section;
    r.file = c.file;
    r.description = c.description;
    core::Tolerance tol = c.tolerance;
    r.toleranceSource = "case";
    for (const auto& e : expectations)
        if (e.caseName == c.name && (e.driver == "*" || e.driver == o.glDriver)) {
            if (e.knownFailure) { out.knownFailure = e.why + " (measured: " + e.measured + ")"; continue; }
            tol = e.tolerance;
            r.toleranceSource = "expectations: " + e.why + " (measured: " + e.measured + ")";
        }
    r.tolerance = tol.describe();
    const std::string hook = hookFor(c.name);
    if (hook == "crash") {
        const rlimit none{0, 0};
        ::setrlimit(RLIMIT_CORE, &none);
        std::abort();
    }
    if (hook == "hang") for (;;) ::pause();

    core::Image gi, vi;
    const auto t0 = std::chrono::steady_clock::now();
    core::Status s = gl.render(c.frame, gi);
    const auto t1 = std::chrono::steady_clock::now();
    r.glMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
    if (!s) { out.outcome = "crash"; r.message = "GL: " + s.message(); return out; }
    if (!o.saveGl.empty())
        if (core::Status w = saveGlImage(o.saveGl, c.name, gi); !w) { out.outcome = "crash"; r.message = w.message(); return out; }
    const std::size_t before = vk.validationMessageCount();
    s = vk.render(c.frame, vi);
    r.vkMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    if (!s) { out.outcome = "crash"; r.message = "Vulkan: " + s.message(); r.images["gl"] = base64(core::encodeColorPng(gi)); return out; }
    const core::Comparison cmp = core::compare(gi, vi, tol);
    for (int i = 0; i < 4; i++) r.maxChannelDiff[i] = cmp.maxChannelDiff[i];
    r.colorPixelsDiffering = cmp.colorPixelsDiffering;
    r.colorPixelsFailing = cmp.colorPixelsFailing;
    r.maxDepthDiff = cmp.maxDepthDiff;
    r.depthPixelsDiffering = cmp.depthPixelsDiffering;
    r.depthPixelsFailing = cmp.depthPixelsFailing;
    std::string why;
    if (!cmp.colorPass) {
        why += "colour beyond tolerance";
        if (cmp.worstX >= 0) {  // the worst pixel, so nobody has to decode the PNGs to find it
            const std::uint8_t *g = gi.pixel(cmp.worstX, cmp.worstY), *v = vi.pixel(cmp.worstX, cmp.worstY);
            char buf[160];
            std::snprintf(buf, sizeof buf, " (worst pixel (%d, %d) from the top: GL %d,%d,%d,%d, VK %d,%d,%d,%d)", cmp.worstX, cmp.worstY, g[0], g[1], g[2],
                          g[3], v[0], v[1], v[2], v[3]);
            why += buf;
        }
        why += "; ";
    }
    if (!cmp.depthPass) {
        why += "depth beyond tolerance";
        if (cmp.worstDepthX >= 0) {
            char buf[160];
            std::snprintf(buf, sizeof buf, " (worst depth (%d, %d) from the top: GL %.9g, VK %.9g)", cmp.worstDepthX, cmp.worstDepthY,
                          double(gi.depthAt(cmp.worstDepthX, cmp.worstDepthY)), double(vi.depthAt(cmp.worstDepthX, cmp.worstDepthY)));
            why += buf;
        }
        why += "; ";
    }
    if (vk.validationMessageCount() != before)
        why += std::to_string(vk.validationMessageCount() - before) + " validation messages (first: " + vk.validationMessages()[before] + "); ";
    for (const auto& p : c.pixelProbes) {
        Json pj{{"kind", "pixel"}, {"x", p.x}, {"y", p.y}, {"expected", Json{p.rgba[0], p.rgba[1], p.rgba[2], p.rgba[3]}}, {"tolerance", p.tolerance}};
        for (const core::Image* im : {&gi, &vi}) {
            const bool inside = p.x >= 0 && p.y >= 0 && p.x < im->width && p.y < im->height;
            const char* side = im == &gi ? "gl" : "vk";
            bool ok = inside;
            Json v = Json::array();
            if (inside) {
                const std::uint8_t* px = im->pixel(p.x, p.y);
                for (int ch = 0; ch < 4; ch++) { v.push_back(px[ch]); ok = ok && std::abs(int(px[ch]) - p.rgba[ch]) <= p.tolerance; }
            }
            pj[side] = v;
            pj[std::string(side) + "Pass"] = ok;
            if (!ok) {
                char buf[200];
                std::snprintf(buf, sizeof buf, "%s pixel (%d,%d) is %s, expected %d,%d,%d,%d ±%d", im == &gi ? "GL" : "VK", p.x, p.y, v.dump().c_str(),
                              p.rgba[0], p.rgba[1], p.rgba[2], p.rgba[3], p.tolerance);
                r.probeFailures.push_back(buf);
            }
        }
        r.probes.push_back(pj);
    }
    for (const auto& p : c.depthProbes) {
        Json pj{{"kind", "depth"}, {"x", p.x}, {"y", p.y}, {"expected", p.value}, {"expectedD24", d24(p.value)}, {"tolerance", p.tolerance}};
        for (const core::Image* im : {&gi, &vi}) {
            const bool inside = p.x >= 0 && p.y >= 0 && p.x < im->width && p.y < im->height;
            const char* side = im == &gi ? "gl" : "vk";
            const float d = inside ? im->depthAt(p.x, p.y) : -1.0f;
            const bool ok = inside && std::fabs(d - p.value) <= p.tolerance;
            pj[side] = d;
            pj[std::string(side) + "D24"] = d24(d);
            pj[std::string(side) + "Pass"] = ok;
            if (!ok) {
                char buf[200];
                std::snprintf(buf, sizeof buf, "%s depth (%d,%d) is %.9g, expected %.9g ±%g", im == &gi ? "GL" : "VK", p.x, p.y, double(d), double(p.value), double(p.tolerance));
                r.probeFailures.push_back(buf);
            }
        }
        r.probes.push_back(pj);
    }
    if (!r.probeFailures.empty()) why += std::to_string(r.probeFailures.size()) + " probe(s) off; ";
    if (hook == "fail" || (hook == "fail-once" && attempt == 0)) why += "forced by the test hook LOCKSTEP_CONFORM_TEST_HOOK=" + hook + "; ";
    if (why.empty()) {
        out.outcome = "pass";
        r.match = cmp.colorExact() && cmp.depthExact() ? "exact" : "within";
    } else {
        out.outcome = "fail";
        r.message = why.substr(0, why.size() - 2);
        if (o.bisect && (!cmp.colorPass || !cmp.depthPass)) r.bisect = bisect(c.frame, tol, gl, vk);
    }
    r.images["gl"] = base64(core::encodeColorPng(gi));
    r.images["vk"] = base64(core::encodeColorPng(vi));
    r.images["diff"] = base64(core::encodeDiffPng(gi, vi));
    r.images["mask"] = base64(core::encodeErrorMaskPng(gi, vi, tol));
    r.images["gl-depth"] = base64(core::encodeDepthPng(gi));
    r.images["vk-depth"] = base64(core::encodeDepthPng(vi));
    if (auto dd = depthDiffPng(gi, vi, r.worstDepth); !dd.empty()) r.images["depth-diff"] = base64(dd);
    return out;
}

Json environmentOf(const backend_gl::GlBackend& gl, const backend_vk::VkBackend& vk) {
    auto env = [](const char* k) { const char* v = std::getenv(k); return std::string(v ? v : "(unset)"); };
    const core::DeviceInfo g = gl.device(), v = vk.device();
    return Json{{"gl", {{"driver", g.driver}, {"renderer", g.renderer}, {"api", g.api}}},
                {"vk", {{"driver", v.driver}, {"renderer", v.renderer}, {"api", v.api}}},
                {"LP_NUM_THREADS", env("LP_NUM_THREADS")}, {"GALLIUM_DRIVER", env("GALLIUM_DRIVER")},
                {"MESA_LOADER_DRIVER_OVERRIDE", env("MESA_LOADER_DRIVER_OVERRIDE")}, {"cpus", long(::sysconf(_SC_NPROCESSORS_ONLN))}};
}

}  // namespace

int runWorker(const WorkerOptions& o) {
    gProtocolFd = ::dup(1);
    ::dup2(2, 1);
    std::signal(SIGINT, SIG_IGN);
    backend_gl::GlDriver driver;
    if (core::Status s = backend_gl::parseGlDriver(o.glDriver, driver); !s) { sendLine({{"type", "fatal"}, {"message", "--gl-driver: " + s.message()}}); return kBadInput; }
    std::vector<core::io::Expectation> expectations;
    if (!o.expectations.empty()) {
        core::Status s;
        try { s = core::io::loadExpectations(o.expectations, expectations); } catch (const std::exception& e) { s = core::Status::error(o.expectations + ": " + e.what()); }
        if (!s) { sendLine({{"type", "fatal"}, {"message", s.message()}}); return kBadInput; }
    }
    std::unique_ptr<backend_gl::GlBackend> gl;
    if (core::Status s = backend_gl::createGlBackend(driver, gl); !s) { sendLine({{"type", "fatal"}, {"message", "GL: " + s.message()}}); return kFailure; }
    std::unique_ptr<backend_vk::VkBackend> vk;
    backend_vk::VkOptions opt;
    opt.validation = true;
    opt.textbookShader = o.textbookShader;
    if (core::Status s = backend_vk::createVkBackend(opt, vk); !s) { sendLine({{"type", "fatal"}, {"message", "Vulkan: " + s.message()}}); return kFailure; }
    sendLine({{"type", "hello"}, {"environment", environmentOf(*gl, *vk)}});
    for (std::string line; std::getline(std::cin, line);) {
        int attempt = 0, used = 0;
        if (std::sscanf(line.c_str(), "RUN %d %n", &attempt, &used) != 1 || used == 0) { sendLine({{"type", "fatal"}, {"message", "worker: bad request '" + line + "'"}}); return kFailure; }
        const std::string file = line.substr(std::size_t(used));
        core::io::Case c;
        core::Status s;
        try { s = core::io::loadCase(file, c); } catch (const std::exception& e) { s = core::Status::error(file + ": " + e.what()); }
        Outcome out;
        if (!s) {
            out.outcome = "crash";
            out.r.file = file;
            out.r.message = "the case file cannot be read: " + s.message();
        } else {
            out = runCase(c, expectations, o, attempt, *gl, *vk);
        }
        sendLine({{"type", "result"}, {"outcome", out.outcome}, {"knownFailure", out.knownFailure}, {"result", toJson(out.r)}});
    }
    return kOk;
}

}  // namespace lockstep::app
