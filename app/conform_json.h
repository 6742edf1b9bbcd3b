// app/conform_json.h — JSON files the conformance runner reads (results, baselines, suites).
//
// A path is checked before it is opened: only a regular file (after following symlinks) is read,
// so a named pipe, a folder or a symlink loop gives an error instead of blocking or aborting.
// Nothing nlohmann throws escapes (syntax errors and number overflow such as 1e999 alike); the
// message names the file, the line and column, and the reason.
#pragma once
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/status.h"

namespace lockstep::app {

core::Status readJsonFile(const std::string& path, nlohmann::json& out, std::uintmax_t limit = 512u << 20);
// Parses text; `name` names it in messages ("FILE:LINE:COL: ...").
core::Status parseJsonText(const std::string& text, const std::string& name, nlohmann::json& out);
// A regular, readable file of at most `limit` bytes, read whole into `out`.
core::Status readRegularFile(const std::string& path, std::string& out, std::uintmax_t limit = 512u << 20);

}  // namespace lockstep::app
