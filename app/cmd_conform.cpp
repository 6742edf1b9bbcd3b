// app/cmd_conform.cpp — `lockstep conform`, `lockstep lint`, `lockstep report`.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "app/commands.h"
#include "app/report.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/image.h"
#include "core/io/case_file.h"

namespace lockstep::app {

namespace {

using Json = nlohmann::json;

struct ConformArgs {
    std::vector<std::string> paths;
    std::string report;
    std::string results;        // write results.json here (used by --jobs children)
    std::string glDriver = "osmesa";
    std::string expectations;   // default: <first dir>/expectations.json if present
    std::string shard;          // "I/N"
    std::string saveGl;         // folder: GL colour PNG + raw float depth per case (for `lockstep agreement`)
    int jobs = 1;
    bool quiet = false;
};

bool parseShard(const std::string& s, int& i, int& n) {
    int used = 0;
    if (std::sscanf(s.c_str(), "%d/%d%n", &i, &n, &used) != 2 || used != int(s.size())) return false;
    return n >= 1 && i >= 0 && i < n;
}

std::vector<std::string> defaultPaths() {
    if (std::filesystem::is_directory("tests/cases")) return {"tests/cases"};
    return {};
}

int usage(const std::string& cmd, const std::string& msg) {
    std::fprintf(stderr, "lockstep %s: %s\n", cmd.c_str(), msg.c_str());
    return kBadInput;
}

class Progress {
public:
    Progress(std::size_t total, bool quiet) : total_(total), quiet_(quiet), tty_(::isatty(2)) {}
    void step(std::size_t done, const std::string& name, std::size_t failed) {
        if (quiet_) return;
        if (tty_) {
            const int width = 30, filled = total_ ? int(width * done / total_) : width;
            std::fprintf(stderr, "\r[%s%s] %zu/%zu  %zu failed  %-40.40s", std::string(std::size_t(filled), '#').c_str(),
                         std::string(std::size_t(width - filled), '.').c_str(), done, total_, failed, name.c_str());
            if (done == total_) std::fprintf(stderr, "\n");
        } else if (done == total_ || (total_ >= 10 && done % (total_ / 10) == 0)) {
            std::fprintf(stderr, "conform: %zu/%zu cases, %zu failed\n", done, total_, failed);
        }
    }
private:
    std::size_t total_;
    bool quiet_, tty_;
};

Json environment(const backend_gl::GlBackend& gl, const backend_vk::VkBackend& vk, const std::string& shard) {
    auto env = [](const char* k) { const char* v = std::getenv(k); return std::string(v ? v : "(unset)"); };
    const core::DeviceInfo g = gl.device(), v = vk.device();
    return Json{{"gl", {{"driver", g.driver}, {"renderer", g.renderer}, {"api", g.api}}},
                {"vk", {{"driver", v.driver}, {"renderer", v.renderer}, {"api", v.api}}},
                {"LP_NUM_THREADS", env("LP_NUM_THREADS")}, {"GALLIUM_DRIVER", env("GALLIUM_DRIVER")},
                {"cpus", long(::sysconf(_SC_NPROCESSORS_ONLN))}, {"shard", shard}};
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

CaseResult runCase(const core::io::Case& c, const std::vector<core::io::Expectation>& expectations, const std::string& driver,
                   backend_gl::GlBackend& gl, backend_vk::VkBackend& vk, const std::string& saveGl) {
    CaseResult r;
    r.name = c.name;
    r.section = c.section;
    r.file = c.file;
    r.description = c.description;
    core::Tolerance tol = c.tolerance;
    r.toleranceSource = "case";
    const core::io::Expectation* known = nullptr;
    for (const auto& e : expectations)
        if (e.caseName == c.name && (e.driver == "*" || e.driver == driver)) {
            if (e.knownFailure) { known = &e; continue; }
            tol = e.tolerance;
            r.toleranceSource = "expectations: " + e.why + " (measured: " + e.measured + ")";
        }
    r.tolerance = tol.describe();
    core::Image gi, vi;
    const auto t0 = std::chrono::steady_clock::now();
    core::Status s = gl.render(c.frame, gi);
    const auto t1 = std::chrono::steady_clock::now();
    r.glMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
    if (!s) { r.status = "error"; r.message = "GL: " + s.message(); return r; }
    if (!saveGl.empty())
        if (core::Status w = saveGlImage(saveGl, c.name, gi); !w) { r.status = "error"; r.message = w.message(); return r; }
    const std::size_t before = vk.validationMessageCount();
    s = vk.render(c.frame, vi);
    r.vkMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    if (!s) { r.status = "error"; r.message = "Vulkan: " + s.message(); r.images["gl"] = base64(core::encodeColorPng(gi)); return r; }
    const core::Comparison cmp = core::compare(gi, vi, tol);
    for (int i = 0; i < 4; i++) r.maxChannelDiff[i] = cmp.maxChannelDiff[i];
    r.colorPixelsDiffering = cmp.colorPixelsDiffering;
    r.colorPixelsFailing = cmp.colorPixelsFailing;
    r.maxDepthDiff = cmp.maxDepthDiff;
    r.depthPixelsDiffering = cmp.depthPixelsDiffering;
    r.depthPixelsFailing = cmp.depthPixelsFailing;
    std::string why;
    if (!cmp.colorPass) why += "colour beyond tolerance; ";
    if (!cmp.depthPass) why += "depth beyond tolerance; ";
    if (vk.validationMessageCount() != before) {
        why += std::to_string(vk.validationMessageCount() - before) + " validation messages (first: " + vk.validationMessages()[before] + "); ";
    }
    for (const auto& p : c.pixelProbes)
        for (const core::Image* im : {&gi, &vi}) {
            const std::uint8_t* px = im->pixel(p.x, p.y);
            for (int ch = 0; ch < 4; ch++)
                if (std::abs(int(px[ch]) - p.rgba[ch]) > p.tolerance) {
                    char buf[200];
                    std::snprintf(buf, sizeof buf, "%s pixel (%d,%d) is %d,%d,%d,%d, expected %d,%d,%d,%d ±%d", im == &gi ? "GL" : "VK", p.x, p.y,
                                  px[0], px[1], px[2], px[3], p.rgba[0], p.rgba[1], p.rgba[2], p.rgba[3], p.tolerance);
                    r.probeFailures.push_back(buf);
                    break;
                }
        }
    for (const auto& p : c.depthProbes)
        for (const core::Image* im : {&gi, &vi}) {
            const float d = im->depthAt(p.x, p.y);
            if (!(std::fabs(d - p.value) <= p.tolerance)) {
                char buf[200];
                std::snprintf(buf, sizeof buf, "%s depth (%d,%d) is %.9g, expected %.9g ±%g", im == &gi ? "GL" : "VK", p.x, p.y, double(d), double(p.value), double(p.tolerance));
                r.probeFailures.push_back(buf);
            }
        }
    if (!r.probeFailures.empty()) why += std::to_string(r.probeFailures.size()) + " probe(s) off; ";
    if (why.empty()) {
        r.status = cmp.colorExact() && cmp.depthExact() ? "exact" : "within";
        if (known) {
            r.status = "failed";
            r.message = "passes now, but tests/cases/expectations.json lists it as a known failure: remove that entry";
        }
    } else if (known) {
        r.status = "known";
        r.message = "known failure: " + known->why + " (measured: " + known->measured + "); now: " + why.substr(0, why.size() - 2);
        r.toleranceSource = "expectations: known failure";
    } else {
        r.status = "failed";
        r.message = why.substr(0, why.size() - 2);
    }
    r.images["gl"] = base64(core::encodeColorPng(gi));
    r.images["vk"] = base64(core::encodeColorPng(vi));
    r.images["diff"] = base64(core::encodeDiffPng(gi, vi));
    r.images["mask"] = base64(core::encodeErrorMaskPng(gi, vi, tol));
    r.images["gl-depth"] = base64(core::encodeDepthPng(gi));
    r.images["vk-depth"] = base64(core::encodeDepthPng(vi));
    return r;
}

// --jobs N: run N children of this binary, each with --shard k/N, and merge their results.
int runJobs(const ConformArgs& a, Results& merged) {
    std::vector<pid_t> children;
    std::vector<std::string> files;
    const std::string tmp = std::filesystem::temp_directory_path() / ("lockstep-conform-" + std::to_string(::getpid()));
    std::filesystem::create_directories(tmp);
    for (int k = 0; k < a.jobs; k++) {
        const std::string out = tmp + "/results-" + std::to_string(k) + ".json";
        files.push_back(out);
        std::vector<std::string> argv = {"/proc/self/exe", "conform", "--quiet", "--results", out, "--shard", std::to_string(k) + "/" + std::to_string(a.jobs),
                                         "--gl-driver", a.glDriver};
        if (!a.expectations.empty()) { argv.push_back("--expectations"); argv.push_back(a.expectations); }
        if (!a.saveGl.empty()) { argv.push_back("--save-gl"); argv.push_back(a.saveGl); }
        for (const auto& p : a.paths) argv.push_back(p);
        const pid_t pid = ::fork();
        if (pid == 0) {
            std::vector<char*> cargv;
            for (auto& s : argv) cargv.push_back(s.data());
            cargv.push_back(nullptr);
            ::execv("/proc/self/exe", cargv.data());
            std::_Exit(kFailure);
        }
        if (pid < 0) return usage("conform", "cannot start a job process");
        children.push_back(pid);
    }
    int worst = kOk;
    for (pid_t pid : children) {
        int st = 0;
        ::waitpid(pid, &st, 0);
        const int code = WIFEXITED(st) ? WEXITSTATUS(st) : kFailure;
        if (code != kOk && code != kMismatch) worst = code;
    }
    if (worst != kOk) { std::filesystem::remove_all(tmp); return worst; }
    for (const auto& f : files) {
        Results part;
        if (core::Status s = readResultsJson(f, part); !s) { std::filesystem::remove_all(tmp); return usage("conform", s.message()); }
        if (merged.environment.is_null()) merged.environment = part.environment;
        merged.environment["jobs"] = a.jobs;
        for (auto& c : part.cases) merged.cases.push_back(std::move(c));
    }
    std::sort(merged.cases.begin(), merged.cases.end(), [](const CaseResult& x, const CaseResult& y) { return x.file < y.file; });
    std::filesystem::remove_all(tmp);
    return kOk;
}

int finish(const ConformArgs& a, const Results& res) {
    if (!a.results.empty())
        if (core::Status s = writeResultsJson(res, a.results); !s) return usage("conform", s.message());
    if (!a.report.empty()) {
        if (core::Status s = writeReport(res, a.report); !s) return usage("conform", s.message());
        if (!a.quiet) std::printf("report: %s/index.html (and results.json, junit.xml)\n", a.report.c_str());
    }
    bool failed = false;
    for (const auto& c : res.cases) failed = failed || c.status == "failed" || c.status == "error";
    if (!a.quiet) {
        for (const auto& c : res.cases)
            if (c.status == "failed" || c.status == "error") std::printf("FAILED %s: %s\n", c.name.c_str(), c.message.c_str());
        std::printf("%s", summaryTable(res.cases).c_str());
    }
    return failed ? kMismatch : kOk;
}

int runConform(ConformArgs a) {
    if (a.paths.empty()) a.paths = defaultPaths();
    if (a.paths.empty()) return usage("conform", "no cases given and no tests/cases folder here");
    int shardI = 0, shardN = 1;
    if (!a.shard.empty() && !parseShard(a.shard, shardI, shardN)) return usage("conform", "--shard '" + a.shard + "': expected I/N with 0 <= I < N");
    if (a.jobs < 1 || a.jobs > 64) return usage("conform", "--jobs must be 1..64");
    backend_gl::GlDriver driver;
    if (core::Status s = backend_gl::parseGlDriver(a.glDriver, driver); !s) return usage("conform", "--gl-driver: " + s.message());
    std::vector<std::string> files;
    if (core::Status s = core::io::findCaseFiles(a.paths, files); !s) return usage("conform", s.message());
    if (a.expectations.empty()) {
        for (const auto& p : a.paths) {
            const std::string e = (std::filesystem::is_directory(p) ? p : std::filesystem::path(p).parent_path().string()) + "/expectations.json";
            if (std::filesystem::is_regular_file(e)) { a.expectations = e; break; }
        }
    }
    std::vector<core::io::Expectation> expectations;
    if (!a.expectations.empty())
        if (core::Status s = core::io::loadExpectations(a.expectations, expectations); !s) return usage("conform", s.message());

    if (a.jobs > 1 && a.shard.empty()) {
        Results res;
        const int code = runJobs(a, res);
        if (code != kOk) return code;
        return finish(a, res);
    }

    // This process's share: case k belongs to shard k % N, in sorted file order.
    if (!a.saveGl.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(a.saveGl, ec);
        if (ec) return usage("conform", "--save-gl '" + a.saveGl + "': cannot create folder");
    }
    std::vector<core::io::Case> cases;
    for (std::size_t k = 0; k < files.size(); k++) {
        if (int(k % std::size_t(shardN)) != shardI) continue;
        core::io::Case c;
        if (core::Status s = core::io::loadCase(files[k], c); !s) return usage("conform", s.message());
        cases.push_back(std::move(c));
    }
    std::unique_ptr<backend_gl::GlBackend> gl;
    if (core::Status s = backend_gl::createGlBackend(driver, gl); !s) { std::fprintf(stderr, "lockstep conform: GL: %s\n", s.message().c_str()); return kFailure; }
    std::unique_ptr<backend_vk::VkBackend> vk;
    backend_vk::VkOptions opt;
    opt.validation = true;
    if (core::Status s = backend_vk::createVkBackend(opt, vk); !s) { std::fprintf(stderr, "lockstep conform: Vulkan: %s\n", s.message().c_str()); return kFailure; }

    Results res;
    res.environment = environment(*gl, *vk, a.shard.empty() ? "0/1" : a.shard);
    res.environment["expectations"] = a.expectations;
    Progress progress(cases.size(), a.quiet);
    std::size_t failed = 0;
    for (std::size_t i = 0; i < cases.size(); i++) {
        res.cases.push_back(runCase(cases[i], expectations, a.glDriver, *gl, *vk, a.saveGl));
        if (res.cases.back().status == "failed" || res.cases.back().status == "error") failed++;
        progress.step(i + 1, cases[i].name, failed);
    }
    return finish(a, res);
}

}  // namespace

void addConform(CLI::App& app, int& result) {
    auto a = std::make_shared<ConformArgs>();
    CLI::App* cmd = app.add_subcommand("conform", "Run declarative cases on both backends and compare them (docs/case-format.md)");
    cmd->add_option("CASES", a->paths, "case files or folders (default: tests/cases)");
    cmd->add_option("--report", a->report, "write index.html, results.json and junit.xml into this folder");
    cmd->add_option("--results", a->results, "write results.json to this file");
    cmd->add_option("--gl-driver", a->glDriver, "osmesa, softpipe, egl or zink")->capture_default_str();
    cmd->add_option("--expectations", a->expectations, "known differences (default: expectations.json beside the cases)");
    cmd->add_option("--jobs", a->jobs, "run in N processes")->capture_default_str();
    cmd->add_option("--shard", a->shard, "run only shard I of N (I/N, 0-based): case k runs in shard k mod N, in sorted file order");
    cmd->add_flag("--quiet", a->quiet, "no progress bar or summary");
    cmd->add_option("--save-gl", a->saveGl, "also save each case's GL colour (PNG) and depth (raw float) into this folder");
    cmd->callback([a, &result] { result = runConform(*a); });

    auto lintPaths = std::make_shared<std::vector<std::string>>();
    CLI::App* lint = app.add_subcommand("lint", "Check case files without rendering: every key and value");
    lint->add_option("CASES", *lintPaths, "case files or folders")->required();
    lint->callback([lintPaths, &result] {
        std::vector<std::string> files;
        if (core::Status s = core::io::findCaseFiles(*lintPaths, files); !s) { result = usage("lint", s.message()); return; }
        int bad = 0;
        for (const auto& f : files) {
            core::io::Case c;
            if (core::Status s = core::io::loadCase(f, c); !s) { std::fprintf(stderr, "%s\n", s.message().c_str()); bad++; }
        }
        std::printf("%zu case files, %d with errors\n", files.size(), bad);
        result = bad ? kBadInput : kOk;
    });

    auto merge = std::make_shared<std::vector<std::string>>();
    auto out = std::make_shared<std::string>();
    CLI::App* rep = app.add_subcommand("report", "Join results.json files of several shards into one report");
    rep->add_option("--merge", *merge, "results.json files")->required();
    rep->add_option("--out", *out, "folder for index.html, results.json and junit.xml")->required();
    rep->callback([merge, out, &result] {
        Results all;
        Json shards = Json::array();
        for (const auto& f : *merge) {
            Results r;
            if (core::Status s = readResultsJson(f, r); !s) { result = usage("report", s.message()); return; }
            shards.push_back(r.environment);
            for (auto& c : r.cases) all.cases.push_back(std::move(c));
        }
        std::sort(all.cases.begin(), all.cases.end(), [](const CaseResult& x, const CaseResult& y) { return x.file < y.file; });
        for (std::size_t i = 1; i < all.cases.size(); i++)
            if (all.cases[i].name == all.cases[i - 1].name) { result = usage("report", "case '" + all.cases[i].name + "' appears in more than one shard"); return; }
        all.environment = Json{{"shards", shards}};
        if (core::Status s = writeReport(all, *out); !s) { result = usage("report", s.message()); return; }
        std::printf("%s", summaryTable(all.cases).c_str());
        std::printf("report: %s/index.html\n", out->c_str());
        bool failed = false;
        for (const auto& c : all.cases) failed = failed || c.status == "failed" || c.status == "error";
        result = failed ? kMismatch : kOk;
    });
}

}  // namespace lockstep::app
