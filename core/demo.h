// core/demo.h — the built-in demo scene: the manual's variant 1, a working desk fan that slowly
// turns about its vertical axis (base, stand, head that sweeps, rotor with three blades, guard).
#pragma once
#include "core/scene.h"

namespace lockstep::core {

Scene deskFan();

}  // namespace lockstep::core
