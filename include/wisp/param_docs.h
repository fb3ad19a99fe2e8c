#pragma once
// schema/scene.schema.json and the key tables of docs/scene-format.md, made
// from the parameter tables (wisp/params.h). `wisp-schema` writes them;
// `cmake --build build --target update-schema` updates the committed copies,
// and test_schema_generated fails when those differ from what this makes.

#include <string>
#include <string_view>

namespace wisp {

// The whole schema, as schema/scene.schema.json holds it.
std::string scene_schema_text();
// `doc` with each table between `<!-- keys: NAME begin -->` and
// `<!-- keys: NAME end -->` made anew from the table NAME. Throws
// std::runtime_error for an unknown NAME or a begin without its end.
std::string with_key_tables(std::string_view doc);

}  // namespace wisp
