// core/trace.h — where a backend records the API calls it makes (for `lockstep trace`,
// `render --trace` and the conformance report).
//
// Each backend routes every call through one place (backend_gl/gl_api, backend_vk/vk_api) that
// appends a TraceCall here when a Trace is attached. A call carries:
//   - text:   the call as issued, e.g. "glRotated(30, 0, 1, 0)", "vkCmdDraw(cmd, 36, 1, 0, 0)";
//   - name:   the entry point ("glRotated", "vkCmdDraw"), for counts per kind;
//   - result: what it returned or created ("3", "VK_SUCCESS", "VkBuffer 0x5"), "" for void;
//   - phase:  Setup (context, device, pipelines, uploads, anything cached across frames) or Frame;
//   - node:   index into `nodes` (the scene node / Draw the call belongs to), -1 = frame-level work;
//   - depth:  0 = issued by Lockstep; 1 = what the driver received on its behalf (e.g. the
//             glMultMatrixd that gluPerspective issues), listed right after its parent;
//   - redundant: a GL state call that set a value already current (marked, never hidden);
//   - repeat: how many calls the entry stands for (the per-vertex calls between glBegin and
//             glEnd are listed once, "glVertex4f x 36", with repeat 36), for counts per kind.
// The backends set `phase` and `node` through the helpers below; the call sites only add calls.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace lockstep::core {

enum class TracePhase { Setup, Frame };

struct TraceCall {
    std::string text;
    std::string name;
    std::string result;
    TracePhase phase = TracePhase::Frame;
    int node = -1;
    int depth = 0;
    bool redundant = false;
    int repeat = 1;
};

struct Trace {
    std::vector<TraceCall> calls;
    std::vector<std::string> nodes;  // labels of the scene nodes, in first-use order
    TracePhase phase = TracePhase::Frame;
    int node = -1;

    // Appends a call at the current phase and node. `name` defaults to the text up to '(' or ' '.
    TraceCall& add(std::string text, std::string result = {}, std::string name = {}) {
        if (name.empty()) name = text.substr(0, text.find_first_of("( "));
        calls.push_back(TraceCall{std::move(text), std::move(name), std::move(result), phase, node, 0, false});
        return calls.back();
    }
    // Subsequent calls belong to the node labelled `label` (reused when seen before).
    void beginNode(const std::string& label) {
        for (std::size_t i = 0; i < nodes.size(); i++)
            if (nodes[i] == label) { node = int(i); return; }
        nodes.push_back(label);
        node = int(nodes.size()) - 1;
    }
    void endNode() { node = -1; }
    // Appends a depth-1 call: what the driver received on behalf of the call added just before.
    TraceCall& addReceived(std::string text, std::string name = {}) {
        TraceCall& c = add(std::move(text), {}, std::move(name));
        c.depth = 1;
        return c;
    }

    // The texts alone, in order (what gl-calls.txt and vk-calls.txt list).
    std::vector<std::string> lines() const {
        std::vector<std::string> out;
        out.reserve(calls.size());
        for (const auto& c : calls) out.push_back(c.text);
        return out;
    }
};

// Sets trace->phase for the lifetime of the guard (no-op on a null trace).
class TracePhaseScope {
public:
    TracePhaseScope(Trace* t, TracePhase p) : t_(t), old_(t ? t->phase : p) { if (t_) t_->phase = p; }
    ~TracePhaseScope() { if (t_) t_->phase = old_; }
    TracePhaseScope(const TracePhaseScope&) = delete;
    TracePhaseScope& operator=(const TracePhaseScope&) = delete;
private:
    Trace* t_;
    TracePhase old_;
};

}  // namespace lockstep::core
