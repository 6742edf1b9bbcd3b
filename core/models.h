// core/models.h — the manual's 25 assignment variants (SEED.md §7) as built-in models.
//
// Each model is a Scene: a node tree whose dependent objects follow their parents, a material
// per object, a camera that frames it at 512x512, lights, controls for its independent parts and
// an animation (Node::animate) that shows it working over Scene::duration seconds.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/scene.h"

namespace lockstep::core {

struct ModelInfo {
    int variant;                  // 1..25, the manual's numbering
    std::string name;             // "desk-fan": what `lockstep render --model` takes
    std::string manual;           // the manual's wording of the variant (English)
    std::function<Scene()> build;
};

const std::vector<ModelInfo>& builtinModels();       // in variant order
const ModelInfo* findModel(const std::string& name);  // nullptr if unknown

namespace models {
Scene deskFan();          // 1
Scene wheelOnBoard();     // 2
Scene computerTable();    // 3
Scene refrigerator();     // 4
Scene robotArm();         // 5
Scene deskDrawers();      // 6
Scene hut();              // 7
Scene chest();            // 8
Scene tractor();          // 9
Scene hammer();           // 10
Scene castleTower();      // 11
Scene waterMill();        // 12
Scene basculeBridge();    // 13
Scene wardrobe();         // 14
Scene apc();              // 15
Scene gasStove();         // 16
Scene wheelLoader();      // 17
Scene dumpTruck();        // 18
Scene excavator();        // 19
Scene elevator();         // 20
Scene well();             // 21
Scene paramotor();        // 22
Scene airship();          // 23
Scene carOnTrack();       // 24
Scene radar();            // 25
}  // namespace models

}  // namespace lockstep::core
