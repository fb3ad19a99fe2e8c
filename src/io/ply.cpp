// Binary little-endian PLY: one element "vertex" with every exported particle
// attribute as a property, in registry order (x y z vx vy vz density pressure
// temperature age composition id first). ParaView, Blender and MeshLab read it.
// And the one reader of such files' headers (parse_ply_header), which
// read_ply() below, read_frame() (frames.cpp) and the resume check share.
#include <bit>
#include <cstring>
#include <fstream>
#include <optional>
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

std::optional<AttrType> attr_type(std::string_view ply) {
  if (ply == "float") return AttrType::f32;
  if (ply == "uint") return AttrType::u32;
  if (ply == "uchar") return AttrType::u8;
  return std::nullopt;
}

Error bad(const std::string& what) { return Error{Error::Kind::invalid_input, "", what}; }

// The header parser's error, naming the file it was read from.
Error damaged(const Error& e, const std::string& path) {
  return Error{e.kind, path, fmt::format("damaged PLY file: {}", e.message)};
}

}  // namespace

std::string ply_header(const Particles& P, std::size_t rows) {
  const auto& attrs = P.attributes();
  std::string header =
      fmt::format("ply\nformat binary_little_endian 1.0\ncomment written by wisp\nelement vertex {}\n", rows);
  for (const auto& a : attrs) {
    if (a.exported) header += fmt::format("property {} {}\n", ply_type(a.type), a.name);
  }
  return header + "end_header\n";
}

void append_ply_rows(const Particles& P, std::string& out) {
  const auto& attrs = P.attributes();
  std::vector<AttrId> cols;
  for (AttrId a = 0; a < attrs.size(); ++a) {
    if (attrs[a].exported) cols.push_back(a);
  }
  const std::size_t at = out.size();
  out.resize(at + P.exported_bytes() * P.size());
  char* dst = out.data() + at;
  for (std::size_t i = 0; i < P.size(); ++i) {
    for (AttrId a : cols) {
      switch (attrs[a].type) {
        case AttrType::f32: std::memcpy(dst, &P.f32(a)[i], 4); dst += 4; break;
        case AttrType::u32: std::memcpy(dst, &P.u32(a)[i], 4); dst += 4; break;
        case AttrType::u8: *dst++ = static_cast<char>(P.u8(a)[i]); break;
      }
    }
  }
}

std::string encode_ply(const Particles& P) {
  std::string out = ply_header(P, P.size());
  append_ply_rows(P, out);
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

Expected<PlyLayout> parse_ply_header(std::string_view bytes) {
  if (!bytes.starts_with("ply\n")) return bad("not a PLY file");
  PlyLayout layout;
  bool element_seen = false;
  // Line by line to the first that is "end_header" alone: a property name
  // that merely ends in it does not end the header.
  for (std::size_t at = 4;;) {
    const std::size_t nl = bytes.find('\n', at);
    if (nl == std::string_view::npos) return bad("not a PLY file");
    const std::string line(bytes.substr(at, nl - at));
    at = nl + 1;
    if (line == "end_header") {
      layout.body = at;
      return layout;
    }
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "format") {
      std::string format;
      ls >> format;
      if (format != "binary_little_endian") {
        return bad(fmt::format("the header says \"{}\": only binary_little_endian PLY is read", line));
      }
    } else if (word == "element") {
      std::string element;
      if (element_seen || !(ls >> element >> layout.rows)) return bad(fmt::format("bad element line \"{}\"", line));
      element_seen = true;
    } else if (word == "property") {
      std::string type, name;
      ls >> type >> name;
      const auto t = attr_type(type);
      if (!t) return bad(fmt::format("property \"{}\" has type \"{}\" (float, uint or uchar expected)", name, type));
      layout.properties.push_back({name, *t});
      layout.row_bytes += attr_bytes(*t);
    }
  }
}

Status check_ply_size(const PlyLayout& layout, std::size_t size) {
  const std::size_t body = size >= layout.body ? size - layout.body : 0;
  // Divided, not multiplied: a header's row count can be anything.
  const std::size_t row = layout.row_bytes;
  if (size < layout.body || row == 0 || body / row != layout.rows || body % row != 0) {
    return bad(fmt::format("{} bytes of data for {} particles of {} bytes (cut short?)", body, layout.rows, row));
  }
  return std::nullopt;
}

Expected<PlyTable> decode_ply(std::string_view data, const std::string& path) {
  auto layout = parse_ply_header(data);
  if (!layout) return damaged(layout.error(), path);
  if (Status e = check_ply_size(*layout, data.size())) return damaged(*e, path);
  PlyTable t;
  t.rows = layout->rows;
  for (const auto& p : layout->properties) {
    t.names.push_back(p.name);
    t.types.emplace_back(ply_type(p.type));
  }
  const char* p = data.data() + layout->body;
  t.values.reserve(t.rows * t.names.size());
  for (std::size_t r = 0; r < t.rows; ++r) {
    for (const auto& prop : layout->properties) {
      switch (prop.type) {
        case AttrType::f32: { float f; std::memcpy(&f, p, 4); t.values.push_back(f); break; }
        case AttrType::u32: { uint32_t u; std::memcpy(&u, p, 4); t.values.push_back(u); break; }
        case AttrType::u8: t.values.push_back(static_cast<unsigned char>(*p)); break;
      }
      p += attr_bytes(prop.type);
    }
  }
  return t;
}

Expected<PlyTable> read_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{Error::Kind::io, path, "cannot open the PLY file"};
  std::stringstream ss;
  ss << in.rdbuf();
  return decode_ply(ss.str(), path);
}

}  // namespace wisp
