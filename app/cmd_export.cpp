// app/cmd_export.cpp — `lockstep export MODEL out.gltf|out.glb`.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/io/gltf.h"
#include "core/io/load.h"

namespace lockstep::app {

void addExport(CLI::App& app, int& result) {
    auto model = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto rate = std::make_shared<double>(30.0);
    CLI::App* cmd = app.add_subcommand("export", "Write a model (built-in or file) as glTF 2.0 (.gltf embedded or .glb), animations sampled");
    cmd->add_option("MODEL", *model, "a built-in model (see `lockstep list`) or a .gltf/.glb/.3ds file")->required();
    cmd->add_option("OUT", *out, "the file to write: .gltf or .glb")->required();
    cmd->add_option("--sample-rate", *rate, "animation samples per second")->capture_default_str();
    cmd->callback([model, out, rate, &result] {
        core::Scene scene;
        std::vector<std::string> warnings;
        core::io::LoadOptions load;
        load.warnings = &warnings;
        if (core::Status s = core::io::loadModel(*model, scene, load); !s) {
            std::fprintf(stderr, "lockstep export: %s\n", s.message().c_str());
            result = kBadInput;
            return;
        }
        for (const std::string& w : warnings) std::fprintf(stderr, "lockstep export: warning: %s\n", w.c_str());
        core::io::ExportOptions opt;
        opt.sampleRate = *rate;
        if (!(*rate > 0 && *rate <= 1000)) {
            std::fprintf(stderr, "lockstep export: --sample-rate must be in (0, 1000]\n");
            result = kBadInput;
            return;
        }
        bool writeError = false;
        if (core::Status s = core::io::exportGltf(scene, *out, opt, writeError); !s) {
            std::fprintf(stderr, "lockstep export: %s\n", s.message().c_str());
            result = writeError ? kOutput : kBadInput;
            return;
        }
        std::printf("wrote %s (%s)\n", out->c_str(), scene.name.c_str());
        result = kOk;
    });
}

}  // namespace lockstep::app
