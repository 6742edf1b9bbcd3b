// core/trace.h — where a backend records the API calls it makes (for `lockstep trace`).
// Each backend routes its calls through one place that appends here when a Trace is attached.
#pragma once
#include <string>
#include <vector>

namespace lockstep::core {

struct Trace {
    std::vector<std::string> calls;  // one line per API call, e.g. "glRotated(30, 0, 1, 0)"
    void add(std::string line) { calls.push_back(std::move(line)); }
};

}  // namespace lockstep::core
