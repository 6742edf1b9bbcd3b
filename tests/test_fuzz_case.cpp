// The fuzzer's generator and shrinker (core/fuzz): deterministic, valid, and shrinking keeps cases valid.
#include <gtest/gtest.h>

#include "core/fuzz/fuzz_case.h"
#include "core/io/case_file.h"
#include "core/models.h"
#include "core/scene.h"

using namespace lockstep::core;

TEST(FuzzCase, SameSeedSameCaseOtherSeedOtherCase) {
    for (std::uint64_t i = 0; i < 20; i++) {
        EXPECT_EQ(fuzz::generateCase(42, i).doc, fuzz::generateCase(42, i).doc);
        EXPECT_NE(fuzz::generateCase(42, i).doc, fuzz::generateCase(43, i).doc);
    }
}

TEST(FuzzCase, EveryGeneratedCaseIsValidAndEveryFeatureIsReached) {
    std::map<std::string, int> seen;
    for (std::uint64_t i = 0; i < 1500; i++) {
        const fuzz::Generated g = fuzz::generateCase(7, i, 0.1);
        io::Case c;
        const Status s = io::parseCase(g.doc.dump(), "gen.json", c);
        ASSERT_TRUE(s.ok()) << "frame " << i << ": " << s.message() << "\n" << g.doc.dump();
        for (const auto& f : g.features) seen[f]++;
    }
    for (const std::string& f : fuzz::featureNames()) {
        if (f.rfind("model:", 0) == 0 && f != "model:controls") continue;  // 25 models at 10%: not every one in 1500
        EXPECT_GT(seen[f], 0) << f << " was never generated";
    }
}

TEST(FuzzCase, ShrinkCandidatesAreValidAndSmaller) {
    for (std::uint64_t i = 0; i < 40; i++) {
        const fuzz::Generated g = fuzz::generateCase(3, i, 0.0);
        for (const nlohmann::json& cand : fuzz::shrinkCandidates(g.doc)) {
            io::Case c;
            const Status s = io::parseCase(cand.dump(), "cand.json", c);
            ASSERT_TRUE(s.ok()) << s.message() << "\n" << cand.dump();
            EXPECT_LE(fuzz::caseWeight(cand), fuzz::caseWeight(g.doc));
            EXPECT_NE(cand, g.doc);
        }
    }
}

// A model's frame written inline parses back to the same frame (written again, the same JSON).
TEST(FuzzCase, FrameToCaseRoundTripsEveryModel) {
    for (const ModelInfo& m : builtinModels()) {
        const Frame f = evaluate(m.build(), 1.7, {}, 96, 80);
        const nlohmann::json doc = fuzz::frameToCase(f, "roundtrip/" + m.name);
        io::Case c;
        const Status s = io::parseCase(doc.dump(), m.name + ".json", c);
        ASSERT_TRUE(s.ok()) << m.name << ": " << s.message();
        EXPECT_EQ(c.frame.draws.size(), f.draws.size()) << m.name;
        EXPECT_EQ(fuzz::frameToCase(c.frame, "roundtrip/" + m.name), doc) << m.name;
    }
}

TEST(FuzzCase, SceneCaseKeepsTheChosenDrawsAndLights) {
    io::Case c;
    const Status s = io::parseCase(R"({"name": "t/s", "size": [64, 64], "scene": {"model": "refrigerator", "time": 3.5, "draws": [1, 3], "lights": [0]}})", "s.json", c);
    ASSERT_TRUE(s.ok()) << s.message();
    const Frame full = evaluate(findModel("refrigerator")->build(), 3.5, {}, 64, 64);
    ASSERT_EQ(c.frame.draws.size(), 2u);
    EXPECT_EQ(c.frame.draws[0].name, full.draws[1].name);
    EXPECT_EQ(c.frame.draws[1].name, full.draws[3].name);
    EXPECT_TRUE(c.frame.lights[0].enabled);
    for (int i = 1; i < 8; i++) EXPECT_FALSE(c.frame.lights[std::size_t(i)].enabled);
    io::Case bad;
    const Status e = io::parseCase(R"({"name": "t/s", "scene": {"model": "refrigerator", "draws": [3, 1]}})", "bad.json", bad);
    EXPECT_FALSE(e.ok());
    EXPECT_EQ(e.message(), "bad.json: scene.draws[1]: draw indices must increase");
}
