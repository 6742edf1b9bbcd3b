// core/io/limits.cpp — Limits parsing, the memory Budget and the JSON depth scan.
#include "core/io/limits.h"

#include <cctype>

namespace lockstep::core::io {

const std::vector<std::string>& limitNames() {
    static const std::vector<std::string> names = {"memory", "file-size", "nodes", "texture-side", "json-depth"};
    return names;
}

bool parseSize(const std::string& text, std::uint64_t& out) {
    if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0]))) return false;
    std::uint64_t v = 0;
    std::size_t i = 0;
    for (; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); i++) {
        const std::uint64_t d = std::uint64_t(text[i] - '0');
        if (v > (UINT64_MAX - d) / 10) return false;
        v = v * 10 + d;
    }
    int shift = 0;
    if (i < text.size()) {
        switch (std::toupper(static_cast<unsigned char>(text[i]))) {
            case 'K': shift = 10; break;
            case 'M': shift = 20; break;
            case 'G': shift = 30; break;
            case 'T': shift = 40; break;
            default: return false;
        }
        i++;
        if (i < text.size() && (text[i] == 'i' || text[i] == 'I')) i++;
        if (i < text.size() && (text[i] == 'b' || text[i] == 'B')) i++;
    }
    if (i != text.size()) return false;
    if (shift && v > (UINT64_MAX >> shift)) return false;
    out = v << shift;
    return true;
}

std::string describeBytes(std::uint64_t b) {
    const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
    int u = 0;
    while (u < 4 && b >= 1024 && b % 1024 == 0) { b /= 1024; u++; }
    return std::to_string(b) + " " + units[u];
}

Status setLimit(Limits& limits, const std::string& kv) {
    const auto eq = kv.find('=');
    std::string names;
    for (const std::string& n : limitNames()) names += (names.empty() ? "" : ", ") + n;
    if (eq == std::string::npos) return Status::error("--limit '" + kv + "': expected NAME=VALUE with NAME one of " + names);
    const std::string name = kv.substr(0, eq);
    std::uint64_t v = 0;
    if (!parseSize(kv.substr(eq + 1), v) || v == 0)
        return Status::error("--limit '" + kv + "': the value must be a positive whole number, optionally with K, M, G or T (powers of 1024)");
    if (name == "memory") limits.memoryBytes = v;
    else if (name == "file-size") limits.fileBytes = v;
    else if (name == "nodes") limits.nodes = v;
    else if (name == "texture-side") limits.textureSide = v;
    else if (name == "json-depth") limits.jsonDepth = v;
    else return Status::error("--limit '" + kv + "': unknown limit '" + name + "' (expected one of " + names + ")");
    return {};
}

bool Budget::charge(std::uint64_t bytes, const std::string& what, std::string& why) {
    if (bytes > limit_ || used_ > limit_ - bytes) {
        why = what + " needs " + std::to_string(bytes) + " bytes, which would take this file past the memory limit of " + describeBytes(limit_) +
              " (" + std::to_string(used_) + " bytes used so far; raise it with --max-memory or --limit memory=SIZE)";
        return false;
    }
    used_ += bytes;
    return true;
}

bool jsonDepthWithin(const char* p, std::size_t n, std::uint64_t limit, std::size_t& at) {
    std::uint64_t depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < n; i++) {
        const char c = p[i];
        if (inString) {
            if (c == '\\') i++;
            else if (c == '"') inString = false;
            continue;
        }
        if (c == '"') inString = true;
        else if (c == '[' || c == '{') {
            if (++depth > limit) { at = i; return false; }
        } else if ((c == ']' || c == '}') && depth > 0) depth--;
    }
    return true;
}

}  // namespace lockstep::core::io
