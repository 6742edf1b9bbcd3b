// app/cmd_contact.cpp — `lockstep contact-sheet`: all 25 models on one picture, and docs/models.md.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <stb_easy_font.h>

#include "app/commands.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/image.h"
#include "core/models.h"

namespace lockstep::app {

namespace {

struct ContactArgs {
    std::string images = "docs/images";
    std::string markdown = "docs/models.md";
    int size = 256;
    int columns = 5;
    double phase = 0.3;  // fraction of each model's loop
};

// Draws `text` with stb_easy_font (axis-aligned quads) into an RGBA image at (x, y), scaled 2x.
void label(std::vector<std::uint8_t>& rgba, int w, int h, int x, int y, const std::string& text) {
    static char buf[60000];
    const int quads = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), nullptr, buf, sizeof buf);
    const float* v = reinterpret_cast<const float*>(buf);  // 4 vertices of 16 bytes (x, y, z, colour) per quad
    for (int q = 0; q < quads; q++) {
        const float* p = v + q * 16;
        const int x0 = x + int(p[0]) * 2, y0 = y + int(p[1]) * 2, x1 = x + int(p[8]) * 2, y1 = y + int(p[9]) * 2;
        for (int yy = std::max(0, y0); yy < std::min(h, y1); yy++)
            for (int xx = std::max(0, x0); xx < std::min(w, x1); xx++) {
                std::uint8_t* o = &rgba[(std::size_t(yy) * w + xx) * 4];
                o[0] = o[1] = o[2] = 20;
                o[3] = 255;
            }
    }
}

int fail(const std::string& msg) {
    std::fprintf(stderr, "lockstep contact-sheet: %s\n", msg.c_str());
    return kFailure;
}

int run(const ContactArgs& a) {
    if (a.size < 64 || a.size > 1024 || a.columns < 1 || a.columns > 25) {
        std::fprintf(stderr, "lockstep contact-sheet: --size must be 64..1024 and --columns 1..25\n");
        return kBadInput;
    }
    std::unique_ptr<backend_gl::GlBackend> gl;
    if (core::Status s = backend_gl::createGlBackend(backend_gl::GlDriver::OSMesa, gl); !s) return fail("GL: " + s.message());
    std::unique_ptr<backend_vk::VkBackend> vk;
    if (core::Status s = backend_vk::createVkBackend({}, vk); !s) return fail("Vulkan: " + s.message());
    std::error_code ec;
    std::filesystem::create_directories(a.images + "/models", ec);
    if (ec) return fail(a.images + "/models: cannot create (" + ec.message() + ")");

    const auto& models = core::builtinModels();
    const int labelH = 22, cell = a.size, cols = a.columns, rows = int((models.size() + cols - 1) / cols);
    const int W = cols * cell, H = rows * (cell + labelH);
    std::vector<std::uint8_t> sheet(std::size_t(W) * H * 4, 255);
    std::ostringstream table;
    int exact = 0;
    for (std::size_t i = 0; i < models.size(); i++) {
        const core::ModelInfo& m = models[i];
        const core::Scene scene = m.build();
        const double t = a.phase * scene.duration;
        const core::Frame f = core::evaluate(scene, t, {}, cell, cell);
        core::Image gi, vi;
        if (core::Status s = gl->render(f, gi); !s) return fail(m.name + ": GL: " + s.message());
        if (core::Status s = vk->render(f, vi); !s) return fail(m.name + ": Vulkan: " + s.message());
        const core::Comparison cmp = core::compare(gi, vi, {});
        if (cmp.colorExact() && cmp.depthExact()) exact++;
        if (core::Status s = core::writeColorPng(gi, a.images + "/models/" + m.name + ".png"); !s) return fail(s.message());
        const int cx = int(i % cols) * cell, cy = int(i / cols) * (cell + labelH);
        for (int y = 0; y < cell; y++) std::memcpy(&sheet[(std::size_t(cy + y) * W + cx) * 4], &gi.rgba[std::size_t(y) * cell * 4], std::size_t(cell) * 4);
        label(sheet, W, H, cx + 6, cy + cell + 3, std::to_string(m.variant) + " " + m.name);

        std::string controls;
        for (const core::Control& c : scene.controls) {
            char buf[200];
            std::snprintf(buf, sizeof buf, "%s`%s` %g..%g %s (%s/%s)", controls.empty() ? "" : "<br>", c.name.c_str(), c.min, c.max, c.unit.c_str(),
                          c.keyDown.c_str(), c.keyUp.c_str());
            controls += buf;
        }
        char agree[160];
        if (cmp.colorExact() && cmp.depthExact()) std::snprintf(agree, sizeof agree, "exact");
        else std::snprintf(agree, sizeof agree, "%zu px colour, %zu px depth differ", cmp.colorPixelsDiffering, cmp.depthPixelsDiffering);
        table << "| " << m.variant << " | [`" << m.name << "`](images/models/" << m.name << ".png) | " << m.manual << " | " << scene.description << " | "
              << controls << " | " << f.draws.size() << " | " << agree << " |\n";
    }
    const std::string sheetPath = a.images + "/models-contact-sheet.png";
    core::Image sheetIm;
    sheetIm.width = W;
    sheetIm.height = H;
    sheetIm.rgba = std::move(sheet);
    if (core::Status s = core::writeColorPng(sheetIm, sheetPath); !s) return fail(s.message());

    std::ostringstream md;
    md << "# The 25 models\n\n"
       << "The lab manual's assignment (SEED.md §7) as built-in models: each has dependent objects that move with their parents, "
       << "a material per object, controls for its independent parts and an animation that shows it working. "
       << "`lockstep list --controls` prints the same information; `lockstep render NAME` draws one on GL and Vulkan.\n\n"
       << "Generated by `lockstep contact-sheet` (GL on llvmpipe, " << cell << "x" << cell << " per model, each at "
       << a.phase << " of its animation loop); the last column compares that frame with the Vulkan backend: "
       << exact << " of " << models.size() << " bit-exact.\n\n"
       << "![All 25 models](" << std::filesystem::path(sheetPath).lexically_relative(std::filesystem::path(a.markdown).parent_path()).string() << ")\n\n"
       << "| # | model | the manual's variant | what it is | controls (range, keys) | draws | GL vs VK |\n"
       << "| ---: | --- | --- | --- | --- | ---: | --- |\n"
       << table.str();
    const std::string tmp = a.markdown + ".tmp";
    {
        std::ofstream out(tmp);
        if (!(out << md.str())) return fail(a.markdown + ": cannot write");
    }
    std::filesystem::rename(tmp, a.markdown, ec);
    if (ec) return fail(a.markdown + ": cannot rename into place");
    std::printf("wrote %s, %s and %zu model images (%d/%zu frames bit-exact GL vs VK)\n", a.markdown.c_str(), sheetPath.c_str(), models.size(), exact,
                models.size());
    return exact == int(models.size()) ? kOk : kMismatch;
}

}  // namespace

void addContactSheet(CLI::App& app, int& result) {
    auto a = std::make_shared<ContactArgs>();
    CLI::App* cmd = app.add_subcommand("contact-sheet", "Render all 25 models into one picture and write docs/models.md");
    cmd->add_option("--images", a->images, "folder for the sheet and the per-model PNGs")->capture_default_str();
    cmd->add_option("--markdown", a->markdown, "the markdown page to write")->capture_default_str();
    cmd->add_option("--size", a->size, "pixels per model")->capture_default_str();
    cmd->add_option("--columns", a->columns, "models per row")->capture_default_str();
    cmd->add_option("--phase", a->phase, "moment of each model's loop, 0..1")->capture_default_str();
    cmd->callback([a, &result] { result = run(*a); });
}

}  // namespace lockstep::app
