// app/main.cpp — the `lockstep` command.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "app/commands.h"

int main(int argc, char** argv) {
    CLI::App app{"Lockstep: one scene, legacy OpenGL and Vulkan, compared pixel by pixel."};
    app.require_subcommand(1);
    int result = lockstep::app::kOk;
    lockstep::app::addRender(app, result);
    lockstep::app::addList(app, result);
    lockstep::app::addConform(app, result);
    lockstep::app::addAgreement(app, result);
    lockstep::app::addExport(app, result);
    lockstep::app::addContactSheet(app, result);
    lockstep::app::addFuzz(app, result);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "lockstep: %s\n", e.what());
        std::fprintf(stderr, "Run 'lockstep --help' or 'lockstep COMMAND --help'.\n");
        return lockstep::app::kBadInput;
    }
    return result;
}
