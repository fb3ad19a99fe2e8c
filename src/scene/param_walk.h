#pragma once
// Reading and writing a section by walking its table (wisp/params.h). A hook
// is asked before each row and returns true when it has read (or written) the
// key itself: the structural keys, the defaults that come from another section
// and the checks that span keys stay as code beside the walk.

#include <functional>
#include <string>
#include <vector>

#include "scene/json_reader.h"
#include "wisp/params.h"

namespace wisp {

using params::is;
using params::row;

using ReadHook = std::function<bool(const params::Param&)>;
using WriteHook = std::function<bool(const params::Param&, Json&)>;

Range range_of(const params::Bounds& b);
// The values a string or choice row allows (empty: any string).
std::vector<std::string> allowed_names(const params::Param& p);

// Reads one row into its member in `owner`; the member's current value is the default.
void read_param(ObjectReader& r, const params::Param& p, void* owner);
void read_params(ObjectReader& r, const params::Table& t, void* owner, const ReadHook& hook = {});

// Writes one row's member as scene.resolved.json holds it.
void write_param(Json& j, const params::Param& p, const void* owner);
void write_params(Json& j, const params::Table& t, const void* owner, const WriteHook& hook = {});

// Floats as the shortest decimal that reads back to the same float.
Json float_json(float v);
Json vec3_json(Vec3 v);
// A row's value in `owner` as JSON (what write_param writes).
Json value_json(const params::Param& p, const void* owner);

}  // namespace wisp
