#include "wisp/particles.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

namespace wisp {
namespace {

// Every attribute wisp registers and its unit (docs/scene-format.md lists the
// exported ones); a name ending in '_' stands for a family of that prefix.
struct UnitOf {
  std::string_view name, unit;
};
constexpr UnitOf kUnits[] = {
    {"x", "m"}, {"y", "m"}, {"z", "m"}, {"vx", "m/s"}, {"vy", "m/s"}, {"vz", "m/s"},
    {"density", "kg/m^3"}, {"pressure", "Pa"}, {"temperature", "K"}, {"age", "s"}, {"composition", ""},
    {"id", ""}, {"lifetime", "s"}, {"mass", "kg"}, {"molar_mass", "kg/mol"}, {"loading", "kg/kg"},
    {"visibility", "1"}, {"settling_speed", "m/s"}, {"passage", ""}, {"carry_x", "m"}, {"carry_y", "m"},
    {"carry_z", "m"}, {"kappa_divergence", "Pa s m^6"}, {"kappa_density", "Pa s^2 m^6"}, {"Y_", "1"},
    {"aerosol_", "1"},
};

}  // namespace

std::string_view attr_unit(std::string_view name) {
  for (const UnitOf& u : kUnits) {
    const bool family = u.name.back() == '_';
    if (family ? name.size() > u.name.size() && name.starts_with(u.name) : name == u.name) return u.unit;
  }
  return {};
}

Particles::Particles() {
  core_.x = add("x", AttrType::f32, true);
  core_.y = add("y", AttrType::f32, true);
  core_.z = add("z", AttrType::f32, true);
  core_.vx = add("vx", AttrType::f32, true);
  core_.vy = add("vy", AttrType::f32, true);
  core_.vz = add("vz", AttrType::f32, true);
  core_.density = add("density", AttrType::f32, true);
  core_.pressure = add("pressure", AttrType::f32, true);
  core_.temperature = add("temperature", AttrType::f32, true);
  core_.age = add("age", AttrType::f32, true);
  core_.composition = add("composition", AttrType::u8, true);
  core_.id = add("id", AttrType::u32, true);
  core_.lifetime = add("lifetime", AttrType::f32, false);
}

AttrId Particles::add(std::string name, AttrType type, bool exported) {
  std::string unit(attr_unit(name));
  info_.push_back({std::move(name), type, exported, std::move(unit)});
  switch (type) {
    case AttrType::f32: cols_.emplace_back(Col<float>(size_)); break;
    case AttrType::u32: cols_.emplace_back(Col<uint32_t>(size_)); break;
    case AttrType::u8: cols_.emplace_back(Col<uint8_t>(size_)); break;
  }
  return static_cast<AttrId>(info_.size() - 1);
}

AttrId Particles::find(std::string_view name) const {
  for (std::size_t a = 0; a < info_.size(); ++a) {
    if (info_[a].name == name) return static_cast<AttrId>(a);
  }
  return static_cast<AttrId>(info_.size());
}

void Particles::resize(std::size_t n) {
  for (auto& c : cols_) std::visit([n](auto& v) { v.resize(n); }, c);
  size_ = n;
}

void Particles::reserve(std::size_t n) {
  for (auto& c : cols_) std::visit([n](auto& v) { v.reserve(n); }, c);
}

void Particles::permute(std::span<const uint32_t> order, std::vector<std::byte>& scratch) {
  const std::size_t n = size_;
  if (n == 0) return;  // empty arrays may have no storage, and memcpy must not see null
  // One byte buffer serves every attribute type; memcpy keeps it free of aliasing.
  scratch.resize(n * 4);
  for (auto& c : cols_) {
    std::visit(
        [&](auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          const T* src = v.data();
          std::byte* tmp = scratch.data();
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) std::memcpy(tmp + i * sizeof(T), src + order[i], sizeof(T));
          T* dst = v.data();
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) std::memcpy(dst + i, tmp + i * sizeof(T), sizeof(T));
        },
        c);
  }
}

void Particles::compact(std::span<const uint8_t> keep) {
  // The kept run at the start stays where it is.
  std::size_t first = 0;
  while (first < size_ && keep[first]) ++first;
  std::size_t kept = first;
  for (auto& c : cols_) {
    std::visit(
        [&](auto& v) {
          std::size_t o = first;
          for (std::size_t i = first; i < size_; ++i) {
            if (keep[i]) v[o++] = v[i];
          }
          kept = o;
        },
        c);
  }
  resize(kept);
}

void Particles::keep_range(std::size_t lo, std::size_t hi) {
  if (lo > 0) {
    for (auto& c : cols_) {
      std::visit([lo, hi](auto& v) { std::move(v.begin() + static_cast<std::ptrdiff_t>(lo), v.begin() + static_cast<std::ptrdiff_t>(hi), v.begin()); }, c);
    }
  }
  resize(hi - lo);
}

void Particles::append_copies(std::span<const uint32_t> rows) {
  const std::size_t first = size_;
  resize(size_ + rows.size());
  for (auto& c : cols_) {
    std::visit(
        [&](auto& v) {
          for (std::size_t k = 0; k < rows.size(); ++k) v[first + k] = v[rows[k]];
        },
        c);
  }
}

void Particles::pack_rows(std::span<const uint32_t> rows, std::vector<std::byte>& out) const {
  std::size_t at = out.size();
  out.resize(at + rows.size() * row_bytes());
  for (const auto& c : cols_) {
    std::visit(
        [&](const auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          // Runs of consecutive rows (a cell's particles, a row of cells) in one copy.
          for (std::size_t k = 0; k < rows.size();) {
            std::size_t e = k + 1;
            while (e < rows.size() && rows[e] == rows[e - 1] + 1) ++e;
            std::memcpy(out.data() + at, &v[rows[k]], (e - k) * sizeof(T));
            at += (e - k) * sizeof(T);
            k = e;
          }
        },
        c);
  }
}

void Particles::append_packed(const std::byte* data, std::size_t count) {
  const std::size_t first = size_;
  resize(size_ + count);
  for (auto& c : cols_) {
    std::visit(
        [&](auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          if (count > 0) std::memcpy(&v[first], data, count * sizeof(T));
          data += count * sizeof(T);
        },
        c);
  }
}

std::size_t Particles::row_bytes() const {
  std::size_t n = 0;
  for (const AttrInfo& a : info_) n += a.bytes();
  return n;
}

std::size_t Particles::exported_bytes() const {
  std::size_t n = 0;
  for (const AttrInfo& a : info_) {
    if (a.exported) n += a.bytes();
  }
  return n;
}

std::size_t Particles::memory_bytes() const {
  std::size_t bytes = 0;
  for (const auto& c : cols_) {
    std::visit([&](const auto& v) { bytes += v.capacity() * sizeof(v[0]); }, c);
  }
  return bytes;
}

}  // namespace wisp
