// app/cmd_conform.cpp — `lockstep conform`, `lockstep lint`, `lockstep report` (docs/conformance.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <sys/utsname.h>
#include <unistd.h>

#include "app/baseline.h"
#include "app/commands.h"
#include "app/conform_json.h"
#include "app/conform_pool.h"
#include "app/conform_shard.h"
#include "app/conform_suite.h"
#include "app/conform_worker.h"
#include "app/report.h"
#include "backend_gl/gl_backend.h"
#include "core/io/case_file.h"

#ifndef LOCKSTEP_GIT_DESCRIBE
#define LOCKSTEP_GIT_DESCRIBE "unknown"
#endif
#ifndef LOCKSTEP_SOURCE_DIR
#define LOCKSTEP_SOURCE_DIR ""
#endif

namespace lockstep::app {

namespace {

using Json = nlohmann::json;

struct ConformArgs {
    std::vector<std::string> paths;
    std::string report;
    std::string results;        // write results.json here
    std::string glDriver = "osmesa";
    std::string shader = "exact";  // the Vulkan vertex stage: exact (ff.vert) or textbook (ff_textbook.vert)
    std::string expectations;   // default: <first dir>/expectations.json if present
    std::string baseline, updateBaseline;
    std::string shard;          // I/N, gitlab, k8s, auto
    std::vector<std::string> shardTimings;  // earlier results.json (or timings files): shards balanced by time
    int shardTotal = 0;
    std::string saveGl;         // folder: GL colour PNG + raw float depth per case (for `lockstep agreement`)
    std::string expectRenderer, expectMesa;  // renderer check (the suite passes these)
    std::vector<std::string> history;        // earlier results.json, oldest first
    std::string suite, suiteOut = "conform-out";
    int jobs = 1;
    int retries = 1;
    double timeout = 60.0;
    bool quiet = false, list = false, bisect = false, worker = false;
};

std::vector<std::string> defaultPaths() {
    if (std::filesystem::is_directory("tests/cases")) return {"tests/cases"};
    return {};
}

int usage(const std::string& cmd, const std::string& msg) {
    std::fprintf(stderr, "lockstep %s: %s\n", cmd.c_str(), msg.c_str());
    return kBadInput;
}

std::string joined(const std::vector<std::string>& v, const std::string& sep = ", ") {
    std::string s;
    for (std::size_t i = 0; i < v.size(); i++) s += (i ? sep : "") + v[i];
    return s;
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

std::string nowUtc() {
    char b[32];
    const std::time_t t = std::time(nullptr);
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return b;
}


std::string commandLine() {
    std::string text;
    if (!readRegularFile("/proc/self/cmdline", text, 1 << 20)) return "";
    std::string out;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= text.size(); i++) {
        if (i < text.size() && text[i] != '\0') continue;
        if (i > start) {
            std::string arg = text.substr(start, i - start);
            if (arg.find_first_of(" \t'\"$") != std::string::npos) arg = "'" + arg + "'";
            out += (out.empty() ? "" : " ") + arg;
        }
        start = i + 1;
    }
    return out;
}

Json machine() {
    Json m;
    utsname u{};
    if (::uname(&u) == 0) m["system"] = std::string(u.sysname) + " " + u.release + " " + u.machine, m["host"] = u.nodename;
    std::ifstream cpu("/proc/cpuinfo");
    for (std::string line; std::getline(cpu, line);)
        if (line.rfind("model name", 0) == 0) { m["cpu"] = line.substr(line.find(':') + 2); break; }
    m["cpus"] = long(::sysconf(_SC_NPROCESSORS_ONLN));
    std::ifstream mem("/proc/meminfo");
    for (std::string line; std::getline(mem, line);)
        if (line.rfind("MemTotal:", 0) == 0) { long kb = 0; std::sscanf(line.c_str(), "MemTotal: %ld", &kb); m["memoryGiB"] = double(kb) / 1048576.0; break; }
    return m;
}

// One selected case file: what the runner knows before rendering.
struct Planned {
    std::string file, name, section, description, text;
    std::string problem;  // malformed or duplicate: reported as Crash, not run
    std::string readerError;  // the case reader's own message (file, key path, reason), for lint
};

core::Status findCases(const std::vector<std::string>& paths, std::vector<std::string>& files) {
    for (const std::string& p : paths) {  // what core's finder would call "no such file or folder"
        struct stat l {}, st {};
        if (::lstat(p.c_str(), &l) != 0) continue;
        if (::stat(p.c_str(), &st) != 0)  // the readers' wording (core/io): a loop is named as one
            return core::Status::error(p + (errno == ELOOP ? ": symbolic link loop (" : ": cannot be followed (") + std::strerror(errno) + ")");
        if (S_ISFIFO(st.st_mode)) return core::Status::error(p + ": is a named pipe (FIFO), not a regular file");
        if (!S_ISDIR(st.st_mode) && !S_ISREG(st.st_mode)) return core::Status::error(p + ": not a case file or folder (a socket or device is not read)");
    }
    try {
        LOCKSTEP_TRY(core::io::findCaseFiles(paths, files));
    } catch (const std::exception& e) {  // e.g. a symlink loop under a case folder
        return core::Status::error("cannot list the cases in " + joined(paths) + ": " + e.what());
    }
    if (files.empty())
        return core::Status::error("no case files (*.json other than expectations.json) found in " + joined(paths) +
                                   " (searched recursively); a run with no cases is not a pass");
    return {};
}

std::vector<Planned> plan(const std::vector<std::string>& files) {
    std::vector<Planned> out;
    std::map<std::string, std::string> firstFile;
    for (const std::string& f : files) {
        Planned p;
        p.file = f;
        std::filesystem::path rel(f);
        p.name = rel.parent_path().filename().string() + "/" + rel.stem().string();
        p.section = "(unreadable)";
        core::io::Case c;
        core::Status s;
        try { s = core::io::loadCase(f, c); } catch (const std::exception& e) { s = core::Status::error(f + ": " + e.what()); }
        if (!s) {
            p.problem = "the case file cannot be read: " + s.message();
            p.readerError = s.message();
            p.name += " (unreadable)";
        } else {
            p.name = c.name;
            p.section = c.section;
            p.description = c.description;
            std::string text;
            if (readRegularFile(f, text, 1 << 20)) p.text = text;
            if (auto it = firstFile.find(c.name); it != firstFile.end()) {
                p.problem = "duplicate case name '" + c.name + "': " + it->second + " already defines it; this file is not run";
                p.name = c.name + " (duplicate in " + f + ")";
            } else {
                firstFile[c.name] = f;
            }
        }
        out.push_back(std::move(p));
    }
    return out;
}

// The renderer check: the run must have loaded the driver and Mesa version it was meant to test.
core::Status checkRenderer(const ConformArgs& a, const Json& env) {
    const Json gl = env.value("gl", Json::object());
    const std::string renderer = gl.value("renderer", ""), api = gl.value("api", "");
    if (!a.expectRenderer.empty() && renderer.find(a.expectRenderer) == std::string::npos)
        return core::Status::error("renderer check: expected a GL renderer containing '" + a.expectRenderer + "', the run loaded '" + renderer + "' (" + api + ")");
    if (!a.expectMesa.empty() && mesaVersionOf(api) != a.expectMesa)
        return core::Status::error("renderer check: expected Mesa " + a.expectMesa + ", the run loaded '" + api + "'");
    return {};
}

CaseResult finalResult(const Planned& p, const PoolTask& t, const BaselineEntry* expected, const std::string& status) {
    CaseResult r;
    // Show the attempt that tells the story: the first failing one for a Flake, else the last.
    const Attempt* shown = t.attempts.empty() ? nullptr : &t.attempts.back();
    if (status == "Flake")
        for (const Attempt& a : t.attempts) if (a.outcome != "pass") { shown = &a; break; }
    if (shown && shown->result.is_object()) {
        Json j = shown->result;
        j["status"] = status;
        if (core::Status s = fromJson(j, p.file, r); !s) r.message = "the worker's result cannot be read: " + s.message();
    }
    r.name = p.name;
    r.section = p.section;
    r.file = p.file;
    r.description = p.description;
    r.caseJson = p.text;
    r.status = status;
    r.attempts = Json::array();
    r.wallMs = 0;
    for (const Attempt& a : t.attempts) {
        std::string msg = a.message;
        if (msg.empty() && a.result.is_object()) msg = a.result.value("message", "");
        r.attempts.push_back(Json{{"outcome", a.outcome}, {"ms", a.ms}, {"message", msg}});
        r.wallMs += a.ms;
    }
    if (shown && !shown->message.empty()) r.message = shown->message;
    if (expected) {
        r.expected = expected->status;
        r.expectedWhy = expected->why;
        r.expectedSource = expected->source;
    }
    if (status == "Skip") r.message = "skipped: " + (expected ? expected->why : std::string());
    else if (status == "ExpectedFail") r.message = "expected " + r.expected + ": " + r.expectedWhy + "; now: " + r.message;
    else if (status == "UnexpectedPass") r.message = "passes now, but the baseline expects " + r.expected + " (" + r.expectedWhy + "): update the baseline";
    else if (status == "Flake") {
        std::string seq;
        for (std::size_t i = 0; i < t.attempts.size(); i++) seq += (i ? ", " : "") + t.attempts[i].outcome;
        r.message = "attempts: " + seq + (expected ? " (the baseline lists it as flaky: " + r.expectedWhy + ")" : "") + "; first failure: " + r.message;
    } else if (expected && status != "Pass") r.message = "the baseline expects " + r.expected + ", got " + status + ": " + r.message;
    if (status != "Pass" && status != "UnexpectedPass") r.match = "";
    if (status == "Pass" && r.match.empty()) r.match = "exact";
    return r;
}

int finish(const ConformArgs& a, const Results& res, const Configuration* config, const Baseline& base) {
    if (!a.results.empty())
        if (core::Status s = writeResultsJson(res, a.results); !s) return usage("conform", s.message());
    if (!a.report.empty()) {
        if (core::Status s = writeReport(res, a.report); !s) return usage("conform", s.message());
        if (!a.quiet) std::printf("report: %s/index.html (and results.json, junit.xml)\n", a.report.c_str());
    }
    if (!a.updateBaseline.empty()) {
        if (!config) return usage("conform", "--update-baseline: no case ran, so the configuration is not known");
        Baseline old = base;
        if (a.updateBaseline != a.baseline && std::filesystem::exists(a.updateBaseline))
            if (core::Status s = loadBaseline(a.updateBaseline, old); !s) return usage("conform", s.message());
        if (core::Status s = writeBaseline(a.updateBaseline, old, *config, res.cases, nowUtc()); !s) return usage("conform", s.message());
        if (!a.quiet) std::printf("baseline: wrote %s\n", a.updateBaseline.c_str());
    }
    bool failed = false;
    for (const auto& c : res.cases) failed = failed || isFailureStatus(c.status);
    if (!a.quiet) {
        for (const auto& c : res.cases)
            if (c.status != "Pass") std::printf("%-14s %s: %s\n", c.status.c_str(), c.name.c_str(), c.message.substr(0, 300).c_str());
        std::printf("%s", summaryTable(res.cases).c_str());
    }
    return failed ? kMismatch : kOk;
}

int runConform(ConformArgs a) {
    if (a.worker) return runWorker(WorkerOptions{a.glDriver, a.expectations, a.saveGl, a.bisect, a.shader == "textbook"});
    if (!a.suite.empty()) return runSuite(SuiteOptions{a.suite, a.suiteOut, a.shard, a.shardTotal, a.quiet});
    const auto t0 = std::chrono::steady_clock::now();
    const std::string date = nowUtc();
    if (a.paths.empty()) a.paths = defaultPaths();
    if (a.paths.empty()) return usage("conform", "no cases given and no tests/cases folder here");
    Shard shard;
    std::string err;
    if (!resolveShard(a.shard, a.shardTotal, [](const char* k) { return std::getenv(k); }, shard, err)) return usage("conform", err);
    if (a.jobs < 1 || a.jobs > 64) return usage("conform", "--jobs must be 1..64");
    if (a.retries < 0 || a.retries > 10) return usage("conform", "--retries must be 0..10");
    if (!(a.timeout > 0 && a.timeout <= 86400)) return usage("conform", "--timeout must be a number of seconds in (0, 86400]");
    backend_gl::GlDriver driver;
    if (core::Status s = backend_gl::parseGlDriver(a.glDriver, driver); !s) return usage("conform", "--gl-driver: " + s.message());
    std::vector<std::string> files;
    if (core::Status s = findCases(a.paths, files); !s) return usage("conform", s.message());
    if (a.expectations.empty()) {
        for (const auto& p : a.paths) {
            const std::string e = (std::filesystem::is_directory(p) ? p : std::filesystem::path(p).parent_path().string()) + "/expectations.json";
            if (std::filesystem::is_regular_file(e)) { a.expectations = e; break; }
        }
    }
    if (!a.expectations.empty()) {  // checked here so that a bad file is exit 2 before any worker starts
        Json j;
        if (core::Status s = readJsonFile(a.expectations, j, 64u << 20); !s) return usage("conform", "--expectations: " + s.message());
        std::vector<core::io::Expectation> ex;
        core::Status s;
        try { s = core::io::loadExpectations(a.expectations, ex); } catch (const std::exception& e) { s = core::Status::error(a.expectations + ": " + e.what()); }
        if (!s) return usage("conform", s.message());
    }
    Baseline base;
    if (!a.baseline.empty())
        if (core::Status s = loadBaseline(a.baseline, base); !s) return usage("conform", "--baseline: " + s.message());
    std::vector<Results> history;
    for (const auto& h : a.history) {
        Results r;
        if (core::Status s = readResultsJson(h, r); !s) return usage("conform", "--history: " + s.message());
        history.push_back(std::move(r));
    }
    if (!a.saveGl.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(a.saveGl, ec);
        if (ec) return usage("conform", "--save-gl '" + a.saveGl + "': cannot create folder");
    }

    // Every file is read (so that duplicate names are found across shards); this shard takes its
    // part of the partition: k mod N, or balanced by the timings of an earlier run.
    const std::vector<Planned> all = plan(files);
    std::map<std::string, double> timings;
    for (const std::string& t : a.shardTimings)
        if (!loadTimings(t, timings, err)) return usage("conform", "--shard-timings: " + err);
    std::vector<std::string> allNames;
    std::size_t timed = 0;
    for (const Planned& p : all) { allNames.push_back(p.name); timed += timings.count(p.name); }
    std::vector<double> load;
    const std::vector<int> partition = partitionCases(allNames, timings, shard.count, &load);
    std::vector<Planned> mine;
    for (std::size_t k = 0; k < all.size(); k++)
        if (partition[k] == shard.index) mine.push_back(all[k]);
    const std::string partitionText = timed ? "balanced by the timings of " + joined(a.shardTimings) + " (" + std::to_string(timed) + " of " +
                                                  std::to_string(all.size()) + " cases timed, the others count as the median)"
                                            : a.shardTimings.empty() ? "interleaved (case k in shard k mod N)"
                                                                     : "interleaved: none of the cases is in " + joined(a.shardTimings);
    if (timed && shard.count > 1 && !a.quiet) {  // what the partition expects each shard to take
        std::string loads;
        for (double l : load) loads += (loads.empty() ? "" : ", ") + std::to_string(long(std::lround(l)));
        std::fprintf(stderr, "lockstep conform: shards by timings (ms): %s; this is shard %d\n", loads.c_str(), shard.index);
    }
    if (!a.shardTimings.empty() && !timed)
        std::fprintf(stderr, "lockstep conform: --shard-timings: none of the %zu selected cases has a time in %s; shards are interleaved\n", all.size(), joined(a.shardTimings).c_str());
    if (mine.empty())
        std::fprintf(stderr, "lockstep conform: shard %d of %d has no cases (the selection has %zu): nothing to run\n", shard.index, shard.count, all.size());
    if (a.list) {
        for (const Planned& p : mine) std::printf("%s\t%s%s\n", p.name.c_str(), p.file.c_str(), p.problem.empty() ? "" : "\t(not run)");
        return kOk;
    }

    std::vector<PoolTask> tasks(mine.size());
    std::vector<const BaselineEntry*> expected(mine.size(), nullptr);
    std::vector<std::string> statuses(mine.size());
    std::map<std::string, BaselineEntry> entries;
    std::vector<BaselineEntry> known(mine.size());  // expectations.json known failures, as entries
    for (std::size_t i = 0; i < mine.size(); i++) {
        tasks[i].file = mine[i].file;
        if (!mine[i].problem.empty()) { tasks[i].done = true; tasks[i].attempts.push_back(Attempt{"crash", "", Json(), mine[i].problem, 0.0}); }
    }
    Json environment;
    Configuration config;
    bool haveConfig = false;
    Progress progress(mine.size(), a.quiet);
    std::size_t done = 0, failed = 0;
    std::map<std::string, std::size_t> byFile;
    for (std::size_t i = 0; i < mine.size(); i++) byFile[mine[i].file] = i;

    PoolOptions po;
    po.workerArgv = {"/proc/self/exe", "conform", "--worker", "--gl-driver", a.glDriver};
    if (!a.expectations.empty()) { po.workerArgv.push_back("--expectations"); po.workerArgv.push_back(a.expectations); }
    if (!a.saveGl.empty()) { po.workerArgv.push_back("--save-gl"); po.workerArgv.push_back(a.saveGl); }
    if (a.bisect) po.workerArgv.push_back("--bisect");
    if (a.shader != "exact") { po.workerArgv.push_back("--shader"); po.workerArgv.push_back(a.shader); }
    po.jobs = a.jobs;
    po.timeoutSeconds = a.timeout;
    PoolCallbacks cb;
    cb.hello = [&](const Json& env) -> core::Status {
        environment = env;
        LOCKSTEP_TRY(checkRenderer(a, env));
        config = configurationOf(env, a.glDriver);
        haveConfig = true;
        entries = entriesFor(base, config);
        for (std::size_t i = 0; i < mine.size(); i++) {
            auto it = entries.find(mine[i].name);
            if (it == entries.end()) continue;
            expected[i] = &it->second;
            if (it->second.status == "Skip" && !tasks[i].done) { tasks[i].done = true; statuses[i] = "Skip"; }
        }
        return {};
    };
    auto outcomes = [](const PoolTask& t) { std::vector<std::string> o; for (const auto& x : t.attempts) o.push_back(x.outcome); return o; };
    cb.again = [&](const PoolTask& t) {
        const std::size_t i = byFile[t.file];
        if (!expected[i] && !t.attempts.empty() && !t.attempts.front().knownFailure.empty()) {
            known[i] = BaselineEntry{mine[i].name, "Fail", t.attempts.front().knownFailure, a.expectations + ": known-failure"};
            expected[i] = &known[i];
        }
        return wantsRetry(outcomes(t), expected[i], a.retries);
    };
    cb.finished = [&](const PoolTask& t) {
        const std::size_t i = byFile[t.file];
        statuses[i] = classify(outcomes(t), expected[i]);
        done++;
        if (isFailureStatus(statuses[i])) failed++;
        progress.step(done, mine[i].name, failed);
    };
    std::string interruptedBy;
    if (core::Status s = runPool(po, tasks, cb, interruptedBy); !s) {
        const std::string& m = s.message();
        std::fprintf(stderr, "lockstep %s%s\n", m.rfind("conform: ", 0) == 0 ? "" : "conform: ", m.c_str());
        return kFailure;
    }

    Results res;
    res.environment = environment.is_object() ? environment : Json::object();
    res.environment["run"] = Json{{"date", date}, {"commit", commitDescribe()}, {"command", commandLine()},
                                  {"durationMs", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()},
                                  {"jobs", a.jobs}, {"retries", a.retries}, {"timeoutSeconds", a.timeout}};
    res.environment["machine"] = machine();
    if (shard.count > 1 || !a.shard.empty())
        res.environment["shard"] = Json{{"index", shard.index}, {"count", shard.count}, {"source", shard.source}, {"partition", partitionText}};
    res.environment["expectations"] = a.expectations;
    if (!a.baseline.empty()) res.environment["baseline"] = a.baseline;
    if (haveConfig) res.environment["configuration"] = config.toJson();
    std::size_t notRun = 0;
    for (std::size_t i = 0; i < mine.size(); i++) {
        if (!tasks[i].done) { notRun++; continue; }  // interrupted before it finished
        std::string status = statuses[i];
        if (status.empty()) status = classify(outcomes(tasks[i]), expected[i]);  // malformed or duplicate
        res.cases.push_back(finalResult(mine[i], tasks[i], expected[i], status));
    }
    for (std::size_t i = 0; i < history.size(); i++) res.history.push_back(historyOf(history[i], a.history[i]));
    if (!interruptedBy.empty()) {
        res.environment["interrupted"] = true;
        res.environment["interruptedBy"] = interruptedBy;
        res.environment["notRun"] = notRun;
        std::fprintf(stderr, "\nlockstep conform: interrupted by %s: %zu of %zu cases finished, writing what there is\n", interruptedBy.c_str(), res.cases.size(), mine.size());
        ConformArgs partial = a;
        if (!partial.updateBaseline.empty()) std::fprintf(stderr, "lockstep conform: --update-baseline: not written, the run is incomplete\n");
        partial.updateBaseline.clear();
        finish(partial, res, haveConfig ? &config : nullptr, base);
        return 128 + (interruptedBy == "SIGINT" ? 2 : 15);
    }
    return finish(a, res, haveConfig ? &config : nullptr, base);
}

}  // namespace

// (app/commands.h) `git describe` of the source tree the binary was built from, read now; the configure-time value
// when the tree is not there (an installed binary, a container without .git).
std::string commitDescribe() {
    const std::string dir = LOCKSTEP_SOURCE_DIR;
    if (!dir.empty() && std::filesystem::exists(dir + "/.git")) {
        const std::string cmd = "git -C '" + dir + "' describe --always --dirty --tags 2>/dev/null";
        if (std::FILE* p = ::popen(cmd.c_str(), "r")) {
            char b[256] = {0};
            const bool got = std::fgets(b, sizeof b, p) != nullptr;
            ::pclose(p);
            std::string s = got ? b : "";
            while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
            if (!s.empty()) return s;
        }
    }
    return LOCKSTEP_GIT_DESCRIBE;
}

void addConform(CLI::App& app, int& result) {
    auto a = std::make_shared<ConformArgs>();
    CLI::App* cmd = app.add_subcommand("conform", "Run declarative cases on both backends and compare them (docs/conformance.md)");
    cmd->add_option("CASES", a->paths, "case files or folders (default: tests/cases)");
    cmd->add_option("--report", a->report, "write index.html, results.json and junit.xml into this folder");
    cmd->add_option("--results", a->results, "write results.json to this file");
    cmd->add_option("--gl-driver", a->glDriver, "osmesa, softpipe, egl or zink")->capture_default_str();
    cmd->add_option("--expectations", a->expectations, "tolerance overrides and known failures (default: expectations.json beside the cases)");
    cmd->add_option("--baseline", a->baseline, "expected failures, flakes and skips per configuration (docs/conformance.md)");
    cmd->add_option("--update-baseline", a->updateBaseline, "write what this run saw into this baseline file (its configuration's entry)");
    cmd->add_option("--retries", a->retries, "re-run a failing case up to N times: failed then passed is a Flake")->capture_default_str();
    cmd->add_option("--timeout", a->timeout, "seconds per case attempt; a case that overruns is a Timeout")->capture_default_str();
    cmd->add_option("--jobs", a->jobs, "worker processes")->capture_default_str();
    cmd->add_option("--shard", a->shard, "I/N (0-based), gitlab (CI_NODE_INDEX/CI_NODE_TOTAL), k8s (JOB_COMPLETION_INDEX) or auto: case k runs in shard k mod N (or see --shard-timings)");
    cmd->add_option("--shard-timings", a->shardTimings, "an earlier results.json (repeatable; or {\"lockstep-timings\": 1, \"ms\": {...}}): shards of equal time, longest case first into the least-loaded shard")
        ->allow_extra_args(false);
    cmd->add_option("--shard-total", a->shardTotal, "the number of shards for --shard k8s (else LOCKSTEP_SHARD_TOTAL)");
    cmd->add_flag("--list", a->list, "print the cases this shard would run, and run nothing");
    cmd->add_option("--shader", a->shader, "the Vulkan vertex stage: exact (Mesa's program, op for op) or textbook (the GL 2.1 equations written plainly; for the lesson, not exact)")
        ->check(CLI::IsMember({"exact", "textbook"}))->capture_default_str();
    cmd->add_flag("--bisect", a->bisect, "on a failure, find the first draw whose buffers differ and show its state");
    cmd->add_option("--expect-renderer", a->expectRenderer, "fail (exit 3) unless the GL renderer string contains this");
    cmd->add_option("--expect-mesa", a->expectMesa, "fail (exit 3) unless the GL driver is this Mesa version");
    cmd->add_option("--history", a->history, "an earlier results.json (repeat the option for several, oldest first): the report shows what changed")->allow_extra_args(false);
    cmd->add_option("--suite", a->suite, "run every run of this suite file (docs/conformance.md)");
    cmd->add_option("--suite-out", a->suiteOut, "folder for the suite's results (one subfolder per run)")->capture_default_str();
    cmd->add_flag("--quiet", a->quiet, "no progress bar or summary");
    cmd->add_option("--save-gl", a->saveGl, "also save each case's GL colour (PNG) and depth (raw float) into this folder");
    cmd->add_flag("--worker", a->worker, "(internal) the worker process of a run")->group("");
    cmd->callback([a, &result] { result = runConform(*a); });

    auto lintPaths = std::make_shared<std::vector<std::string>>();
    CLI::App* lint = app.add_subcommand("lint", "Check case files without rendering: every key and value");
    lint->add_option("CASES", *lintPaths, "case files or folders")->required();
    lint->callback([lintPaths, &result] {
        std::vector<std::string> files;
        if (core::Status s = findCases(*lintPaths, files); !s) { result = usage("lint", s.message()); return; }
        int bad = 0;
        for (const Planned& p : plan(files))
            if (!p.problem.empty()) { std::fprintf(stderr, "%s\n", (p.readerError.empty() ? p.problem : p.readerError).c_str()); bad++; }
        std::printf("%zu case files, %d with errors\n", files.size(), bad);
        result = bad ? kBadInput : kOk;
    });

    auto merge = std::make_shared<std::vector<std::string>>();
    auto hist = std::make_shared<std::vector<std::string>>();
    auto out = std::make_shared<std::string>();
    CLI::App* rep = app.add_subcommand("report", "Join results.json files of several shards into one report");
    rep->add_option("--merge", *merge, "results.json files of one run's shards")->required();
    rep->add_option("--history", *hist, "results.json files of earlier runs, oldest first");
    rep->add_option("--out", *out, "folder for index.html, results.json and junit.xml")->required();
    rep->callback([merge, hist, out, &result] {
        Results all;
        Json shards = Json::array();
        std::string interrupted;
        int notRun = 0, shardCount = 0;
        std::set<int> haveShard;
        for (const auto& f : *merge) {
            Results r;
            if (core::Status s = readResultsJson(f, r); !s) { result = usage("report", s.message()); return; }
            if (all.environment.is_null()) all.environment = r.environment;
            if (r.environment.value("interrupted", false)) {  // one interrupted shard makes the whole run incomplete
                interrupted += (interrupted.empty() ? "" : ", ") + r.environment.value("interruptedBy", std::string("?")) + " (" + f + ")";
                notRun += r.environment.value("notRun", 0);
            }
            if (const Json sh = r.environment.value("shard", Json()); sh.is_object()) {
                const int n = sh.value("count", 1), i = sh.value("index", 0);
                if (shardCount && n != shardCount) { result = usage("report", f + " is shard " + std::to_string(i) + " of " + std::to_string(n) + ", the others are of " + std::to_string(shardCount)); return; }
                shardCount = n;
                haveShard.insert(i);
            }
            shards.push_back(Json{{"file", f}, {"shard", r.environment.value("shard", Json())}, {"run", r.environment.value("run", Json())},
                                  {"machine", r.environment.value("machine", Json())}});
            for (auto& c : r.cases) all.cases.push_back(std::move(c));
        }
        std::sort(all.cases.begin(), all.cases.end(), [](const CaseResult& x, const CaseResult& y) { return x.file < y.file; });
        std::vector<std::string> names;
        for (const auto& c : all.cases) names.push_back(c.name);
        std::sort(names.begin(), names.end());
        for (std::size_t i = 1; i < names.size(); i++)
            if (names[i] == names[i - 1]) { result = usage("report", "case '" + names[i] + "' appears in more than one of the merged files"); return; }
        if (all.environment.is_object()) all.environment.erase("shard");
        else all.environment = Json::object();
        all.environment["shards"] = shards;
        all.environment.erase("interrupted");
        all.environment.erase("interruptedBy");
        all.environment.erase("notRun");
        if (!interrupted.empty()) {
            all.environment["interrupted"] = true;
            all.environment["interruptedBy"] = interrupted;
            all.environment["notRun"] = notRun;
        }
        for (const auto& h : *hist) {
            Results r;
            if (core::Status s = readResultsJson(h, r); !s) { result = usage("report", "--history: " + s.message()); return; }
            all.history.push_back(historyOf(r, h));
        }
        std::string missing;
        for (int i = 0; i < shardCount; i++)
            if (!haveShard.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
        if (!missing.empty()) {
            all.environment["missingShards"] = "shards " + missing + " of " + std::to_string(shardCount) + " (0-based) are not among the merged files";
            all.environment["interrupted"] = true;
            all.environment["interruptedBy"] = all.environment.value("interruptedBy", std::string()) + (interrupted.empty() ? "" : "; ") + "missing shards " + missing;
        }
        if (core::Status s = writeReport(all, *out); !s) { result = usage("report", s.message()); return; }
        std::printf("%s", summaryTable(all.cases).c_str());
        std::printf("report: %s/index.html\n", out->c_str());
        bool failed = false;
        for (const auto& c : all.cases) failed = failed || isFailureStatus(c.status);
        if (!missing.empty()) std::fprintf(stderr, "lockstep report: incomplete: shards %s of %d (0-based) are missing\n", missing.c_str(), shardCount);
        if (!interrupted.empty()) std::fprintf(stderr, "lockstep report: incomplete: %s was interrupted (%d cases did not run)\n", interrupted.c_str(), notRun);
        result = failed || !missing.empty() || !interrupted.empty() ? kMismatch : kOk;
    });
}

}  // namespace lockstep::app
