// core/models/basics.h — the helpers models 9–16 use: common.h's material, part, transformed
// mesh, transparency and key/fill lights, in the namespace those models open.
#pragma once
#include "core/geometry.h"
#include "core/models/common.h"

namespace lockstep::core::models::basics {

using namespace geometry;
using common::mat, common::part, common::transparent, common::moved, common::keyAndFill;

}  // namespace lockstep::core::models::basics
