#pragma once
// The scene keys of the domain's faces (domain.faces), in DomainDef::faces order.

#include <string_view>

#include "wisp/scene.h"

namespace wisp {

inline constexpr std::string_view kFaceNames[kFaceCount] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};

}  // namespace wisp
