// Fuzz target: the scene reader. Any bytes either load or give an Error; a
// scene that loads must survive its own round trip (resolve, write, read
// again) unchanged, and its cost estimate must be computable.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "wisp/estimate.h"
#include "wisp/scene_load.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto scene = wisp::parse_scene(text, "fuzz.json");
  if (!scene) {
    if (scene.error().message.empty()) std::abort();
    return 0;
  }
  const std::string json = wisp::scene_to_json(*scene);
  auto again = wisp::parse_scene(json, "resolved.json");
  if (!again || wisp::scene_to_json(*again) != json) std::abort();
  (void)wisp::estimate(*scene);
  return 0;
}
