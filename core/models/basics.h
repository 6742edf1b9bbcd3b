// core/models/basics.h — the helpers models 9–16 use: common.h's material, part, transformed
// mesh, transparency, key/fill lights and T/R matrices, in the namespace those models open.
#pragma once
#include "core/geometry.h"
#include "core/models/common.h"

namespace lockstep::core::models::basics {

using namespace geometry;
using common::kPi, common::mat, common::part, common::transparent, common::moved, common::keyAndFill, common::T, common::R;

}  // namespace lockstep::core::models::basics
