// bench/report.cpp — derived figures, results.md, gnuplot plots and docs/performance.md.
#include "bench/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/image.h"

namespace lockstep::bench {
namespace {

namespace fs = std::filesystem;

// The three configurations of the headline comparison (when present in the run).
constexpr const char* kGl = "osmesa-model";
constexpr const char* kZink = "zink-model";
constexpr const char* kVk = "vk";

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}
std::string ms(double v) { return v < 0 ? "–" : v < 10 ? fmt("%.2f", v) : v < 100 ? fmt("%.1f", v) : fmt("%.0f", v); }
std::string ratio(double v) { return std::isfinite(v) && v > 0 ? fmt("%.2fx", v) : "–"; }
std::string sci(double v) { return fmt("%.3g", v); }

struct Index {
    std::map<std::string, const Json*> byKey;  // config|threads|workload -> result
    std::vector<std::string> configs;          // in run order
    std::map<std::string, std::string> labels;
    std::vector<int> threads;
    int t0 = 2;
    std::vector<std::string> models;  // model/NAME workload names in run order
    const Json* root = nullptr;       // the results
    const Json* get(const std::string& c, int t, const std::string& w) const {
        auto it = byKey.find(c + "|" + std::to_string(t) + "|" + w);
        return it == byKey.end() || it->second->contains("error") ? nullptr : it->second;
    }
    double med(const std::string& c, int t, const std::string& w, const char* what = "draw", const char* stat = "median") const {
        const Json* r = get(c, t, w);
        return r && r->contains(what) ? (*r)[what][stat].get<double>() : -1;
    }
    bool has(const std::string& c) const { return std::find(configs.begin(), configs.end(), c) != configs.end(); }
};

Index indexOf(const Json& results) {
    Index ix;
    ix.root = &results;
    for (const Json& r : results["results"]) {
        ix.byKey[r["config"].get<std::string>() + "|" + std::to_string(r["threads"].get<int>()) + "|" + r["workload"].get<std::string>()] = &r;
        if (!ix.has(r["config"])) ix.configs.push_back(r["config"]);
    }
    for (const Json& c : results["configs"]) ix.labels[c["config"]] = c["label"];
    for (const Json& t : results["threads"]) ix.threads.push_back(t.get<int>());
    if (!ix.threads.empty()) ix.t0 = ix.threads[0];
    for (const Json& w : results["workloads"])
        if (w["group"] == "model") ix.models.push_back(w["name"]);
    return ix;
}

std::string floorOf(const Json& w) { return "floor/" + std::to_string(w["width"].get<int>()) + "x" + std::to_string(w["height"].get<int>()); }

double geomean(const std::vector<double>& v) {
    if (v.empty()) return NAN;
    double s = 0;
    for (double x : v) s += std::log(x);
    return std::exp(s / double(v.size()));
}

const char* unitOf(const std::string& series) {
    if (series.rfind("tris", 0) == 0) return "ms per 1k triangles";
    if (series == "nodes") return "ms per 1k nodes";
    if (series == "res") return "ms per Mpixel";
    if (series == "lights") return "ms per light";
    return "ms per layer";
}
double unitScale(const std::string& series) {
    if (series.rfind("tris", 0) == 0 || series == "nodes") return 1e3;
    if (series == "res") return 1e6;
    return 1;
}

}  // namespace

Fit fitLine(const std::vector<double>& x, const std::vector<double>& y) {
    Fit f;
    f.points = int(x.size());
    if (x.size() < 2) return f;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = double(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
    const double d = n * sxx - sx * sx;
    if (d == 0) return f;
    f.slope = (n * sxy - sx * sy) / d;
    f.intercept = (sy - f.slope * sx) / n;
    double ssr = 0, sst = 0;
    const double my = sy / n;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double e = y[i] - (f.intercept + f.slope * x[i]);
        ssr += e * e, sst += (y[i] - my) * (y[i] - my);
    }
    f.r2 = sst > 0 ? 1 - ssr / sst : 1;
    return f;
}

Json summarise(std::vector<double> v) {
    if (v.empty()) return Json::object();
    std::sort(v.begin(), v.end());
    auto q = [&](double p) {
        const double k = p * double(v.size() - 1);
        const std::size_t i = std::size_t(k);
        return i + 1 < v.size() ? v[i] + (v[i + 1] - v[i]) * (k - double(i)) : v[i];
    };
    return {{"median", q(0.5)}, {"p10", q(0.1)}, {"p90", q(0.9)}, {"min", v.front()}, {"max", v.back()}, {"n", v.size()}};
}

PairedRatio pairedRatio(const std::vector<double>& a, const std::vector<double>& b) {
    PairedRatio p;
    if (a.size() != b.size() || a.empty()) return p;
    std::vector<double> q;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i] > 0 && b[i] > 0) q.push_back(a[i] / b[i]);
    if (q.empty()) return p;
    std::sort(q.begin(), q.end());
    const std::size_t n = q.size();
    p.n = int(n);
    p.median = n % 2 ? q[n / 2] : 0.5 * (q[n / 2 - 1] + q[n / 2]);
    // Distribution-free 95 % interval of the median: the order statistics at n/2 -+ 1.96 sqrt(n)/2
    // (normal approximation of the binomial; with few repetitions it spans every ratio).
    const double h = 0.98 * std::sqrt(double(n));
    const long lo = long(std::floor(double(n) / 2 - h)), hi = long(std::ceil(double(n) / 2 + h));
    p.lo = q[std::size_t(std::clamp(lo, 0L, long(n) - 1))];
    p.hi = q[std::size_t(std::clamp(hi, 0L, long(n) - 1))];
    return p;
}

namespace {

// The models' paired VK/`other` ratios at thread count t: how many lie wholly below 1 (VK faster),
// wholly above (slower), and wholly at or below the issue's target (1.0x GL, 0.8x zink).
struct PairedCount {
    int models = 0, faster = 0, slower = 0, atTarget = 0, reps = 0;
    double target = 1.0;
};
PairedCount countPaired(const Json& paired, int t, const char* other) {
    PairedCount c;
    c.target = std::string(other) == kGl ? 1.0 : 0.8;
    for (const Json& p : paired)
        if (p["threads"] == t && p["vk_over"] == other && p["metric"] == "draw") {
            c.models++, c.reps = p["n"];
            c.faster += p["hi95"].get<double>() < 1.0;
            c.slower += p["lo95"].get<double>() > 1.0;
            c.atTarget += p["hi95"].get<double>() <= c.target;
        }
    return c;
}

}  // namespace

void analyse(Json& results) {
    const Index ix = indexOf(results);
    std::map<std::string, Json> workloads;
    for (const Json& w : results["workloads"]) workloads[w["name"]] = w;
    // --- per result: floor, raster bound, throughput ---
    for (Json& r : results["results"]) {
        if (r.contains("error")) continue;
        const std::string c = r["config"], name = r["workload"];
        const int t = r["threads"];
        const Json& w = workloads[name];
        Json d = Json::object();
        const double draw = r["draw"]["median"], both = r["render_read"]["median"];
        const double fl = ix.med(c, t, floorOf(w)), flr = ix.med(c, t, floorOf(w), "render_read");
        if (fl > 0 && w["group"] != "floor") {
            d["floor_ms"] = fl, d["floor_ratio"] = draw / fl, d["floor_diff_ms"] = draw - fl;
            d["floor_read_ms"] = flr, d["floor_read_ratio"] = both / flr;
        }
        const double ra = ix.med(c, t, "raster/" + name);
        if (ra > 0) d["raster_ms"] = ra, d["raster_ratio"] = draw / ra;
        const double tris = r["counts"]["triangles"], px = r["counts"]["pixels"];
        if (draw > 0) d["triangles_per_s"] = tris / (draw / 1000), d["pixels_per_s"] = px / (draw / 1000);
        r["derived"] = d;
    }
    // --- fits per series and configuration (first thread count) ---
    Json fits = Json::array();
    std::map<std::string, std::vector<std::pair<double, std::string>>> series;
    for (const auto& [name, w] : workloads)
        if (w["group"] != "model" && w["group"] != "floor" && w["group"] != "raster") series[w["series"]].push_back({w["x"].get<double>(), name});
    for (auto& [s, pts] : series) {
        std::sort(pts.begin(), pts.end());
        if (pts.size() < 2) continue;
        for (const std::string& c : ix.configs) {
            std::vector<double> x, y, spread;
            for (const auto& [xv, name] : pts) {
                const double m = ix.med(c, ix.t0, name);
                if (m > 0) x.push_back(xv), y.push_back(m), spread.push_back(ix.med(c, ix.t0, name, "draw", "p90") - ix.med(c, ix.t0, name, "draw", "p10"));
            }
            if (x.size() < 2) continue;
            const Fit f = fitLine(x, y);
            const std::size_t n = x.size();
            const double last = (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
            // How much more the last step cost than the line predicts for it, against the p10-p90
            // spread of its two end points' repetitions: an excess inside that spread is noise.
            const double excess = (y[n - 1] - y[n - 2]) - f.slope * (x[n - 1] - x[n - 2]);
            fits.push_back({{"series", s}, {"config", c}, {"threads", ix.t0}, {"slope", f.slope}, {"intercept", f.intercept}, {"r2", f.r2},
                            {"points", f.points}, {"unit", unitOf(s)}, {"slope_per_unit", f.slope * unitScale(s)},
                            {"last_step_over_slope", f.slope != 0 ? last / f.slope : NAN}, {"last_step_excess_ms", excess},
                            {"last_step_spread_ms", std::max(spread[n - 1], spread[n - 2])}});
        }
    }
    results["fits"] = fits;
    // --- geomeans over the models: VK against every other configuration, per thread count ---
    Json geo = Json::array();
    for (int t : ix.threads)
        for (const std::string& other : ix.configs) {
            if (other == kVk) continue;
            for (const char* metric : {"draw", "render_read"}) {
                std::vector<double> q;
                std::string worst;
                double worstV = 0;
                int below = 0;
                for (const std::string& m : ix.models) {
                    const double a = ix.med(kVk, t, m, metric), b = ix.med(other, t, m, metric);
                    if (a <= 0 || b <= 0) continue;
                    q.push_back(a / b);
                    if (a / b > worstV) worstV = a / b, worst = m;
                    if (a <= b) below++;
                }
                if (q.empty()) continue;
                geo.push_back({{"threads", t}, {"vk_over", other}, {"metric", metric}, {"geomean", geomean(q)}, {"models", q.size()},
                               {"vk_faster_on", below}, {"worst", worst}, {"worst_ratio", worstV},
                               {"best_ratio", *std::min_element(q.begin(), q.end())}});
            }
        }
    results["geomeans"] = geo;
    // --- per model, VK against GL and zink repetition by repetition (same round) ---
    Json paired = Json::array();
    for (int t : ix.threads)
        for (const char* other : {kGl, kZink})
            for (const char* metric : {"draw", "render_read"})
                for (const std::string& m : ix.models) {
                    const Json *v = ix.get(kVk, t, m), *o = ix.get(other, t, m);
                    const std::string key = std::string(metric) + "_samples";
                    if (!v || !o || !v->contains(key) || !o->contains(key)) continue;
                    const PairedRatio p = pairedRatio((*v)[key].get<std::vector<double>>(), (*o)[key].get<std::vector<double>>());
                    if (p.n == 0) continue;
                    paired.push_back({{"threads", t}, {"vk_over", other}, {"metric", metric}, {"workload", m}, {"n", p.n},
                                      {"median", p.median}, {"lo95", p.lo}, {"hi95", p.hi}});
                }
    results["paired_ratios"] = paired;
    for (const Json& g : geo)
        if (g["threads"] == ix.t0 && (g["vk_over"] == kGl || g["vk_over"] == kZink))
            std::printf("geomean VK/%s %-12s %.3fx over %d models (VK faster on %d; worst %s %.2fx)\n",
                        g["vk_over"] == kGl ? "GL  " : "zink", g["metric"] == "draw" ? "render" : "render+read", g["geomean"].get<double>(),
                        g["models"].get<int>(), g["vk_faster_on"].get<int>(), g["worst"].get<std::string>().c_str(), g["worst_ratio"].get<double>());
    for (const char* other : {kGl, kZink}) {
        const PairedCount c = countPaired(paired, ix.t0, other);
        if (c.models)
            std::printf("paired  VK/%s render, per model (95 %% interval of the median ratio): VK faster on %d, slower on %d, not distinguishable on %d; at or below %.1fx on %d of %d\n",
                        std::string(other) == kGl ? "GL  " : "zink", c.faster, c.slower, c.models - c.faster - c.slower, c.target, c.atTarget, c.models);
    }
    for (const Json& f : fits)
        if (f["config"] == kGl || f["config"] == kVk || f["config"] == kZink)
            std::printf("fit  %-12s %-13s slope %9.4f %-20s R2 %.4f  last step %.2fx the slope\n", f["series"].get<std::string>().c_str(),
                        f["config"].get<std::string>().c_str(), f["slope_per_unit"].get<double>(), f["unit"].get<std::string>().c_str(),
                        f["r2"].get<double>(), f["last_step_over_slope"].is_number() ? f["last_step_over_slope"].get<double>() : 0.0);
}

namespace {

// ---------------------------------------------------------------- tables

std::string environment(const Json& r) {
    std::ostringstream o;
    std::map<std::string, std::string> devs;  // device -> the configurations on it
    for (const Json& c : r["configs"])
        if (!c.contains("error") && c["threads"] == r["threads"][0]) {
            std::string& v = devs[c["api"].get<std::string>() + ", " + c["renderer"].get<std::string>()];
            v += (v.empty() ? "" : ", ") + c["config"].get<std::string>();
        }
    o << "- run: " << r["date"].get<std::string>() << ", lockstep " << r["lockstep"].get<std::string>() << " (" << r["git"].get<std::string>()
      << "), " << r["reps"] << " timed repetitions after " << r["warmup"] << " warm-up, " << fmt("%.0f", r.value("seconds", 0.0)) << " s in all"
      << (r["quick"].get<bool>() ? " (--quick)" : "") << "\n";
    o << "- CPU: " << r["machine"]["cpu"].get<std::string>() << ", " << r["machine"]["cpus"] << " online; load average at start `"
      << r["machine"]["loadavg_start"].get<std::string>() << "`, at end `" << r["machine"].value("loadavg_end", std::string("?")) << "`\n";
    o << "- LP_NUM_THREADS: ";
    for (std::size_t i = 0; i < r["threads"].size(); ++i) o << (i ? ", " : "") << r["threads"][i];
    o << " (the first for every workload, the others for the models and the 512x512 floor)\n- environment of every child:";
    for (const auto& [k, v] : r["env"].items()) if (!v.is_null() && v != "") o << " `" << k << "=" << v.get<std::string>() << "`";
    o << "\n- devices:\n";
    for (const auto& [d, cs] : devs) o << "  - " << d << ": " << cs << "\n";
    return o.str();
}

std::string configTable(const Json& r, const Index& ix) {
    std::ostringstream o;
    o << "| configuration | what | LP_NUM_THREADS | process start (ms) | backend creation (ms) | first frame / median (geomean over models) |\n| --- | --- | ---: | ---: | ---: | ---: |\n";
    for (const Json& c : r["configs"]) {
        const std::string name = c["config"];
        const int t = c["threads"];
        std::vector<double> q;
        for (const auto& m : ix.models) {
            const Json* x = ix.get(name, t, m);
            if (x && (*x)["first_draw_ms"].get<double>() > 0) q.push_back((*x)["first_draw_ms"].get<double>() / (*x)["draw"]["median"].get<double>());
        }
        o << "| `" << name << "` | " << c["label"].get<std::string>() << " | " << t << " | "
          << (c.contains("error") ? "failed: " + c["error"].get<std::string>() : ms(c["spawn_ms"]) + " | " + ms(c["create_ms"])) << " | "
          << (c.contains("error") ? "" : ratio(geomean(q))) << " |\n";
    }
    return o.str();
}

std::string short_(const std::string& model) { return model.substr(model.find('/') + 1); }

// The paired ratio of VK to `other` on model `m` at the first thread count, or null (results saved
// before samples were kept have none).
const Json* pairedOf(const Index& ix, const char* other, const char* metric, const std::string& m) {
    if (!ix.root || !ix.root->contains("paired_ratios")) return nullptr;
    for (const Json& p : (*ix.root)["paired_ratios"])
        if (p["threads"] == ix.t0 && p["vk_over"] == other && p["metric"] == metric && p["workload"] == m) return &p;
    return nullptr;
}

std::string modelTable(const Index& ix, const char* metric) {
    std::ostringstream o;
    const bool draw = std::string(metric) == "draw";
    o << "| model | triangles | draws | GL ms | zink ms | VK ms | VK/GL | VK/zink | VK/GL paired [95 %] | VK/zink paired [95 %] |"
      << (draw ? " GL/floor | VK/floor | VK−floor ms | GL/raster | VK/raster |" : "") << "\n| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
      << (draw ? " ---: | ---: | ---: | ---: | ---: |" : "") << "\n";
    auto pairedCell = [&](const char* other, const std::string& m) -> std::string {
        const Json* p = pairedOf(ix, other, metric, m);
        if (!p) return "–";
        return ratio((*p)["median"]) + " [" + fmt("%.2f", (*p)["lo95"]) + "–" + fmt("%.2f", (*p)["hi95"]) + "]";
    };
    std::vector<double> a, b;
    for (const auto& m : ix.models) {
        const double g = ix.med(kGl, ix.t0, m, metric), z = ix.med(kZink, ix.t0, m, metric), v = ix.med(kVk, ix.t0, m, metric);
        const Json* any = ix.get(kVk, ix.t0, m) ? ix.get(kVk, ix.t0, m) : ix.get(kGl, ix.t0, m);
        o << "| " << short_(m) << " | " << (any ? fmt("%.0f", (*any)["counts"]["triangles"]) : "") << " | "
          << (any ? fmt("%.0f", (*any)["counts"]["draws"]) : "") << " | " << ms(g) << " | " << ms(z) << " | " << ms(v) << " | "
          << ratio(g > 0 && v > 0 ? v / g : NAN) << " | " << ratio(z > 0 && v > 0 ? v / z : NAN) << " | " << pairedCell(kGl, m) << " | "
          << pairedCell(kZink, m) << " |";
        if (g > 0 && v > 0) a.push_back(v / g);
        if (z > 0 && v > 0) b.push_back(v / z);
        if (draw) {
            auto der = [&](const char* c, const char* k) {
                const Json* x = ix.get(c, ix.t0, m);
                return x && (*x)["derived"].contains(k) ? (*x)["derived"][k].get<double>() : NAN;
            };
            o << " " << ratio(der(kGl, "floor_ratio")) << " | " << ratio(der(kVk, "floor_ratio")) << " | "
              << (std::isnan(der(kVk, "floor_diff_ms")) ? "–" : ms(der(kVk, "floor_diff_ms"))) << " | " << ratio(der(kGl, "raster_ratio")) << " | "
              << ratio(der(kVk, "raster_ratio")) << " |";
        }
        o << "\n";
    }
    o << "| **geomean** | | | | | | **" << ratio(geomean(a)) << "** | **" << ratio(geomean(b)) << "** | | |" << (draw ? " | | | | |" : "") << "\n";
    return o.str();
}

std::string pathTable(const Json& r, const Index& ix) {
    std::ostringstream o;
    o << "| configuration | render: geomean vs `" << kGl << "` | render+readback: geomean vs `" << kGl << "` | VK/this, render | VK/this, render+readback | VK faster on (render) |\n| --- | ---: | ---: | ---: | ---: | ---: |\n";
    for (const std::string& c : ix.configs) {
        std::vector<double> a, b;
        for (const auto& m : ix.models) {
            const double x = ix.med(c, ix.t0, m), g = ix.med(kGl, ix.t0, m);
            const double xr = ix.med(c, ix.t0, m, "render_read"), gr = ix.med(kGl, ix.t0, m, "render_read");
            if (x > 0 && g > 0) a.push_back(x / g);
            if (xr > 0 && gr > 0) b.push_back(xr / gr);
        }
        std::string vr = "–", vrr = "–", below = "–";
        for (const Json& g : r["geomeans"])
            if (g["threads"] == ix.t0 && g["vk_over"] == c) {
                (g["metric"] == "draw" ? vr : vrr) = ratio(g["geomean"]);
                if (g["metric"] == "draw") below = std::to_string(g["vk_faster_on"].get<int>()) + " of " + std::to_string(g["models"].get<int>());
            }
        o << "| `" << c << "` | " << ratio(geomean(a)) << " | " << ratio(geomean(b)) << " | " << vr << " | " << vrr << " | " << below << " |\n";
    }
    return o.str();
}

std::string threadTable(const Index& ix) {
    if (ix.threads.size() < 2) return "";
    std::ostringstream o;
    o << "Geomean over the models of the render time relative to the same configuration at LP_NUM_THREADS=" << ix.t0
      << ", and the VK/GL and VK/zink geomeans at each thread count:\n\n| configuration |";
    for (int t : ix.threads) o << " threads " << t << " |";
    o << "\n| --- |";
    for (std::size_t i = 0; i < ix.threads.size(); ++i) o << " ---: |";
    o << "\n";
    for (const std::string& c : ix.configs) {
        o << "| `" << c << "` |";
        for (int t : ix.threads) {
            std::vector<double> q;
            for (const auto& m : ix.models) {
                const double a = ix.med(c, t, m), b = ix.med(c, ix.t0, m);
                if (a > 0 && b > 0) q.push_back(a / b);
            }
            o << " " << ratio(geomean(q)) << " |";
        }
        o << "\n";
    }
    for (const char* other : {kGl, kZink}) {
        o << "| VK/" << (other == kGl ? "GL" : "zink") << " |";
        for (int t : ix.threads) {
            std::vector<double> q;
            for (const auto& m : ix.models) {
                const double a = ix.med(kVk, t, m), b = ix.med(other, t, m);
                if (a > 0 && b > 0) q.push_back(a / b);
            }
            o << " " << ratio(geomean(q)) << " |";
        }
        o << "\n";
    }
    return o.str();
}

std::vector<std::string> floorNames(const Json& r) {
    std::vector<std::pair<double, std::string>> v;
    for (const Json& w : r["workloads"])
        if (w["group"] == "floor") v.push_back({w["x"].get<double>(), w["name"]});
    std::sort(v.begin(), v.end());
    std::vector<std::string> out;
    for (auto& p : v) out.push_back(p.second);
    return out;
}

std::string floorTable(const Json& r, const Index& ix) {
    std::ostringstream o;
    const auto floors = floorNames(r);
    if (floors.empty()) return "";
    o << "Clear = `draw()` of a Frame without draws (both backends clear in draw(); neither can submit without a clear), "
         "+ readback = `draw()` + `readback()`. 1x1 is the per-frame fixed cost.\n\n| configuration |";
    for (const auto& f : floors) o << " " << short_(f) << " clear | + readback |";
    o << "\n| --- |";
    for (std::size_t i = 0; i < floors.size(); ++i) o << " ---: | ---: |";
    o << "\n";
    for (const std::string& c : ix.configs) {
        o << "| `" << c << "` |";
        for (const auto& f : floors) o << " " << ms(ix.med(c, ix.t0, f)) << " | " << ms(ix.med(c, ix.t0, f, "render_read")) << " |";
        o << "\n";
    }
    return o.str();
}

std::string fitTable(const Json& r) {
    std::ostringstream o;
    o << "| series | configuration | slope | unit | intercept (ms) | R² | points | last step / slope |\n| --- | --- | ---: | --- | ---: | ---: | ---: | ---: |\n";
    for (const Json& f : r["fits"])
        o << "| " << f["series"].get<std::string>() << " | `" << f["config"].get<std::string>() << "` | " << sci(f["slope_per_unit"]) << " | "
          << f["unit"].get<std::string>() << " | " << ms(f["intercept"]) << " | " << fmt("%.4f", f["r2"]) << " | " << f["points"] << " | "
          << (f["last_step_over_slope"].is_number() ? fmt("%.2f", f["last_step_over_slope"]) : "–") << " |\n";
    return o.str();
}

struct Split { double eval = 0, issue = 0, wait = 0, draw = 0, copy = 0, convert = 0, read = 0, faults = 0; bool split = false; int n = 0; };

Split splitOf(const Index& ix, const std::string& c) {
    Split s;
    for (const auto& m : ix.models) {
        const Json* x = ix.get(c, ix.t0, m);
        if (!x) continue;
        s.n++;
        s.eval += (*x)["eval"]["median"].get<double>();
        s.faults += (*x)["minflt"]["median"].get<double>();
        if (x->contains("issue")) s.split = true, s.issue += (*x)["issue"]["median"].get<double>(), s.wait += (*x)["wait"]["median"].get<double>();
        else s.draw += (*x)["draw"]["median"].get<double>();
        if (x->contains("copy")) s.copy += (*x)["copy"]["median"].get<double>(), s.convert += (*x)["convert"]["median"].get<double>();
        else s.read += (*x)["read"]["median"].get<double>();
    }
    return s;
}

std::string splitTable(const Index& ix) {
    std::ostringstream o;
    o << "Sum over the models of each part's median (ms per tour of all models; medians of parts need not add up to the median of the whole). "
         "issue/wait and copy/convert come from `Backend::lastTiming()`: for GL issue is Lockstep's GL calls, wait glFinish, copy glReadPixels; for VK "
         "issue is everything before the fence wait (checks, plans, caches, recording, vkQueueSubmit), wait the fence, copy the image-to-buffer copies; "
         "convert is Lockstep's flip and depth conversion on both.\n\n"
         "| configuration | models | evaluate | issue (GL calls / recording) | wait (glFinish / fence) | draw (unsplit) | readback copy | readback convert | readback (unsplit) | minor faults per tour |\n"
         "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const std::string& c : ix.configs) {
        const Split s = splitOf(ix, c);
        if (!s.n) continue;
        o << "| `" << c << "` | " << s.n << " | " << ms(s.eval) << " | " << (s.split ? ms(s.issue) : "–") << " | " << (s.split ? ms(s.wait) : "–")
          << " | " << (s.split ? "–" : ms(s.draw)) << " | " << (s.copy > 0 ? ms(s.copy) : "–") << " | " << (s.copy > 0 ? ms(s.convert) : "–")
          << " | " << (s.copy > 0 ? "–" : ms(s.read)) << " | " << fmt("%.0f", s.faults) << " |\n";
    }
    return o.str();
}

std::string allTable(const Json& r, const Index& ix) {
    std::ostringstream o;
    o << "Median `draw()` ms [p10, p90] at LP_NUM_THREADS=" << ix.t0 << "; render+readback median after the slash.\n\n| workload | triangles |";
    for (const auto& c : ix.configs) o << " `" << c << "` |";
    o << "\n| --- | ---: |";
    for (std::size_t i = 0; i < ix.configs.size(); ++i) o << " ---: |";
    o << "\n";
    for (const Json& w : r["workloads"]) {
        const std::string n = w["name"];
        std::string tris;
        for (const auto& c : ix.configs)
            if (const Json* x = ix.get(c, ix.t0, n)) { tris = fmt("%.0f", (*x)["counts"]["triangles"]); break; }
        o << "| " << n << " | " << tris << " |";
        for (const auto& c : ix.configs) {
            auto it = ix.byKey.find(c + "|" + std::to_string(ix.t0) + "|" + n);
            if (it == ix.byKey.end()) { o << " |"; continue; }
            const Json& x = *it->second;
            if (x.contains("error")) { o << " error |"; continue; }
            o << " " << ms(x["draw"]["median"]) << " [" << ms(x["draw"]["p10"]) << ", " << ms(x["draw"]["p90"]) << "] / " << ms(x["render_read"]["median"]) << " |";
        }
        o << "\n";
    }
    return o.str();
}

// ---------------------------------------------------------------- plots

std::string gpString(std::string s) {
    for (char& c : s) if (c == '"') c = '\'';
    return "\"" + s + "\"";
}

core::Status writePlots(const Json& r, const Index& ix, const std::string& out, std::vector<std::string>& pngs) {
    const std::string dir = out + "/plot";
    std::error_code ec;
    fs::create_directories(dir, ec);
    std::ostringstream gp;
    gp << "set terminal pngcairo noenhanced size 1200,600 font 'sans,10'\nset grid ytics\nset key top left\n";
    std::vector<std::string> main;
    for (const char* c : {kGl, "osmesa-bo", "egl-bo", kZink, kVk}) if (ix.has(c)) main.push_back(c);
    // --- frame time per model per configuration ---
    if (!ix.models.empty() && !main.empty()) {
        for (const char* metric : {"draw", "render_read"}) {
            std::ostringstream d;
            d << "model";
            for (const auto& c : main) d << " " << c;
            d << "\n";
            for (const auto& m : ix.models) {
                d << short_(m);
                for (const auto& c : main) { const double v = ix.med(c, ix.t0, m, metric); d << " " << (v > 0 ? fmt("%.4f", v) : "NaN"); }
                d << "\n";
            }
            const std::string dat = dir + "/models-" + metric + ".dat", png = std::string("perf-models") + (std::string(metric) == "draw" ? "" : "-readback") + ".png";
            LOCKSTEP_TRY(core::writeFileWhole(dat, d.str()));
            gp << "set output " << gpString(out + "/" + png) << "\nset title " << gpString(std::string(std::string(metric) == "draw" ? "render only (draw + wait)" : "render + readback") + ", median ms per model, LP_NUM_THREADS=" + std::to_string(ix.t0))
               << "\nset style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\nset boxwidth 0.9\nset xtics rotate by -45 scale 0\nset ylabel 'ms'\nset logscale y\nunset logscale x\nset xrange [*:*]\nset yrange [*:*]\n"
               << "plot for [i=2:" << main.size() + 1 << "] " << gpString(dat) << " using i:xtic(1) title columnheader(i)\n"
               << "set xtics norotate\nunset logscale y\n";
            pngs.push_back(png);
        }
    }
    // --- scaling curves with their fits ---
    struct Curve { std::string file, title; };
    std::map<std::string, std::vector<std::pair<double, std::string>>> series;
    for (const Json& w : r["workloads"])
        if (w["group"] != "model" && w["group"] != "floor" && w["group"] != "raster") series[w["series"]].push_back({w["x"].get<double>(), w["name"]});
    const std::vector<std::pair<std::string, std::string>> plots = {{"tris", "triangles"}, {"nodes", "nodes (one draw each)"}, {"res", "pixels"}, {"lights", "lights"}, {"fill", "full-view layers"}};
    for (const auto& [prefix, xlabel] : plots) {
        std::vector<Curve> curves;
        for (auto& [s, pts] : series) {
            if (s.rfind(prefix, 0) != 0) continue;
            std::sort(pts.begin(), pts.end());
            for (const char* c : {kGl, kZink, kVk}) {
                std::ostringstream d;
                int n = 0;
                for (const auto& [x, name] : pts) {
                    const double v = ix.med(c, ix.t0, name);
                    if (v > 0) d << x << " " << v << "\n", n++;
                }
                if (n < 2) continue;
                std::string label = s + " " + c;
                for (const Json& f : r["fits"])
                    if (f["series"] == s && f["config"] == c) label += ": " + sci(f["slope_per_unit"]) + " " + f["unit"].get<std::string>() + ", R²=" + fmt("%.3f", f["r2"]);
                std::string file = dir + "/scale-" + s + "-" + c + ".dat";
                std::replace(file.begin() + long(dir.size()) + 1, file.end(), '/', '-');
                LOCKSTEP_TRY(core::writeFileWhole(file, d.str()));
                curves.push_back({file, label});
            }
        }
        if (curves.empty()) continue;
        const bool logx = prefix == "tris" || prefix == "nodes" || prefix == "res";
        const std::string png = "perf-scaling-" + prefix + ".png";
        gp << "set output " << gpString(out + "/" + png) << "\nset title " << gpString("median draw() ms against " + xlabel + ", LP_NUM_THREADS=" + std::to_string(ix.t0) + " (fits: least squares on linear axes)")
           << "\nset xlabel " << gpString(xlabel) << "\nset ylabel 'ms'\n" << (logx ? "set logscale xy\n" : "unset logscale\n") << "set key top left font ',8'\nset xrange [*:*]\nset yrange [*:*]\nplot ";
        for (std::size_t i = 0; i < curves.size(); ++i) gp << (i ? ", " : "") << gpString(curves[i].file) << " using 1:2 with linespoints title " << gpString(curves[i].title);
        gp << "\nunset logscale\nunset xlabel\n";
        pngs.push_back(png);
    }
    // --- time split as stacked bars ---
    {
        std::ostringstream d;
        d << "config evaluate issue wait draw copy convert readback\n";
        int n = 0;
        for (const auto& c : ix.configs) {
            const Split s = splitOf(ix, c);
            if (!s.n) continue;
            d << c << " " << s.eval << " " << s.issue << " " << s.wait << " " << s.draw << " " << s.copy << " " << s.convert << " " << s.read << "\n";
            n++;
        }
        if (n) {
            const std::string dat = dir + "/split.dat", png = "perf-split.png";
            LOCKSTEP_TRY(core::writeFileWhole(dat, d.str()));
            gp << "set output " << gpString(out + "/" + png) << "\nset title " << gpString("where the time of one tour of the models goes (sum of medians, ms), LP_NUM_THREADS=" + std::to_string(ix.t0))
               << "\nset style data histograms\nset style histogram rowstacked\nset style fill solid 0.8 border -1\nset boxwidth 0.7\nset xtics rotate by -30 scale 0\nset ylabel 'ms'\nunset logscale\nset xrange [*:*]\nset yrange [0:*]\nset key outside right top\n"
               << "plot for [i=2:8] " << gpString(dat) << " using i:xtic(1) title columnheader(i)\n";
            pngs.push_back(png);
        }
    }
    const std::string script = dir + "/plots.gp";
    LOCKSTEP_TRY(core::writeFileWhole(script, gp.str()));
    const std::string cmd = "gnuplot " + script + " 2>" + dir + "/gnuplot.log";
    if (std::system(cmd.c_str()) != 0) {
        std::ifstream log(dir + "/gnuplot.log");
        std::stringstream ss;
        ss << log.rdbuf();
        return core::Status::error("lockstep bench: gnuplot failed on " + script + " (is Debian's gnuplot-nox installed? scripts/install-deps.sh): " + ss.str().substr(0, 400));
    }
    return {};
}

// Statements computed from the run (no number in them is typed by hand).
std::string findings(const Json& r, const Index& ix) {
    std::ostringstream o;
    // 1. the issue's targets
    int vkGl = 0, vkZink = 0, n = 0;
    for (const auto& m : ix.models) {
        const double v = ix.med(kVk, ix.t0, m), g = ix.med(kGl, ix.t0, m), z = ix.med(kZink, ix.t0, m);
        if (v <= 0 || g <= 0 || z <= 0) continue;
        n++;
        vkGl += v <= g;
        vkZink += v <= 0.8 * z;
    }
    if (n) o << "- Targets of issue 10, render only, by the ratio of medians: VK ≤ 1.0x llvmpipe GL on **" << vkGl << " of " << n << "** models, VK ≤ 0.8x zink on **" << vkZink << " of " << n << "**.\n";
    for (const char* other : {kGl, kZink}) {
        const PairedCount c = r.contains("paired_ratios") ? countPaired(r["paired_ratios"], ix.t0, other) : PairedCount{};
        if (c.models)
            o << "- Paired, repetition by repetition (" << c.reps << " rounds; the median of VK's time over " << (std::string(other) == kGl ? "GL's" : "zink's")
              << " in the same round, with its 95 % interval): VK is faster than `" << other << "` on **" << c.faster << "** models, slower on **" << c.slower
              << "**, not distinguishable on " << (c.models - c.faster - c.slower) << "; the whole interval is at or below " << ratio(c.target) << " on **"
              << c.atTarget << " of " << c.models << "**.\n";
    }
    // 2. raster bound
    for (const char* c : {kGl, kVk, kZink}) {
        int within = 0, k = 0;
        std::string worst;
        double wv = 0;
        for (const auto& m : ix.models) {
            const Json* x = ix.get(c, ix.t0, m);
            if (!x || !(*x)["derived"].contains("raster_ratio")) continue;
            const double q = (*x)["derived"]["raster_ratio"];
            k++;
            within += q <= 1.5;
            if (q > wv) wv = q, worst = short_(m);
        }
        if (k) o << "- `" << c << "`: " << within << " of " << k << " models within 1.5x of their raster bound (same triangles, lighting off, one draw); the farthest is " << worst << " at " << ratio(wv) << ".\n";
    }
    // 3. GL split
    const Split g = splitOf(ix, kGl), v = splitOf(ix, kVk);
    if (g.n && g.split && g.issue + g.wait > 0)
        o << "- llvmpipe GL (`" << kGl << "`), summed over the models: Lockstep's GL calls return after " << ms(g.issue) << " ms and glFinish takes "
          << ms(g.wait) << " ms (" << fmt("%.0f", 100 * g.wait / (g.issue + g.wait)) << " % of draw)"
          << (g.wait > g.issue ? ": llvmpipe rasterises and shades in its threads when the scene is flushed, so most of draw() is the driver's work after Lockstep's calls have returned" : "")
          << ". Readback: glReadPixels " << ms(g.copy) << " ms, Lockstep's flip + depth conversion " << ms(g.convert) << " ms.\n";
    if (g.n && v.n) {
        const double vDraw = v.split ? v.issue + v.wait : v.draw;
        o << "- core::evaluate costs " << ms(v.eval) << " ms per tour of the models, " << fmt("%.1f", 100 * v.eval / std::max(1e-9, vDraw)) << " % of VK's draw time.\n";
        if (v.split && vDraw > 0)
            o << "- Lockstep-VK (`" << kVk << "`), summed over the models: checks, plans, caches, recording and vkQueueSubmit take " << ms(v.issue)
              << " ms, the fence wait (lavapipe executing the command buffer) " << ms(v.wait) << " ms (" << fmt("%.0f", 100 * v.wait / vDraw) << " % of draw).\n";
        const double gr = g.split ? g.copy + g.convert : g.read, vr = v.split ? v.copy + v.convert : v.read;
        o << "- Readback per tour: GL " << ms(gr) << " ms, VK " << ms(vr) << " ms. Minor page faults per tour (draw + readback): GL " << fmt("%.0f", g.faults) << ", VK " << fmt("%.0f", v.faults) << ".\n";
    }
    // 4. paths
    std::vector<std::pair<double, std::string>> paths;
    for (const std::string& c : ix.configs) {
        if (c == kVk) continue;
        std::vector<double> q;
        for (const auto& m : ix.models) {
            const double a = ix.med(c, ix.t0, m), b = ix.med(kGl, ix.t0, m);
            if (a > 0 && b > 0) q.push_back(a / b);
        }
        if (!q.empty()) paths.push_back({geomean(q), c});
    }
    std::sort(paths.begin(), paths.end());
    if (paths.size() > 1)
        o << "- Fastest GL configuration on the models: `" << paths.front().second << "` (" << ratio(paths.front().first) << " of `" << kGl << "`); slowest `"
          << paths.back().second << "` (" << ratio(paths.back().first) << ").\n";
    // 5. super-linear steps
    std::vector<std::string> steep, noisy, flat;
    for (const Json& f : r["fits"]) {
        // No rising trend to speak of (a poor fit, or a slope at or below 0, as for the lights, whose
        // cost is per vertex and small): the step ratio would mean nothing.
        if (f["r2"].get<double>() < 0.5 || f["slope"].get<double>() <= 0) {
            flat.push_back(f["series"].get<std::string>() + " on `" + f["config"].get<std::string>() + "`");
            continue;
        }
        if (f["last_step_over_slope"].is_number() && f["last_step_over_slope"].get<double>() > 1.5 && f["r2"].get<double>() < 0.98) {
            const std::string what = f["series"].get<std::string>() + " on `" + f["config"].get<std::string>() + "` (last step " +
                                     fmt("%.2f", f["last_step_over_slope"]) + "x the slope, R² " + fmt("%.3f", f["r2"]);
            // Results saved before the spread was recorded count as beyond it.
            const double excess = f.value("last_step_excess_ms", 1.0), spread = f.value("last_step_spread_ms", 0.0);
            if (excess <= 0) continue;
            if (excess > spread) steep.push_back(what + ", " + fmt("%.2f", excess) + " ms more than the line, p10–p90 spread " + fmt("%.2f", spread) + " ms)");
            else noisy.push_back(what + ": " + fmt("%.2f", excess) + " ms more than the line, within the p10–p90 spread of " + fmt("%.2f", spread) + " ms)");
        }
    }
    if (r["fits"].size()) {
        o << "- Super-linear steps (last step > 1.5x the fitted slope, R² < 0.98, and the step's excess over the line larger than the p10–p90 spread of its end points): ";
        if (steep.empty()) o << "none.\n";
        else { for (std::size_t i = 0; i < steep.size(); ++i) o << (i ? "; " : "") << steep[i]; o << ".\n"; }
        if (!noisy.empty()) {
            o << "- Steps that look super-linear by the ratio but whose excess is within the repetitions' spread (noise, not a step): ";
            for (std::size_t i = 0; i < noisy.size(); ++i) o << (i ? "; " : "") << noisy[i];
            o << ".\n";
        }
        if (!flat.empty()) {
            o << "- Nearly flat (R² < 0.5 or a fitted slope ≤ 0: the cost hardly depends on the swept quantity, noise dominates the fit): ";
            for (std::size_t i = 0; i < flat.size(); ++i) o << (i ? "; " : "") << flat[i];
            o << ".\n";
        }
    }
    // 6. threads
    if (ix.threads.size() > 1)
        for (const char* c : {kGl, kVk, kZink})
            for (int t : ix.threads) {
                if (t == ix.t0) continue;
                std::vector<double> q;
                for (const auto& m : ix.models) {
                    const double a = ix.med(c, t, m), b = ix.med(c, ix.t0, m);
                    if (a > 0 && b > 0) q.push_back(a / b);
                }
                if (!q.empty()) o << "- `" << c << "` at LP_NUM_THREADS=" << t << ": " << ratio(geomean(q)) << " of its time at " << ix.t0 << " (geomean over the models).\n";
            }
    return o.str();
}

std::string readAll(const std::string& path) {
    std::ifstream in(path);
    if (!in) return "";
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string headline(const Json& r, const Index& ix) {
    std::ostringstream o;
    for (const Json& g : r["geomeans"])
        if (g["threads"] == ix.t0 && (g["vk_over"] == kGl || g["vk_over"] == kZink))
            o << "- **VK / " << (g["vk_over"] == kGl ? "llvmpipe GL" : "zink") << "**, " << (g["metric"] == "draw" ? "render only" : "render + readback")
              << ": geomean **" << ratio(g["geomean"]) << "** over " << g["models"] << " models; VK is faster on " << g["vk_faster_on"]
              << "; from " << ratio(g["best_ratio"]) << " to " << ratio(g["worst_ratio"]) << " (" << short_(g["worst"]) << ")\n";
    return o.str();
}

}  // namespace

core::Status writeReport(const Json& results, const std::string& out, const std::string& doc, const std::string& profile, const std::string& notes) {
    const Index ix = indexOf(results);
    std::vector<std::string> pngs;
    LOCKSTEP_TRY(writePlots(results, ix, out, pngs));
    std::ostringstream md;
    md << "# lockstep bench results\n\n" << environment(results) << "\n## Headline\n\n" << headline(results, ix) << "\n" << findings(results, ix)
       << "\n## Models, render only\n\n" << modelTable(ix, "draw") << "\n## Models, render + readback\n\n" << modelTable(ix, "render_read")
       << "\n## Submission paths and drivers\n\n" << pathTable(results, ix) << "\n" << threadTable(ix) << "\n## Floors\n\n" << floorTable(results, ix)
       << "\n## Scaling fits\n\n" << fitTable(results) << "\n## Time split\n\n" << splitTable(ix) << "\n## Configurations and start-up\n\n"
       << configTable(results, ix) << "\n## Every workload\n\n" << allTable(results, ix);
    LOCKSTEP_TRY(core::writeFileWhole(out + "/results.md", md.str()));
    std::printf("wrote  %s/results.md and %zu plots\n", out.c_str(), pngs.size());
    if (doc.empty()) return {};

    const fs::path docDir = fs::path(doc).parent_path().empty() ? fs::path(".") : fs::path(doc).parent_path();
    std::error_code ec;
    fs::create_directories(docDir / "images", ec);
    for (const auto& p : pngs) {
        fs::copy_file(fs::path(out) / p, docDir / "images" / p, fs::copy_options::overwrite_existing, ec);
        if (ec) return core::Status::error("lockstep bench: cannot copy " + out + "/" + p + " to " + (docDir / "images").string() + ": " + ec.message());
    }
    auto img = [&](const std::string& p, const std::string& alt) {
        return std::find(pngs.begin(), pngs.end(), p) == pngs.end() ? std::string() : "![" + alt + "](images/" + p + ")\n\n";
    };
    std::ostringstream d;
    d << "# Performance: llvmpipe GL, Lockstep's Vulkan on lavapipe, zink\n\n"
      << "Generated by `make bench` (`./build/app/lockstep bench --threads 2,1,0 --out out/bench --doc docs/performance.md`) on "
      << results["date"].get<std::string>() << ". Every number below was measured in that one run; rerun the command to refresh the page."
      << (results.contains("reported_from") ? " This page was reported again from the run's saved results (`lockstep bench --from " + results["reported_from"].get<std::string>() + " --doc ...`)." : std::string())
      << "\n\n"
      << "**Read the ratios, not the milliseconds.** This machine has 2 cores shared with other jobs: absolute times move by tens of per cent "
         "between runs, the ratios between configurations measured in the same run much less. Nothing here was edited by hand.\n\n"
      << "## Method\n\n"
      << "- Every configuration runs in its own process (`lockstep bench` re-executes itself with `--child CONFIG`), started one after the other so that "
         "start-up is timed alone. One GL driver per process, as the GL backend requires.\n"
      << "- The same Frames for all: every child builds each workload from its name (`bench/workloads.h`) and evaluates it with `core::evaluate` at "
         "t = 1 s; models and sweeps render at 512x512 except the resolution sweep and the floors. GL configurations with a fixed submission path set "
         "`Draw::submission` on every draw; `-model` ones keep the paths the models choose.\n"
      << "- Per workload: " << results["warmup"] << " warm-up repetitions (the first one's `draw()` is reported as the first frame), then "
      << results["reps"] << " timed repetitions, **round-robin** over the configurations (the first to go rotates every repetition), so only one "
         "process renders at a time and drifts of the machine reach all alike. Median, p10 and p90 of each.\n"
      << "- Per repetition: `core::evaluate` (Lockstep's CPU work before any backend), `Backend::draw()` (render: Lockstep's GL calls or Vulkan "
         "recording + the driver + rasterisation until `glFinish` / the fence), `Backend::readback()`; GL also splits draw() into issue and glFinish and "
         "readback into glReadPixels and conversion (`Backend::lastTiming()`), and the minor page faults of draw + readback are counted.\n"
      << "- Floors at every resolution: an empty Frame (clear only) and the same with readback; the raster bound of a scene (`raster/...`) "
         "is the same triangles transformed to eye space on the CPU, lighting off, one draw. Scenes are reported as ratio to and difference from their floor, and as ratio to their raster bound.\n"
      << "- Recorded with the run (results.json): LP_NUM_THREADS, the malloc settings given to every child, CPU model, load average before and after, "
         "Mesa versions (DeviceInfo).\n"
      << "- Sweep limits, to keep a full run near half an hour on 2 cores: medium triangles stop at 256k and large at 64k (1M large triangles would be "
         "2 Gpixel of fill per frame), the node sweep stops at 30k nodes (one draw each).\n\n"
      << "## The run\n\n" << environment(results) << "\n## Headline\n\n" << headline(results, ix)
      << "\n## What the run shows\n\n" << findings(results, ix)
      << "\n## Frame time per model\n\nGL = `" << kGl << "` (llvmpipe through OSMesa, each model's own submission paths), zink = `" << kZink
      << "`, VK = `" << kVk << "`. floor = the clear-only frame of the same size and configuration; raster = the scene's raster bound.\n\n"
      << modelTable(ix, "draw") << "\n" << img("perf-models.png", "median render time per model") << "### With readback\n\n"
      << modelTable(ix, "render_read") << "\n" << img("perf-models-readback.png", "median render+readback time per model")
      << "## Submission paths and drivers\n\n" << pathTable(results, ix) << "\n" << threadTable(ix) << "\n## Floors\n\n" << floorTable(results, ix)
      << "\n## Scaling\n\nLeast-squares line of the median draw() time against the swept quantity (linear axes; the plots are log-log for triangles, "
         "nodes and pixels). \"last step / slope\" above 1 means the last step of the sweep costs more per unit than the fitted line: a super-linear step.\n\n"
      << fitTable(results) << "\n" << img("perf-scaling-tris.png", "triangle sweep") << img("perf-scaling-nodes.png", "node sweep")
      << img("perf-scaling-res.png", "resolution sweep") << img("perf-scaling-lights.png", "light sweep") << img("perf-scaling-fill.png", "fill sweep")
      << "## Where the time goes\n\n" << splitTable(ix) << "\n" << img("perf-split.png", "time split") << "## Start-up\n\n" << configTable(results, ix);
    const std::string prof = readAll(profile);
    d << "\n## Profile\n\n"
      << (prof.empty() ? "No profile file (" + profile + "): run `scripts/perf-profile.sh` first.\n" : prof);
    if (const std::string n = notes.empty() ? std::string() : readAll(notes); !n.empty()) d << "\n" << n;
    d << "\n## Every workload\n\n" << allTable(results, ix);
    LOCKSTEP_TRY(core::writeFileWhole(doc, d.str()));
    std::printf("wrote  %s and %zu plots in %s\n", doc.c_str(), pngs.size(), (docDir / "images").string().c_str());
    return {};
}

}  // namespace lockstep::bench
