// app/cmd_fuzz.cpp — `lockstep fuzz`: a differential frame fuzzer for the two backends.
//
// From a seed it generates random valid frames as case files (core/fuzz/fuzz_case.h), draws each
// on GL and on Vulkan, and compares colour and depth exactly. A disagreement is shrunk (parts of
// the case removed while the buffers still differ) and the minimal case is written to --out, where
// `lockstep conform FILE` reproduces it. --jobs N runs N processes over interleaved frame indices;
// each writes its tally to --out/job-K.json and the parent merges them into the summary.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/diagnose.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/fuzz/fuzz_case.h"
#include "core/image.h"
#include "core/io/case_file.h"

namespace lockstep::app {

namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;
constexpr std::uint64_t kFramesPerBackend = 48;  // frames before a job starts fresh backends

struct FuzzArgs {
    std::uint64_t seed = 1;
    std::uint64_t count = 0;     // 0: run for --seconds
    double seconds = 0;          // 0 with count 0: 60 s
    int jobs = 1;
    std::string out = "out/fuzz";
    std::string glDriver = "osmesa";
    double modelShare = 0.15;
    double shrinkSeconds = 60;
    int maxFindings = 20;        // per job: written and shrunk; later ones are only counted
    bool quiet = false;
    std::string shrinkFile;      // --shrink FILE: shrink an existing case instead of generating
    std::vector<std::string> focus;  // --focus: only the stream's frames that exercise every one of these features
    int job = -1;                // internal: this process is job K of --jobs
};

struct Tally {
    std::uint64_t frames = 0, disagreements = 0, backendErrors = 0, invalid = 0;
    std::map<std::string, std::uint64_t> features;
    Json findings = Json::array();
};

Json tallyJson(const Tally& t) {
    return {{"frames", t.frames}, {"disagreements", t.disagreements}, {"backendErrors", t.backendErrors}, {"invalid", t.invalid},
            {"features", t.features}, {"findings", t.findings}};
}

void mergeTally(Tally& into, const Json& j) {
    into.frames += j.value("frames", std::uint64_t(0));
    into.disagreements += j.value("disagreements", std::uint64_t(0));
    into.backendErrors += j.value("backendErrors", std::uint64_t(0));
    into.invalid += j.value("invalid", std::uint64_t(0));
    if (j.contains("features"))
        for (auto it = j["features"].begin(); it != j["features"].end(); ++it) into.features[it.key()] += it.value().get<std::uint64_t>();
    if (j.contains("findings"))
        for (const Json& f : j["findings"]) into.findings.push_back(f);
}

struct Pair {
    std::unique_ptr<backend_gl::GlBackend> gl;
    std::unique_ptr<backend_vk::VkBackend> vk;
};

// What one case does on the two backends.
struct Outcome {
    enum Kind { Agree, Differ, BackendError, Invalid } kind = Agree;
    std::string message;       // the error, or the comparison summary
    core::Comparison cmp;
    core::io::Case parsed;
    core::Image gl, vk;
};

// Fresh GL and Vulkan backends; the error names the one that failed.
int makePair(backend_gl::GlDriver driver, Pair& p) {
    p.vk.reset();
    p.gl.reset();
    if (core::Status s = backend_gl::createGlBackend(driver, p.gl); !s) {
        std::fprintf(stderr, "lockstep fuzz: GL backend: %s\n", s.message().c_str());
        return kFailure;
    }
    if (core::Status s = backend_vk::createVkBackend({}, p.vk); !s) {
        std::fprintf(stderr, "lockstep fuzz: Vulkan backend: %s\n", s.message().c_str());
        return kFailure;
    }
    return kOk;
}

Outcome runCase(Pair& p, const Json& doc) {
    Outcome o;
    const std::string name = doc.value("name", std::string("fuzz"));
    if (core::Status s = core::io::parseCase(doc.dump(), name + ".json", o.parsed); !s) {
        o.kind = Outcome::Invalid;
        o.message = s.message();
        return o;
    }
    if (core::Status s = p.gl->render(o.parsed.frame, o.gl); !s) { o.kind = Outcome::BackendError; o.message = "GL: " + s.message(); return o; }
    if (core::Status s = p.vk->render(o.parsed.frame, o.vk); !s) { o.kind = Outcome::BackendError; o.message = "Vulkan: " + s.message(); return o; }
    o.cmp = core::compare(o.gl, o.vk, core::Tolerance{});
    if (o.cmp.pass()) return o;
    o.kind = Outcome::Differ;
    o.message = o.cmp.summary();
    return o;
}

// Greedy shrinking: take the first smaller candidate that still disagrees (or still fails the
// same backend), until none does or the time is up.
Json shrink(Pair& p, Json doc, Outcome::Kind kind, double seconds, int& tried) {
    const auto until = Clock::now() + std::chrono::duration<double>(seconds);
    if (doc.contains("scene")) {  // make the model's draws and lights explicit, so they can be dropped
        core::io::Case c;
        if (core::io::parseCase(doc.dump(), "shrink", c)) {
            Json draws = Json::array(), lights = Json::array();
            for (std::size_t i = 0; i < c.frame.draws.size(); i++) draws.push_back(i);
            for (std::size_t i = 0; i < 8; i++) if (c.frame.lights[i].enabled) lights.push_back(i);
            doc["scene"]["draws"] = draws;
            doc["scene"]["lights"] = lights;
        }
    }
    bool progress = true;
    while (Clock::now() < until) {
        while (progress && Clock::now() < until) {
            progress = false;
            for (Json& cand : core::fuzz::shrinkCandidates(doc)) {
                if (Clock::now() >= until) break;
                tried++;
                const Outcome o = runCase(p, cand);
                if (o.kind == kind) {
                    doc = std::move(cand);
                    progress = true;
                    break;
                }
            }
        }
        if (!doc.contains("scene")) break;
        // The model's draws and lights are as few as they go: write its frame inline and go on
        // shrinking primitives, arrays and state.
        core::io::Case c;
        if (!core::io::parseCase(doc.dump(), "shrink", c)) break;
        Json flat = core::fuzz::frameToCase(c.frame, doc.value("name", std::string("fuzz")));
        for (const char* k : {"section", "description"}) if (doc.contains(k)) flat[k] = doc[k];
        tried++;
        if (runCase(p, flat).kind != kind) break;  // not the same frame: keep the scene form
        doc = std::move(flat);
        progress = true;
    }
    return doc;
}

std::string progressFile(const std::string& out, int job) { return out + "/.progress-" + std::to_string(job); }

// One process's share of the frames: indices job, job + jobs, ...
int runJob(const FuzzArgs& a, int job, int jobs, Tally& t) {
    backend_gl::GlDriver driver;
    if (!backend_gl::parseGlDriver(a.glDriver, driver)) {
        std::fprintf(stderr, "lockstep fuzz: --gl-driver '%s': expected osmesa, softpipe, egl or zink\n", a.glDriver.c_str());
        return kBadInput;
    }
    Pair p;
    if (const int rc = makePair(driver, p); rc != kOk) return rc;
    const auto start = Clock::now();
    const double budget = a.count ? 1e18 : (a.seconds > 0 ? a.seconds : 60.0);
    auto lastProgress = start;
    std::uint64_t sinceFresh = 0;
    // Without --focus job k takes stream frames k, k + jobs, ...; with it, the frames of the stream
    // that exercise every focus feature are numbered in order and dealt out the same way (--count
    // counts those), so a seed gives the same frames either way.
    const bool focused = !a.focus.empty();
    std::uint64_t matched = 0, sinceMatch = 0;
    for (std::uint64_t i = focused ? 0 : std::uint64_t(job); focused || a.count == 0 || i < a.count; i += focused ? 1 : std::uint64_t(jobs)) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        if (elapsed >= budget) break;
        core::fuzz::Generated g = core::fuzz::generateCase(a.seed, i, a.modelShare);
        if (focused) {
            bool all = true;
            for (const std::string& f : a.focus) all = all && std::find(g.features.begin(), g.features.end(), f) != g.features.end();
            if (!all) {
                if (++sinceMatch > 200000) {
                    std::fprintf(stderr, "lockstep fuzz: no frame among 200000 exercises every --focus feature together\n");
                    return kBadInput;
                }
                continue;
            }
            sinceMatch = 0;
            const std::uint64_t k = matched++;
            if (a.count && k >= a.count) break;
            if (k % std::uint64_t(jobs) != std::uint64_t(job)) continue;
        }
        // Every frame brings new meshes, textures and pipeline keys, which both backends cache for
        // the life of the backend: start fresh ones now and then so a long run stays flat in memory.
        if (++sinceFresh > kFramesPerBackend) {
            sinceFresh = 1;
            if (const int rc = makePair(driver, p); rc != kOk) return rc;
        }
        const Outcome o = runCase(p, g.doc);
        t.frames++;
        for (const auto& f : g.features) t.features[f]++;
        if (o.kind == Outcome::Invalid) {
            t.invalid++;  // a generator bug: the case reader refused what the generator wrote
            std::fprintf(stderr, "\nlockstep fuzz: generated an invalid case (frame %llu): %s\n", (unsigned long long)i, o.message.c_str());
        } else if (o.kind != Outcome::Agree) {
            (o.kind == Outcome::Differ ? t.disagreements : t.backendErrors)++;
            if (int(t.findings.size()) < a.maxFindings) {
                int tried = 0;
                const auto s0 = Clock::now();
                Json small = shrink(p, g.doc, o.kind, a.shrinkSeconds, tried);
                const Outcome so = runCase(p, small);
                std::string where;
                if (so.kind == Outcome::Differ) where = describeDisagreement(so.parsed.frame, so.gl, so.vk, so.cmp, p.gl.get(), p.vk.get());
                const std::string file = a.out + "/s" + std::to_string(a.seed) + "_" + std::to_string(i) + ".json";
                std::string how = "--seed " + std::to_string(a.seed);
                for (const std::string& f : a.focus) how += " --focus " + f;
                small["description"] = "Found by `lockstep fuzz " + how + "` at frame " + std::to_string(i) +
                                       " and shrunk: " + (so.kind == Outcome::Differ ? so.message : so.message);
                std::string text = small.dump(2) + "\n";
                if (core::Status s = core::writeFileWhole(file, text); !s) std::fprintf(stderr, "lockstep fuzz: %s\n", s.message().c_str());
                t.findings.push_back({{"frame", i},
                                      {"file", file},
                                      {"kind", o.kind == Outcome::Differ ? "disagreement" : "backend error"},
                                      {"found", o.message},
                                      {"shrunk", so.message},
                                      {"where", where},
                                      {"atSeconds", elapsed},
                                      {"shrinkTried", tried},
                                      {"shrinkSeconds", std::chrono::duration<double>(Clock::now() - s0).count()},
                                      {"features", g.features}});
            }
        }
        if (Clock::now() - lastProgress > std::chrono::milliseconds(500)) {
            lastProgress = Clock::now();
            std::ofstream(progressFile(a.out, job)) << t.frames << " " << (t.disagreements + t.backendErrors) << "\n";
        }
    }
    std::ofstream(progressFile(a.out, job)) << t.frames << " " << (t.disagreements + t.backendErrors) << "\n";
    return kOk;
}

// The progress bar on a terminal; into a log or a pipe, one line per tenth of the budget instead
// (a `\r` bar would leave thousands of updates on one line). Returns the tenths printed so far.
int printBar(double fraction, std::uint64_t frames, std::uint64_t found, double elapsed, int tenthsShown) {
    fraction = std::clamp(fraction, 0.0, 1.0);
    if (::isatty(2)) {
        const int width = 30, filled = int(fraction * width);
        std::fprintf(stderr, "\r[%s%s] %6llu frames, %llu found, %.0f s ", std::string(std::size_t(filled), '#').c_str(),
                     std::string(std::size_t(width - filled), '-').c_str(), (unsigned long long)frames, (unsigned long long)found, elapsed);
        std::fflush(stderr);
        return tenthsShown;
    }
    const int tenths = int(fraction * 10.0);
    if (tenths <= tenthsShown) return tenthsShown;
    std::fprintf(stderr, "fuzz: %3d %%  %llu frames, %llu found, %.0f s\n", tenths * 10, (unsigned long long)frames, (unsigned long long)found, elapsed);
    return tenths;
}

int summary(const FuzzArgs& a, const Tally& t, double elapsed) {
    std::printf("fuzz   seed %llu, %d job%s, %.0f s, %llu frames (%.1f per second), GL driver %s\n", (unsigned long long)a.seed, a.jobs,
                a.jobs == 1 ? "" : "s", elapsed, (unsigned long long)t.frames, elapsed > 0 ? double(t.frames) / elapsed : 0.0, a.glDriver.c_str());
    if (!a.focus.empty()) {
        std::string list;
        for (const std::string& f : a.focus) list += (list.empty() ? "" : ", ") + f;
        std::printf("focus  %s (only the frames of the stream that exercise all of them)\n", list.c_str());
    }
    std::printf("tried  frames per feature:\n");
    std::vector<std::string> names = core::fuzz::featureNames();
    for (const auto& [f, n] : t.features)
        if (std::find(names.begin(), names.end(), f) == names.end()) names.push_back(f);
    std::size_t unexercised = 0, col = 0;
    for (const std::string& f : names) {
        const auto it = t.features.find(f);
        const std::uint64_t n = it == t.features.end() ? 0 : it->second;
        if (n == 0) unexercised++;
        std::printf("  %-34s %7llu%s", f.c_str(), (unsigned long long)n, ++col % 3 == 0 ? "\n" : "");
    }
    if (col % 3) std::printf("\n");
    std::printf("found  %llu disagreement%s, %llu backend error%s, %llu invalid generated case%s; %zu feature%s not exercised\n",
                (unsigned long long)t.disagreements, t.disagreements == 1 ? "" : "s", (unsigned long long)t.backendErrors,
                t.backendErrors == 1 ? "" : "s", (unsigned long long)t.invalid, t.invalid == 1 ? "" : "s", unexercised, unexercised == 1 ? "" : "s");
    for (const Json& f : t.findings) {
        std::printf("- %s at %.0f s (frame %llu): %s\n  shrunk in %.0f s (%d tries) to %s: %s\n", f["kind"].get<std::string>().c_str(),
                    f["atSeconds"].get<double>(), (unsigned long long)f["frame"].get<std::uint64_t>(), f["found"].get<std::string>().c_str(),
                    f["shrinkSeconds"].get<double>(), f["shrinkTried"].get<int>(), f["file"].get<std::string>().c_str(),
                    f["shrunk"].get<std::string>().c_str());
        const std::string where = f.value("where", std::string());
        if (!where.empty()) std::printf("%s", where.c_str());
    }
    Json all = tallyJson(t);
    all["seed"] = a.seed;
    all["seconds"] = elapsed;
    all["jobs"] = a.jobs;
    all["glDriver"] = a.glDriver;
    if (!a.focus.empty()) all["focus"] = a.focus;
    (void)core::writeFileWhole(a.out + "/summary.json", all.dump(2) + "\n");
    std::printf("wrote  %s/summary.json%s\n", a.out.c_str(), t.findings.empty() ? "" : " and the shrunk cases (run them with `lockstep conform FILE`)");
    if (t.invalid) return kFailure;
    return t.disagreements + t.backendErrors ? kMismatch : kOk;
}

// --shrink FILE: the same shrinking for a case a person wrote (or an earlier run found).
int shrinkOne(const FuzzArgs& a) {
    core::io::Case c;
    if (core::Status s = core::io::loadCase(a.shrinkFile, c); !s) { std::fprintf(stderr, "lockstep fuzz: %s\n", s.message().c_str()); return kBadInput; }
    Json doc;
    try {
        std::ifstream in(a.shrinkFile);
        in >> doc;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lockstep fuzz: %s: %s\n", a.shrinkFile.c_str(), e.what());
        return kBadInput;
    }
    backend_gl::GlDriver driver;
    if (!backend_gl::parseGlDriver(a.glDriver, driver)) return kBadInput;
    Pair p;
    if (const int rc = makePair(driver, p); rc != kOk) return rc;
    doc.erase("compare");
    const Outcome o = runCase(p, doc);
    if (o.kind == Outcome::Agree) { std::printf("shrink %s: the backends agree exactly; nothing to shrink\n", a.shrinkFile.c_str()); return kOk; }
    if (o.kind == Outcome::Invalid) { std::fprintf(stderr, "lockstep fuzz: %s\n", o.message.c_str()); return kBadInput; }
    int tried = 0;
    Json small = shrink(p, doc, o.kind, a.shrinkSeconds, tried);
    const Outcome so = runCase(p, small);
    const std::string file = a.out + "/" + std::filesystem::path(a.shrinkFile).stem().string() + ".shrunk.json";
    if (core::Status s = core::writeFileWhole(file, small.dump(2) + "\n"); !s) { std::fprintf(stderr, "lockstep fuzz: %s\n", s.message().c_str()); return kFailure; }
    std::printf("shrink %s (%d tries): %zu -> %zu JSON values\n%s\n", a.shrinkFile.c_str(), tried, core::fuzz::caseWeight(doc), core::fuzz::caseWeight(small), so.message.c_str());
    if (so.kind == Outcome::Differ) std::printf("%s", describeDisagreement(so.parsed.frame, so.gl, so.vk, so.cmp, p.gl.get(), p.vk.get()).c_str());
    std::printf("wrote  %s\n", file.c_str());
    return kMismatch;
}

int run(const FuzzArgs& a) {
    if (a.jobs < 1 || a.jobs > 64) { std::fprintf(stderr, "lockstep fuzz: --jobs must be 1..64\n"); return kBadInput; }
    if (!(a.seconds >= 0) || a.seconds > 7 * 86400) { std::fprintf(stderr, "lockstep fuzz: --seconds must be 0..604800\n"); return kBadInput; }
    if (!(a.modelShare >= 0 && a.modelShare <= 1)) { std::fprintf(stderr, "lockstep fuzz: --model-share must be 0..1\n"); return kBadInput; }
    for (const std::string& f : a.focus) {
        const std::vector<std::string>& names = core::fuzz::featureNames();
        if (std::find(names.begin(), names.end(), f) == names.end()) {
            std::fprintf(stderr, "lockstep fuzz: --focus '%s': not a feature the generator counts (the summary's list names them)\n", f.c_str());
            return kBadInput;
        }
    }
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) { std::fprintf(stderr, "lockstep fuzz: --out '%s': cannot create folder (%s)\n", a.out.c_str(), ec.message().c_str()); return kBadInput; }

    if (!a.shrinkFile.empty()) return shrinkOne(a);
    if (a.job >= 0) {  // a child of --jobs
        Tally t;
        const int rc = runJob(a, a.job, a.jobs, t);
        if (rc != kOk) return rc;
        if (!core::writeFileWhole(a.out + "/job-" + std::to_string(a.job) + ".json", tallyJson(t).dump() + "\n")) return kFailure;
        return kOk;
    }
    const auto start = Clock::now();
    const double budget = a.count ? 0 : (a.seconds > 0 ? a.seconds : 60.0);
    int tenthsShown = 0;  // printBar's lines so far (not a terminal)
    std::vector<pid_t> children;
    for (int k = 0; k < a.jobs; k++) {
        std::filesystem::remove(a.out + "/job-" + std::to_string(k) + ".json", ec);
        std::filesystem::remove(progressFile(a.out, k), ec);
        std::vector<std::string> argv = {"/proc/self/exe", "fuzz", "--seed", std::to_string(a.seed), "--jobs", std::to_string(a.jobs),
                                         "--job", std::to_string(k), "--out", a.out, "--gl-driver", a.glDriver,
                                         "--model-share", std::to_string(a.modelShare), "--shrink-seconds", std::to_string(a.shrinkSeconds),
                                         "--max-findings", std::to_string(a.maxFindings)};
        for (const std::string& f : a.focus) { argv.push_back("--focus"); argv.push_back(f); }
        if (a.count) { argv.push_back("--count"); argv.push_back(std::to_string(a.count)); }
        else { argv.push_back("--seconds"); argv.push_back(std::to_string(budget)); }
        const pid_t pid = ::fork();
        if (pid < 0) { std::fprintf(stderr, "lockstep fuzz: fork failed\n"); return kFailure; }
        if (pid == 0) {
            std::vector<char*> cargv;
            for (auto& s : argv) cargv.push_back(s.data());
            cargv.push_back(nullptr);
            ::execv("/proc/self/exe", cargv.data());
            std::_Exit(kFailure);
        }
        children.push_back(pid);
    }
    int running = int(children.size()), worst = kOk;
    while (running > 0) {
        int status = 0;
        const pid_t done = ::waitpid(-1, &status, WNOHANG);
        if (done > 0) {
            running--;
            const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : kFailure;
            if (rc != kOk) worst = rc;
            continue;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
        if (a.quiet) continue;
        std::uint64_t frames = 0, found = 0;
        for (int k = 0; k < a.jobs; k++) {
            std::ifstream in(progressFile(a.out, k));
            std::uint64_t f = 0, d = 0;
            if (in >> f >> d) { frames += f; found += d; }
        }
        const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        tenthsShown = printBar(a.count ? double(frames) / double(a.count) : elapsed / budget, frames, found, elapsed, tenthsShown);
    }
    if (!a.quiet && ::isatty(2)) std::fprintf(stderr, "\n");
    if (worst != kOk) { std::fprintf(stderr, "lockstep fuzz: a job failed (exit %d)\n", worst); return worst; }
    Tally t;
    for (int k = 0; k < a.jobs; k++) {
        std::ifstream in(a.out + "/job-" + std::to_string(k) + ".json");
        Json j;
        try { in >> j; } catch (const std::exception&) { std::fprintf(stderr, "lockstep fuzz: job %d left no tally\n", k); return kFailure; }
        mergeTally(t, j);
        std::filesystem::remove(a.out + "/job-" + std::to_string(k) + ".json", ec);
        std::filesystem::remove(progressFile(a.out, k), ec);
    }
    return summary(a, t, std::chrono::duration<double>(Clock::now() - start).count());
}

}  // namespace

void addFuzz(CLI::App& app, int& result) {
    auto a = std::make_shared<FuzzArgs>();
    CLI::App* cmd = app.add_subcommand("fuzz", "Differential frame fuzzer: random valid frames on GL and Vulkan, compared exactly; disagreements shrunk to case files");
    cmd->add_option("--seed", a->seed, "stream of frames (the same seed gives the same frames)")->capture_default_str();
    cmd->add_option("--count", a->count, "frames to try (0: run for --seconds)")->capture_default_str();
    cmd->add_option("--seconds", a->seconds, "time budget when --count is 0 (default 60)");
    cmd->add_option("--jobs", a->jobs, "processes (frames are interleaved among them)")->capture_default_str();
    cmd->add_option("--out", a->out, "folder for the shrunk cases and summary.json")->capture_default_str();
    cmd->add_option("--gl-driver", a->glDriver, "osmesa (llvmpipe), softpipe, egl or zink")->capture_default_str();
    cmd->add_option("--model-share", a->modelShare, "share of frames that are built-in models at random times and controls")->capture_default_str();
    cmd->add_option("--shrink-seconds", a->shrinkSeconds, "time limit for shrinking one finding")->capture_default_str();
    cmd->add_option("--max-findings", a->maxFindings, "findings per job to shrink and write (later ones are counted)")->capture_default_str();
    cmd->add_flag("--quiet", a->quiet, "no progress bar");
    cmd->add_option("--shrink", a->shrinkFile, "shrink this case file (one that disagrees) instead of generating frames");
    cmd->add_option("--focus", a->focus, "only frames that exercise this feature (repeatable: all of them; names as in the summary), e.g. polygon-mode:GL_LINE");
    cmd->add_option("--job", a->job, "internal: run as job K of --jobs")->group("");
    cmd->callback([a, &result] { result = run(*a); });
}

}  // namespace lockstep::app
