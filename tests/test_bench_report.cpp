// tests/test_bench_report.cpp — bench/report.cpp's statistics on made-up results: the paired
// per-repetition ratio and its interval, and the rule that calls the last step of a sweep
// super-linear only when its excess over the fitted line is larger than the repetitions' spread.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/report.h"

namespace lockstep::bench {
namespace {

TEST(BenchReport, PairedRatioOfConstantRatioIsExact) {
    std::vector<double> a, b;
    for (int i = 0; i < 61; ++i) b.push_back(1.0 + 0.1 * (i % 7)), a.push_back(0.5 * b.back());
    const PairedRatio p = pairedRatio(a, b);
    EXPECT_EQ(p.n, 61);
    EXPECT_DOUBLE_EQ(p.median, 0.5);
    EXPECT_DOUBLE_EQ(p.lo, 0.5);
    EXPECT_DOUBLE_EQ(p.hi, 0.5);
}

TEST(BenchReport, PairedRatioIntervalIsOrderStatistics) {
    // Ratios 1, 2, ..., 100 in shuffled order: median 50.5; the 95 % interval of the median runs
    // from the order statistic at 50 - 9.8 to the one at 50 + 9.8 (ranks 40 and 60, 0-based).
    std::vector<double> a, b;
    for (int i = 0; i < 100; ++i) a.push_back(double((i * 37) % 100 + 1)), b.push_back(1.0);
    const PairedRatio p = pairedRatio(a, b);
    EXPECT_EQ(p.n, 100);
    EXPECT_DOUBLE_EQ(p.median, 50.5);
    EXPECT_DOUBLE_EQ(p.lo, 41.0);
    EXPECT_DOUBLE_EQ(p.hi, 61.0);
    // Few repetitions: the interval is the whole range.
    const PairedRatio q = pairedRatio({1.0, 3.0, 2.0}, {1.0, 1.0, 1.0});
    EXPECT_DOUBLE_EQ(q.median, 2.0);
    EXPECT_DOUBLE_EQ(q.lo, 1.0);
    EXPECT_DOUBLE_EQ(q.hi, 3.0);
}

TEST(BenchReport, PairedRatioNeedsRepetitionsOfTheSameRounds) {
    EXPECT_EQ(pairedRatio({1.0, 2.0}, {1.0}).n, 0);
    EXPECT_EQ(pairedRatio({}, {}).n, 0);
}

Json stat(double median, double spread) {
    return {{"median", median}, {"p10", median - spread / 2}, {"p90", median + spread / 2}, {"min", median - spread}, {"max", median + spread}, {"n", 15}};
}

// A run of two series on one configuration: "fill/opaque" rises steeply at its last point, with
// `spread` ms between p10 and p90 at every point; and a model with 41 paired samples.
Json madeUpRun(double spread) {
    Json r = {{"threads", {2}}, {"configs", Json::array()}, {"workloads", Json::array()}, {"results", Json::array()}};
    for (const char* c : {"osmesa-model", "vk"}) r["configs"].push_back({{"config", c}, {"label", c}, {"threads", 2}});
    const double xs[5] = {1, 2, 4, 8, 16}, ys[5] = {1.0, 1.3, 1.9, 3.1, 7.0};  // 0.3 ms per layer, then 0.49
    for (int i = 0; i < 5; ++i) {
        const std::string name = "fill/opaque/" + std::to_string(int(xs[i]));
        r["workloads"].push_back({{"name", name}, {"group", "fill"}, {"series", "fill/opaque"}, {"x", xs[i]}, {"width", 512}, {"height", 512}});
        for (const char* c : {"osmesa-model", "vk"})
            r["results"].push_back({{"config", c}, {"threads", 2}, {"workload", name}, {"draw", stat(ys[i], spread)}, {"render_read", stat(ys[i] + 0.5, spread)},
                                    {"counts", {{"triangles", 2 * xs[i]}, {"pixels", 262144}}}});
    }
    r["workloads"].push_back({{"name", "model/hut"}, {"group", "model"}, {"series", ""}, {"x", 0}, {"width", 512}, {"height", 512}});
    std::vector<double> gl, vk;
    for (int i = 0; i < 41; ++i) gl.push_back(4.0 + 0.01 * i), vk.push_back(0.9 * gl.back());
    for (const char* c : {"osmesa-model", "vk"}) {
        const std::vector<double>& s = std::string(c) == "vk" ? vk : gl;
        r["results"].push_back({{"config", c}, {"threads", 2}, {"workload", "model/hut"}, {"draw", stat(s[20], 0.4)}, {"render_read", stat(s[20] + 0.5, 0.4)},
                                {"draw_samples", s}, {"render_read_samples", s}, {"counts", {{"triangles", 6068}, {"pixels", 262144}}}});
    }
    return r;
}

const Json& fitOf(const Json& r, const char* config) {
    for (const Json& f : r["fits"])
        if (f["config"] == config && f["series"] == "fill/opaque") return f;
    ADD_FAILURE() << "no fit for " << config;
    static Json none;
    return none;
}

TEST(BenchReport, LastStepExcessIsMeasuredAgainstTheSpread) {
    Json r = madeUpRun(0.2);
    analyse(r);
    const Json& f = fitOf(r, "vk");
    // Fit over (1,1.0) (2,1.3) (4,1.9) (8,3.1) (16,7.0): mean x 6.2, mean y 2.86, Sxx 148.8,
    // Sxy 59.34, slope 0.398790; the last step costs 3.9 ms over 8 layers, the line predicts
    // 3.190: excess 0.7097 ms.
    EXPECT_NEAR(f["slope"].get<double>(), 59.34 / 148.8, 1e-9);
    EXPECT_NEAR(f["last_step_excess_ms"].get<double>(), 3.9 - 8 * 59.34 / 148.8, 1e-9);
    EXPECT_NEAR(f["last_step_spread_ms"].get<double>(), 0.2, 1e-12);
    EXPECT_GT(f["last_step_excess_ms"].get<double>(), f["last_step_spread_ms"].get<double>());
    // The same sweep with 1 ms between p10 and p90: the excess is inside it.
    Json noisy = madeUpRun(1.0);
    analyse(noisy);
    EXPECT_LT(fitOf(noisy, "vk")["last_step_excess_ms"].get<double>(), fitOf(noisy, "vk")["last_step_spread_ms"].get<double>());
}

TEST(BenchReport, PairedRatiosPerModel) {
    Json r = madeUpRun(0.2);
    analyse(r);
    int found = 0;
    for (const Json& p : r["paired_ratios"])
        if (p["workload"] == "model/hut" && p["vk_over"] == "osmesa-model" && p["metric"] == "draw") {
            ++found;
            EXPECT_EQ(p["n"], 41);
            EXPECT_NEAR(p["median"].get<double>(), 0.9, 1e-12);
            EXPECT_NEAR(p["hi95"].get<double>(), 0.9, 1e-12);
        }
    EXPECT_EQ(found, 1);
}

}  // namespace
}  // namespace lockstep::bench
