// app/cmd_list.cpp — `lockstep list`: the built-in models, the manual's variant each answers, its controls.
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "core/models.h"

namespace lockstep::app {

void addList(CLI::App& app, int& result) {
    auto verbose = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand("list", "List the built-in models (the lab manual's 25 variants)");
    cmd->add_flag("--controls", *verbose, "also list each model's controls with range and keys");
    cmd->callback([verbose, &result] {
        for (const core::ModelInfo& m : core::builtinModels()) {
            const core::Scene s = m.build();
            std::printf("%2d  %-16s %s\n", m.variant, m.name.c_str(), m.manual.c_str());
            if (!*verbose) continue;
            for (const core::Control& c : s.controls)
                std::printf("      %-12s %-28s %g..%g %s (initial %g; keys %s/%s)\n", c.name.c_str(), c.description.c_str(),
                            c.min, c.max, c.unit.c_str(), c.initial, c.keyDown.c_str(), c.keyUp.c_str());
        }
        result = kOk;
    });
}

}  // namespace lockstep::app
