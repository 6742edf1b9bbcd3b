// app/conform_worker.h — the process that renders cases for `lockstep conform` (hidden `--worker`).
//
// Protocol, one line each way (docs/conformance.md): the worker creates both backends and writes
//   {"type":"hello","environment":{gl, vk, LP_NUM_THREADS, ...}}   or   {"type":"fatal","message":...}
// then reads "RUN <attempt> <case file>" lines from stdin and answers each with
//   {"type":"result","outcome":"pass|fail|crash","knownFailure":"...","result":{CaseResult}}
// It exits at the end of stdin. Its own stdout is redirected to stderr, so that nothing a driver
// prints can break the protocol. SIGINT is ignored: the runner decides when a worker stops.
//
// Test hook (tests only): LOCKSTEP_CONFORM_TEST_HOOK="ACTION:CASE,..." with ACTION one of
//   fail (the comparison is reported failed), fail-once (failed on attempt 0 only, then as rendered),
//   crash (the worker aborts), hang (the worker sleeps until killed). It lets the tests reach every
//   status with cases that really render; it never changes a result unless set.
#pragma once
#include <string>

namespace lockstep::app {

struct WorkerOptions {
    std::string glDriver = "osmesa";
    std::string expectations;  // loaded by the worker (tolerance overrides, known failures)
    std::string saveGl;        // folder for `lockstep agreement`
    bool bisect = false;       // on a comparison failure, find the first draw whose buffers differ
    bool textbookShader = false;  // backend_vk with ff_textbook.vert (`--shader textbook`)
};

int runWorker(const WorkerOptions& options);

}  // namespace lockstep::app
