#pragma once
// Reading output.render (scene-format.md, "output.render"), and the [width, height] sizes both previews and renders take.

#include <string>
#include <utility>

#include "scene/json_reader.h"
#include "wisp/scene.h"

namespace wisp {

// [width, height], whole pixels from 16 to 8192.
std::pair<int, int> read_pixel_size(const Json& j, const std::string& pointer);
RenderDef read_render(const Json& j, const std::string& pointer);

}  // namespace wisp
