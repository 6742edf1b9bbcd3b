// app/cmd_agreement.cpp — `lockstep agreement`: the measured agreement matrix of docs/agreement.md.
//
// Runs `lockstep conform` once per GL driver (one GL driver per process), then compares
// Lockstep-VK with the reference GL (llvmpipe), and every other GL driver's images with the
// reference GL's, per section.
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "app/commands.h"
#include "app/report.h"
#include "core/image.h"

namespace lockstep::app {

namespace {

struct AgreementArgs {
    std::vector<std::string> paths;
    std::string drivers = "osmesa,zink,softpipe";
    std::string out = "docs/agreement.md";
    int jobs = 2;
};

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> v;
    std::stringstream ss(s);
    for (std::string item; std::getline(ss, item, ',');)
        if (!item.empty()) v.push_back(item);
    return v;
}

std::string flatName(const std::string& name) {
    std::string n = name;
    for (char& ch : n) if (ch == '/') ch = '~';
    return n;
}

bool loadGl(const std::string& dir, const std::string& name, core::Image& im) {
    const std::string base = dir + "/" + flatName(name);
    if (!core::readColorPng(base + ".png", im)) return false;
    std::FILE* f = std::fopen((base + ".depth").c_str(), "rb");
    if (!f) return false;
    std::int32_t wh[2];
    bool ok = std::fread(wh, sizeof wh, 1, f) == 1 && wh[0] == im.width && wh[1] == im.height;
    if (ok) ok = std::fread(im.depth.data(), sizeof(float), im.depth.size(), f) == im.depth.size();
    std::fclose(f);
    return ok;
}

int runChild(const std::vector<std::string>& args) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        std::vector<std::string> a = args;
        std::vector<char*> argv;
        for (auto& s : a) argv.push_back(s.data());
        argv.push_back(nullptr);
        ::execv("/proc/self/exe", argv.data());
        std::_Exit(kFailure);
    }
    if (pid < 0) return kFailure;
    int st = 0;
    ::waitpid(pid, &st, 0);
    return WIFEXITED(st) ? WEXITSTATUS(st) : kFailure;
}

struct Cell {
    int cases = 0, exact = 0, oneLsb = 0, worse = 0, depthExact = 0, missing = 0;
    int maxDiff = 0;
    double maxDepth = 0.0;
};

std::string cellText(const Cell& c) {
    if (c.cases == 0) return "—";
    std::ostringstream os;
    os << c.exact << "/" << c.cases << " exact";
    if (c.oneLsb) os << ", " << c.oneLsb << " ≤1 LSB";
    if (c.worse) os << ", " << c.worse << " worse (max " << c.maxDiff << " LSB)";
    if (c.missing) os << ", " << c.missing << " not rendered";
    os << "; depth " << c.depthExact << "/" << c.cases - c.missing << " exact";
    if (c.maxDepth > 0) { char b[32]; std::snprintf(b, sizeof b, " (max %.2g)", c.maxDepth); os << b; }
    return os.str();
}

void add(Cell& cell, const core::Comparison& cmp) {
    cell.cases++;
    const int md = std::max({cmp.maxChannelDiff[0], cmp.maxChannelDiff[1], cmp.maxChannelDiff[2], cmp.maxChannelDiff[3]});
    if (cmp.colorExact()) cell.exact++;
    else if (md <= 1) cell.oneLsb++;
    else cell.worse++;
    cell.maxDiff = std::max(cell.maxDiff, md);
    if (cmp.depthExact()) cell.depthExact++;
    cell.maxDepth = std::max(cell.maxDepth, double(cmp.maxDepthDiff));
}

int runAgreement(const AgreementArgs& a) {
    const std::vector<std::string> drivers = split(a.drivers);
    if (drivers.empty()) { std::fprintf(stderr, "lockstep agreement: --drivers is empty\n"); return kBadInput; }
    const std::vector<std::string> paths = a.paths.empty() ? std::vector<std::string>{"tests/cases"} : a.paths;
    const std::string tmp = std::filesystem::temp_directory_path() / ("lockstep-agreement-" + std::to_string(::getpid()));
    std::filesystem::create_directories(tmp);
    std::map<std::string, Results> results;
    std::map<std::string, std::string> unavailable;
    for (const std::string& d : drivers) {
        std::vector<std::string> args = {"/proc/self/exe", "conform", "--quiet", "--gl-driver", d, "--results", tmp + "/" + d + ".json",
                                         "--save-gl", tmp + "/" + d, "--jobs", std::to_string(a.jobs)};
        for (const auto& p : paths) args.push_back(p);
        std::fprintf(stderr, "agreement: running the cases with GL on %s\n", d.c_str());
        const int code = runChild(args);
        Results r;
        if ((code == kOk || code == kMismatch) && readResultsJson(tmp + "/" + d + ".json", r)) results[d] = std::move(r);
        else unavailable[d] = "conform exited " + std::to_string(code);
    }
    const std::string ref = drivers[0];
    // The lesson of ff_textbook.vert: the same cases with the GL 2.1 equations written plainly.
    Results textbook;
    bool haveTextbook = false;
    if (results.count(ref)) {
        std::vector<std::string> args = {"/proc/self/exe", "conform", "--quiet", "--gl-driver", ref, "--shader", "textbook",
                                         "--results", tmp + "/textbook.json", "--jobs", std::to_string(a.jobs)};
        for (const auto& p : paths) args.push_back(p);
        std::fprintf(stderr, "agreement: running the cases with the textbook vertex shader (GL on %s)\n", ref.c_str());
        const int code = runChild(args);
        haveTextbook = (code == kOk || code == kMismatch) && readResultsJson(tmp + "/textbook.json", textbook);
        if (!haveTextbook) unavailable["textbook shader"] = "conform exited " + std::to_string(code);
    }
    if (!results.count(ref)) {
        std::fprintf(stderr, "lockstep agreement: the reference driver %s did not run (%s)\n", ref.c_str(), unavailable[ref].c_str());
        std::filesystem::remove_all(tmp);
        return kFailure;
    }
    // Columns: Lockstep-VK vs reference GL, then each other GL driver vs reference GL.
    std::map<std::string, std::map<std::string, Cell>> table;  // section -> column -> cell
    auto label = [](const std::string& d) {
        if (d == "osmesa" || d == "egl") return "llvmpipe GL (" + d + ")";
        if (d == "zink") return std::string("zink GL on lavapipe");
        if (d == "softpipe") return std::string("softpipe GL");
        return d;
    };
    std::vector<std::string> columns = {"Lockstep-VK vs " + label(ref)};
    for (std::size_t i = 1; i < drivers.size(); i++) columns.push_back(label(drivers[i]) + " vs " + label(ref));
    const std::string textbookColumn = "Lockstep-VK, textbook shader, vs " + label(ref);
    if (haveTextbook) columns.push_back(textbookColumn);
    std::vector<std::string> details;
    // One case into a Lockstep-VK column; returns its largest channel difference, -1 when it crashed.
    auto addVk = [&](const CaseResult& c, const std::string& column) {
        Cell& vk = table[c.section][column];
        vk.cases++;
        if (c.status == "Crash") { vk.missing++; details.push_back("- `" + c.name + "` " + column + ": " + c.message); return -1; }
        const int md = std::max({c.maxChannelDiff[0], c.maxChannelDiff[1], c.maxChannelDiff[2], c.maxChannelDiff[3]});
        if (c.colorPixelsDiffering == 0) vk.exact++;
        else if (md <= 1) vk.oneLsb++;
        else vk.worse++;
        vk.maxDiff = std::max(vk.maxDiff, md);
        if (c.depthPixelsDiffering == 0) vk.depthExact++;
        vk.maxDepth = std::max(vk.maxDepth, c.maxDepthDiff);
        return md;
    };
    if (haveTextbook)
        for (const CaseResult& c : textbook.cases) {
            const int md = addVk(c, textbookColumn);
            if (md >= 0 && c.colorPixelsDiffering)  // depth differences of the textbook shader are many and small: counted, not listed
                details.push_back("- `" + c.name + "` " + textbookColumn + ": " + std::to_string(c.colorPixelsDiffering) + " px colour (max " +
                                  std::to_string(md) + " LSB)");
        }
    for (const CaseResult& c : results[ref].cases) {
        const int md = addVk(c, columns[0]);
        if (md < 0) continue;
        if (c.colorPixelsDiffering || c.depthPixelsDiffering)
            details.push_back("- `" + c.name + "` " + columns[0] + ": " + std::to_string(c.colorPixelsDiffering) + " px colour (max " + std::to_string(md) +
                              " LSB), " + std::to_string(c.depthPixelsDiffering) + " px depth; tolerance " + c.tolerance + " [" + c.toleranceSource + "]");
        core::Image refIm;
        const bool haveRef = loadGl(tmp + "/" + ref, c.name, refIm);
        for (std::size_t i = 1; i < drivers.size(); i++) {
            Cell& cell = table[c.section][columns[i]];
            core::Image im;
            if (!results.count(drivers[i]) || !haveRef || !loadGl(tmp + "/" + drivers[i], c.name, im)) { cell.cases++; cell.missing++; continue; }
            const core::Comparison cmp = core::compare(refIm, im, {});
            add(cell, cmp);
            if (!cmp.colorExact() || !cmp.depthExact()) {
                const int md2 = std::max({cmp.maxChannelDiff[0], cmp.maxChannelDiff[1], cmp.maxChannelDiff[2], cmp.maxChannelDiff[3]});
                char buf[160];
                std::snprintf(buf, sizeof buf, ": %zu px colour (max %d LSB), %zu px depth (max %.2g)", cmp.colorPixelsDiffering, md2,
                              cmp.depthPixelsDiffering, double(cmp.maxDepthDiff));
                details.push_back("- `" + c.name + "` " + columns[i] + buf);
            }
        }
    }
    std::ostringstream md;
    char date[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
    md << "# Measured agreement\n\nGenerated by `lockstep agreement";
    for (const auto& p : a.paths) md << " " << p;
    md << " --drivers " << a.drivers << "` on " << date << " (rerun it to refresh this file).\n\n";
    md << "Each cell counts the conformance cases of one manual section whose images are bit-identical (colour and depth), "
          "within one step of 255 in colour, or worse. The first column is Lockstep's own claim (its Vulkan backend against "
          "fixed-function GL on llvmpipe); the others are third opinions: Mesa's other GL implementations rendering the same "
          "calls, against llvmpipe. The last column is the lesson of `--shader textbook` (shaders/ff_textbook.vert): the same "
          "Vulkan backend with the GL 2.1 lighting and transform equations written plainly (dot(), normalize(), pow(), "
          "mvp * position, no `precise`) instead of Mesa's program replayed op for op; the equations are the same, so every difference in "
          "it comes from how the floating-point arithmetic is ordered, fused and rounded (a vertex exactly on a spot cone's edge "
          "falls inside or outside by one rounding: up to 142 LSB).\n\n";
    md << "Environment:\n\n";
    for (const std::string& d : drivers) {
        if (!results.count(d)) continue;
        const auto& env = results[d].environment;
        md << "- `--gl-driver " << d << "`: GL " << env.value("/gl/renderer"_json_pointer, std::string("?")) << ", "
           << env.value("/gl/api"_json_pointer, std::string("?")) << "; Vulkan " << env.value("/vk/renderer"_json_pointer, std::string("?")) << ", "
           << env.value("/vk/api"_json_pointer, std::string("?")) << "; LP_NUM_THREADS " << env.value("LP_NUM_THREADS", std::string("?")) << "\n";
    }
    md << "\n";
    for (const auto& [d, why] : unavailable) md << "- GL driver `" << d << "` did not run: " << why << "\n";
    md << "\n| section |";
    for (const auto& c : columns) md << " " << c << " |";
    md << "\n| --- |";
    for (std::size_t i = 0; i < columns.size(); i++) md << " --- |";
    md << "\n";
    std::map<std::string, Cell> totals;
    for (const auto& [section, cells] : table) {
        md << "| " << section << " |";
        for (const auto& c : columns) {
            auto it = cells.find(c);
            const Cell cell = it == cells.end() ? Cell{} : it->second;
            md << " " << cellText(cell) << " |";
            Cell& t = totals[c];
            t.cases += cell.cases; t.exact += cell.exact; t.oneLsb += cell.oneLsb; t.worse += cell.worse;
            t.depthExact += cell.depthExact; t.missing += cell.missing;
            t.maxDiff = std::max(t.maxDiff, cell.maxDiff); t.maxDepth = std::max(t.maxDepth, cell.maxDepth);
        }
        md << "\n";
    }
    md << "| **all** |";
    for (const auto& c : columns) md << " **" << cellText(totals[c]) << "** |";
    md << "\n";
    // The narrative half (what the differential fuzzer found, how each class was fixed, what
    // cannot be emulated) is kept beside this file and included as it is.
    const std::string notes = (std::filesystem::path(a.out).parent_path() / "agreement-fuzzing.md").string();
    if (std::ifstream in{notes}) md << "\n" << in.rdbuf();
    md << "\n## Cases that are not bit-exact\n\n";
    if (details.empty()) md << "None.\n";
    for (const auto& d : details) md << d << "\n";
    std::filesystem::remove_all(tmp);
    const std::string tmpOut = a.out + ".tmp";
    {
        std::ofstream f(tmpOut);
        if (!(f << md.str())) { std::fprintf(stderr, "lockstep agreement: cannot write %s\n", a.out.c_str()); return kFailure; }
    }
    std::filesystem::rename(tmpOut, a.out);
    std::printf("wrote %s\n", a.out.c_str());
    return kOk;
}

}  // namespace

void addAgreement(CLI::App& app, int& result) {
    auto a = std::make_shared<AgreementArgs>();
    CLI::App* cmd = app.add_subcommand("agreement", "Measure agreement per section: Lockstep-VK, zink and softpipe against llvmpipe GL");
    cmd->add_option("CASES", a->paths, "case files or folders (default: tests/cases)");
    cmd->add_option("--drivers", a->drivers, "GL drivers, the first is the reference")->capture_default_str();
    cmd->add_option("--out", a->out, "the markdown file to write")->capture_default_str();
    cmd->add_option("--jobs", a->jobs, "processes per driver")->capture_default_str();
    cmd->callback([a, &result] { result = runAgreement(*a); });
}

}  // namespace lockstep::app
