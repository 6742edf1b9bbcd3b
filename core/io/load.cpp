// core/io/load.cpp
#include "core/io/load.h"

#include <algorithm>
#include <cctype>

#include "core/models.h"

namespace lockstep::core::io {

namespace {
std::string lowerExtension(const std::string& path) {
    const auto dot = path.find_last_of('.');
    const auto slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = path.substr(dot + 1);
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}
}  // namespace

Status loadModel(const std::string& model, Scene& out) {
    if (const ModelInfo* m = findModel(model)) {
        out = m->build();
        return {};
    }
    const std::string ext = lowerExtension(model);
    if (ext == "gltf" || ext == "glb") return importGltf(model, out);
    if (ext == "3ds") return import3ds(model, out);
    std::string names;
    for (const ModelInfo& m : builtinModels()) names += (names.empty() ? "" : ", ") + m.name;
    return Status::error("'" + model + "': not a built-in model (" + names + ") nor a .gltf, .glb or .3ds file");
}

}  // namespace lockstep::core::io
