// app/conform_pool.cpp
#include "app/conform_pool.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <deque>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/conform_json.h"

namespace lockstep::app {

namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t gSignal = 0;
void onSignal(int s) { gSignal = s; }

struct Worker {
    pid_t pid = -1;
    int in = -1, out = -1;  // our ends: the worker's stdin, its protocol output
    std::string buf;
    bool ready = false;
    int task = -1;
    Clock::time_point deadline, started;
};

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

core::Status spawn(Worker& w, const std::vector<std::string>& argv, double startupSeconds) {
    int toW[2], fromW[2];
    if (::pipe2(toW, O_CLOEXEC) != 0) return core::Status::error(std::string("conform: pipe: ") + std::strerror(errno));
    if (::pipe2(fromW, O_CLOEXEC) != 0) { ::close(toW[0]); ::close(toW[1]); return core::Status::error(std::string("conform: pipe: ") + std::strerror(errno)); }
    const pid_t pid = ::fork();
    if (pid < 0) return core::Status::error(std::string("conform: cannot start a worker: ") + std::strerror(errno));
    if (pid == 0) {
        ::dup2(toW[0], 0);
        ::dup2(fromW[1], 1);
        std::signal(SIGINT, SIG_IGN);
        std::signal(SIGTERM, SIG_DFL);
        std::signal(SIGPIPE, SIG_DFL);
        std::vector<char*> a;
        std::vector<std::string> copy = argv;
        for (auto& s : copy) a.push_back(s.data());
        a.push_back(nullptr);
        ::execv(a[0], a.data());
        std::_Exit(127);
    }
    ::close(toW[0]);
    ::close(fromW[1]);
    ::fcntl(fromW[0], F_SETFL, O_NONBLOCK);
    w = Worker{};
    w.pid = pid;
    w.in = toW[1];
    w.out = fromW[0];
    w.deadline = Clock::now() + std::chrono::milliseconds(long(startupSeconds * 1000));
    return {};
}

// Kills (if asked) and reaps the worker; returns a description of how it ended.
std::string reap(Worker& w, bool kill) {
    if (w.pid < 0) return "";
    if (kill) ::kill(w.pid, SIGKILL);
    if (w.in >= 0) ::close(w.in);
    if (w.out >= 0) ::close(w.out);
    int st = 0;
    while (::waitpid(w.pid, &st, 0) < 0 && errno == EINTR) {}
    w.pid = -1;
    w.in = w.out = -1;
    if (WIFSIGNALED(st)) return "was killed by signal " + std::to_string(WTERMSIG(st)) + " (" + strsignal(WTERMSIG(st)) + ")";
    if (WIFEXITED(st)) return "exited with code " + std::to_string(WEXITSTATUS(st));
    return "ended";
}

}  // namespace

core::Status runPool(const PoolOptions& o, std::vector<PoolTask>& tasks, const PoolCallbacks& cb, std::string& interruptedBy) {
    gSignal = 0;
    struct sigaction sa {}, oldInt {}, oldTerm {}, oldPipe {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &oldInt);
    ::sigaction(SIGTERM, &sa, &oldTerm);
    struct sigaction ign {};
    ign.sa_handler = SIG_IGN;
    ::sigaction(SIGPIPE, &ign, &oldPipe);
    struct Restore {
        struct sigaction i, t, p;
        ~Restore() { ::sigaction(SIGINT, &i, nullptr); ::sigaction(SIGTERM, &t, nullptr); ::sigaction(SIGPIPE, &p, nullptr); }
    } restore{oldInt, oldTerm, oldPipe};

    std::deque<int> pending;
    for (std::size_t i = 0; i < tasks.size(); i++) if (!tasks[i].done) pending.push_back(int(i));
    std::vector<Worker> workers(std::size_t(std::max(1, o.jobs)));
    bool greeted = false;
    int startFailures = 0;
    auto killAll = [&] { for (Worker& w : workers) reap(w, true); };

    auto record = [&](int t, Attempt a) {
        PoolTask& task = tasks[std::size_t(t)];
        task.attempts.push_back(std::move(a));
        if (cb.again && cb.again(task)) { pending.push_back(t); return; }
        task.done = true;
        if (cb.finished) cb.finished(task);
    };

    for (;;) {
        if (gSignal) { killAll(); interruptedBy = gSignal == SIGINT ? "SIGINT" : "SIGTERM"; return {}; }
        int inflight = 0;
        for (const Worker& w : workers) inflight += w.task >= 0;
        if (pending.empty() && inflight == 0) break;
        // Start workers for the work there is; hand out cases to ready, idle ones.
        std::size_t wanted = std::min(workers.size(), pending.size() + std::size_t(inflight));
        if (!greeted) wanted = 1;
        for (std::size_t i = 0; i < workers.size(); i++) {
            Worker& w = workers[i];
            if (w.pid < 0 && i < wanted && !pending.empty()) LOCKSTEP_TRY(spawn(w, o.workerArgv, o.startupSeconds));
            if (w.pid >= 0 && w.ready && w.task < 0 && !pending.empty()) {
                const int t = pending.front();
                pending.pop_front();
                const std::string line = "RUN " + std::to_string(tasks[std::size_t(t)].attempts.size()) + " " + tasks[std::size_t(t)].file + "\n";
                w.task = t;
                w.started = Clock::now();
                w.deadline = w.started + std::chrono::milliseconds(long(o.timeoutSeconds * 1000));
                if (::write(w.in, line.data(), line.size()) != ssize_t(line.size())) {
                    const std::string how = reap(w, true);
                    record(t, Attempt{"crash", "", Json(), "the worker process could not take the case (" + how + ")", 0.0});
                    w.task = -1;
                }
            }
        }
        // Wait for output or the nearest deadline.
        std::vector<pollfd> fds;
        std::vector<std::size_t> who;
        Clock::time_point nearest = Clock::now() + std::chrono::seconds(1);
        for (std::size_t i = 0; i < workers.size(); i++) {
            if (workers[i].pid < 0) continue;
            fds.push_back(pollfd{workers[i].out, POLLIN, 0});
            who.push_back(i);
            if (workers[i].task >= 0 || !workers[i].ready) nearest = std::min(nearest, workers[i].deadline);
        }
        const long waitMs = std::max(0L, long(std::chrono::duration_cast<std::chrono::milliseconds>(nearest - Clock::now()).count()) + 1);
        const int n = ::poll(fds.data(), fds.size(), int(std::min(waitMs, 1000L)));
        if (n < 0 && errno != EINTR) { killAll(); return core::Status::error(std::string("conform: poll: ") + std::strerror(errno)); }
        for (std::size_t k = 0; n > 0 && k < fds.size(); k++) {
            if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            Worker& w = workers[who[k]];
            char buf[1 << 16];
            bool eof = false;
            for (;;) {
                const ssize_t got = ::read(w.out, buf, sizeof buf);
                if (got > 0) { w.buf.append(buf, std::size_t(got)); continue; }
                if (got == 0) eof = true;
                else if (errno == EINTR) continue;
                break;
            }
            for (std::size_t nl; (nl = w.buf.find('\n')) != std::string::npos;) {
                const std::string line = w.buf.substr(0, nl);
                w.buf.erase(0, nl + 1);
                Json msg;
                if (core::Status s = parseJsonText(line, "worker output", msg); !s || !msg.is_object()) { killAll(); return core::Status::error("conform: a worker wrote something that is not the protocol: " + line.substr(0, 200)); }
                const std::string type = msg.value("type", "");
                if (type == "fatal") { killAll(); return core::Status::error("conform: " + msg.value("message", "a worker failed")); }
                if (type == "hello") {
                    w.ready = true;
                    startFailures = 0;
                    if (!greeted) {
                        greeted = true;
                        if (cb.hello) {
                            if (core::Status s = cb.hello(msg.value("environment", Json::object())); !s) { killAll(); return s; }
                            pending.clear();
                            for (std::size_t i = 0; i < tasks.size(); i++) if (!tasks[i].done) pending.push_back(int(i));
                        }
                    }
                } else if (type == "result" && w.task >= 0) {
                    const int t = w.task;
                    w.task = -1;
                    record(t, Attempt{msg.value("outcome", "crash"), msg.value("knownFailure", ""), msg.value("result", Json()), "", msSince(w.started)});
                }
            }
            if (eof) {
                const std::string how = reap(w, false);
                if (w.task >= 0) {
                    const int t = w.task;
                    w.task = -1;
                    record(t, Attempt{"crash", "", Json(), "the worker process " + how + " while it ran this case", msSince(w.started)});
                } else if (!w.ready) {
                    if (++startFailures >= 3) { killAll(); return core::Status::error("conform: a worker process " + how + " before it was ready (3 times)"); }
                }
            }
        }
        // Deadlines.
        const Clock::time_point now = Clock::now();
        for (Worker& w : workers) {
            if (w.pid < 0) continue;
            if (w.task >= 0 && now > w.deadline) {
                const int t = w.task;
                w.task = -1;
                reap(w, true);
                char b[160];
                std::snprintf(b, sizeof b, "no result within %.3g s: the worker was killed (--timeout)", o.timeoutSeconds);
                record(t, Attempt{"timeout", "", Json(), b, msSince(w.started)});
            } else if (!w.ready && now > w.deadline) {
                killAll();
                return core::Status::error("conform: a worker did not create its backends within " + std::to_string(int(o.startupSeconds)) + " s");
            }
        }
    }
    killAll();
    return {};
}

}  // namespace lockstep::app
