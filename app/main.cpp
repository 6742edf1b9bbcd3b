// app/main.cpp — the `lockstep` command.
#include <cstdio>
#include <cstring>
#include <string>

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
    lockstep::app::addDigest(app, result);
    lockstep::app::addInfo(app, result);
    lockstep::app::addAnim(app, result);
    lockstep::app::addExplain(app, result);
    lockstep::app::addTrace(app, result);
    lockstep::app::addBench(app, result);
    lockstep::app::addSoak(app, result);
#ifdef LOCKSTEP_VIEWER
    lockstep::app::addView(app, result);
#endif
    app.set_version_flag("--version", std::string("lockstep ") + LOCKSTEP_VERSION);
    // A first word that is neither an option nor a command: say so (CLI11 would only say that a
    // subcommand is required).
    if (argc > 1 && argv[1][0] != '-') {
        bool known = false;
        std::string names;
        for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
            known = known || sub->check_name(argv[1]);
            names += (names.empty() ? "" : ", ") + sub->get_name();
        }
        if (!known) {
            std::fprintf(stderr, "lockstep: unknown command '%s' (commands: %s)\n", argv[1], names.c_str());
            std::fprintf(stderr, "Run 'lockstep --help'.\n");
            return lockstep::app::kBadInput;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "lockstep: %s\n", e.what());
        std::fprintf(stderr, "Run 'lockstep --help' or 'lockstep COMMAND --help'.\n");
        return lockstep::app::kBadInput;
    }
    return result;
}
