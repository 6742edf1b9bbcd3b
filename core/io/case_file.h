// core/io/case_file.h — declarative conformance cases (JSON, docs/case-format.md).
//
// A case is one Frame plus how to judge it: the comparison tolerance between the backends and
// optional probes (expected pixel colours / depths) so that both backends cannot be wrong the same
// way. Every key is checked: an unknown key or a bad value is an error naming the file, the key's
// path (e.g. "nodes[2].state.cull") and what was expected.
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/frame.h"
#include "core/image.h"
#include "core/status.h"

namespace lockstep::core::io {

struct PixelProbe {
    int x = 0, y = 0;            // image coordinates, row 0 at the top
    glm::ivec4 rgba{0};          // expected 0..255
    int tolerance = 0;           // per channel
};

struct DepthProbe {
    int x = 0, y = 0;
    float value = 0.0f;          // window-space depth
    float tolerance = 0.0f;
};

struct Case {
    std::string file;            // where it came from
    std::string name;            // unique, e.g. "lighting/spot_cutoff_30"
    std::string section;         // manual section: projections, camera, transforms, lighting, ...
    std::string description;
    Frame frame;
    Tolerance tolerance;         // default exact
    std::vector<PixelProbe> pixelProbes;
    std::vector<DepthProbe> depthProbes;
};

// Parses one case file. `out` is filled only on success.
Status loadCase(const std::string& path, Case& out);
// Parses JSON text (for tests); `file` names it in messages.
Status parseCase(const std::string& text, const std::string& file, Case& out);

// Every *.json under each path (files are taken as they are), sorted by path; expectations.json is
// not a case and is skipped.
Status findCaseFiles(const std::vector<std::string>& paths, std::vector<std::string>& files);

// A known, explained difference: replaces the case's tolerance for one backend pairing.
struct Expectation {
    std::string caseName;
    std::string driver;          // GL driver it applies to ("osmesa", "egl", "zink", "softpipe", "*")
    Tolerance tolerance;
    std::string measured;        // the measured difference, in words and numbers
    std::string why;             // the reason
    // A known defect rather than a tolerance: the case is reported as "known" while it fails and
    // as failed once it passes (so the entry is removed when the defect is fixed).
    bool knownFailure = false;
};
// Loads an expectations file (a JSON array of {case, driver, tolerance, measured, why}).
Status loadExpectations(const std::string& path, std::vector<Expectation>& out);

}  // namespace lockstep::core::io
