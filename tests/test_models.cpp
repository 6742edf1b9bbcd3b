// The 25 built-in models answer the assignment (SEED.md §7): dependent objects, a material per
// object, controls that move independent parts, an animation that shows the model working.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "core/models.h"

using namespace lockstep::core;

namespace {

struct Stats {
    int meshNodes = 0;
    int dependentMeshNodes = 0;  // mesh nodes below another mesh node
    int defaultMaterials = 0;
    std::set<std::vector<float>> materials;
    int maxDepth = 0;
};

std::vector<float> key(const Material& m) {
    return {m.ambient.r, m.ambient.g, m.ambient.b, m.diffuse.r, m.diffuse.g, m.diffuse.b, m.diffuse.a,
            m.specular.r, m.specular.g, m.specular.b, m.emission.r, m.emission.g, m.emission.b, m.shininess};
}

void walk(const Node& n, int depth, bool underMesh, Stats& s) {
    s.maxDepth = std::max(s.maxDepth, depth);
    if (n.mesh) {
        s.meshNodes++;
        if (underMesh) s.dependentMeshNodes++;
        s.materials.insert(key(n.front));
        if (key(n.front) == key(Material{})) s.defaultMaterials++;
    }
    for (const Node& c : n.children) walk(c, depth + 1, underMesh || bool(n.mesh), s);
}

bool framesDiffer(const Frame& a, const Frame& b) {
    if (a.draws.size() != b.draws.size()) return true;
    for (std::size_t i = 0; i < a.draws.size(); i++)
        if (drawMatrices(a, a.draws[i]).modelview != drawMatrices(b, b.draws[i]).modelview) return true;
    return false;
}

bool allFinite(const Frame& f) {
    for (const Draw& d : f.draws) {
        const DrawMatrices m = drawMatrices(f, d);
        for (int c = 0; c < 4; c++)
            for (int r = 0; r < 4; r++)
                if (!std::isfinite(m.mvp[c][r])) return false;
    }
    return true;
}

class Model : public ::testing::TestWithParam<std::size_t> {};

}  // namespace

TEST(Models, TwentyFiveVariantsInOrderWithUniqueNames) {
    const auto& all = builtinModels();
    ASSERT_EQ(all.size(), 25u);
    std::set<std::string> names;
    for (std::size_t i = 0; i < all.size(); i++) {
        EXPECT_EQ(all[i].variant, int(i) + 1);
        EXPECT_TRUE(names.insert(all[i].name).second) << all[i].name;
        EXPECT_EQ(findModel(all[i].name), &all[i]);
    }
    EXPECT_EQ(findModel("no-such-model"), nullptr);
}

TEST_P(Model, AnswersTheAssignment) {
    const ModelInfo& info = builtinModels()[GetParam()];
    const Scene s = info.build();
    EXPECT_EQ(s.name, info.name);
    EXPECT_FALSE(s.description.empty());
    Stats st;
    walk(s.root, 0, false, st);
    EXPECT_GE(st.meshNodes, 4) << "a model is more than a few boxes";
    EXPECT_GE(st.dependentMeshNodes, 1) << "needs a dependent object (a part that moves with its parent)";
    EXPECT_EQ(st.defaultMaterials, 0) << "every object has its own material, none GL's default";
    EXPECT_GE(int(st.materials.size()), std::min(st.meshNodes, 4)) << "distinct materials per object";
    EXPECT_GE(st.maxDepth, 2);
    EXPECT_FALSE(s.lights.empty());
    EXPECT_LE(s.lights.size(), 8u);
    EXPECT_GT(s.duration, 0.0);

    // It works: the animation moves something.
    const Frame f0 = evaluate(s, 0.0, {}, 128, 128);
    EXPECT_FALSE(f0.draws.empty());
    bool moved = false;
    for (double t : {s.duration * 0.25, s.duration * 0.5, s.duration * 0.75})
        moved = moved || framesDiffer(f0, evaluate(s, t, {}, 128, 128));
    EXPECT_TRUE(moved) << "the animation must move a part";

    // Controls drive independent parts and stay in range.
    EXPECT_FALSE(s.controls.empty());
    for (const Control& c : s.controls) {
        EXPECT_LT(c.min, c.max) << c.name;
        EXPECT_GE(c.initial, c.min) << c.name;
        EXPECT_LE(c.initial, c.max) << c.name;
        EXPECT_FALSE(c.keyDown.empty() || c.keyUp.empty()) << c.name << " needs key bindings";
        const Frame lo = evaluate(s, 0.37, {{c.name, c.min}}, 128, 128);
        const Frame hi = evaluate(s, 0.37, {{c.name, c.max}}, 128, 128);
        EXPECT_TRUE(framesDiffer(lo, hi)) << "control '" << c.name << "' changes nothing at t = 0.37";
        EXPECT_TRUE(allFinite(lo) && allFinite(hi)) << c.name;
    }
    // Determinism.
    const Frame a = evaluate(s, 1.234, {}, 128, 128), b = evaluate(s, 1.234, {}, 128, 128);
    EXPECT_FALSE(framesDiffer(a, b));
}

INSTANTIATE_TEST_SUITE_P(Builtin, Model, ::testing::Range<std::size_t>(0, 25),
                         [](const ::testing::TestParamInfo<std::size_t>& i) {
                             std::string n = builtinModels()[i.param].name;
                             for (char& c : n) if (c == '-') c = '_';
                             return n;
                         });
