// core/io/limits.h — what one model file may make Lockstep read and allocate (docs/robustness.md).
//
// Every reader checks these before it reads or allocates, and a refusal names the limit the way
// the command line sets it ("--limit memory=8G"), so the user knows what to raise. The defaults
// fit a machine with a few GB free (the CI machine has 24 GB): a legal but hostile 500-byte file
// cannot take the machine down, and every sample model loads far below them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.h"

namespace lockstep::core::io {

struct Limits {
    // Bytes a file may make Lockstep materialise: every accessor decoded (8 bytes per component),
    // every image decoded and every texture copied (4 bytes per texel), counted as they are made.
    std::uint64_t memoryBytes = 4ull << 30;
    std::uint64_t fileBytes = 256ull << 20;   // the model file and each external file it names
    std::uint64_t nodes = 100000;             // glTF nodes / 3DS keyframer nodes
    std::uint64_t textureSide = 16384;        // width and height of one decoded image
    std::uint64_t jsonDepth = 256;            // nesting of arrays/objects in a JSON file (glTF, case)
};

// "memory", "file-size", "nodes", "texture-side", "json-depth": the names --limit takes.
const std::vector<std::string>& limitNames();
// Parses NAME=VALUE (VALUE a whole number with an optional K, M, G or T suffix, powers of 1024)
// into `limits`; the error names the option and what was expected.
Status setLimit(Limits& limits, const std::string& nameEqValue);
// Parses a size such as "4G", "512M", "100000" (the value of --max-memory).
bool parseSize(const std::string& text, std::uint64_t& out);
// "4 GiB", "256 MiB", "100000" — for messages.
std::string describeBytes(std::uint64_t bytes);

// A running total charged against Limits::memoryBytes before each allocation it guards.
class Budget {
public:
    explicit Budget(std::uint64_t limit) : limit_(limit) {}
    // False (and `why` set) if `bytes` more would exceed the budget; `what` names the allocation.
    bool charge(std::uint64_t bytes, const std::string& what, std::string& why);
    std::uint64_t used() const { return used_; }
private:
    std::uint64_t limit_, used_ = 0;
};

// The deepest nesting of arrays and objects in JSON `text` (strings skipped), scanning without
// recursion; stops early and returns the offset where `limit` was first exceeded in `at`.
// Returns true if the depth stays within `limit`.
bool jsonDepthWithin(const char* text, std::size_t size, std::uint64_t limit, std::size_t& at);

}  // namespace lockstep::core::io
