#include "wisp/param_docs.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "scene/param_walk.h"
#include "wisp/scene_load.h"

namespace wisp {

// The parts of the schema that are structure rather than keys (shapes,
// rotations, the top level): schema_structure.cpp.
extern const char* const kSchemaStructure;

namespace {

using params::Param;
using params::Table;
using params::Type;

// Markdown to plain text: `code` and [text](#anchor) lose their marks.
std::string plain(std::string_view md) {
  std::string out;
  for (std::size_t i = 0; i < md.size(); ++i) {
    if (md[i] == '`') continue;
    if (md[i] == '[') {
      const auto close = md.find("](", i);
      const auto end = close == std::string_view::npos ? close : md.find(')', close);
      if (end != std::string_view::npos) {
        out += md.substr(i + 1, close - i - 1);
        i = end;
        continue;
      }
    }
    out += md[i];
  }
  return out;
}

std::string description(const Param& p) {
  std::string d = plain(p.doc);
  while (!d.empty() && d.back() == '.') d.pop_back();
  const bool number = p.type != Type::section && p.type != Type::string && p.type != Type::choice &&
                      p.type != Type::boolean;
  if (number && !p.range_text.empty()) d += "; " + plain(p.range_text);
  if (p.has(params::kDerived) && p.default_text != "none") d += ". Default: " + plain(p.default_text);
  if (!p.unit.empty() && p.unit != "1") d = std::string(p.unit) + ", " + d;
  else if (!d.empty() && d[0] >= 'a' && d[0] <= 'z') d[0] = static_cast<char>(d[0] - 'a' + 'A');
  if (p.has(params::kRequired)) d = "Required: " + d;
  return d + ".";
}

bool is_integer(Type t) { return t == Type::i32 || t == Type::u32 || t == Type::u64; }

// A bound as JSON: whole numbers as integers.
Json bound(double v) {
  if (v == std::floor(v) && std::abs(v) < 9.1e15) return static_cast<int64_t>(v);
  return v;
}

void add_bounds(Json& s, const params::Bounds& b) {
  if (b.has_lo()) s[b.lo_open ? "exclusiveMinimum" : "minimum"] = bound(b.lo);
  if (b.has_hi()) s[b.hi_open ? "exclusiveMaximum" : "maximum"] = bound(b.hi);
}

Json object_schema(const Table& t);

Json entry(const Param& p);
void add_properties(Json& props, Json& required, const Table& t);
Json shape_schema(const Json& f);

const Param& row_named(std::string_view path) {
  const auto dot = path.rfind('.');
  const Table* t = dot == std::string_view::npos ? nullptr : params::find_table(path.substr(0, dot));
  const Param* p = t ? params::find(*t, path.substr(dot + 1)) : nullptr;
  if (!p) throw std::runtime_error(fmt::format("the schema names no row \"{}\"", path));
  return *p;
}

// Fills in a fragment: {"$key": "table.key"} is that row's entry,
// {"$table": name} that table's object, {"$shape": name} a shape type's
// object (shape_schema), "$names" the row's allowed values,
// "$resolved:/pointer" what the loader makes of a minimal scene there.
void substitute(Json& f, const Param* owner) {
  if (f.is_object()) {
    if (f.contains("$key")) {
      Json e = entry(row_named(f["$key"].get<std::string>()));
      for (auto it = f.begin(); it != f.end(); ++it) {
        if (it.key() != "$key") e[it.key()] = it.value();
      }
      f = e;
      return;
    }
    if (f.contains("$shape")) {
      f = shape_schema(f);
      return;
    }
    if (f.contains("$table")) {
      const Table* t = params::find_table(f["$table"].get<std::string>());
      if (!t) throw std::runtime_error("the schema names no table " + f["$table"].dump());
      f = object_schema(*t);
      return;
    }
    for (auto& [k, v] : f.items()) substitute(v, owner);
  } else if (f.is_array()) {
    for (auto& v : f) substitute(v, owner);
  } else if (f.is_string() && owner && f.get<std::string>() == "$names") {
    f = allowed_names(*owner);
  } else if (f.is_string() && f.get<std::string>().starts_with("$resolved:")) {
    const auto scene = parse_scene(R"({"solver": {"particle_spacing": 0.02}})");
    if (!scene) throw std::runtime_error(scene.error().text());
    f = Json::parse(scene_to_json(*scene)).at(Json::json_pointer(f.get<std::string>().substr(10)));
  }
}

// {"$shape": "collider_shape.cylinder", "$patch": {...}}: one shape type's
// object, its "type" the table name's last part, then its table's keys; the
// patch (a JSON merge patch) adds what the rows do not say.
Json shape_schema(const Json& f) {
  const std::string name = f["$shape"].get<std::string>();
  const Table* t = params::find_table(name);
  if (!t) throw std::runtime_error("the schema names no shape table " + name);
  Json props = {{"type", {{"const", name.substr(name.rfind('.') + 1)}}}};
  Json required = Json::array({"type"});
  add_properties(props, required, *t);
  Json s = {{"type", "object"}, {"description", t->doc}, {"properties", props}, {"required", required},
            {"additionalProperties", false}};
  if (f.contains("$patch")) s.merge_patch(f["$patch"]);
  return s;
}

Json default_value(const Param& p, const Table& t) {
  return value_json(p, t.defaults());
}

Json entry_in(const Param& p, const Table* t) {
  Json s = Json::object();
  if (!p.schema.empty()) {
    s = Json::parse(p.schema);
    substitute(s, &p);
    if (!s.contains("description")) s["description"] = description(p);
    return s;
  }
  const bool constant_default = t && !p.has(params::kDerived) && !p.has(params::kRequired);
  switch (p.type) {
    case Type::f32:
    case Type::f64:
    case Type::i32:
    case Type::u32:
    case Type::u64:
      s["type"] = is_integer(p.type) ? "integer" : "number";
      add_bounds(s, p.valid);
      break;
    case Type::boolean: s["type"] = "boolean"; break;
    case Type::string:
    case Type::choice: {
      const auto names = allowed_names(p);
      if (names.empty()) s["type"] = "string";
      else s["enum"] = names;
      break;
    }
    case Type::vec3:
      if (p.valid.has_lo() || p.valid.has_hi()) {
        s["type"] = "array";
        Json items = {{"type", "number"}};
        add_bounds(items, p.valid);
        s["items"] = items;
        s["minItems"] = 3;
        s["maxItems"] = 3;
      } else {
        s["$ref"] = "#/$defs/vec3";
      }
      break;
    case Type::section:
      if (!p.sub) {  // a custom key without a member: a string (of allowed names), an array, an object
        const auto names = allowed_names(p);
        if (names.empty()) s["type"] = p.type_text;
        else s["enum"] = names;
        break;
      }
      s = object_schema(*p.sub);
      s["description"] = p.sub->doc;
      return s;
  }
  if (constant_default && p.field) s["default"] = default_value(p, *t);
  s["description"] = description(p);
  return s;
}

const Table* owner_table(const Param& p) {
  for (const Table* t : params::all_tables()) {
    for (const Param& q : t->params) {
      if (&q == &p) return t;
    }
  }
  return nullptr;
}

Json entry(const Param& p) { return entry_in(p, owner_table(p)); }

void add_properties(Json& props, Json& required, const Table& t) {
  for (const Param& p : t.params) {
    if (p.type == Type::section && p.has(params::kInline)) {
      add_properties(props, required, *p.sub);
      continue;
    }
    props[std::string(p.key)] = entry_in(p, &t);
    if (p.has(params::kRequired)) required.push_back(p.key);
  }
}

Json object_schema(const Table& t) {
  Json s = {{"type", "object"}, {"description", t.doc}};
  Json props = Json::object(), required = Json::array();
  add_properties(props, required, t);
  s["properties"] = props;
  if (!required.empty()) s["required"] = required;
  s["additionalProperties"] = false;
  return s;
}

// ---------------------------------------------------------------------------
// Markdown tables.

std::string number_text(double v, bool integer) {
  if (integer || (v == std::floor(v) && std::abs(v) < 1e6)) return fmt::format("{}", static_cast<int64_t>(v));
  std::string s = fmt::format("{}", v);
  for (const char* e : {"e+0", "e+", "e-0"}) {
    if (const auto at = s.find(e); at != std::string::npos) {
      s.replace(at, std::string_view(e).size(), std::string_view(e) == "e-0" ? "e-" : "e");
      break;
    }
  }
  return s;
}

std::string bounds_text(const params::Bounds& b, bool integer) {
  const auto n = [&](double v) { return number_text(v, integer); };
  if (b.has_lo() && b.has_hi()) {
    if (!b.lo_open && !b.hi_open) return n(b.lo) + " to " + n(b.hi);
    return fmt::format("{} {} and {} {}", b.lo_open ? ">" : ">=", n(b.lo), b.hi_open ? "<" : "<=", n(b.hi));
  }
  if (b.has_lo()) return fmt::format("{} {}", b.lo_open ? ">" : ">=", n(b.lo));
  if (b.has_hi()) return fmt::format("{} {}", b.hi_open ? "<" : "<=", n(b.hi));
  return "";
}

// JSON as the docs write it: `[0, -9.81, 0]`, `{"air": 1}`.
std::string md_json(const Json& j) {
  if (j.is_array()) {
    std::string s = "[";
    for (std::size_t k = 0; k < j.size(); ++k) s += (k ? ", " : "") + md_json(j[k]);
    return s + "]";
  }
  if (j.is_object()) {
    std::string s = "{";
    for (auto it = j.begin(); it != j.end(); ++it) s += (s.size() > 1 ? ", " : "") + Json(it.key()).dump() + ": " + md_json(*it);
    return s + "}";
  }
  if (j.is_number_float()) return number_text(j.get<double>(), false);
  return j.dump();
}

std::string type_text(const Param& p) {
  if (!p.type_text.empty()) return std::string(p.type_text);
  switch (p.type) {
    case Type::f32:
    case Type::f64: return "number";
    case Type::i32:
    case Type::u32:
    case Type::u64: return "integer";
    case Type::boolean: return "boolean";
    case Type::string:
    case Type::choice: return "string";
    case Type::vec3: return "vec3";
    case Type::section: return "object";
  }
  return "";
}

std::string range_text(const Param& p) {
  std::string r;
  if (p.type == Type::choice || (p.type == Type::string && p.range_text.empty())) {
    for (const auto& n : allowed_names(p)) r += (r.empty() ? "`\"" : ", `\"") + std::string(n) + "\"`";
  } else if (p.type != Type::boolean && p.type != Type::string && p.type != Type::section) {
    r = bounds_text(p.valid, is_integer(p.type));
    if (p.type == Type::vec3 && !r.empty()) r = "each " + r;
    if (r.empty() && p.range_text.empty() && p.field) r = "any";
  }
  if (!p.range_text.empty()) r += (r.empty() ? "" : ", ") + std::string(p.range_text);
  return r;
}

void table_rows(std::string& out, const Table& t) {
  for (const Param& p : t.params) {
    if (p.type == Type::section && p.has(params::kInline)) {
      table_rows(out, *p.sub);
      continue;
    }
    std::string dflt;
    if (p.has(params::kRequired)) dflt = "**required**";
    else if (!p.default_text.empty()) dflt = std::string(p.default_text);
    else if (p.field) dflt = "`" + md_json(default_value(p, t)) + "`";
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", p.key, type_text(p), dflt, range_text(p), p.unit, p.doc);
  }
}

std::string key_table(const Table& t) {
  std::string out = "| key | type | default | range | unit | meaning |\n|---|---|---|---|---|---|\n";
  table_rows(out, t);
  return out;
}

}  // namespace

std::string scene_schema_text() {
  Json s = Json::parse(kSchemaStructure);
  substitute(s, nullptr);
  return s.dump(2) + "\n";
}

std::string with_key_tables(std::string_view doc) {
  std::string out;
  std::size_t at = 0;
  const std::string_view open = "<!-- keys: ";
  while (true) {
    const auto b = doc.find(open, at);
    if (b == std::string_view::npos) break;
    const auto name_end = doc.find(" begin -->", b);
    if (name_end == std::string_view::npos) throw std::runtime_error("a keys marker without \"begin -->\"");
    const std::string name(doc.substr(b + open.size(), name_end - b - open.size()));
    const Table* t = params::find_table(name);
    if (!t) throw std::runtime_error("a keys marker names no table: " + name);
    const std::string end_marker = fmt::format("<!-- keys: {} end -->", name);
    const auto e = doc.find(end_marker, name_end);
    if (e == std::string_view::npos) throw std::runtime_error("no end marker for the table " + name);
    const auto body = doc.find('\n', name_end) + 1;
    out += doc.substr(at, body - at);
    out += key_table(*t);
    out += end_marker;
    at = e + end_marker.size();
  }
  out += doc.substr(at);
  return out;
}

}  // namespace wisp
