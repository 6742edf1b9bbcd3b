// tests/fuzz/fuzz_3ds.cpp — libFuzzer harness for the 3DS reader (core/io/import_3ds.cpp, assimp).
#include "core/io/load.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace lockstep;
    const std::string path = fuzz::scratch("model.3ds");
    if (!fuzz::writeInput(path, data, size)) return 0;
    core::io::LoadOptions opt;
    opt.limits = fuzz::fuzzLimits();
    std::vector<std::string> warnings;
    opt.warnings = &warnings;
    core::Scene scene;
    if (core::io::import3ds(path, scene, opt).ok()) (void)core::evaluate(scene, 0.5, {}, 8, 8);
    return 0;
}
