// Setting one value of a scene by its JSON pointer. The scene goes through
// its resolved JSON and the loader again, so an edit is checked by exactly
// what checks a scene file (each table's ranges, the checks across keys):
// there is no second set of rules to keep in step.
#include <fmt/format.h>

#include "scene/json_reader.h"
#include "wisp/scene_load.h"

namespace wisp {

Expected<SceneDef> with_scene_value(const SceneDef& scene, std::string_view pointer, std::string_view value_json,
                                    std::string_view origin) {
  auto fail = [&](std::string message) {
    return Error{Error::Kind::invalid_input, fmt::format("{}: {}", origin, pointer.empty() ? "/" : pointer),
                 std::move(message)};
  };
  if (pointer.empty() || pointer.front() != '/') return fail("expected a JSON pointer such as /solver/viscosity");
  Json value;
  try {
    value = Json::parse(value_json);
  } catch (const Json::parse_error& e) {
    return fail(fmt::format("the value is not JSON: {}", e.what()));
  }
  Json doc = Json::parse(scene_to_json(scene));
  try {
    const Json::json_pointer ptr{std::string(pointer)};
    // The key itself may be new (the loader then names it unknown, with a
    // hint), but not the object that would hold it.
    const Json& parent = doc.at(ptr.parent_pointer());
    if (parent.is_array() && !doc.contains(ptr)) {
      return fail(fmt::format("no such item: the array holds {}", parent.size()));
    }
    if (!parent.is_object() && !parent.is_array()) {
      return fail(fmt::format("{} holds a value, not keys", ptr.parent_pointer().to_string()));
    }
    doc[ptr] = std::move(value);
  } catch (const Json::exception&) {
    return fail("no such key in the scene");
  }
  return parse_scene(doc.dump(), origin);
}

}  // namespace wisp
