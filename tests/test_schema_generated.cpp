// The committed schema/scene.schema.json and the key tables of
// docs/scene-format.md are what the parameter tables (src/scene/params_*.cpp)
// generate; a table changed without regenerating them fails here.
#include <gtest/gtest.h>

#include <string>

#include "wisp/param_docs.h"
#include "support.h"
#include "wisp/params.h"

namespace wisp {
namespace {

constexpr const char* kUpdate =
    "is not what the parameter tables generate; run `cmake --build build --target update-schema` and commit the result";

TEST(SchemaGenerated, CommittedSchemaIsGenerated) {
  const std::string committed = test::read_text(test::source_path("schema/scene.schema.json"));
  EXPECT_TRUE(committed == scene_schema_text()) << "schema/scene.schema.json " << kUpdate;
}

TEST(SchemaGenerated, CommittedDocsTablesAreGenerated) {
  const std::string committed = test::read_text(test::source_path("docs/scene-format.md"));
  EXPECT_TRUE(committed == with_key_tables(committed)) << "a key table of docs/scene-format.md " << kUpdate;
}

// Every table is in the docs, so each key is documented.
TEST(SchemaGenerated, EveryTableHasItsDocsTable) {
  const std::string docs = test::read_text(test::source_path("docs/scene-format.md"));
  for (const params::Table* t : params::all_tables()) {
    if (t == &params::material_table()) continue;  // its keys are the collider's
    EXPECT_NE(docs.find("<!-- keys: " + std::string(t->name) + " begin -->"), std::string::npos) << t->name;
  }
}

TEST(SchemaGenerated, MarkersAreChecked) {
  EXPECT_THROW(with_key_tables("<!-- keys: no_such_table begin -->\n<!-- keys: no_such_table end -->"), std::runtime_error);
  EXPECT_THROW(with_key_tables("<!-- keys: solver begin -->\n"), std::runtime_error);
  const std::string made = with_key_tables("a\n<!-- keys: solver.dfsph begin -->\nold\n<!-- keys: solver.dfsph end -->\nb");
  EXPECT_EQ(made.find("old"), std::string::npos);
  EXPECT_NE(made.find("| `max_iterations` | integer | `100` | 1 to 10000 |"), std::string::npos) << made;
}

// The viewer's soft slider ranges lie inside what the loader accepts.
TEST(SchemaGenerated, SliderRangesAreValid) {
  for (const params::Table* t : params::all_tables()) {
    for (const params::Param& p : t->params) {
      if (p.ui_lo == p.ui_hi) continue;
      EXPECT_LT(p.ui_lo, p.ui_hi) << t->name << "." << p.key;
      if (p.valid.has_lo()) {
        EXPECT_GE(p.ui_lo, static_cast<float>(p.valid.lo)) << t->name << "." << p.key;
      }
      if (p.valid.has_hi()) {
        EXPECT_LE(p.ui_hi, static_cast<float>(p.valid.hi)) << t->name << "." << p.key;
      }
    }
  }
}

}  // namespace
}  // namespace wisp
