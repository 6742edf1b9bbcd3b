// app/trace_format.h — `lockstep trace` output: the calls each backend recorded in a core::Trace,
// as text, JSON or one self-contained HTML page (GL left, Vulkan right, one row per scene node).
//
// Works on any core::Trace (nothing here knows a backend): calls are grouped by phase (set-up,
// then frame) and, within a phase, by node in order of first use; frame-level calls (node -1) are
// a row of their own, "frame-level" before the first node and "after 'NODE'" once nodes began.
// Counts per call name are of what the driver received: depth-1 calls count, a call that has
// depth-1 calls beneath it (a GLU call) is listed apart as "issued on the API's behalf", and a
// summarised call ("glVertex4f x 36") counts its repeat.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/backend.h"
#include "core/trace.h"

namespace lockstep::app {

struct TracedApi {
    std::string api;             // "gl" or "vk"
    std::string title;           // "OpenGL", "Vulkan"
    core::DeviceInfo device;
    const core::Trace* trace = nullptr;
};

struct TraceReport {
    std::string scene;           // model or case name
    std::string source;          // what the user asked for (MODEL, FILE or CASE)
    double time = 0;
    int width = 0, height = 0;
    std::size_t draws = 0;
    std::vector<TracedApi> apis;  // in column order
};

// Per call name: calls the driver received, in set-up and in the frame.
struct CallCount {
    long setup = 0, frame = 0;
    long total() const { return setup + frame; }
};
std::map<std::string, CallCount> receivedCounts(const core::Trace& t);
// Per call name: calls that had depth-1 calls beneath them (issued, never received by the driver).
std::map<std::string, CallCount> wrapperCounts(const core::Trace& t);

// A state-setting call (glEnable, glMaterialfv, glBindTexture, vkCmdBind*, vkCmdSet* ...), by name.
bool isStateCall(const std::string& name);
// A call that draws (glBegin/glEnd, glDrawArrays, glDrawElements, vkCmdDraw*).
bool isDrawCall(const std::string& name);

std::string formatTraceText(const TraceReport& r);
std::string formatTraceJson(const TraceReport& r);
std::string formatTraceHtml(const TraceReport& r);

}  // namespace lockstep::app
