// core/io/load.h — one entry point for everything `lockstep render MODEL` accepts.
#pragma once
#include <string>
#include <vector>

#include "core/io/limits.h"
#include "core/scene.h"
#include "core/status.h"

namespace lockstep::core::io {

// How a model is read: the limits it is held to, and where the warnings go. A warning names a
// feature of the file that is not applied (a skin, morph targets, an extension, a 3DS chunk...);
// each is reported once. With `warnings` null they are written to stderr ("warning: ...").
struct LoadOptions {
    Limits limits;
    std::vector<std::string>* warnings = nullptr;
};

// `model` is a built-in name ("desk-fan", see core/models.h) or a path to a .gltf / .glb / .3ds
// file. Errors name the file, where in it and what is wrong.
Status loadModel(const std::string& model, Scene& out);
Status loadModel(const std::string& model, Scene& out, const LoadOptions& options);

// File readers (core/io/gltf_import.cpp, core/io/import_3ds.cpp). They never read outside the
// folder of `path`, never crash or hang on bad input, and fill `out` only on success.
Status importGltf(const std::string& path, Scene& out);
Status import3ds(const std::string& path, Scene& out);
Status import3ds(const std::string& path, Scene& out, const LoadOptions& options);

// Checks that `path` names a regular file (not a directory, FIFO, device or dangling/looping
// symlink) of at most `maxBytes`, without opening it; the error reads "PATH: REASON" and is worded
// the same for every reader.
Status checkInputFile(const std::string& path, std::uint64_t maxBytes, std::uint64_t& size);
// Reads such a file whole (opened with O_NONBLOCK, so a FIFO swapped in after the check cannot block).
Status readInputFile(const std::string& path, std::uint64_t maxBytes, std::vector<unsigned char>& out);

// Writes the warnings to stderr, one "warning: ..." line each (what loadModel does without a list).
void printWarnings(const std::vector<std::string>& warnings);

}  // namespace lockstep::core::io
