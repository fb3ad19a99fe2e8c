// schema/scene.schema.json against the loader (parse_scene) and the writer
// (scene_to_json): each check fails when one of them changes and the schema
// does not. The schema is read with a small validator below that knows the
// keywords the schema uses, and no others (SchemaUsesOnlyKnownKeywords).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wisp/presets.h"
#include "support.h"
#include "wisp/scene_load.h"

namespace wisp {
namespace {

using json = nlohmann::json;
using Pointer = json::json_pointer;

// ---------------------------------------------------------------------------
// The schema and a validator for the subset of draft 2020-12 it uses.

const std::set<std::string> kKeywords = {
    "$schema", "$defs", "$ref", "title", "description", "default", "type", "enum", "const",
    "properties", "additionalProperties", "propertyNames", "required", "minProperties", "maxProperties",
    "items", "minItems", "maxItems", "minimum", "maximum", "exclusiveMinimum", "minLength", "oneOf"};

// Object keys whose values are JSON data, not subschemas.
bool is_data_keyword(const std::string& k) { return k == "default" || k == "enum" || k == "const"; }

class Schema {
 public:
  explicit Schema(json root) : root_(std::move(root)) {}
  const json& root() const { return root_; }
  const json& at(const std::string& ptr) const { return root_.at(Pointer(ptr)); }

  // Follows "$ref" (local "#/..." only) to the schema that holds the structure.
  std::string deref(std::string ptr) const {
    for (int guard = 0; guard < 32; ++guard) {
      const json& n = at(ptr);
      if (!n.is_object() || !n.contains("$ref")) return ptr;
      const std::string ref = n["$ref"].get<std::string>();
      if (ref.rfind("#", 0) != 0) throw std::runtime_error("non-local $ref " + ref);
      ptr = ref.substr(1);
    }
    throw std::runtime_error("$ref loop at " + ptr);
  }

  // Whether `v` is valid against the schema at `ptr`.
  bool valid(const json& v, const std::string& ptr) const {
    const json& s = at(ptr);
    if (s.is_boolean()) return s.get<bool>();
    if (s.contains("$ref") && !valid(v, deref(ptr))) return false;
    if (s.contains("type")) {
      bool any = false;
      const json types = s["type"].is_array() ? s["type"] : json::array({s["type"]});
      for (const auto& t : types) any = any || has_type(v, t.get<std::string>());
      if (!any) return false;
    }
    if (s.contains("enum") && std::find(s["enum"].begin(), s["enum"].end(), v) == s["enum"].end()) return false;
    if (s.contains("const") && v != s["const"]) return false;
    if (v.is_number()) {
      const double d = v.get<double>();
      if (s.contains("minimum") && !(d >= s["minimum"].get<double>())) return false;
      if (s.contains("maximum") && !(d <= s["maximum"].get<double>())) return false;
      if (s.contains("exclusiveMinimum") && !(d > s["exclusiveMinimum"].get<double>())) return false;
    }
    if (v.is_string() && s.contains("minLength") && v.get<std::string>().size() < s["minLength"].get<std::size_t>()) {
      return false;
    }
    if (v.is_array()) {
      if (s.contains("minItems") && v.size() < s["minItems"].get<std::size_t>()) return false;
      if (s.contains("maxItems") && v.size() > s["maxItems"].get<std::size_t>()) return false;
      if (s.contains("items")) {
        for (const auto& e : v) {
          if (!valid(e, ptr + "/items")) return false;
        }
      }
    }
    if (v.is_object()) {
      if (s.contains("minProperties") && v.size() < s["minProperties"].get<std::size_t>()) return false;
      if (s.contains("maxProperties") && v.size() > s["maxProperties"].get<std::size_t>()) return false;
      if (s.contains("required")) {
        for (const auto& k : s["required"]) {
          if (!v.contains(k.get<std::string>())) return false;
        }
      }
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (s.contains("propertyNames") && !valid(json(it.key()), ptr + "/propertyNames")) return false;
        if (s.contains("properties") && s["properties"].contains(it.key())) {
          if (!valid(it.value(), ptr + "/properties/" + escape(it.key()))) return false;
        } else if (s.contains("additionalProperties")) {
          if (!valid(it.value(), ptr + "/additionalProperties")) return false;
        }
      }
    }
    if (s.contains("oneOf")) {
      int matches = 0;
      for (std::size_t b = 0; b < s["oneOf"].size(); ++b) matches += valid(v, ptr + "/oneOf/" + std::to_string(b));
      if (matches != 1) return false;
    }
    return true;
  }

  static std::string escape(const std::string& key) {
    std::string out;
    for (char c : key) {
      if (c == '~') out += "~0";
      else if (c == '/') out += "~1";
      else out += c;
    }
    return out;
  }

 private:
  static bool has_type(const json& v, const std::string& t) {
    if (t == "object") return v.is_object();
    if (t == "array") return v.is_array();
    if (t == "string") return v.is_string();
    if (t == "boolean") return v.is_boolean();
    if (t == "null") return v.is_null();
    if (t == "number") return v.is_number();
    if (t == "integer") {
      return v.is_number_integer() || (v.is_number_float() && v.get<double>() == std::floor(v.get<double>()));
    }
    return false;
  }

  json root_;
};

const Schema& schema() {
  static const Schema s(json::parse(test::read_text(test::source_path("schema/scene.schema.json"))));
  return s;
}

// Every subschema of the schema, by pointer (data under default/enum/const skipped).
void for_each_subschema(const json& node, const std::string& ptr,
                        const std::function<void(const json&, const std::string&)>& f) {
  if (!node.is_object()) return;
  f(node, ptr);
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (is_data_keyword(it.key())) continue;
    const std::string child = ptr + "/" + Schema::escape(it.key());
    if (it.key() == "properties" || it.key() == "$defs") {
      for (auto p = it->begin(); p != it->end(); ++p) for_each_subschema(*p, child + "/" + Schema::escape(p.key()), f);
    } else if (it.key() == "oneOf") {
      for (std::size_t b = 0; b < it->size(); ++b) for_each_subschema((*it)[b], child + "/" + std::to_string(b), f);
    } else if (it->is_object()) {
      for_each_subschema(*it, child, f);
    }
  }
}

// ---------------------------------------------------------------------------
// Walking a scene (JSON) alongside the schema.

struct Visit {
  const json& value;
  std::string iptr;  // where in the scene
  std::string sptr;  // the schema that describes it (before $ref)
};

// Calls f for every value of `scene` with the schema that describes it, and
// adds to `errors` every key the schema does not declare at that place.
void walk(const json& v, const std::string& iptr, const std::string& sptr, std::vector<std::string>& errors,
          const std::function<void(const Visit&)>& f) {
  f({v, iptr, sptr});
  const Schema& S = schema();
  const std::string d = S.deref(sptr);
  const json& s = S.at(d);
  if (s.contains("oneOf")) {
    // The branch whose keys, required keys and constants fit.
    std::vector<std::string> fits;
    for (std::size_t b = 0; b < s["oneOf"].size(); ++b) {
      const std::string bp = S.deref(d + "/oneOf/" + std::to_string(b));
      const json& br = S.at(bp);
      // A plain value (a face's "wall") fits the branch that accepts it.
      bool ok = v.is_object() || (!br.contains("properties") && S.valid(v, bp));
      for (auto it = v.begin(); ok && v.is_object() && it != v.end(); ++it) {
        ok = br.contains("properties") && br["properties"].contains(it.key());
        if (ok && br["properties"][it.key()].contains("const")) ok = br["properties"][it.key()]["const"] == *it;
      }
      if (ok && v.is_object() && br.contains("required")) {
        for (const auto& k : br["required"]) ok = ok && v.contains(k.get<std::string>());
      }
      if (ok) fits.push_back(d + "/oneOf/" + std::to_string(b));
    }
    if (fits.size() != 1) {
      errors.push_back(iptr + ": " + std::to_string(fits.size()) + " branches of " + d + " fit " + v.dump());
      return;
    }
    walk(v, iptr, fits.front(), errors, f);
    return;
  }
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      const std::string ip = iptr + "/" + Schema::escape(it.key());
      if (s.contains("properties") && s["properties"].contains(it.key())) {
        walk(*it, ip, d + "/properties/" + Schema::escape(it.key()), errors, f);
      } else if (s.contains("additionalProperties") && s["additionalProperties"].is_object()) {
        walk(*it, ip, d + "/additionalProperties", errors, f);
      } else {
        errors.push_back(ip + ": not declared in the schema at " + d);
      }
    }
  } else if (v.is_array() && s.contains("items")) {
    for (std::size_t k = 0; k < v.size(); ++k) walk(v[k], iptr + "/" + std::to_string(k), d + "/items", errors, f);
  }
}

std::vector<std::string> walk_all(const json& scene, const std::function<void(const Visit&)>& f) {
  std::vector<std::string> errors;
  walk(scene, "", "", errors, f);
  return errors;
}

// ---------------------------------------------------------------------------
// Scenes.

// Every key the loader reads, and every shape type (shared with the validation tests).
const std::string kFullScene = test::read_text(test::source_path("tests/scenes/every_key.json"));

// A closed cube, by its absolute path (scenes here are parsed from text, and
// a relative path would be found from the current folder). Twelve triangles
// rather than the kettle: the range and type checks load the scene hundreds
// of times, each with other settings, and so build its field anew.
std::string mesh_file() {
  static const std::string path = [] {
    const auto dir = test::temp_dir("schema-mesh");
    const std::string p = (dir / "cube.obj").string();
    test::write_text(p, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                        "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n");
    return p;
  }();
  return path;
}

json full_input(bool fixed_step) {
  json j = json::parse(kFullScene);
  if (fixed_step) j["solver"]["time_step"] = {{"fixed", 0.002}};
  // every_key.json has no mesh (the validation tests read it from text and
  // from other folders); the full scene adds one.
  j["colliders"].push_back({{"shape", {{"type", "mesh"}, {"file", mesh_file()}, {"center", {0.3, 0.0, -0.3}},
                                       {"rotation", {{"axis", {0, 1, 0}}, {"angle", 45}}}, {"scale", 0.2},
                                       {"voxel", 0.1}, {"thickness", 0.02}}},
                            {"material", "wood"}});
  return j;
}

// scene_to_json of a scene, as JSON; the test fails if the scene is invalid.
json resolved(const json& input) {
  auto s = parse_scene(input.dump());
  EXPECT_TRUE(s.ok()) << input.dump() << "\n" << (s ? "" : s.error().text());
  return s ? json::parse(scene_to_json(*s)) : json::object();
}

// The resolved full scene with what spans keys taken out, so that one value
// can be varied alone: every emitter starts at 0 (stop >= start) and uses the
// first composition (which also exists without "compositions").
json base_scene(bool fixed_step) {
  json j = resolved(full_input(fixed_step));
  for (auto& e : j["emitters"]) {
    e["start"] = 0.0;
    e["composition"] = "smoke";
  }
  return j;
}

struct Verdict {
  bool loads;
  std::string where, message;
};

Verdict load(const json& scene) {
  auto s = parse_scene(scene.dump());
  if (s) return {true, "", ""};
  return {false, s.error().where, s.error().message};
}

// Sets `ptr` in a copy of `scene` to `value` and expects both the schema and
// the loader to give `expect_ok`; a rejection by the loader must name `ptr`.
void expect_verdict(const json& scene, const std::string& ptr, const json& value, bool expect_ok) {
  json m = scene;
  m[Pointer(ptr)] = value;
  const bool schema_ok = schema().valid(m, "");
  const Verdict v = load(m);
  EXPECT_EQ(schema_ok, expect_ok) << "schema, " << ptr << " = " << value.dump();
  EXPECT_EQ(v.loads, expect_ok) << "loader, " << ptr << " = " << value.dump() << ": " << v.where << ": " << v.message;
  if (!v.loads && !expect_ok) {
    EXPECT_EQ(v.where, "<string>: " + ptr) << v.message;
  }
}

// The quoted choices in a loader message `expected one of "a", "b", got ...`.
std::set<std::string> listed_choices(const std::string& message) {
  std::set<std::string> out;
  const auto b = message.find("expected one of ");
  const auto e = message.find(", got ");
  if (b == std::string::npos || e == std::string::npos) return out;
  const std::string list = message.substr(b, e - b);
  for (std::size_t p = list.find('"'); p != std::string::npos;) {
    const std::size_t q = list.find('"', p + 1);
    if (q == std::string::npos) break;
    out.insert(list.substr(p + 1, q - p - 1));
    p = list.find('"', q + 1);
  }
  return out;
}

// ---------------------------------------------------------------------------

TEST(Schema, Parses) {
  const json& s = schema().root();
  EXPECT_EQ(s.value("$schema", ""), "https://json-schema.org/draft/2020-12/schema");
  EXPECT_EQ(s.value("type", ""), "object");
  for_each_subschema(s, "", [](const json& n, const std::string& ptr) {
    if (n.contains("$ref")) {
      EXPECT_NO_THROW(schema().at(schema().deref(ptr))) << ptr;
    }
  });
}

TEST(Schema, SchemaUsesOnlyKnownKeywords) {
  for_each_subschema(schema().root(), "", [](const json& n, const std::string& ptr) {
    const bool container = ptr.ends_with("/properties") || ptr.ends_with("/$defs");
    if (container) return;
    for (auto it = n.begin(); it != n.end(); ++it) {
      EXPECT_TRUE(kKeywords.count(it.key())) << ptr << " uses \"" << it.key() << "\", which this test does not check";
    }
  });
}

TEST(Schema, EveryObjectRejectsUnknownKeys) {
  int objects = 0;
  for_each_subschema(schema().root(), "", [&](const json& n, const std::string& ptr) {
    if (ptr.ends_with("/properties") || ptr.ends_with("/$defs")) return;
    if (n.value("type", json()) != "object" && !n.contains("properties")) return;
    ++objects;
    ASSERT_TRUE(n.contains("additionalProperties")) << ptr;
    if (ptr == "/properties/compositions") {
      // A map: any name is a composition, each one a closed object.
      EXPECT_TRUE(n["additionalProperties"].is_object()) << ptr;
    } else if (ptr == "/$defs/composition/properties/species") {
      // A map whose names are the known species.
      EXPECT_TRUE(n["additionalProperties"].is_object()) << ptr;
      EXPECT_TRUE(n.contains("propertyNames")) << ptr;
    } else {
      EXPECT_EQ(n["additionalProperties"], false) << ptr;
    }
  });
  EXPECT_GE(objects, 14);
}

TEST(Schema, ScenesAreValid) {
  const json def = json::parse(test::read_text(test::source_path("scenes/default.json")));
  EXPECT_TRUE(schema().valid(def, "")) << "scenes/default.json";
  EXPECT_TRUE(load(def).loads);
  for (bool fixed : {false, true}) {
    EXPECT_TRUE(schema().valid(full_input(fixed), "")) << "full scene, fixed " << fixed;
    EXPECT_TRUE(schema().valid(resolved(full_input(fixed)), "")) << "resolved full scene, fixed " << fixed;
  }
  EXPECT_TRUE(schema().valid(resolved(json::parse(R"({"solver": {"particle_spacing": 0.02}})")), ""));
  EXPECT_TRUE(schema().valid(json::parse(R"({"solver": {"particle_spacing": 0.02}})"), ""));
}

// Every key scene_to_json writes is declared where it writes it, and every key
// the schema declares is one the loader reads or the writer writes.
TEST(Schema, DeclaresExactlyTheKeysOfTheFormat) {
  std::set<std::string> visited;
  auto note = [&](const Visit& v) { visited.insert(v.sptr); };
  for (bool fixed : {false, true}) {
    const json in = full_input(fixed);
    const json out = resolved(in);
    const auto written = walk_all(out, note);
    EXPECT_TRUE(written.empty()) << "scene_to_json writes keys the schema lacks:\n" << json(written).dump(1);
    const auto read = walk_all(in, note);
    EXPECT_TRUE(read.empty()) << json(read).dump(1);
    EXPECT_TRUE(load(in).loads);
  }
  {
    // What air mode alone takes (an inflow face), which the full scene's
    // smoke-only keys (wind, drag, entrainment) rule out.
    const json air = json::parse(R"({"domain": {"min": [0, 0, 0], "max": [0.2, 0.2, 0.2], "boundary": "closed",
        "faces": {"x_min": {"type": "inflow", "velocity": [0.5, 0, 0]}, "x_max": "outflow"}},
        "ambient": {"air": true}, "solver": {"particle_spacing": 0.02}, "emitters": []})");
    EXPECT_TRUE(walk_all(air, note).empty());
    EXPECT_TRUE(walk_all(resolved(air), note).empty());
    EXPECT_TRUE(load(air).loads);
  }
  for_each_subschema(schema().root(), "", [&](const json& n, const std::string& ptr) {
    if (!n.contains("properties")) return;
    for (auto it = n["properties"].begin(); it != n["properties"].end(); ++it) {
      const std::string p = ptr + "/properties/" + Schema::escape(it.key());
      EXPECT_TRUE(visited.count(p)) << p << " is declared but the full scene never reaches it";
    }
  });
  // Each shape type of each kind appears in the full scene.
  const json out = resolved(full_input(false));
  std::set<std::string> emitter_types, collider_types;
  for (const auto& e : out["emitters"]) emitter_types.insert(e["shape"]["type"].get<std::string>());
  for (const auto& c : out["colliders"]) collider_types.insert(c["shape"]["type"].get<std::string>());
  EXPECT_EQ(emitter_types, (std::set<std::string>{"point", "sphere", "disc", "box"}));
  EXPECT_EQ(collider_types, (std::set<std::string>{"plane", "box", "sphere", "cylinder", "capsule", "cone", "torus",
                                                   "mesh", "union", "intersection", "difference", "shell"}));
}

// Every "default" equals what scene_to_json writes for a key the scene leaves out.
TEST(Schema, DefaultsAreTheLoadersDefaults) {
  std::set<std::string> with_default;
  for_each_subschema(schema().root(), "", [&](const json& n, const std::string& ptr) {
    if (n.contains("default")) with_default.insert(ptr);
  });
  ASSERT_GE(with_default.size(), 40u);

  const std::vector<std::string> inputs = {
      R"({"solver": {"particle_spacing": 0.02}})",
      R"({"solver": {"particle_spacing": 0.02},
          "emitters": [{}, {"shape": {"type": "point"}}, {"shape": {"type": "sphere"}},
                       {"shape": {"type": "disc"}}, {"shape": {"type": "box"}}],
          "colliders": [{"shape": {"type": "plane"}}, {"shape": {"type": "box"}}, {"shape": {"type": "sphere"}}]})",
      // The other collider shapes (children and the mesh's file are required), and keyframes.
      R"({"solver": {"particle_spacing": 0.02},
          "colliders": [{"shape": {"type": "cylinder"}}, {"shape": {"type": "cylinder", "capped": false}},
                        {"shape": {"type": "capsule"}}, {"shape": {"type": "cone"}}, {"shape": {"type": "torus"}},
                        {"shape": {"type": "mesh", "file": "MESH"}},
                        {"shape": {"type": "union", "children": [{"type": "sphere"}, {"type": "box"}]}},
                        {"shape": {"type": "intersection", "children": [{"type": "sphere"}, {"type": "box"}]}},
                        {"shape": {"type": "difference", "children": [{"type": "sphere"}, {"type": "box"}]}},
                        {"shape": {"type": "shell", "children": [{"type": "sphere"}]}},
                        {"shape": {"type": "sphere"}, "motion": {"keyframes": [{"time": 0}]}}]})",
      // A camera needs its position and target; the rest of it has defaults.
      R"({"solver": {"particle_spacing": 0.02},
          "output": {"render": {"camera": {"position": [2, 1, 2], "target": [0, 0.5, 0]}}}})",
  };
  std::set<std::string> checked;
  for (const auto& text : inputs) {
    json in = json::parse(text);
    if (in.contains("colliders")) {
      for (auto& c : in["colliders"]) {
        if (c["shape"].value("file", "") == "MESH") c["shape"]["file"] = mesh_file();
      }
    }
    const json out = resolved(in);
    const auto errors = walk_all(out, [&](const Visit& v) {
      const json& node = schema().at(v.sptr);
      if (!node.contains("default") || in.contains(Pointer(v.iptr))) return;
      checked.insert(v.sptr);
      EXPECT_EQ(node["default"], v.value) << v.iptr << " (schema " << v.sptr << ")";
    });
    EXPECT_TRUE(errors.empty()) << json(errors).dump(1);
  }
  for (const auto& p : with_default) EXPECT_TRUE(checked.count(p)) << p << " has a default that no test scene checks";

  // Keys whose default is not a constant carry no "default"; what the loader
  // makes of them instead.
  const json& emitter = schema().at("/$defs/emitter/properties");
  for (const char* k : {"temperature", "seed", "composition"}) {
    EXPECT_FALSE(emitter[k].contains("default")) << k;
  }
  const json out = resolved(json::parse(
      R"({"ambient": {"temperature": 280}, "solver": {"particle_spacing": 0.02}, "emitters": [{}, {}, {}]})"));
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(out["emitters"][k]["temperature"], 280);
    EXPECT_EQ(out["emitters"][k]["seed"], k + 1);
  }
  EXPECT_FALSE(schema().at("/$defs/collider/properties/temperature").contains("default"));
  for (const char* p : {"/$defs/motion/oneOf/0/properties/pivot", "/$defs/motion/oneOf/1/properties/pivot",
                        "/$defs/open_cylinder/properties/thickness", "/$defs/mesh/properties/thickness",
                        "/$defs/mesh/properties/voxel", "/$defs/shell/properties/thickness"}) {
    EXPECT_FALSE(schema().at(p).contains("default")) << p;
  }
  const json walls = resolved(json::parse(R"({"ambient": {"temperature": 280}, "solver": {"particle_spacing": 0.02},
      "colliders": [{"shape": {"type": "shell", "center": [0, 1, 0], "children": [{"type": "sphere"}]}}]})"));
  EXPECT_EQ(walls["colliders"][0]["temperature"], 280);
  EXPECT_EQ(walls["colliders"][0]["shape"]["thickness"], 0.02);
  EXPECT_EQ(walls["colliders"][0]["motion"].value("pivot", json()), json());  // not written: the shape's center
}

// Leaving out a key is an error exactly where the schema says so, and the
// error names the missing key.
TEST(Schema, RequiredKeysAreTheLoadersRequiredKeys) {
  EXPECT_EQ(schema().at("")["required"], json::array({"solver"}));
  EXPECT_EQ(schema().at("/properties/solver")["required"], json::array({"particle_spacing"}));
  int missing = 0, optional = 0;
  for (bool fixed : {false, true}) {
    const json base = base_scene(fixed);
    const auto errors = walk_all(base, [&](const Visit& v) {
      if (!v.value.is_object()) return;
      const json& s = schema().at(schema().deref(v.sptr));
      if (!s.contains("properties")) return;  // a oneOf: its branch comes next; the composition map
      for (auto it = v.value.begin(); it != v.value.end(); ++it) {
        const std::string key = it.key();
        if (!s["properties"].contains(key)) continue;
        json m = base;
        m[Pointer(v.iptr)].erase(key);
        const bool expect_ok = schema().valid(m, "");
        const Verdict r = load(m);
        EXPECT_EQ(r.loads, expect_ok) << "without " << v.iptr << "/" << key << ": " << r.where << ": " << r.message;
        if (!expect_ok && !r.loads) {
          // Two errors name another place than the missing key: a rotation
          // left without its one form is named itself, and an open cylinder
          // without "capped" is a capped one, whose thickness is an unknown key.
          const std::string where = key == "quaternion" ? v.iptr
                                    : key == "capped"   ? v.iptr + "/thickness"
                                                        : v.iptr + "/" + key;
          EXPECT_EQ(r.where, "<string>: " + where) << r.message;
        }
        ++(expect_ok ? optional : missing);
      }
    });
    EXPECT_TRUE(errors.empty()) << json(errors).dump(1);
  }
  // In each scene: solver, particle_spacing; the shape of 12 colliders; the
  // type of 23 shapes (4 emitters', 12 colliders' and 7 children); the
  // quaternion of 20 rotations (19 collider shapes' and a keyframe's); the
  // children of the 4 combinations; the mesh's file; the open cylinder's
  // capped; the keyframe's time; the render camera's position and target: 66.
  EXPECT_EQ(missing, 132);
  EXPECT_GE(optional, 100);
}

// Each enum value loads, and anything else is rejected with a message that
// lists exactly the schema's choices.
TEST(Schema, EnumsAreTheLoadersChoices) {
  int enums = 0, shapes = 0;
  std::map<std::string, std::set<std::string>> seen;  // schema pointer -> choices
  const json base = base_scene(false);
  const json input = full_input(false);
  for (const json* scene : {&base, &input}) {
    const auto errors = walk_all(*scene, [&](const Visit& v) {
      const json& s = schema().at(schema().deref(v.sptr));
      if (s.contains("enum")) {
        ++enums;
        std::set<std::string> choices;
        for (const auto& e : s["enum"]) {
          choices.insert(e.get<std::string>());
          expect_verdict(*scene, v.iptr, e, true);
        }
        seen[v.sptr] = choices;
        expect_verdict(*scene, v.iptr, "no-such-choice", false);
        json m = *scene;
        m[Pointer(v.iptr)] = "no-such-choice";
        EXPECT_EQ(listed_choices(load(m).message), choices) << v.iptr << ": " << load(m).message;
      } else if (s.contains("oneOf") && v.value.is_object() && v.value.contains("type")) {
        // A shape: the branches' "type" constants are the loader's shape types.
        ++shapes;
        // The type alone is a shape unless every branch of the type requires
        // more (a mesh's file, a combination's children); then both refuse
        // it, and the loader names what is missing inside the shape.
        std::set<std::string> types, bare;
        for (std::size_t b = 0; b < s["oneOf"].size(); ++b) {
          const json& br = schema().at(schema().deref(schema().deref(v.sptr) + "/oneOf/" + std::to_string(b)));
          const std::string t = br["properties"]["type"]["const"].get<std::string>();
          types.insert(t);
          if (br["required"] == json::array({"type"})) bare.insert(t);
        }
        for (const std::string& t : types) {
          json m = *scene;
          m[Pointer(v.iptr)] = {{"type", t}};
          const bool expect_ok = bare.count(t) > 0;
          EXPECT_EQ(schema().valid(m, ""), expect_ok) << v.iptr << " = " << m[Pointer(v.iptr)].dump();
          const Verdict r = load(m);
          EXPECT_EQ(r.loads, expect_ok) << v.iptr << " = " << t << ": " << r.where << ": " << r.message;
          if (!r.loads) {
            EXPECT_EQ(r.where.rfind("<string>: " + v.iptr + "/", 0), 0u) << r.where << ": " << r.message;
          }
        }
        expect_verdict(*scene, v.iptr + "/type", "no-such-shape", false);
        json m = *scene;
        m[Pointer(v.iptr + "/type")] = "no-such-shape";
        EXPECT_EQ(listed_choices(load(m).message), types) << v.iptr << ": " << load(m).message;
      }
    });
    EXPECT_TRUE(errors.empty()) << json(errors).dump(1);
  }
  EXPECT_GE(enums, 6);
  // In each of the two scenes: 4 emitter shapes, and 19 collider shapes (12
  // colliders', 7 children in the combinations).
  EXPECT_EQ(shapes, 46);

  // The preset enums name every built-in preset.
  std::set<std::string> compositions, materials;
  for (const auto& p : composition_presets()) compositions.insert(p.name);
  for (const auto& p : material_presets()) materials.insert(p.name);
  EXPECT_EQ(seen["/$defs/composition/properties/preset"], compositions);
  EXPECT_EQ(seen["/$defs/collider/properties/material"], materials);
  EXPECT_EQ(seen["/properties/domain/properties/boundary"], (std::set<std::string>{"open", "closed"}));
  EXPECT_EQ(seen["/properties/solver/properties/neighbours"], (std::set<std::string>{"exact", "cell_average"}));
  EXPECT_EQ(seen["/$defs/emitter/properties/mode"], (std::set<std::string>{"continuous", "burst"}));
}

// Each range bound of the schema is the loader's: on the bound and just
// inside it loads, just outside it is rejected, naming the key.
TEST(Schema, RangesAreTheLoadersRanges) {
  int bounds = 0, integers = 0;
  for (bool fixed : {false, true}) {
    const json base = base_scene(fixed);
    std::set<std::string> done;
    const auto errors = walk_all(base, [&](const Visit& v) {
      if (!v.value.is_number() && !v.value.is_null()) return;
      if (!done.insert(v.iptr).second) return;
      // A species fraction cannot vary alone: the fractions must add up to 1
      // (SceneValidation tests that check). (A torus's radius can: the full
      // scene's tube_radius is 0.001 m, the smallest radius tried.)
      if (v.iptr.find("/species/") != std::string::npos) return;
      // Nor a band of air: it needs air mode and a kernel support's width
      // (AirBandLoad tests the loader's refusals, the negative one too).
      if (v.iptr == "/ambient/air_band") return;
      const json& s = schema().at(schema().deref(v.sptr));
      const json types = s.contains("type") ? (s["type"].is_array() ? s["type"] : json::array({s["type"]})) : json();
      const bool integer = std::find(types.begin(), types.end(), "integer") != types.end();
      auto value = [&](double d) { return integer ? json(static_cast<int64_t>(d)) : json(d); };
      auto delta = [&](double at) { return integer ? 1.0 : 1e-3 * std::max(1.0, std::abs(at)); };
      if (s.contains("minimum")) {
        const double m = s["minimum"].get<double>();
        expect_verdict(base, v.iptr, value(m), true);
        expect_verdict(base, v.iptr, value(m - delta(m)), false);
        ++bounds;
      }
      if (s.contains("exclusiveMinimum")) {
        const double m = s["exclusiveMinimum"].get<double>();
        expect_verdict(base, v.iptr, value(m), false);
        expect_verdict(base, v.iptr, value(m + delta(m)), true);
        ++bounds;
      }
      if (s.contains("maximum")) {
        const double m = s["maximum"].get<double>();
        expect_verdict(base, v.iptr, value(m), true);
        expect_verdict(base, v.iptr, value(m + delta(m)), false);
        ++bounds;
      }
      if (integer) {
        ++integers;
        expect_verdict(base, v.iptr, v.value.get<double>() + 0.5, false);
      } else {
        // A number (not only a whole one) inside the range loads.
        const json lo = s.contains("minimum") ? s["minimum"] : s.value("exclusiveMinimum", json());
        const json hi = s.value("maximum", json());
        const double width = lo.is_null() || hi.is_null() ? 0.0 : hi.get<double>() - lo.get<double>();
        const double x = lo.is_null()  ? 0.375
                         : hi.is_null() ? lo.get<double>() + 0.00375
                         : width < 2    ? lo.get<double>() + 0.375 * width
                                        : std::floor(lo.get<double>() + 0.37 * width) + 0.375;
        if (!v.iptr.starts_with("/domain/m")) expect_verdict(base, v.iptr, x, true);
      }
      // A number where there is no bound at all: any finite number loads.
      if (!s.contains("minimum") && !s.contains("exclusiveMinimum") && !s.contains("maximum") && !integer &&
          v.value.is_number() && !v.iptr.starts_with("/domain/")) {
        expect_verdict(base, v.iptr, -1.0e6, true);
      }
    });
    EXPECT_TRUE(errors.empty()) << json(errors).dump(1);
  }
  EXPECT_GE(bounds, 60);
  EXPECT_GE(integers, 8);
}

// A value of the wrong JSON type is rejected by both, naming the key.
TEST(Schema, TypesAreTheLoadersTypes) {
  int checked = 0;
  for (bool fixed : {false, true}) {
    const json base = base_scene(fixed);
    std::set<std::string> done;
    const auto errors = walk_all(base, [&](const Visit& v) {
      if (v.iptr.empty() || !done.insert(v.iptr).second) return;
      const json& s = schema().at(schema().deref(v.sptr));
      json wrong;
      if (v.value.is_string()) wrong = 3;
      else if (v.value.is_boolean()) wrong = 1;
      else if (v.value.is_number() || v.value.is_null()) wrong = "1";
      else wrong = true;  // arrays and objects
      expect_verdict(base, v.iptr, wrong, false);
      if (v.value.is_array() && s.contains("minItems") && !v.value.empty()) {
        // One entry fewer or more: refused by both where that leaves the
        // schema's count (a vector, a shell's one child), taken by both where
        // it does not (a union's children).
        const std::size_t lo = s["minItems"].get<std::size_t>();
        const std::size_t hi = s.value("maxItems", std::numeric_limits<std::size_t>::max());
        json shorter = v.value;
        shorter.erase(shorter.size() - 1);
        expect_verdict(base, v.iptr, shorter, shorter.size() >= lo);
        json longer = v.value;
        longer.push_back(v.value.back());
        // Keyframe times must increase: the copy comes a second later.
        if (longer.back().is_object() && longer.back().contains("time")) {
          longer.back()["time"] = longer.back()["time"].get<double>() + 1;
        }
        expect_verdict(base, v.iptr, longer, longer.size() <= hi);
      }
      ++checked;
    });
    EXPECT_TRUE(errors.empty()) << json(errors).dump(1);
  }
  EXPECT_GE(checked, 150);
}

// What the schema cannot say, the loader checks; the schema's descriptions
// say so. These pin the loader's side.
TEST(Schema, CrossSectionChecksHold) {
  const json base = base_scene(false);
  auto rejects = [&](json m, const std::string& where) {
    const Verdict v = load(m);
    EXPECT_FALSE(v.loads) << where;
    EXPECT_EQ(v.where, "<string>: " + where) << v.message;
  };
  {
    json m = base;
    m["domain"]["max"][1] = 0;  // not above min
    rejects(m, "/domain/max");
  }
  {
    json m = base;
    m["solver"]["particle_spacing"] = 1.01;  // more than half the smallest side (2 m)
    rejects(m, "/solver/particle_spacing");
  }
  {
    json m = base;
    m["solver"]["time_step"] = {{"fixed", 0.05}};  // longer than 1/24 s
    rejects(m, "/solver/time_step/fixed");
  }
  {
    json m = base;
    m["solver"]["time_step"] = {{"fixed", 0.002}, {"cfl", 0.3}};
    EXPECT_FALSE(schema().valid(m, ""));
    rejects(m, "/solver/time_step/cfl");
  }
  {
    json m = base;
    m["emitters"][0]["start"] = 3.0;  // after stop (2 s)
    m["emitters"][0]["stop"] = 2.0;
    rejects(m, "/emitters/0/stop");
  }
  {
    json m = base;
    m["emitters"][0]["composition"] = "fire";
    rejects(m, "/emitters/0/composition");
  }
  {
    json m = base;
    m["compositions"]["fog"]["species"]["CO2"] = 0.5;  // the fractions now add up to 1.2
    EXPECT_TRUE(schema().valid(m, ""));
    rejects(m, "/compositions/fog/species");
  }
  {
    json m = base;
    m["compositions"]["custom"]["species"] = {{"air", 1.0}};  // beside its molar_mass
    rejects(m, "/compositions/custom/molar_mass");
  }
  {
    json m = base;
    m["colliders"][0]["shape"]["normal"] = {0, 0, 0};
    rejects(m, "/colliders/0/shape/normal");
  }
  {
    json m = base;
    m["name"] = "";
    EXPECT_FALSE(schema().valid(m, ""));
    rejects(m, "/name");
  }
}

}  // namespace
}  // namespace wisp
