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

#include "app/bisect.h"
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
    if (auto dd = depthDiffPng(gi, vi, r.worstDepth, &r.depthSteps); !dd.empty()) r.images["depth-diff"] = base64(dd);
    return out;
}

Json environmentOf(const backend_gl::GlBackend& gl, const backend_vk::VkBackend& vk, bool textbookShader) {
    auto env = [](const char* k) { const char* v = std::getenv(k); return std::string(v ? v : "(unset)"); };
    const core::DeviceInfo g = gl.device(), v = vk.device();
    return Json{{"gl", {{"driver", g.driver}, {"renderer", g.renderer}, {"api", g.api}}},
                {"vk", {{"driver", v.driver}, {"renderer", v.renderer}, {"api", v.api}, {"shader", textbookShader ? "textbook" : "exact"}}},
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
    sendLine({{"type", "hello"}, {"environment", environmentOf(*gl, *vk, o.textbookShader)}});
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
