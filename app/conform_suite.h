// app/conform_suite.h — `lockstep conform --suite FILE`: several runs, each with its own
// environment, GL driver, baseline and result folder, in one command (docs/conformance.md).
//
//   {"lockstep-suite": 1,
//    "cases": ["../tests/cases"],                 // relative to the suite file
//    "jobs": 2, "retries": 1, "timeout": 60,      // defaults for every run
//    "runs": [{"name": "llvmpipe-t1", "gl-driver": "osmesa", "vk-shader": "exact", "env": {"LP_NUM_THREADS": "1"},
//              "baseline": "baseline.json", "expect": {"renderer": "llvmpipe", "mesa": "22.3.6"},
//              "prefix": "llvmpipe-t1", "cases": [...], "jobs": 1, "retries": 2, "timeout": 30}]}
// Each run is a child `lockstep conform` with the run's variables set (a null value unsets one),
// the Lockstep-VK variant "vk-shader" (exact, the default, or textbook: `--shader`),
// whose report goes to OUT/<prefix>/. Its renderer check fails the run (exit 3) when the GL
// renderer or Mesa version that was loaded is not the one the run names.
#pragma once
#include <string>

namespace lockstep::app {

struct SuiteOptions {
    std::string file, out;
    std::string shard;  // passed to every run
    int shardTotal = 0;
    bool quiet = false;
};

int runSuite(const SuiteOptions& options);

}  // namespace lockstep::app
