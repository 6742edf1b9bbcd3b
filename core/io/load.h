// core/io/load.h — one entry point for everything `lockstep render MODEL` accepts.
#pragma once
#include <string>

#include "core/scene.h"
#include "core/status.h"

namespace lockstep::core::io {

// `model` is a built-in name ("desk-fan", see core/models.h) or a path to a .gltf / .glb / .3ds
// file. Errors name the file, where in it and what is wrong.
Status loadModel(const std::string& model, Scene& out);

// File readers (core/io/gltf_import.cpp, core/io/import_3ds.cpp). They never read outside the
// folder of `path`, never crash or hang on bad input, and fill `out` only on success.
Status importGltf(const std::string& path, Scene& out);
Status import3ds(const std::string& path, Scene& out);

}  // namespace lockstep::core::io
