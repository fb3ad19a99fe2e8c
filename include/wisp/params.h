#pragma once
// Scene parameters described once. Each key of a scene section is one Param:
// its name, the struct member it sets, its unit, valid range and a line of
// documentation. The loader, the resolved-scene writer, the viewer's panel,
// schema/scene.schema.json and the key tables of docs/scene-format.md all walk
// these tables, so a new parameter is a member (with its default) in scene.h
// and one line in its section's table (src/scene/params_*.cpp).
//
// Defaults are not repeated here: a table reads them from a default-made
// owner struct through the member's accessor.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "wisp/vec3.h"

namespace wisp {
enum class ShapeType;  // wisp/scene.h
}

namespace wisp::params {

// How a member is stored; choice is an enum whose underlying type is int,
// section a nested object with a table of its own.
enum class Type : uint8_t { f32, f64, i32, u32, u64, boolean, string, vec3, choice, section };

// What the loader accepts for a number (for a vec3: for each component).
struct Bounds {
  double lo = -1e300, hi = 1e300;
  bool lo_open = false, hi_open = false;
  bool has_lo() const { return lo > -1e299; }
  bool has_hi() const { return hi < 1e299; }
};
constexpr Bounds any() { return {}; }
constexpr Bounds at_least(double v) { return {v, 1e300, false, false}; }
constexpr Bounds above(double v) { return {v, 1e300, true, false}; }
constexpr Bounds between(double a, double b) { return {a, b, false, false}; }

enum Flag : uint16_t {
  kRequired = 1,        // the scene must give it
  kDerived = 2,         // its default comes from elsewhere (default_text says where); no constant default
  kCustom = 4,          // the loader and writer handle it in code beside the walk (structure, cross-checks)
  kOnReset = 8,         // the viewer applies an edit on reset only
  kInline = 16,         // section: its keys sit in the parent object, not under `key`
  kNoPanel = 32,        // the viewer does not offer it
};

struct Table;

struct Param {
  std::string_view key;
  Type type = Type::f32;
  std::string_view unit;                   // "" none, "1" dimensionless
  std::string_view doc;                    // one line (markdown: `code`)
  Bounds valid;
  std::span<const std::string_view> names; // choice: by enum value; string: the allowed values (empty: any)
  std::vector<std::string> (*dynamic_names)() = nullptr;  // string: allowed values known at run time
  float ui_lo = 0, ui_hi = 0;              // the viewer's drag range (soft); lo == hi: from `valid`
  bool ui_log = false;
  uint16_t flags = 0;
  std::string_view default_text;           // a default that is not a constant, for docs and schema
  std::string_view range_text;             // what the loader checks beyond `valid`, for docs
  std::string_view type_text;              // docs' type column where the member's type does not say it
  std::string_view schema;                 // custom: the schema fragment (JSON; {"$key": k} names a row)
  const Table* sub = nullptr;              // section: its keys
  void* (*field)(void* owner) = nullptr;   // the member (section: the nested owner); null: custom, no member

  bool has(Flag f) const { return (flags & f) != 0; }

  // Builders, so that a table row reads as one line.
  constexpr Param range(const Bounds& b) const { Param p = *this; p.valid = b; return p; }
  constexpr Param slider(float lo, float hi, bool log = false) const {
    Param p = *this; p.ui_lo = lo; p.ui_hi = hi; p.ui_log = log; return p;
  }
  constexpr Param with(uint16_t f) const { Param p = *this; p.flags = static_cast<uint16_t>(p.flags | f); return p; }
  constexpr Param choices(std::span<const std::string_view> n) const { Param p = *this; p.names = n; return p; }
  constexpr Param choices(std::vector<std::string> (*f)()) const { Param p = *this; p.dynamic_names = f; return p; }
  constexpr Param derived(std::string_view text) const {
    Param p = *this; p.default_text = text; p.flags = static_cast<uint16_t>(p.flags | kDerived); return p;
  }
  constexpr Param default_note(std::string_view text) const { Param p = *this; p.default_text = text; return p; }
  constexpr Param note(std::string_view text) const { Param p = *this; p.range_text = text; return p; }
  constexpr Param typed(std::string_view text) const { Param p = *this; p.type_text = text; return p; }
  constexpr Param fragment(std::string_view json) const { Param p = *this; p.schema = json; return p; }
};

// One scene section (or nested object): its keys in the order the loader
// reads them and scene.resolved.json writes them.
struct Table {
  std::string_view name;                   // "solver.turbulence"
  std::string_view doc;
  std::span<const Param> params;
  const void* (*defaults)();               // a default owner
};

// The tables, outermost first.
const Table& domain_table();
const Table& ambient_table();
const Table& solver_table();
const Table& turbulence_table();
const Table& dfsph_table();
const Table& time_step_table();
const Table& composition_table();
const Table& aerosol_table();
const Table& emitter_table();
const Table& collider_table();
const Table& material_table();
const Table& motion_table();
const Table& output_table();
const Table& render_table();
const Table& camera_table();
const Table& light_table();
const Table& sky_table();
const Table& export_table();
// One table per shape type (its keys after "type"), emitters' and colliders'.
struct ShapeKind {
  std::string_view name;                   // its "type" in scene files
  ShapeType type;
  const Table* keys;
};
// In the order the loader's messages list them.
std::span<const ShapeKind> emitter_shapes();
std::span<const ShapeKind> collider_shapes();
// The kind of `type` (or named `name`) in `kinds`, or null.
const ShapeKind* find_shape(std::span<const ShapeKind> kinds, ShapeType type);
const ShapeKind* find_shape(std::span<const ShapeKind> kinds, std::string_view name);

std::span<const Table* const> all_tables();

// The table named `name` ("solver.turbulence"), or null.
const Table* find_table(std::string_view name);
// The row of `key` in `t`, or null.
const Param* find(const Table& t, std::string_view key);

// The member `p` describes inside `owner` (an object of t's owner type).
template <class T>
T& member(const Param& p, void* owner) {
  return *static_cast<T*>(p.field(owner));
}
// A choice's value as its index into names (enum members have int as their
// underlying type; read by copying, not through a cast pointer).
int choice_index(const Param& p, const void* owner);
void set_choice_index(const Param& p, void* owner, int index);

// --- Making rows (the tables use these) -------------------------------------

namespace detail {
template <class M> struct MemberOf;
template <class C, class V> struct MemberOf<V C::*> {
  using owner = C;
  using value = V;
};
template <auto M> void* field_of(void* o) {
  return &(static_cast<typename MemberOf<decltype(M)>::owner*>(o)->*M);
}
template <class V> constexpr Type type_of() {
  if constexpr (std::is_same_v<V, float>) return Type::f32;
  else if constexpr (std::is_same_v<V, double>) return Type::f64;
  else if constexpr (std::is_same_v<V, int>) return Type::i32;
  else if constexpr (std::is_same_v<V, uint32_t>) return Type::u32;
  else if constexpr (std::is_same_v<V, uint64_t>) return Type::u64;
  else if constexpr (std::is_same_v<V, bool>) return Type::boolean;
  else if constexpr (std::is_same_v<V, std::string>) return Type::string;
  else if constexpr (std::is_same_v<V, Vec3>) return Type::vec3;
  else if constexpr (std::is_enum_v<V>) {
    static_assert(std::is_same_v<std::underlying_type_t<V>, int>, "a choice is an enum of int");
    return Type::choice;
  } else {
    return Type::section;
  }
}
inline void* same_owner(void* o) { return o; }
template <class S> const void* defaults_of() {
  static const S s{};
  return &s;
}
}  // namespace detail

// A key stored in member M.
template <auto M>
constexpr Param param(std::string_view key, std::string_view unit, std::string_view doc) {
  Param p;
  p.key = key;
  p.type = detail::type_of<typename detail::MemberOf<decltype(M)>::value>();
  p.unit = unit;
  p.doc = doc;
  p.field = &detail::field_of<M>;
  return p;
}
// A nested object stored in member M (M null: in the same owner), its keys in `sub`.
template <auto M>
constexpr Param section(std::string_view key, const Table& sub, std::string_view doc) {
  Param p;
  p.key = key;
  p.type = Type::section;
  p.doc = doc;
  p.sub = &sub;
  if constexpr (std::is_same_v<decltype(M), std::nullptr_t>) p.field = &detail::same_owner;
  else p.field = &detail::field_of<M>;
  return p;
}
// A key whose reading and writing is code beside the walk (p.field null).
constexpr Param custom(std::string_view key, std::string_view type_text, std::string_view unit, std::string_view doc) {
  Param p;
  p.key = key;
  p.type = Type::section;
  p.type_text = type_text;
  p.unit = unit;
  p.doc = doc;
  p.flags = kCustom;
  return p;
}

// --- Rows by member (the loader's hooks and the viewer name rows so) ---------

// Whether `p` is the row of member M (hooks name rows by member, not by key).
// It compares the addresses of field_of<M>'s instantiations, which the
// dynamic linker makes one across libwisp and the programs and libraries
// that include this header (default symbol visibility, as wisp builds).
template <auto M>
bool is(const Param& p) {
  return p.field == &detail::field_of<M>;
}

// The row of member M in `t`.
template <auto M>
const Param& row(const Table& t) {
  for (const Param& p : t.params) {
    if (is<M>(p)) return p;
  }
  throw std::logic_error("no row for the member");
}

}  // namespace wisp::params
