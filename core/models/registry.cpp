// core/models/registry.cpp — the list `lockstep list` prints.
#include "core/demo.h"
#include "core/models.h"

namespace lockstep::core {

const std::vector<ModelInfo>& builtinModels() {
    static const std::vector<ModelInfo> all = {
        {1, "desk-fan", "A working desk fan that slowly turns about its vertical axis", models::deskFan},
        {2, "wheel-on-board", "A wheel rolling back and forth along a board; the board tilts so the wheel never rolls off", models::wheelOnBoard},
        {3, "computer-table", "A computer on a rotating table", models::computerTable},
        {4, "refrigerator", "A refrigerator whose door opens and closes", models::refrigerator},
        {5, "robot-arm", "A robot arm with two joints", models::robotArm},
        {6, "desk-drawers", "A desk with sliding drawers", models::deskDrawers},
        {7, "hut", "A hut with a chimney, an opening door and windows", models::hut},
        {8, "chest", "A chest that opens and closes", models::chest},
        {9, "tractor", "A tractor driving on a plane", models::tractor},
        {10, "hammer", "A hammer hitting a nail", models::hammer},
        {11, "castle-tower", "A castle tower with a drawbridge over a moat", models::castleTower},
        {12, "water-mill", "A working water mill", models::waterMill},
        {13, "bascule-bridge", "A working bascule bridge over a canal", models::basculeBridge},
        {14, "wardrobe", "A wardrobe with opening doors and sliding drawers", models::wardrobe},
        {15, "apc", "A moving armoured personnel carrier with a rotating turret", models::apc},
        {16, "gas-stove", "A gas stove whose oven door opens", models::gasStove},
        {17, "wheel-loader", "A steerable wheel loader", models::wheelLoader},
        {18, "dump-truck", "A moving dump truck whose body rises and lowers", models::dumpTruck},
        {19, "excavator", "A working excavator", models::excavator},
        {20, "elevator", "A lift going up and down, with an opening door", models::elevator},
        {21, "well", "A working well with a windlass", models::well},
        {22, "paramotor", "A flying paramotor (powered paraglider) with a propeller", models::paramotor},
        {23, "airship", "A flying airship with a propeller", models::airship},
        {24, "car-on-track", "A car driving around a circular track", models::carOnTrack},
        {25, "radar", "A working radar installation", models::radar},
    };
    return all;
}

const ModelInfo* findModel(const std::string& name) {
    for (const ModelInfo& m : builtinModels())
        if (m.name == name) return &m;
    return nullptr;
}

namespace models {
Scene deskFan() { return core::deskFan(); }
}  // namespace models

}  // namespace lockstep::core
