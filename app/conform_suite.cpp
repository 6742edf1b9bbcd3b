// app/conform_suite.cpp
#include "app/conform_suite.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <sys/wait.h>
#include <unistd.h>

#include "app/commands.h"
#include "app/conform_json.h"
#include "app/report.h"

namespace lockstep::app {

namespace {

using Json = nlohmann::json;

struct Run {
    std::string name, prefix, glDriver = "osmesa", vkShader = "exact", baseline, expectRenderer, expectMesa;
    std::vector<std::string> cases;
    Json env = Json::object();
    int jobs = 1, retries = 1;
    double timeout = 60;
};

int bad(const std::string& msg) {
    std::fprintf(stderr, "lockstep conform --suite: %s\n", msg.c_str());
    return kBadInput;
}

std::string relTo(const std::filesystem::path& dir, const std::string& p) {
    if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
    return (dir / p).lexically_normal().string();
}

int runChild(const std::vector<std::string>& argv, const Json& env) {
    const pid_t pid = ::fork();
    if (pid < 0) return kFailure;
    if (pid == 0) {
        for (auto it = env.begin(); it != env.end(); ++it) {
            if (it.value().is_null()) ::unsetenv(it.key().c_str());
            else ::setenv(it.key().c_str(), it.value().get<std::string>().c_str(), 1);
        }
        std::vector<std::string> copy = argv;
        std::vector<char*> a;
        for (auto& s : copy) a.push_back(s.data());
        a.push_back(nullptr);
        ::execv("/proc/self/exe", a.data());
        std::_Exit(kFailure);
    }
    int st = 0;
    while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {}
    if (WIFSIGNALED(st)) return 128 + WTERMSIG(st);
    return WIFEXITED(st) ? WEXITSTATUS(st) : kFailure;
}

}  // namespace

int runSuite(const SuiteOptions& o) {
    Json j;
    if (core::Status s = readJsonFile(o.file, j, 16u << 20); !s) return bad(s.message());
    const std::filesystem::path dir = std::filesystem::path(o.file).parent_path();
    const std::string f = o.file;
    if (!j.is_object()) return bad(f + ": expected an object {\"lockstep-suite\": 1, \"runs\": [...]}");
    static const std::set<std::string> top = {"lockstep-suite", "cases", "jobs", "retries", "timeout", "runs"};
    static const std::set<std::string> runKeys = {"name", "prefix", "gl-driver", "vk-shader", "env", "baseline", "expect", "cases", "jobs", "retries", "timeout"};
    for (auto it = j.begin(); it != j.end(); ++it)
        if (!top.count(it.key())) return bad(f + ": " + it.key() + ": unknown key (expected lockstep-suite, cases, jobs, retries, timeout, runs)");
    if (j.value("lockstep-suite", Json()) != 1) return bad(f + ": lockstep-suite: missing or not 1 (the format version)");
    if (!j.contains("runs") || !j["runs"].is_array() || j["runs"].empty()) return bad(f + ": runs: missing, not an array or empty");
    Run defaults;
    std::vector<Run> runs;
    try {
        auto cases = [&](const Json& v, const std::string& where) {
            if (!v.is_array() || v.empty()) throw std::runtime_error(where + ": expected a non-empty array of case files or folders");
            std::vector<std::string> out;
            for (const Json& c : v) { if (!c.is_string()) throw std::runtime_error(where + ": expected strings"); out.push_back(relTo(dir, c)); }
            return out;
        };
        auto number = [&](const Json& v, const std::string& where, double lo, double hi) {
            if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi)) throw std::runtime_error(where + ": expected a number in " + std::to_string(int(lo)) + ".." + std::to_string(int(hi)));
            return v.get<double>();
        };
        if (j.contains("cases")) defaults.cases = cases(j["cases"], "cases");
        if (j.contains("jobs")) defaults.jobs = int(number(j["jobs"], "jobs", 1, 64));
        if (j.contains("retries")) defaults.retries = int(number(j["retries"], "retries", 0, 10));
        if (j.contains("timeout")) defaults.timeout = number(j["timeout"], "timeout", 1, 86400);
        std::set<std::string> names, prefixes;
        static const std::regex word("[A-Za-z0-9._-]+");
        for (std::size_t i = 0; i < j["runs"].size(); i++) {
            const Json& rj = j["runs"][i];
            const std::string w = "runs[" + std::to_string(i) + "]";
            if (!rj.is_object()) throw std::runtime_error(w + ": expected an object");
            for (auto it = rj.begin(); it != rj.end(); ++it)
                if (!runKeys.count(it.key())) throw std::runtime_error(w + "." + it.key() + ": unknown key (expected name, prefix, gl-driver, vk-shader, env, baseline, expect, cases, jobs, retries, timeout)");
            Run r = defaults;
            if (!rj.contains("name") || !rj["name"].is_string() || !std::regex_match(rj["name"].get<std::string>(), word))
                throw std::runtime_error(w + ".name: missing or not a word of letters, digits, '.', '_', '-'");
            r.name = rj["name"];
            if (!names.insert(r.name).second) throw std::runtime_error(w + ".name: '" + r.name + "' is used by another run");
            r.prefix = rj.value("prefix", r.name);
            if (!std::regex_match(r.prefix, word)) throw std::runtime_error(w + ".prefix: not a word of letters, digits, '.', '_', '-'");
            if (!prefixes.insert(r.prefix).second) throw std::runtime_error(w + ".prefix: '" + r.prefix + "' is used by another run");
            if (rj.contains("gl-driver")) { if (!rj["gl-driver"].is_string()) throw std::runtime_error(w + ".gl-driver: expected a string"); r.glDriver = rj["gl-driver"]; }
            if (rj.contains("vk-shader")) {
                if (!rj["vk-shader"].is_string() || (rj["vk-shader"] != "exact" && rj["vk-shader"] != "textbook"))
                    throw std::runtime_error(w + ".vk-shader: expected \"exact\" (Mesa's program, op for op) or \"textbook\" (the GL 2.1 equations written plainly)");
                r.vkShader = rj["vk-shader"];
            }
            if (rj.contains("baseline")) { if (!rj["baseline"].is_string()) throw std::runtime_error(w + ".baseline: expected a string"); r.baseline = relTo(dir, rj["baseline"]); }
            if (rj.contains("env")) {
                if (!rj["env"].is_object()) throw std::runtime_error(w + ".env: expected an object of NAME: \"value\" (or null to unset)");
                for (auto it = rj["env"].begin(); it != rj["env"].end(); ++it)
                    if (!it.value().is_string() && !it.value().is_null()) throw std::runtime_error(w + ".env." + it.key() + ": expected a string or null");
                r.env = rj["env"];
            }
            if (rj.contains("expect")) {
                const Json& e = rj["expect"];
                if (!e.is_object()) throw std::runtime_error(w + ".expect: expected {renderer, mesa}");
                for (auto it = e.begin(); it != e.end(); ++it) {
                    if (it.key() != "renderer" && it.key() != "mesa") throw std::runtime_error(w + ".expect." + it.key() + ": unknown key (expected renderer, mesa)");
                    if (!it.value().is_string()) throw std::runtime_error(w + ".expect." + it.key() + ": expected a string");
                }
                r.expectRenderer = e.value("renderer", "");
                r.expectMesa = e.value("mesa", "");
            }
            if (rj.contains("cases")) r.cases = cases(rj["cases"], w + ".cases");
            if (rj.contains("jobs")) r.jobs = int(number(rj["jobs"], w + ".jobs", 1, 64));
            if (rj.contains("retries")) r.retries = int(number(rj["retries"], w + ".retries", 0, 10));
            if (rj.contains("timeout")) r.timeout = number(rj["timeout"], w + ".timeout", 1, 86400);
            if (r.cases.empty()) throw std::runtime_error(w + ": no cases (give \"cases\" here or at the top)");
            runs.push_back(r);
        }
    } catch (const std::exception& e) {
        return bad(f + ": " + e.what());
    }

    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec) return bad(o.out + ": cannot create folder (" + ec.message() + ")");
    int worst = kOk;
    Json summary = Json::array();
    for (const Run& r : runs) {
        const std::string out = o.out + "/" + r.prefix;
        std::vector<std::string> argv = {"/proc/self/exe", "conform", "--gl-driver", r.glDriver, "--report", out, "--jobs", std::to_string(r.jobs),
                                         "--retries", std::to_string(r.retries), "--timeout", std::to_string(r.timeout), "--quiet"};
        if (r.vkShader != "exact") { argv.push_back("--shader"); argv.push_back(r.vkShader); }
        if (!r.baseline.empty()) { argv.push_back("--baseline"); argv.push_back(r.baseline); }
        if (!r.expectRenderer.empty()) { argv.push_back("--expect-renderer"); argv.push_back(r.expectRenderer); }
        if (!r.expectMesa.empty()) { argv.push_back("--expect-mesa"); argv.push_back(r.expectMesa); }
        if (!o.shard.empty()) { argv.push_back("--shard"); argv.push_back(o.shard); }
        if (o.shardTotal) { argv.push_back("--shard-total"); argv.push_back(std::to_string(o.shardTotal)); }
        for (const auto& c : r.cases) argv.push_back(c);
        if (!o.quiet) std::fprintf(stderr, "suite: run %s (GL %s, Vulkan %s shader, env %s) -> %s\n", r.name.c_str(), r.glDriver.c_str(), r.vkShader.c_str(), r.env.dump().c_str(), out.c_str());
        const int code = runChild(argv, r.env);
        Json line{{"name", r.name}, {"prefix", r.prefix}, {"gl-driver", r.glDriver}, {"vk-shader", r.vkShader}, {"exit", code}, {"report", out + "/index.html"}};
        Results res;
        if ((code == kOk || code == kMismatch) && readResultsJson(out + "/results.json", res)) {
            Json counts = Json::object();
            for (const auto& c : res.cases) counts[c.status] = counts.value(c.status, 0) + 1;
            line["counts"] = counts;
            line["gl"] = res.environment.value("gl", Json());
        }
        summary.push_back(line);
        if (code != kOk && code != kMismatch) worst = std::max(worst, code);
        else if (code == kMismatch && worst == kOk) worst = kMismatch;
    }
    std::printf("%-24s %5s  %s\n", "run", "exit", "statuses");
    for (const Json& l : summary) {
        std::string counts;
        if (l.contains("counts")) for (auto it = l["counts"].begin(); it != l["counts"].end(); ++it) counts += it.key() + " " + it.value().dump() + "  ";
        else counts = l["exit"] == kFailure ? "did not run (renderer check or driver failure: see above)" : "no results";
        std::printf("%-24s %5d  %s\n", l["name"].get<std::string>().c_str(), l["exit"].get<int>(), counts.c_str());
    }
    std::printf("reports: %s/<prefix>/index.html; summary: %s/suite.json\n", o.out.c_str(), o.out.c_str());
    const std::string tmp = o.out + "/suite.json.tmp";
    if (std::FILE* fp = std::fopen(tmp.c_str(), "wb")) {
        const std::string text = Json{{"suite", o.file}, {"runs", summary}}.dump(1);
        const bool ok = std::fwrite(text.data(), 1, text.size(), fp) == text.size();
        if (std::fclose(fp) == 0 && ok) std::filesystem::rename(tmp, o.out + "/suite.json", ec);
    }
    return worst;
}

}  // namespace lockstep::app
