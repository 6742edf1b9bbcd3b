// tests/test_conform_unit.cpp — the conformance runner's pure parts: status classification and
// retries, baseline matching and validation, shard conventions, JSON input errors.
#include <algorithm>
#include <cstdio>
#include <numeric>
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
    EXPECT_TRUE(matches({{"vk-shader", "exact"}}, c));  // the Lockstep-VK variant: exact unless the run says otherwise
    Configuration textbook = c;
    textbook.vkShader = "textbook";
    EXPECT_FALSE(matches({{"vk-shader", "exact"}}, textbook));
    EXPECT_TRUE(matches({{"gl-driver", "osmesa"}, {"vk-shader", "textbook"}}, textbook));
    EXPECT_EQ(configurationOf({{"vk", {{"shader", "textbook"}}}}, "osmesa").vkShader, "textbook");
    EXPECT_EQ(configurationOf(nlohmann::json::object(), "osmesa").vkShader, "exact");  // results of runs before the variant was recorded
    EXPECT_EQ(textbook.toJson().value("vk-shader", ""), "textbook");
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


// The heaviest shard's time for a partition.
double heaviest(const std::vector<int>& shard, const std::vector<double>& t, int n) {
    std::vector<double> load(std::size_t(n), 0.0);
    for (std::size_t k = 0; k < shard.size(); k++) load[std::size_t(shard[k])] += t[k];
    return *std::max_element(load.begin(), load.end());
}

TEST(ConformShard, TimingsPartitionIsAPartitionDeterministicAndBalanced) {
    // Skewed: sorted order puts the slow cases of one kind next to each other (the 512x512 ones,
    // a 10-draw model), so interleaving hands them round-robin and leaves shards unequal.
    std::vector<std::string> names;
    std::vector<double> t;
    std::map<std::string, double> timings;
    for (int k = 0; k < 40; k++) {
        names.push_back("case" + std::to_string(100 + k));
        t.push_back(k % 4 == 0 ? 900.0 + k : k < 8 ? 400.0 : 20.0 + (k * 37) % 11);
        timings[names.back()] = t.back();
    }
    for (int n : {1, 2, 3, 4, 7}) {
        std::vector<double> loads;
        const std::vector<int> p = partitionCases(names, timings, n, &loads);
        ASSERT_EQ(p.size(), names.size());
        std::vector<int> per(std::size_t(n), 0);
        for (int s : p) { ASSERT_GE(s, 0); ASSERT_LT(s, n); per[std::size_t(s)]++; }  // each case in exactly one shard
        EXPECT_EQ(std::accumulate(per.begin(), per.end(), 0), int(names.size()));
        EXPECT_EQ(partitionCases(names, timings, n), p) << n;  // deterministic: every shard process computes the same
        std::map<std::string, double> reversed(timings.rbegin(), timings.rend());
        EXPECT_EQ(partitionCases(names, reversed, n), p) << n;
        EXPECT_DOUBLE_EQ(heaviest(p, t, n), *std::max_element(loads.begin(), loads.end()));
        std::vector<int> interleaved(names.size());
        for (std::size_t k = 0; k < names.size(); k++) interleaved[k] = int(k % std::size_t(n));
        const double total = std::accumulate(t.begin(), t.end(), 0.0), longest = *std::max_element(t.begin(), t.end());
        EXPECT_LE(heaviest(p, t, n), heaviest(interleaved, t, n)) << n;
        EXPECT_LE(heaviest(p, t, n), total / n + longest) << n;  // greedy's bound: at most one case over the mean
        if (n == 4) {
            EXPECT_LT(heaviest(p, t, n), 0.8 * heaviest(interleaved, t, n)) << "interleaving puts every 900 ms case in shard 0";
        }
    }
    // Without timings for the selection: interleaved, k mod N.
    std::vector<int> none = partitionCases(names, {{"other", 5.0}}, 3);
    for (std::size_t k = 0; k < names.size(); k++) EXPECT_EQ(none[k], int(k % 3));
    // A case without a timing counts as the median of the known ones.
    const std::vector<int> q = partitionCases({"a", "b", "c", "new"}, {{"a", 10}, {"b", 1}, {"c", 1}}, 2);
    EXPECT_EQ(q, (std::vector<int>{0, 1, 1, 1}));
}

TEST(ConformShard, TimingsFiles) {
    std::map<std::string, double> m;
    std::string e;
    ASSERT_TRUE(loadTimings(writeTemp("t1.json", R"({"environment": {}, "cases": [{"name": "a", "wallMs": 12.5}, {"name": "b", "status": "Skip", "wallMs": 0}, {"name": "c"}]})"), m, e)) << e;
    EXPECT_EQ(m, (std::map<std::string, double>{{"a", 12.5}}));
    ASSERT_TRUE(loadTimings(writeTemp("t2.json", R"({"lockstep-timings": 1, "ms": {"a": 3, "d": 4}})"), m, e)) << e;
    EXPECT_EQ(m, (std::map<std::string, double>{{"a", 3}, {"d", 4}}));  // later files override
    struct Bad { const char* text; const char* where; };
    for (const Bad& t : {Bad{R"([1, 2])", "expected a results.json"}, Bad{R"({"lockstep-timings": 2, "ms": {}})", "lockstep-timings: not 1"},
                         Bad{R"({"lockstep-timings": 1, "ms": {"a": -1}})", "ms.a: expected a number"},
                         Bad{R"({"cases": [{"name": "a", "wallMs": "x"}]})", "cases[0].wallMs"}, Bad{R"({"cases": [{"wallMs": 1}]})", "cases[0].name"}}) {
        const std::string p = writeTemp("bad-t.json", t.text);
        EXPECT_FALSE(loadTimings(p, m, e)) << t.text;
        EXPECT_NE(e.find(p + ": "), std::string::npos) << e;
        EXPECT_NE(e.find(t.where), std::string::npos) << e;
    }
}

}  // namespace
}  // namespace lockstep::app
