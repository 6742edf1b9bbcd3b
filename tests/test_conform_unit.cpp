// tests/test_conform_unit.cpp — the conformance runner's pure parts: status classification and
// retries, baseline matching and validation, shard conventions, JSON input errors.
#include <cstdio>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "app/baseline.h"
#include "app/conform_json.h"
#include "app/conform_shard.h"

namespace lockstep::app {
namespace {

using V = std::vector<std::string>;

BaselineEntry entry(const std::string& status) { return BaselineEntry{"c", status, "why", "test"}; }

TEST(ConformStatus, EveryTransition) {
    const BaselineEntry fail = entry("Fail"), crash = entry("Crash"), timeout = entry("Timeout"), flake = entry("Flake"), skip = entry("Skip");
    EXPECT_EQ(classify(V{"pass"}, nullptr), "Pass");
    EXPECT_EQ(classify(V{"fail", "fail"}, nullptr), "Fail");
    EXPECT_EQ(classify(V{"fail", "pass"}, nullptr), "Flake");
    EXPECT_EQ(classify(V{"crash", "pass"}, nullptr), "Flake");
    EXPECT_EQ(classify(V{"crash", "crash"}, nullptr), "Crash");
    EXPECT_EQ(classify(V{"timeout", "timeout"}, nullptr), "Timeout");
    EXPECT_EQ(classify(V{"fail"}, &fail), "ExpectedFail");
    EXPECT_EQ(classify(V{"pass"}, &fail), "UnexpectedPass");
    EXPECT_EQ(classify(V{"crash"}, &fail), "Crash");  // another kind of failure is reported as itself
    EXPECT_EQ(classify(V{"crash"}, &crash), "ExpectedFail");
    EXPECT_EQ(classify(V{"timeout"}, &timeout), "ExpectedFail");
    EXPECT_EQ(classify(V{"fail"}, &timeout), "Fail");
    EXPECT_EQ(classify(V{"pass"}, &flake), "Pass");
    EXPECT_EQ(classify(V{"fail", "pass"}, &flake), "Flake");
    EXPECT_EQ(classify(V{"fail", "fail"}, &flake), "Flake");
    EXPECT_EQ(classify(V{}, &skip), "Skip");
    for (const char* s : {"Fail", "UnexpectedPass", "Crash", "Timeout"}) EXPECT_TRUE(isFailureStatus(s)) << s;
    for (const char* s : {"Pass", "ExpectedFail", "Flake", "Skip"}) EXPECT_FALSE(isFailureStatus(s)) << s;
}

TEST(ConformStatus, Retries) {
    const BaselineEntry fail = entry("Fail"), flake = entry("Flake");
    EXPECT_TRUE(wantsRetry(V{}, nullptr, 0));             // the first attempt
    EXPECT_FALSE(wantsRetry(V{"pass"}, nullptr, 2));
    EXPECT_TRUE(wantsRetry(V{"fail"}, nullptr, 2));
    EXPECT_TRUE(wantsRetry(V{"fail", "timeout"}, nullptr, 2));
    EXPECT_FALSE(wantsRetry(V{"fail", "fail", "fail"}, nullptr, 2));  // 1 + 2 attempts
    EXPECT_FALSE(wantsRetry(V{"fail"}, nullptr, 0));
    EXPECT_FALSE(wantsRetry(V{"fail"}, &fail, 2));         // an expected failure runs once
    EXPECT_TRUE(wantsRetry(V{"fail"}, &flake, 1));
}

TEST(ConformBaseline, MatchesConfigurations) {
    Configuration c{"osmesa", "22.3.6", "2", "llvmpipe (LLVM 15.0.6, 256 bits)"};
    EXPECT_TRUE(matches(nlohmann::json::object(), c));
    EXPECT_TRUE(matches({{"gl-driver", "osmesa"}, {"renderer", "llvmpipe"}}, c));
    EXPECT_FALSE(matches({{"gl-driver", "egl"}}, c));
    EXPECT_FALSE(matches({{"mesa", "23.0"}}, c));
    EXPECT_FALSE(matches({{"LP_NUM_THREADS", "1"}}, c));
    EXPECT_EQ(mesaVersionOf("OpenGL 4.5 (Compatibility Profile) Mesa 22.3.6"), "22.3.6");
    EXPECT_EQ(mesaVersionOf("Vulkan 1.3.230 Mesa 23.1.0-devel (LLVM 15.0.6)"), "23.1.0-devel");
    EXPECT_EQ(mesaVersionOf("OpenGL 4.6 NVIDIA 535"), "unknown");
}

std::string writeTemp(const std::string& name, const std::string& text) {
    const std::string p = testing::TempDir() + name;
    std::ofstream(p) << text;
    return p;
}

TEST(ConformBaseline, LaterConfigurationsOverride) {
    const std::string p = writeTemp("b1.json", R"({"lockstep-baseline": 1, "configurations": [
        {"expected": [{"case": "a", "status": "Fail", "why": "any"}, {"case": "b", "status": "Skip", "why": "any"}]},
        {"match": {"gl-driver": "zink"}, "expected": [{"case": "a", "status": "Flake", "why": "zink"}]}]})");
    Baseline b;
    ASSERT_TRUE(loadBaseline(p, b));
    auto osmesa = entriesFor(b, Configuration{"osmesa", "22.3.6", "unset", "llvmpipe"});
    auto zink = entriesFor(b, Configuration{"zink", "22.3.6", "unset", "zink"});
    EXPECT_EQ(osmesa.at("a").status, "Fail");
    EXPECT_EQ(zink.at("a").status, "Flake");
    EXPECT_EQ(zink.at("b").status, "Skip");
    EXPECT_EQ(zink.at("a").source, p + ": configurations[1].expected[0]");
}

TEST(ConformBaseline, ErrorsNameThePlace) {
    struct Bad { const char* text; const char* where; };
    for (const Bad& t : {Bad{R"({"lockstep-baseline": 2, "configurations": []})", "lockstep-baseline: missing or not 1"},
                         Bad{R"({"lockstep-baseline": 1, "configurations": [{"match": {"driver": "x"}}]})", "configurations[0].match.driver: unknown key"},
                         Bad{R"({"lockstep-baseline": 1, "configurations": [{"expected": [{"case": "a", "status": "Fail"}]}]})", "configurations[0].expected[0].why: missing"},
                         Bad{R"({"lockstep-baseline": 1, "configurations": [{"expected": [{"case": "a", "status": "Pass", "why": "w"}]}]})", "expected[0].status: 'Pass' is not one of"},
                         Bad{R"({"lockstep-baseline": 1, "configurations": [{"expected": [{"case": "a", "status": "Fail", "why": 1e999}]}]})", ":1:"}}) {
        Baseline b;
        const core::Status s = loadBaseline(writeTemp("bad.json", t.text), b);
        ASSERT_FALSE(s) << t.text;
        EXPECT_NE(s.message().find(t.where), std::string::npos) << s.message();
    }
}

TEST(ConformJson, OverflowAndSyntaxHaveLineAndColumn) {
    nlohmann::json j;
    core::Status s = parseJsonText("{\n  \"a\": [1,\n   1e999]}", "f.json", j);
    ASSERT_FALSE(s);
    EXPECT_NE(s.message().find("f.json:3:"), std::string::npos) << s.message();
    EXPECT_NE(s.message().find("number overflow"), std::string::npos) << s.message();
    s = parseJsonText("{\"a\": }", "g.json", j);
    ASSERT_FALSE(s);
    EXPECT_NE(s.message().find("g.json:1:"), std::string::npos) << s.message();
    EXPECT_TRUE(parseJsonText("{\"a\": 1e300}", "h.json", j));
    s = readJsonFile(testing::TempDir(), j);
    ASSERT_FALSE(s);
    EXPECT_NE(s.message().find("is a folder"), std::string::npos) << s.message();
}

TEST(ConformShard, OneAndZeroBasedConventionsAgree) {
    for (int n = 1; n <= 5; n++)
        for (int i = 0; i < n; i++) {
            std::map<std::string, std::string> gitlab{{"CI_NODE_INDEX", std::to_string(i + 1)}, {"CI_NODE_TOTAL", std::to_string(n)}};
            std::map<std::string, std::string> k8s{{"JOB_COMPLETION_INDEX", std::to_string(i)}, {"LOCKSTEP_SHARD_TOTAL", std::to_string(n)}};
            auto from = [](const std::map<std::string, std::string>& m) {
                return [&m](const char* k) -> const char* { auto it = m.find(k); return it == m.end() ? nullptr : it->second.c_str(); };
            };
            Shard a, b, c, d;
            std::string e;
            ASSERT_TRUE(resolveShard("gitlab", 0, from(gitlab), a, e)) << e;
            ASSERT_TRUE(resolveShard("k8s", 0, from(k8s), b, e)) << e;
            ASSERT_TRUE(resolveShard("auto", 0, from(k8s), c, e)) << e;
            ASSERT_TRUE(resolveShard(std::to_string(i) + "/" + std::to_string(n), 0, from({}), d, e)) << e;
            for (const Shard* s : {&a, &b, &c}) { EXPECT_EQ(s->index, d.index); EXPECT_EQ(s->count, d.count); }
        }
    Shard s;
    std::string e;
    auto none = [](const char*) -> const char* { return nullptr; };
    EXPECT_FALSE(resolveShard("auto", 0, none, s, e));
    EXPECT_FALSE(resolveShard("2/2", 0, none, s, e));
    EXPECT_FALSE(resolveShard("1/0", 0, none, s, e));
    EXPECT_FALSE(resolveShard("1/2x", 0, none, s, e));
    auto zero = [](const char* k) -> const char* { return std::string(k) == "CI_NODE_INDEX" ? "0" : std::string(k) == "CI_NODE_TOTAL" ? "3" : nullptr; };
    EXPECT_FALSE(resolveShard("gitlab", 0, zero, s, e));
    EXPECT_NE(e.find("1-based"), std::string::npos) << e;
    auto k8s = [](const char* k) -> const char* { return std::string(k) == "JOB_COMPLETION_INDEX" ? "3" : nullptr; };
    EXPECT_FALSE(resolveShard("k8s", 3, k8s, s, e));  // index 3 of 3: 0-based
    EXPECT_TRUE(resolveShard("k8s", 4, k8s, s, e));
    EXPECT_EQ(s.index, 3);
}

}  // namespace
}  // namespace lockstep::app
