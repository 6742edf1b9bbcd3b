// app/conform_pool.h — runs case files in worker processes under a deadline per attempt.
//
// deqp-runner's shape: `jobs` long-lived workers (conform_worker.h) take cases one at a time from
// one queue. A worker that dies is a Crash of the case it had, one that overruns the deadline is
// killed and the case is a Timeout; either way a fresh worker continues with the next case. A
// SIGINT or SIGTERM stops the dispatch, kills the workers and returns with `interrupted` set, so
// that the caller can write the results it has.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"

namespace lockstep::app {

struct Attempt {
    std::string outcome;  // pass, fail, crash, timeout
    std::string knownFailure;
    nlohmann::json result;  // a CaseResult (toJson), or null for a crash or timeout of the process
    std::string message;    // for a crash or timeout of the process
    double ms = 0.0;        // wall time of the attempt
};

struct PoolTask {
    std::string file;
    std::vector<Attempt> attempts;
    bool done = false;  // set by the caller for a case not to run (e.g. Skip)
};

struct PoolOptions {
    std::vector<std::string> workerArgv;  // argv of a worker, [0] is the executable
    int jobs = 1;
    double timeoutSeconds = 60.0;         // per attempt
    double startupSeconds = 120.0;        // for a worker to create its backends
};

struct PoolCallbacks {
    // After the first worker's hello, before any case is dispatched: may mark tasks done.
    std::function<core::Status(const nlohmann::json& environment)> hello;
    // After each attempt: true to queue the task once more.
    std::function<bool(const PoolTask&)> again;
    // When a task is finished.
    std::function<void(const PoolTask&)> finished;
};

// `interruptedBy` is set to "SIGINT" or "SIGTERM" when a signal stopped the run.
core::Status runPool(const PoolOptions& options, std::vector<PoolTask>& tasks, const PoolCallbacks& callbacks, std::string& interruptedBy);

}  // namespace lockstep::app
