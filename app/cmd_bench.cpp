// app/cmd_bench.cpp — `lockstep bench`: every configuration in its own process, on the same Frames.
//
// The parent starts one child per configuration (re-exec of /proc/self/exe with --child CONFIG and
// the run's environment: LP_NUM_THREADS and the malloc settings), one after the other so that
// start-up is timed alone. Then, per workload: every child builds it (bench/workloads.h), runs the
// warm-up repetitions, and the timed repetitions go round-robin over the children (the starting
// child rotates every repetition), so only one process renders at any moment and slow drifts of the
// machine hit every configuration alike. The models and their raster bounds run in --processes
// rounds of fresh children (the sweeps in the first only), their --model-reps shared out, and
// their repetitions are kept so that report.cpp can compare configurations round by round.
// A child answers on fd 3, one line per command:
//   -> (start)     ready \t create_ms \t api \t renderer \t driver      | error \t message
//   -> load NAME   loaded \t triangles \t draws \t pixels               | error \t message
//   -> rep         rep \t eval \t draw \t read \t issue \t wait \t copy \t convert \t minflt
//   -> warm        the same, for a warm-up repetition (not profiled: see below)
//   -> quit        (exits)
// Times are wall-clock ms from std::chrono::steady_clock: eval = core::evaluate (0 for raster/*),
// draw = Backend::draw() (render + wait), read = Backend::readback(); issue/wait/copy/convert come
// from Backend::lastTiming() (-1 when the backend does not split); minflt = minor page faults of
// draw + readback (getrusage).
// A child that dies or stays silent for --timeout seconds is killed; its remaining results carry
// the error and the run goes on (exit 3 at the end).
// Profiling: with LOCKSTEP_PERF_CONTROL=CTL,ACK (the fifos of `perf record --control fifo:CTL,ACK
// -D -1`), a child enables perf's events just before each timed draw() and disables them just after
// it, so that the profile holds the render only: no start-up, no warm-up, no evaluate, no readback
// (scripts/perf-profile.sh). Without the variable nothing of this runs.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "bench/report.h"
#include "bench/workloads.h"
#include "core/image.h"
#include "core/models.h"


namespace lockstep::app {
namespace {

using Clock = std::chrono::steady_clock;
using bench::Json;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The same malloc settings for every child (glibc's defaults page-fault on every large draw:
// the dynamic mmap threshold hands big vertex arrays back to the kernel after each frame).
// A value already in the environment is kept (and recorded).
const std::vector<std::pair<std::string, std::string>> kMallocEnv = {
    {"MALLOC_ARENA_MAX", "2"},
    {"MALLOC_MMAP_THRESHOLD_", "33554432"},   // 32 MiB, glibc's maximum; fixed (not dynamic)
    {"MALLOC_TRIM_THRESHOLD_", "268435456"},  // 256 MiB: freed memory stays in the heap
    {"MALLOC_TOP_PAD_", "16777216"},          // 16 MiB extra per sbrk
};

struct Config {
    std::string name;   // "osmesa-bo", "vk", "zink-model", ...
    std::string label;  // "llvmpipe GL (OSMesa), buffer objects"
    bool vk = false;
    int vkSubmissions = 0;  // VkOptions::submissions
    backend_vk::ClearScene vkClear = backend_vk::ClearScene::Auto;  // vk+clear-apart, vk+clear-with-draws, vk+halves
    double vkFirstShare = backend_vk::kFirstShare;                  // vk+halves: 0
    backend_gl::GlDriver driver = backend_gl::GlDriver::OSMesa;
    bool setSubmission = false;  // false: each draw keeps the model's own path
    bool midFrameFlush = false;  // NAME+flush: GlBackend::setMidFrameFlush
    core::Submission submission = core::Submission::BufferObject;
};

struct PathName { const char* key; core::Submission s; const char* label; };
const PathName kPaths[] = {{"imm", core::Submission::Immediate, "immediate"},
                           {"ae", core::Submission::ArrayElement, "glArrayElement"},
                           {"da", core::Submission::DrawArrays, "glDrawArrays"},
                           {"de", core::Submission::DrawElements, "glDrawElements"},
                           {"bo", core::Submission::BufferObject, "buffer objects"}};

std::vector<std::string> allConfigNames() {
    std::vector<std::string> v = {"osmesa-model"};
    for (const auto& p : kPaths) v.push_back(std::string("osmesa-") + p.key);
    for (const auto& p : kPaths) v.push_back(std::string("egl-") + p.key);
    v.push_back("zink-model");
    v.push_back("vk");
    v.push_back("vk-1");  // what cutting a frame in two submissions gains (backend_vk's record())
    v.push_back("vk+halves");  // what the small first submission and the clear in its scene gain
    return v;
}

core::Status parseConfig(const std::string& fullName, Config& c) {
    c = Config{};
    c.name = fullName;
    std::string name = fullName;
    if (name.size() > 6 && name.compare(name.size() - 6, 6, "+flush") == 0 && name.rfind("vk", 0) != 0) {
        name.resize(name.size() - 6);
        c.midFrameFlush = true;
    }
    if (name == "vk") {
        c.vk = true;
        c.label = "Lockstep Vulkan on lavapipe";
        return {};
    }
    // In the defaults: the cut backend_vk made before kFirstShare, two equal halves, the clear a
    // scene of its own.
    if (name == "vk+halves") {
        c.vk = true;
        c.vkFirstShare = 0;
        c.vkClear = backend_vk::ClearScene::Apart;
        c.label = "Lockstep Vulkan on lavapipe, cut in equal halves, the clear a scene of its own";
        return {};
    }
    // Not among the defaults: the clear forced apart or into the draws' scene (backend_vk::ClearScene;
    // `vk` has it with the draws; scripts/fs-cache-sim.sh runs both).
    if (name == "vk+clear-apart" || name == "vk+clear-with-draws") {
        const bool apart = name == "vk+clear-apart";
        c.vk = true;
        c.vkClear = apart ? backend_vk::ClearScene::Apart : backend_vk::ClearScene::WithDraws;
        c.label = std::string("Lockstep Vulkan on lavapipe, the clear ") + (apart ? "a scene of its own" : "in the draws' scene");
        return {};
    }
    if (name.rfind("vk-", 0) == 0) {  // vk-N: each frame in N submissions (vk: automatic)
        const std::string n = name.substr(3);
        if (n.empty() || n.size() > 2 || n.find_first_not_of("0123456789") != std::string::npos || std::stoi(n) < 1)
            return core::Status::error("lockstep bench: configuration '" + name + "': expected vk-N with N from 1 to 99 (submissions per frame)");
        c.vk = true;
        c.vkSubmissions = std::stoi(n);
        c.label = "Lockstep Vulkan on lavapipe, " + n + (n == "1" ? " submission" : " submissions") + " per frame";
        return {};
    }
    const auto dash = name.find('-');
    const std::string drv = name.substr(0, dash), path = dash == std::string::npos ? "" : name.substr(dash + 1);
    std::string dl;
    if (drv == "osmesa") c.driver = backend_gl::GlDriver::OSMesa, dl = "llvmpipe GL (OSMesa)";
    else if (drv == "egl") c.driver = backend_gl::GlDriver::Egl, dl = "llvmpipe GL (EGL)";
    else if (drv == "zink") c.driver = backend_gl::GlDriver::Zink, dl = "zink GL on lavapipe";
    else return core::Status::error("lockstep bench: configuration '" + name + "': expected vk, vk-N, vk+clear-apart, vk+clear-with-draws, vk+halves or osmesa|egl|zink-model|imm|ae|da|de|bo (GL ones with an optional +flush)");
    if (c.midFrameFlush) dl += ", glFlush mid-frame";
    if (path == "model") {
        c.label = dl + ", the model's own paths";
        return {};
    }
    for (const auto& p : kPaths)
        if (path == p.key) {
            c.setSubmission = true;
            c.submission = p.s;
            c.label = dl + ", " + p.label;
            return {};
        }
    return core::Status::error("lockstep bench: configuration '" + name + "': submission '" + path + "' is not model, imm, ae, da, de or bo");
}

std::vector<std::string> splitList(const std::vector<std::string>& in) {
    std::vector<std::string> out;
    for (const auto& s : in) {
        std::stringstream ss(s);
        std::string part;
        while (std::getline(ss, part, ','))
            if (!part.empty()) out.push_back(part);
    }
    return out;
}

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> f;
    std::string cur;
    for (char c : line) {
        if (c == '\t') f.push_back(cur), cur.clear();
        else cur += c;
    }
    f.push_back(cur);
    return f;
}

std::string oneLine(std::string s) {
    for (char& c : s) if (c == '\n' || c == '\t') c = ' ';
    return s;
}

// ---------------------------------------------------------------- child

// perf record's control fifos (see the top of this file). draw() is bracketed by enable/disable, each
// acknowledged by perf before the child goes on, so no sample of draw() falls outside the window.
class PerfControl {
public:
    ~PerfControl() {
        if (ctl_ >= 0) ::close(ctl_);
        if (ack_ >= 0) ::close(ack_);
    }
    // Opens the fifos named in LOCKSTEP_PERF_CONTROL; ok without doing anything when it is unset.
    core::Status open() {
        const char* v = std::getenv("LOCKSTEP_PERF_CONTROL");
        if (!v || !*v) return core::Status{};
        const std::string s = v;
        const size_t comma = s.find(',');
        if (comma == std::string::npos) return core::Status::error("LOCKSTEP_PERF_CONTROL must be CTL_FIFO,ACK_FIFO, not '" + s + "'");
        const std::string ctl = s.substr(0, comma), ack = s.substr(comma + 1);
        // Non-blocking opens, so that a fifo nobody reads is an error (ENXIO) rather than a hang;
        // then blocking again, to wait for each acknowledgement.
        ctl_ = ::open(ctl.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
        if (ctl_ < 0) return core::Status::error("LOCKSTEP_PERF_CONTROL: cannot open " + ctl + " (is perf record --control reading it?): " + std::strerror(errno));
        ack_ = ::open(ack.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
        if (ack_ < 0) return core::Status::error("LOCKSTEP_PERF_CONTROL: cannot open " + ack + ": " + std::strerror(errno));
        for (int fd : {ctl_, ack_})
            if (::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK) != 0)
                return core::Status::error(std::string("LOCKSTEP_PERF_CONTROL: fcntl: ") + std::strerror(errno));
        return core::Status{};
    }
    bool active() const { return ctl_ >= 0; }
    // Sends "enable" or "disable" and waits for perf's "ack" (perf 6.1 answers "ack\n\0": a NUL is
    // skipped).
    core::Status command(const char* what) {
        if (!active()) return core::Status{};
        const std::string line = std::string(what) + "\n";
        if (::write(ctl_, line.data(), line.size()) != ssize_t(line.size()))
            return core::Status::error(std::string("LOCKSTEP_PERF_CONTROL: cannot write '") + what + "': " + std::strerror(errno));
        std::string got;
        char c = 0;
        while (got.size() < 16) {
            const ssize_t n = ::read(ack_, &c, 1);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return core::Status::error(std::string("LOCKSTEP_PERF_CONTROL: no acknowledgement of '") + what + "'");
            if (c == '\n') break;
            if (c != '\0') got += c;  // perf writes "ack\n" with its terminating NUL
        }
        if (got != "ack") return core::Status::error(std::string("LOCKSTEP_PERF_CONTROL: perf answered '") + got + "' to '" + what + "'");
        return core::Status{};
    }

private:
    int ctl_ = -1, ack_ = -1;
};

long minorFaults() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt;
}

int runChild(const std::string& configName) {
    FILE* reply = fdopen(3, "w");
    if (!reply) { std::fprintf(stderr, "lockstep bench: --child needs fd 3 (it is run by `lockstep bench`)\n"); return kBadInput; }
    auto say = [&](const std::string& s) { std::fprintf(reply, "%s\n", s.c_str()); std::fflush(reply); };
    Config c;
    if (core::Status s = parseConfig(configName, c); !s) { say("error\t" + oneLine(s.message())); return kBadInput; }
    // The child's threads are named after its configuration (top, perf: scripts/perf-profile.sh tells
    // the children of one run apart by it); the driver's own threads rename themselves.
    ::prctl(PR_SET_NAME, configName.substr(0, 15).c_str(), 0, 0, 0);
    const auto t0 = Clock::now();
    std::unique_ptr<core::Backend> backend;
    core::Status st;
    if (c.vk) {
        std::unique_ptr<backend_vk::VkBackend> b;
        backend_vk::VkOptions o;
        o.submissions = c.vkSubmissions;
        o.clearScene = c.vkClear;
        o.firstShare = c.vkFirstShare;
        st = backend_vk::createVkBackend(o, b);
        backend = std::move(b);
    } else {
        std::unique_ptr<backend_gl::GlBackend> b;
        st = backend_gl::createGlBackend(c.driver, b);
        if (b) b->setMidFrameFlush(c.midFrameFlush);
        backend = std::move(b);
    }
    if (!st) { say("error\t" + oneLine(st.message())); return kFailure; }
    const double createMs = msSince(t0);
    PerfControl perf;
    if (core::Status s = perf.open(); !s) { say("error\t" + oneLine(s.message())); return kBadInput; }
    const core::DeviceInfo dev = backend->device();
    say("ready\t" + std::to_string(createMs) + "\t" + oneLine(dev.api) + "\t" + oneLine(dev.renderer) + "\t" + oneLine(dev.driver));
    bench::Workload w;
    bool loaded = false;
    core::Image image;
    std::string line;
    while (std::getline(std::cin, line)) {
        if (line == "quit") break;
        if (line.rfind("load ", 0) == 0) {
            loaded = false;
            if (core::Status s = bench::buildWorkload(line.substr(5), w); !s) { say("error\t" + oneLine(s.message())); continue; }
            const bench::FrameCounts n = bench::countFrame(w.evaluate());
            loaded = true;
            say("loaded\t" + std::to_string(n.triangles) + "\t" + std::to_string(n.draws) + "\t" + std::to_string(n.pixels));
        } else if (line == "rep" || line == "warm") {  // "warm": a warm-up repetition, kept out of a profile
            if (!loaded) { say("error\tno workload loaded"); continue; }
            auto t = Clock::now();
            core::Frame f = w.scene ? w.evaluate() : core::Frame{};
            const double evalMs = w.scene ? msSince(t) : 0.0;
            const core::Frame& frame = w.scene ? f : w.fixed;
            if (c.setSubmission && w.scene)
                for (core::Draw& d : f.draws) d.submission = c.submission;
            const long faults0 = minorFaults();
            const bool profiled = line == "rep";
            if (core::Status s = profiled ? perf.command("enable") : core::Status{}; !s) { say("error\t" + oneLine(s.message())); continue; }
            t = Clock::now();
            core::Status s = backend->draw(frame);
            const double drawMs = msSince(t);
            if (core::Status p = profiled ? perf.command("disable") : core::Status{}; !p) { say("error\t" + oneLine(p.message())); continue; }
            core::FrameTiming split;
            const bool hasSplit = backend->lastTiming(split);
            t = Clock::now();
            if (s) s = backend->readback(image);
            const double readMs = msSince(t);
            if (!s) { say("error\t" + oneLine(s.message())); continue; }
            core::FrameTiming rs;
            if (hasSplit && backend->lastTiming(rs)) split.copyMs = rs.copyMs, split.convertMs = rs.convertMs;
            char buf[400];
            std::snprintf(buf, sizeof buf, "rep\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%ld", evalMs, drawMs, readMs, split.issueMs,
                          split.waitMs, split.copyMs, split.convertMs, minorFaults() - faults0);
            say(buf);
        } else {
            say("error\tunknown command '" + oneLine(line) + "'");
        }
    }
    return kOk;
}

// ---------------------------------------------------------------- parent

struct Child {
    Config config;
    pid_t pid = -1;
    int toChild = -1, fromChild = -1;
    std::string buffer;  // bytes read but not yet a whole line
    std::string error;   // set once the child is gone
    Json info;
};

// Reads one line within `timeout` seconds; false (and child.error set) on EOF or timeout.
bool readLine(Child& c, double timeout, std::string& line) {
    const auto t0 = Clock::now();
    for (;;) {
        const auto nl = c.buffer.find('\n');
        if (nl != std::string::npos) {
            line = c.buffer.substr(0, nl);
            c.buffer.erase(0, nl + 1);
            return true;
        }
        const double left = timeout - msSince(t0) / 1000;
        if (left <= 0) { c.error = "no answer within " + std::to_string(int(timeout)) + " s (killed)"; return false; }
        pollfd p{c.fromChild, POLLIN, 0};
        const int r = ::poll(&p, 1, int(left * 1000) + 1);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) continue;
        char buf[4096];
        const ssize_t n = ::read(c.fromChild, buf, sizeof buf);
        if (n <= 0) { c.error = "the child process ended"; return false; }
        c.buffer.append(buf, std::size_t(n));
    }
}

void stopChild(Child& c, bool kill) {
    if (c.pid <= 0) return;
    if (c.toChild >= 0) {
        if (!kill) { const char q[] = "quit\n"; (void)!::write(c.toChild, q, sizeof q - 1); }
        ::close(c.toChild);
    }
    if (kill) ::kill(c.pid, SIGKILL);
    int status = 0;
    ::waitpid(c.pid, &status, 0);
    if (c.fromChild >= 0) ::close(c.fromChild);
    if (c.error.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) c.error = "the child process failed at exit";
    c.pid = -1, c.toChild = c.fromChild = -1;
}

// One request-reply; on failure the child is killed and false returned.
bool ask(Child& c, const std::string& cmd, double timeout, std::vector<std::string>& reply) {
    if (c.pid <= 0) return false;
    const std::string msg = cmd + "\n";
    if (::write(c.toChild, msg.data(), msg.size()) != ssize_t(msg.size())) { c.error = "cannot write to the child process"; stopChild(c, true); return false; }
    std::string line;
    if (!readLine(c, timeout, line)) { stopChild(c, true); return false; }
    reply = fields(line);
    return true;
}

bool startChild(Child& c, int threads, double timeout) {
    int in[2], out[2];
    if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) { c.error = "pipe failed"; return false; }
    const auto t0 = Clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) { c.error = "fork failed"; return false; }
    if (pid == 0) {
        // Move the pipe ends above 3 first so that the dup2s below cannot close each other.
        const int r = ::fcntl(in[0], F_DUPFD, 10), w = ::fcntl(out[1], F_DUPFD, 10);
        ::close(in[0]), ::close(in[1]), ::close(out[0]), ::close(out[1]);
        ::dup2(r, 0);
        ::dup2(w, 3);
        ::dup2(2, 1);  // anything a driver prints goes to stderr, never into the replies
        ::close(r), ::close(w);
        ::setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
        if (!c.config.vk && c.config.driver == backend_gl::GlDriver::OSMesa) ::unsetenv("GALLIUM_DRIVER");
        // LOCKSTEP_BENCH_SELF: the program to start instead of this one, e.g. build/app/lockstep
        // when the bench runs under valgrind (where /proc/self/exe is valgrind's own tool).
        const char* self = std::getenv("LOCKSTEP_BENCH_SELF");
        if (!self || !*self) self = "/proc/self/exe";
        std::vector<std::string> argv = {self, "bench", "--child", c.config.name};
        std::vector<char*> cargv;
        for (auto& s : argv) cargv.push_back(s.data());
        cargv.push_back(nullptr);
        ::execv(self, cargv.data());
        std::_Exit(kFailure);
    }
    ::close(in[0]), ::close(out[1]);
    c.pid = pid, c.toChild = in[1], c.fromChild = out[0];
    std::string line;
    if (!readLine(c, timeout, line)) { stopChild(c, true); return false; }
    const auto f = fields(line);
    if (f.size() < 5 || f[0] != "ready") {
        c.error = f.size() >= 2 ? f[1] : line;
        stopChild(c, true);
        return false;
    }
    c.info = {{"config", c.config.name}, {"label", c.config.label}, {"threads", threads}, {"spawn_ms", msSince(t0)},
              {"create_ms", std::atof(f[1].c_str())}, {"api", f[2]}, {"renderer", f[3]}, {"driver", f[4]}};
    return true;
}

std::string readFirstLine(const std::string& path) {
    std::ifstream in(path);
    std::string s;
    std::getline(in, s);
    return s;
}

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            const auto c = line.find(':');
            return c == std::string::npos ? line : line.substr(c + 2);
        }
    return "unknown";
}

std::string utcNow() {
    std::time_t t = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
    return buf;
}

struct BenchArgs {
    bool quick = false;
    std::string out = "out/bench";
    std::vector<std::string> models, sweeps, workloads, configs, threads;
    int reps = 0, warmup = -1, modelReps = 0, processes = 0;
    double timeout = 300;
    std::string doc, profile = "bench/perf-profile.md", notes = "bench/performance-notes.md", from, child;
    bool noPlots = false;
};

int runParent(const BenchArgs& a) {
    // --- what to run ---
    std::vector<std::string> configNames = a.configs.empty() ? allConfigNames() : splitList(a.configs);
    std::vector<Config> configs;
    for (const auto& n : configNames) {
        Config c;
        if (core::Status s = parseConfig(n, c); !s) { std::fprintf(stderr, "%s\n", s.message().c_str()); return kBadInput; }
        configs.push_back(c);
    }
    std::vector<int> threads;
    for (const auto& t : splitList(a.threads.empty() ? std::vector<std::string>{"2"} : a.threads)) {
        char* end = nullptr;
        const long v = std::strtol(t.c_str(), &end, 10);
        if (t.empty() || *end || v < 0 || v > 64) { std::fprintf(stderr, "lockstep bench: --threads '%s' is not a list of 0..64\n", t.c_str()); return kBadInput; }
        threads.push_back(int(v));
    }
    std::vector<std::string> names = a.workloads.empty() ? bench::defaultWorkloads(a.quick) : splitList(a.workloads);
    const std::vector<std::string> sweeps = splitList(a.sweeps), models = splitList(a.models);
    for (const auto& s : sweeps) {
        const auto g = bench::sweepGroups();
        if (std::find(g.begin(), g.end(), s) == g.end()) { std::fprintf(stderr, "lockstep bench: --sweeps '%s' is not one of model, floor, tris, nodes, res, lights, fill, raster\n", s.c_str()); return kBadInput; }
    }
    for (const auto& m : models)
        if (!core::findModel(m)) { std::fprintf(stderr, "lockstep bench: --models '%s': no such built-in model (see `lockstep list`)\n", m.c_str()); return kBadInput; }
    auto keep = [&](const std::string& n) {
        const std::string group = n.substr(0, n.find('/'));
        const std::string inner = group == "raster" ? n.substr(7) : n;
        const std::string innerGroup = inner.substr(0, inner.find('/'));
        if (!sweeps.empty() && std::find(sweeps.begin(), sweeps.end(), group) == sweeps.end() &&
            std::find(sweeps.begin(), sweeps.end(), innerGroup) == sweeps.end()) return false;
        if (!models.empty() && innerGroup == "model" &&
            std::find(models.begin(), models.end(), inner.substr(6)) == models.end()) return false;
        return true;
    };
    if (a.workloads.empty()) {
        std::vector<std::string> kept;
        for (const auto& n : names) if (keep(n)) kept.push_back(n);
        if (!models.empty() && a.quick)  // --quick --models X: those models instead of the desk fan
            for (const auto& m : models)
                if (std::find(kept.begin(), kept.end(), "model/" + m) == kept.end()) kept.push_back("model/" + m);
        names = kept;
    }
    // Every workload, and the floor of its size, must parse before anything starts.
    std::vector<bench::WorkloadInfo> infos;
    for (const auto& n : names) {
        bench::Workload w;
        if (core::Status s = bench::buildWorkload(n, w); !s) { std::fprintf(stderr, "%s\n", s.message().c_str()); return kBadInput; }
        infos.push_back(w.info);
    }
    if (names.empty()) { std::fprintf(stderr, "lockstep bench: no workload left after --models / --sweeps\n"); return kBadInput; }
    const int reps = a.reps > 0 ? a.reps : (a.quick ? 3 : 15);
    const int warmup = a.warmup >= 0 ? a.warmup : (a.quick ? 1 : 3);
    // The models are the headline comparison and cheap (a few ms a frame): they get more
    // repetitions than the sweeps, so that their per-model ratios are tight (paired_ratios).
    const int modelReps = a.modelReps > 0 ? a.modelReps : (a.quick ? reps : std::max(reps, 61));
    const int processes = a.processes > 0 ? a.processes : (a.quick ? 1 : 3);
    if (processes > 100) { std::fprintf(stderr, "lockstep bench: --processes must be 1..100\n"); return kBadInput; }
    if (reps > 10000 || warmup > 1000 || modelReps > 10000) { std::fprintf(stderr, "lockstep bench: --reps and --model-reps must be 1..10000, --warmup 0..1000\n"); return kBadInput; }
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) { std::fprintf(stderr, "lockstep bench: --out '%s': cannot create folder (%s)\n", a.out.c_str(), ec.message().c_str()); return kOutput; }

    for (const auto& [k, v] : kMallocEnv) ::setenv(k.c_str(), v.c_str(), 0);
    Json env = Json::object();
    for (const auto& [k, v] : kMallocEnv) env[k] = std::getenv(k.c_str()) ? std::getenv(k.c_str()) : "";
    for (const char* k : {"GALLIUM_DRIVER", "MESA_LOADER_DRIVER_OVERRIDE", "LIBGL_ALWAYS_SOFTWARE", "VK_ICD_FILENAMES"})
        env[k] = std::getenv(k) ? std::getenv(k) : "";

    Json results = {{"lockstep", LOCKSTEP_VERSION}, {"git", commitDescribe()}, {"date", utcNow()}, {"quick", a.quick},
                    {"reps", reps}, {"model_reps", modelReps}, {"processes", processes}, {"warmup", warmup}, {"threads", threads}, {"env", env},
                    {"machine", {{"cpu", cpuModel()}, {"cpus", int(::sysconf(_SC_NPROCESSORS_ONLN))}, {"loadavg_start", readFirstLine("/proc/loadavg")}}},
                    {"configs", Json::array()}, {"workloads", Json::array()}, {"results", Json::array()}};
    for (const auto& i : infos)
        results["workloads"].push_back({{"name", i.name}, {"group", i.group}, {"series", i.series}, {"x", i.x}, {"width", i.width}, {"height", i.height}});

    const auto start = Clock::now();
    bool anyError = false;
    struct Acc { std::vector<double> eval, draw, read, both, issue, wait, copy, convert, faults; double first = -1; Json counts; std::string error; };
    for (std::size_t ti = 0; ti < threads.size(); ++ti) {
        const int t = threads[ti];
        // Thread counts after the first run the models and the 512x512 floor only.
        std::vector<std::size_t> todo;
        for (std::size_t i = 0; i < names.size(); ++i)
            if (ti == 0 || infos[i].group == "model" || names[i] == "floor/512x512") todo.push_back(i);
        // Process rounds: every round starts a fresh child per configuration. The models (and
        // their raster bounds) are measured in every round, their repetitions shared out between
        // the rounds, because a process's own state (where its buffers landed, which core its
        // threads run on) moves its times by more than its repetitions scatter; the sweeps run in
        // the first round only. Only the first thread count gets rounds and --model-reps.
        std::map<std::size_t, std::vector<Acc>> accs;  // workload index -> per configuration
        const int roundsHere = ti == 0 ? processes : 1;  // later thread counts: one process, --reps
        for (int round = 0; round < roundsHere; ++round) {
            std::vector<Child> kids(configs.size());
            for (std::size_t k = 0; k < configs.size(); ++k) {
                kids[k].config = configs[k];
                if (!startChild(kids[k], t, a.timeout)) {
                    std::fprintf(stderr, "lockstep bench: %s (LP_NUM_THREADS=%d) did not start: %s\n", configs[k].name.c_str(), t, kids[k].error.c_str());
                    anyError = true;
                    if (round == 0) results["configs"].push_back({{"config", configs[k].name}, {"label", configs[k].label}, {"threads", t}, {"error", kids[k].error}});
                } else if (round == 0) {
                    results["configs"].push_back(kids[k].info);
                }
            }
            for (std::size_t wi : todo) {
                const bool model = infos[wi].group == "model" || infos[wi].group == "raster";
                if (round > 0 && !model) continue;
                const std::string& name = names[wi];
                std::fprintf(stderr, "bench  LP_NUM_THREADS=%d  %-28s %5.0f s\n", t, name.c_str(), msSince(start) / 1000);
                std::vector<Acc>& acc = accs[wi];
                if (acc.empty()) acc.resize(kids.size());
                std::vector<std::string> r;
                for (std::size_t k = 0; k < kids.size(); ++k) {
                    if (!acc[k].error.empty()) continue;
                    if (kids[k].pid <= 0) { acc[k].error = kids[k].error; continue; }
                    if (!ask(kids[k], "load " + name, a.timeout, r)) { acc[k].error = kids[k].error; continue; }
                    if (r[0] != "loaded" || r.size() < 4) { acc[k].error = r.size() > 1 ? r[1] : "bad reply"; continue; }
                    acc[k].counts = {{"triangles", std::atof(r[1].c_str())}, {"draws", std::atof(r[2].c_str())}, {"pixels", std::atof(r[3].c_str())}};
                }
                // This round's share of the repetitions (the first rounds take the remainder).
                const int total = model && ti == 0 ? modelReps : reps, rounds = model ? roundsHere : 1;
                const int n = total / rounds + (round < total % rounds ? 1 : 0);
                for (int rep = -warmup; rep < n; ++rep) {
                    for (std::size_t j = 0; j < kids.size(); ++j) {
                        const std::size_t k = (j + std::size_t(rep + warmup)) % kids.size();  // rotate who goes first
                        if (kids[k].pid <= 0 || !acc[k].error.empty()) {
                            if (acc[k].error.empty()) acc[k].error = kids[k].error;
                            continue;
                        }
                        if (!ask(kids[k], rep < 0 ? "warm" : "rep", a.timeout, r)) { acc[k].error = kids[k].error; continue; }
                        if (r[0] != "rep" || r.size() < 9) { acc[k].error = r.size() > 1 ? r[1] : "bad reply"; continue; }
                        double v[8];
                        for (int i = 0; i < 8; ++i) v[i] = std::atof(r[std::size_t(i) + 1].c_str());
                        if (rep == -warmup && round == 0) acc[k].first = v[1];
                        if (rep < 0) continue;
                        Acc& x = acc[k];
                        x.eval.push_back(v[0]), x.draw.push_back(v[1]), x.read.push_back(v[2]), x.both.push_back(v[1] + v[2]);
                        if (v[3] >= 0) x.issue.push_back(v[3]), x.wait.push_back(v[4]);
                        if (v[5] >= 0) x.copy.push_back(v[5]), x.convert.push_back(v[6]);
                        x.faults.push_back(v[7]);
                    }
                }
            }
            for (auto& k : kids) stopChild(k, false);
        }
        for (std::size_t wi : todo) {
            const std::string& name = names[wi];
            const std::vector<Acc>& acc = accs[wi];
            for (std::size_t k = 0; k < configs.size(); ++k) {
                const Acc& x = acc[k];
                Json res = {{"config", configs[k].name}, {"threads", t}, {"workload", name}};
                if (!x.error.empty() || x.draw.empty()) {
                    res["error"] = x.error.empty() ? "no repetitions" : x.error;
                    anyError = true;
                    std::fprintf(stderr, "lockstep bench: %s on %s (LP_NUM_THREADS=%d): %s\n", name.c_str(), configs[k].name.c_str(), t, res["error"].get<std::string>().c_str());
                } else {
                    res["counts"] = x.counts;
                    res["first_draw_ms"] = x.first;
                    res["eval"] = bench::summarise(x.eval), res["draw"] = bench::summarise(x.draw), res["read"] = bench::summarise(x.read);
                    res["render_read"] = bench::summarise(x.both), res["minflt"] = bench::summarise(x.faults);
                    // Every repetition of the models, in round order: repetition i of every
                    // configuration ran in the same round, so they can be compared pairwise.
                    if (infos[wi].group == "model") res["draw_samples"] = x.draw, res["render_read_samples"] = x.both;
                    if (!x.issue.empty()) res["issue"] = bench::summarise(x.issue), res["wait"] = bench::summarise(x.wait);
                    if (!x.copy.empty()) res["copy"] = bench::summarise(x.copy), res["convert"] = bench::summarise(x.convert);
                }
                results["results"].push_back(res);
            }
        }
    }
    results["machine"]["loadavg_end"] = readFirstLine("/proc/loadavg");
    results["seconds"] = msSince(start) / 1000;
    bench::analyse(results);
    if (core::Status s = core::writeFileWhole(a.out + "/results.json", results.dump(1) + "\n"); !s) {
        std::fprintf(stderr, "lockstep bench: %s\n", s.message().c_str());
        return kOutput;
    }
    std::printf("wrote  %s/results.json (%.0f s)\n", a.out.c_str(), msSince(start) / 1000);
    if (!a.noPlots || !a.doc.empty()) {
        if (core::Status s = bench::writeReport(results, a.out, a.doc, a.profile, a.notes); !s) {
            std::fprintf(stderr, "%s\n", s.message().c_str());
            return kOutput;
        }
    }
    return anyError ? kFailure : kOk;
}

int runFrom(const BenchArgs& a) {
    std::ifstream in(a.from);
    if (!in) { std::fprintf(stderr, "lockstep bench: --from '%s': cannot open (%s)\n", a.from.c_str(), std::strerror(errno)); return kBadInput; }
    Json results;
    try {
        in >> results;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lockstep bench: --from '%s': not a results JSON (%s)\n", a.from.c_str(), e.what());
        return kBadInput;
    }
    if (!results.is_object() || !results.contains("results")) { std::fprintf(stderr, "lockstep bench: --from '%s': no \"results\" array\n", a.from.c_str()); return kBadInput; }
    bench::analyse(results);
    results["reported_from"] = a.from;
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (core::Status s = bench::writeReport(results, a.out, a.doc, a.profile, a.notes); !s) { std::fprintf(stderr, "%s\n", s.message().c_str()); return kOutput; }
    return kOk;
}

}  // namespace

void addBench(CLI::App& app, int& result) {
    auto a = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand("bench", "Frame times of GL (llvmpipe: OSMesa, EGL, per submission path), Vulkan (lavapipe) and zink on the same Frames");
    cmd->add_flag("--quick", a->quick, "a few small workloads, 3 repetitions (seconds; what ctest runs)");
    cmd->add_option("--out", a->out, "folder for results.json, results.md and the plots")->capture_default_str();
    cmd->add_option("--models", a->models, "only these built-in models (comma-separated)");
    cmd->add_option("--sweeps", a->sweeps, "only these groups: model, floor, tris, nodes, res, lights, fill, raster");
    cmd->add_option("--workloads", a->workloads, "exactly these workloads (names as in docs/bench.md), instead of the defaults");
    cmd->add_option("--configs", a->configs, "only these configurations (default: all 14; see docs/bench.md)");
    cmd->add_option("--reps", a->reps, "timed repetitions per workload and configuration (default 15, --quick 3)");
    cmd->add_option("--model-reps", a->modelReps, "timed repetitions of model/* and raster/* workloads (default max(--reps, 61), --quick: --reps)");
    cmd->add_option("--processes", a->processes, "process rounds: the models run in this many fresh processes per configuration, their repetitions shared out (default 3, --quick 1)");
    cmd->add_option("--warmup", a->warmup, "untimed repetitions first (default 3, --quick 1)");
    cmd->add_option("--threads", a->threads, "LP_NUM_THREADS values, e.g. 2,1,0 (the first runs everything, the others the models)");
    cmd->add_option("--timeout", a->timeout, "seconds a child may take for one answer before it is killed")->capture_default_str();
    cmd->add_option("--doc", a->doc, "also write this Markdown page (docs/performance.md) and its plots beside it in images/");
    cmd->add_option("--profile", a->profile, "Markdown file included as the profile section of --doc")->capture_default_str();
    cmd->add_option("--notes", a->notes, "Markdown file included after the profile in --doc (what the profile teaches)")->capture_default_str();
    cmd->add_option("--from", a->from, "report a saved results.json again instead of measuring");
    cmd->add_flag("--no-plots", a->noPlots, "results.json only (no results.md, no gnuplot)");
    cmd->add_option("--child", a->child, "internal: run as the child process of one configuration")->group("");
    cmd->callback([a, &result] {
        if (!a->child.empty()) result = runChild(a->child);
        else if (!a->from.empty()) result = runFrom(*a);
        else result = runParent(*a);
    });
}

}  // namespace lockstep::app
