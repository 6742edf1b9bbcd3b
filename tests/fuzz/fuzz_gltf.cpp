// tests/fuzz/fuzz_gltf.cpp — libFuzzer harness for the glTF / GLB reader (core/io/gltf_import.cpp).
// An input that starts with the GLB magic is read as model.glb, any other as model.gltf; a scene
// that loads is also evaluated (the Frame the backends would get).
#include <cstring>

#include "core/io/gltf.h"
#include "core/io/load.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace lockstep;
    const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const std::string path = fuzz::scratch(glb ? "model.glb" : "model.gltf");
    if (!fuzz::writeInput(path, data, size)) return 0;
    core::io::GltfImportOptions opt;
    opt.limits = fuzz::fuzzLimits();
    std::vector<std::string> warnings;
    opt.warnings = &warnings;
    core::Scene scene;
    if (core::io::importGltf(path, scene, opt).ok()) (void)core::evaluate(scene, 0.5, {}, 8, 8);
    return 0;
}
