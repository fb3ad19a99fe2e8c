// Binary little-endian PLY: one element "vertex" with every exported particle
// attribute as a property, in registry order (x y z vx vy vz density pressure
// temperature age composition id first). ParaView, Blender and MeshLab read it.
#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "wisp/io.h"

namespace wisp {
namespace {

static_assert(std::endian::native == std::endian::little, "PLY writer assumes a little-endian host");

const char* ply_type(AttrType t) {
  switch (t) {
    case AttrType::f32: return "float";
    case AttrType::u32: return "uint";
    case AttrType::u8: return "uchar";
  }
  return "float";
}

std::size_t type_size(AttrType t) { return t == AttrType::u8 ? 1 : 4; }

}  // namespace

std::string encode_ply(const Particles& P) {
  const auto& attrs = P.attributes();
  std::vector<AttrId> cols;
  std::size_t row = 0;
  std::string header = fmt::format(
      "ply\nformat binary_little_endian 1.0\ncomment written by wisp\nelement vertex {}\n", P.size());
  for (AttrId a = 0; a < attrs.size(); ++a) {
    if (!attrs[a].exported) continue;
    cols.push_back(a);
    row += type_size(attrs[a].type);
    header += fmt::format("property {} {}\n", ply_type(attrs[a].type), attrs[a].name);
  }
  header += "end_header\n";

  std::string out = header;
  out.resize(header.size() + row * P.size());
  char* dst = out.data() + header.size();
  for (std::size_t i = 0; i < P.size(); ++i) {
    for (AttrId a : cols) {
      switch (attrs[a].type) {
        case AttrType::f32: std::memcpy(dst, &P.f32(a)[i], 4); dst += 4; break;
        case AttrType::u32: std::memcpy(dst, &P.u32(a)[i], 4); dst += 4; break;
        case AttrType::u8: *dst++ = static_cast<char>(P.u8(a)[i]); break;
      }
    }
  }
  return out;
}

Status write_ply(const std::string& path, const Particles& particles) {
  return write_file_atomic(path, encode_ply(particles));
}

std::string encode_deposits_ply(const std::vector<std::vector<DepositPoint>>& per_collider) {
  std::size_t n = 0;
  for (const auto& c : per_collider) n += c.size();
  std::string out = fmt::format(
      "ply\nformat binary_little_endian 1.0\ncomment written by wisp: aerosol deposited on colliders, kg\n"
      "element vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty float mass\n"
      "property uchar collider\nend_header\n", n);
  for (std::size_t c = 0; c < per_collider.size(); ++c) {
    for (const DepositPoint& d : per_collider[c]) {
      const float row[4] = {d.position.x, d.position.y, d.position.z, static_cast<float>(d.mass)};
      out.append(reinterpret_cast<const char*>(row), sizeof row);
      out.push_back(static_cast<char>(c));
    }
  }
  return out;
}

double PlyTable::at(std::size_t row, std::string_view name) const {
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c] == name) return values[row * names.size() + c];
  }
  return 0.0;
}

Expected<PlyTable> read_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{Error::Kind::io, path, "cannot open"};
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string data = ss.str();
  const std::size_t end = data.find("end_header\n");
  if (data.rfind("ply\n", 0) != 0 || end == std::string::npos) {
    return Error{Error::Kind::invalid_input, path, "not a PLY file"};
  }
  PlyTable t;
  std::istringstream header(data.substr(0, end));
  std::string line;
  while (std::getline(header, line)) {
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "element") {
      std::string name;
      ls >> name >> t.rows;
    } else if (word == "property") {
      std::string type, name;
      ls >> type >> name;
      t.types.push_back(type);
      t.names.push_back(name);
    } else if (word == "format" && line.find("binary_little_endian") == std::string::npos) {
      return Error{Error::Kind::invalid_input, path, "only binary_little_endian PLY is read"};
    }
  }
  std::size_t row_bytes = 0;
  for (const auto& ty : t.types) row_bytes += ty == "uchar" ? 1 : 4;
  const char* p = data.data() + end + 11;
  if (data.size() - (end + 11) != row_bytes * t.rows) {
    return Error{Error::Kind::invalid_input, path, "PLY body size does not match its header"};
  }
  t.values.reserve(t.rows * t.names.size());
  for (std::size_t r = 0; r < t.rows; ++r) {
    for (const auto& ty : t.types) {
      if (ty == "float") { float f; std::memcpy(&f, p, 4); p += 4; t.values.push_back(f); }
      else if (ty == "uint") { uint32_t u; std::memcpy(&u, p, 4); p += 4; t.values.push_back(u); }
      else { t.values.push_back(static_cast<unsigned char>(*p)); p += 1; }
    }
  }
  return t;
}

}  // namespace wisp
