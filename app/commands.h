// app/commands.h — the `lockstep` subcommands. Exit codes: 0 done, 1 buffers disagree, 2 bad usage/input,
// 3 a backend failed, 4 an output could not be written (the message gives the OS's reason).
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace lockstep::app {

enum Exit { kOk = 0, kMismatch = 1, kBadInput = 2, kFailure = 3, kOutput = 4 };

// The case file a model argument stands for: SOURCE itself when it ends in .json, the file of a case
// name under the source tree's tests/cases (e.g. "lighting/spot_cutoff_30") when SOURCE is not a
// built-in model, else "" (app/cmd_trace.cpp). render, view and trace take either.
std::string caseFileFor(const std::string& source);

// `git describe --always --dirty --tags` of the source tree, read when called (app/cmd_conform.cpp);
// the configure-time value when the tree is not there. conform's and bench's reports name it.
std::string commitDescribe();

// Each registers its subcommand; the callback stores the exit code in `result`.
void addRender(CLI::App& app, int& result);
void addList(CLI::App& app, int& result);
void addConform(CLI::App& app, int& result);  // conform, lint, report
void addAgreement(CLI::App& app, int& result);
void addExport(CLI::App& app, int& result);
void addContactSheet(CLI::App& app, int& result);
void addFuzz(CLI::App& app, int& result);
void addDigest(CLI::App& app, int& result);  // hashes of every render, for byte-identical checks
void addView(CLI::App& app, int& result);  // only with LOCKSTEP_VIEWER
void addInfo(CLI::App& app, int& result);
void addAnim(CLI::App& app, int& result);
void addExplain(CLI::App& app, int& result);  // what a case teaches: manual section, GL calls, Vulkan mechanisms, agreement
void addTrace(CLI::App& app, int& result);  // every API call of one frame (app/cmd_trace.cpp)
void addBench(CLI::App& app, int& result);  // frame times of every backend configuration (docs/bench.md)
void addSoak(CLI::App& app, int& result);  // thousands of frames in one process, resident memory flat (docs/robustness.md)

}  // namespace lockstep::app
