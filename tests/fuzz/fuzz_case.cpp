// tests/fuzz/fuzz_case.cpp — libFuzzer harness for the case-file reader (core/io/case_file.cpp):
// parseCase on the bytes, and loadExpectations on the same bytes written to a file.
#include <string>
#include <vector>

#include "core/io/case_file.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace lockstep;
    core::io::Case c;
    (void)core::io::parseCase(std::string(reinterpret_cast<const char*>(data), size), "case.json", c);
    const std::string path = fuzz::scratch("expectations.json");
    if (!fuzz::writeInput(path, data, size)) return 0;
    std::vector<core::io::Expectation> e;
    (void)core::io::loadExpectations(path, e);
    return 0;
}
