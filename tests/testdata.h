// tests/testdata.h — where the shared sample models are: $LOCKSTEP_TESTDATA, else ../shared/testdata
// beside the checkout. A user's fresh clone has none: tests that need them GTEST_SKIP() with a message.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <string>

namespace lockstep::tests {

inline std::string testdataDir() {
    const char* env = std::getenv("LOCKSTEP_TESTDATA");
    return env && *env ? std::string(env) : std::string(LOCKSTEP_DEFAULT_TESTDATA);
}

inline bool haveTestdata() { return std::filesystem::is_directory(testdataDir()); }

#define LOCKSTEP_REQUIRE_TESTDATA()                                                                   \
    do {                                                                                              \
        if (!::lockstep::tests::haveTestdata())                                                       \
            GTEST_SKIP() << "sample models not found at " << ::lockstep::tests::testdataDir()         \
                         << " (set LOCKSTEP_TESTDATA to the shared testdata folder to run this test)"; \
    } while (0)

}  // namespace lockstep::tests
