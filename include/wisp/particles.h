#pragma once
// Particle state as a structure of arrays with a registry of named attributes.
// Every writer (PLY, VDB/VTK, checkpoints) and the viewer walks the registry,
// so an attribute added by a later feature is exported, reordered, compacted,
// resized and offered for colouring without touching them. The registry
// knows each attribute's size in bytes and its unit.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace wisp {

enum class AttrType : uint8_t { f32, u32, u8 };

// Bytes of one value of the type: in memory, in frame files and in checkpoints.
constexpr std::size_t attr_bytes(AttrType t) { return t == AttrType::u8 ? 1 : 4; }

// The unit of an attribute wisp registers under `name` ("m", "kg/m^3";
// "1" for fractions; empty for indices, ids and names wisp does not know).
// Names of a family match by prefix: Y_<species>, aerosol_<composition>.
std::string_view attr_unit(std::string_view name);

struct AttrInfo {
  std::string name;
  AttrType type;
  bool exported;     // written to frame files
  std::string unit;  // attr_unit(name)
  std::size_t bytes() const { return attr_bytes(type); }
};

using AttrId = uint32_t;

class Particles {
 public:
  // The attributes every particle has, registered in this order so that frame
  // files start with them: x y z vx vy vz density pressure temperature age
  // composition id.
  struct Core {
    AttrId x, y, z, vx, vy, vz, density, pressure, temperature, age, composition, id, lifetime;
  };

  Particles();

  // Registers an attribute (its unit from attr_unit()), zero for every particle.
  AttrId add(std::string name, AttrType type, bool exported);
  const std::vector<AttrInfo>& attributes() const { return info_; }
  const Core& core() const { return core_; }
  // An attribute's id by name, or attributes().size() when absent.
  AttrId find(std::string_view name) const;

  std::size_t size() const { return size_; }
  void resize(std::size_t n);
  void reserve(std::size_t n);

  std::span<float> f32(AttrId a) { return std::get<Col<float>>(cols_[a]); }
  std::span<const float> f32(AttrId a) const { return std::get<Col<float>>(cols_[a]); }
  std::span<uint32_t> u32(AttrId a) { return std::get<Col<uint32_t>>(cols_[a]); }
  std::span<const uint32_t> u32(AttrId a) const { return std::get<Col<uint32_t>>(cols_[a]); }
  std::span<uint8_t> u8(AttrId a) { return std::get<Col<uint8_t>>(cols_[a]); }
  std::span<const uint8_t> u8(AttrId a) const { return std::get<Col<uint8_t>>(cols_[a]); }
  // An attribute's values as bytes, whatever its type (checkpoints).
  std::span<const std::byte> column_bytes(AttrId a) const {
    return std::visit([](const auto& v) { return std::as_bytes(std::span(v)); }, cols_[a]);
  }

  // Reorders every attribute: new[i] = old[order[i]]. `scratch` is reused
  // between calls so a reorder allocates nothing once warmed up.
  void permute(std::span<const uint32_t> order, std::vector<std::byte>& scratch);
  // Keeps the particles whose flag is nonzero, in order.
  void compact(std::span<const uint8_t> keep);
  // Keeps particles [lo, hi) alone, moved to the front: one block move per
  // attribute, where compact tests every particle.
  void keep_range(std::size_t lo, std::size_t hi);
  // Appends a copy of each listed particle, in list order.
  void append_copies(std::span<const uint32_t> rows);
  // The listed particles as bytes, appended to `out`, attribute by attribute
  // (rows.size() values of each, in registry order), and such bytes of
  // `count` particles appended as particles: how particles move between the
  // processes of a spread run (src/mpi/), which register the same attributes.
  void pack_rows(std::span<const uint32_t> rows, std::vector<std::byte>& out) const;
  void append_packed(const std::byte* data, std::size_t count);
  // Bytes of one particle's attributes, all of them: a packed row.
  std::size_t row_bytes() const;

  // Bytes of one particle's exported attributes: a row of a frame file.
  std::size_t exported_bytes() const;
  // Bytes held by all attribute arrays (capacity, not size).
  std::size_t memory_bytes() const;

 private:
  template <class T>
  using Col = std::vector<T>;
  using Column = std::variant<Col<float>, Col<uint32_t>, Col<uint8_t>>;

  std::vector<AttrInfo> info_;
  std::vector<Column> cols_;
  std::size_t size_ = 0;
  Core core_{};
};

}  // namespace wisp
