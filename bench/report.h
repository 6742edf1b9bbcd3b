// bench/report.h — what `lockstep bench` makes of its measurements: derived figures (ratios to
// floors and raster bounds, geomeans, linear fits), results.md, gnuplot plots and
// docs/performance.md. Everything is computed from the results JSON alone, so a saved
// results.json can be reported again (`lockstep bench --from results.json`).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "core/status.h"

namespace lockstep::bench {

using Json = nlohmann::json;

// Least-squares line y = intercept + slope * x with its coefficient of determination.
struct Fit {
    double slope = 0, intercept = 0, r2 = 0;
    int points = 0;
};
Fit fitLine(const std::vector<double>& x, const std::vector<double>& y);

// Median and the 10th / 90th percentiles (linear interpolation between order statistics).
Json summarise(std::vector<double> v);
// The ratio a[i] / b[i] of repetitions made in the same round, over all rounds: its median and a
// distribution-free 95 % confidence interval of that median (order statistics).
struct PairedRatio {
    int n = 0;
    double median = 0, lo = 0, hi = 0;
};
PairedRatio pairedRatio(const std::vector<double>& a, const std::vector<double>& b);

// Adds results["derived"]: per result floor and raster ratios, triangles/s and pixels/s; per
// series and configuration the linear fit; the geomeans over the models. Prints the headline lines.
void analyse(Json& results);

// Writes OUT/results.md and OUT/perf-*.png (gnuplot; its .dat and .gp files stay in OUT/plot/).
// With `doc` non-empty also writes that Markdown file and copies the plots to
// dirname(doc)/images/perf-*.png; `profile` (may be empty or missing) is a Markdown file included
// as the profile section, and `notes` (likewise) is included after it.
core::Status writeReport(const Json& results, const std::string& out, const std::string& doc, const std::string& profile,
                         const std::string& notes = "");

}  // namespace lockstep::bench
