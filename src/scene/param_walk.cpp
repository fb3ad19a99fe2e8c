#include "scene/param_walk.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace wisp {

using params::Param;
using params::Table;
using params::Type;

Range range_of(const params::Bounds& b) { return {b.lo, b.hi, b.lo_open, b.hi_open}; }

std::vector<std::string> allowed_names(const Param& p) {
  if (p.dynamic_names) return p.dynamic_names();
  return {p.names.begin(), p.names.end()};
}

void read_param(ObjectReader& r, const Param& p, void* owner) {
  if (!p.field) return;  // a custom row without a member: its hook reads it
  const Range range = range_of(p.valid);
  void* f = p.field(owner);
  switch (p.type) {
    case Type::f32: *static_cast<float*>(f) = r.real(p.key, *static_cast<float*>(f), range); break;
    case Type::f64: *static_cast<double*>(f) = r.number(p.key, *static_cast<double*>(f), range); break;
    case Type::i32: *static_cast<int*>(f) = static_cast<int>(r.integer(p.key, *static_cast<int*>(f), range)); break;
    case Type::u32:
      *static_cast<uint32_t*>(f) = static_cast<uint32_t>(r.integer(p.key, *static_cast<uint32_t*>(f), range));
      break;
    case Type::u64: {
      auto* v = static_cast<uint64_t*>(f);
      *v = static_cast<uint64_t>(r.integer(p.key, static_cast<int64_t>(*v), range));
      break;
    }
    case Type::boolean: *static_cast<bool*>(f) = r.boolean(p.key, *static_cast<bool*>(f)); break;
    case Type::string: {
      auto* s = static_cast<std::string*>(f);
      *s = r.string(p.key, *s, allowed_names(p));
      break;
    }
    case Type::vec3: *static_cast<Vec3*>(f) = r.vec3(p.key, *static_cast<Vec3*>(f), range); break;
    case Type::choice: {
      const std::vector<std::string> names = allowed_names(p);
      const std::string s = r.string(p.key, names[static_cast<std::size_t>(params::choice_index(p, owner))], names);
      params::set_choice_index(p, owner, static_cast<int>(std::find(names.begin(), names.end(), s) - names.begin()));
      break;
    }
    case Type::section:
      if (p.has(params::kInline)) {
        read_params(r, *p.sub, f);
      } else if (const Json* j = r.child(p.key)) {
        ObjectReader sr(*j, r.child_pointer(p.key));
        read_params(sr, *p.sub, f);
        sr.finish();
      }
      break;
  }
}

void read_params(ObjectReader& r, const Table& t, void* owner, const ReadHook& hook) {
  for (const Param& p : t.params) {
    if (hook && hook(p)) continue;
    read_param(r, p, owner);
  }
}

Json float_json(float v) {
  char buf[32];
  for (int prec = 6; prec <= 9; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, static_cast<double>(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return Json::parse(buf);
}

Json vec3_json(Vec3 v) { return Json::array({float_json(v.x), float_json(v.y), float_json(v.z)}); }

Json value_json(const Param& p, const void* owner) {
  const void* f = p.field(const_cast<void*>(owner));
  switch (p.type) {
    case Type::f32: return float_json(*static_cast<const float*>(f));
    case Type::f64: return *static_cast<const double*>(f);
    case Type::i32: return *static_cast<const int*>(f);
    case Type::u32: return *static_cast<const uint32_t*>(f);
    case Type::u64: return *static_cast<const uint64_t*>(f);
    case Type::boolean: return *static_cast<const bool*>(f);
    case Type::string: return *static_cast<const std::string*>(f);
    case Type::vec3: return vec3_json(*static_cast<const Vec3*>(f));
    case Type::choice: return allowed_names(p)[static_cast<std::size_t>(params::choice_index(p, owner))];
    case Type::section: {
      Json j = Json::object();
      write_params(j, *p.sub, f);
      return j;
    }
  }
  return nullptr;
}

void write_param(Json& j, const Param& p, const void* owner) {
  if (!p.field) return;
  if (p.type == Type::section && p.has(params::kInline)) {
    write_params(j, *p.sub, p.field(const_cast<void*>(owner)));
    return;
  }
  j[std::string(p.key)] = value_json(p, owner);
}

void write_params(Json& j, const Table& t, const void* owner, const WriteHook& hook) {
  for (const Param& p : t.params) {
    if (hook && hook(p, j)) continue;
    write_param(j, p, owner);
  }
}

}  // namespace wisp
