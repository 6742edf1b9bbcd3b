// core/io/gltf.h — glTF 2.0 import options and export (docs/gltf-mapping.md has the mapping).
//
// importGltf(path, out) (core/io/load.h) uses the default ImportOptions. Files written by
// exportGltf carry Lockstep's exact values in "extras": {"lockstep": ...}; the importer honours
// them, so export -> import reproduces the evaluated Frames exactly at the export's sample times.
#pragma once
#include <string>
#include <vector>

#include "core/io/limits.h"
#include "core/scene.h"
#include "core/status.h"

namespace lockstep::core::io {

struct GltfImportOptions {
    bool useLockstepExtras = true;   // honour "extras": {"lockstep": ...} written by exportGltf
    bool computeFlatNormals = true;  // triangle primitives without NORMAL get face normals
    int maxNodeDepth = 64;           // deeper node hierarchies are refused (the GL limit is checked too)
    Limits limits;                   // file size, memory, nodes, texture size, JSON depth (core/io/limits.h)
    // Features of the file that are not applied (skins, morph targets, animations after the first,
    // extensions, textures fixed-function cannot use): one message each. Null: discarded.
    std::vector<std::string>* warnings = nullptr;
};

Status importGltf(const std::string& path, Scene& out, const GltfImportOptions& options);

struct ExportOptions {
    double sampleRate = 30.0;        // Hz: Node::animate drivers are sampled over Scene::duration
    ControlValues values;            // control values while sampling (missing: the control's initial)
};

// Writes `scene` as .gltf (JSON, buffers embedded as base64 data URIs) or .glb (binary), chosen by
// the extension of `path` (case-insensitive). Written whole or not at all (temporary file + rename).
Status exportGltf(const Scene& scene, const std::string& path, const ExportOptions& options = {});
// The same; `writeError` tells a failure to write the file (exit 4) from one to export the scene.
Status exportGltf(const Scene& scene, const std::string& path, const ExportOptions& options, bool& writeError);

// The times at which exportGltf samples the animation: duration * k / n, k = 0..n,
// n = max(1, ceil(duration * sampleRate)); just {0} when the duration is not positive.
std::vector<double> exportSampleTimes(const Scene& scene, const ExportOptions& options = {});

}  // namespace lockstep::core::io
