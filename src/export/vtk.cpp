// VTK XML particle files (wisp/export.h). Arrays are "binary": base64 of a
// 32-bit byte count followed by the raw little-endian values, which every
// VTK reader takes and which keeps a 500k-particle frame compact.
#include <cstring>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "wisp/export.h"

namespace wisp {
namespace {

std::string tag(const char* type, const std::string& name, int components) {
  return fmt::format(R"(        <DataArray type="{}" Name="{}" NumberOfComponents="{}" format="binary">)", type, name,
                     components) +
         "\n";
}

constexpr const char* kClose = "\n        </DataArray>\n";

template <class T>
std::string bytes_of(std::span<const T> values) {
  return {reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)};
}

// Three columns as rows of three.
std::string interleaved(std::span<const float> a, std::span<const float> b, std::span<const float> c) {
  std::vector<float> v(3 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i) v[3 * i] = a[i], v[3 * i + 1] = b[i], v[3 * i + 2] = c[i];
  return bytes_of(std::span<const float>(v));
}

// The vertex cells' column, one int32 a particle: its index (plus `add`).
std::string indices(std::size_t n, uint64_t first, uint64_t add) {
  std::vector<int32_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<int32_t>(first + i + add);
  return bytes_of(std::span<const int32_t>(v));
}

}  // namespace

std::string vtk_array_head(uint64_t bytes) {
  const auto count = static_cast<uint32_t>(bytes);  // header_type="UInt32"
  std::string head(sizeof count, '\0');
  std::memcpy(head.data(), &count, sizeof count);
  return head;
}

void append_base64(std::string& out, std::string_view bytes) {
  static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = bytes.size();
  out.reserve(out.size() + base64_size(n));
  std::size_t i = 0;
  for (; i + 2 < n; i += 3) {
    const uint32_t v = (uint32_t{p[i]} << 16) | (uint32_t{p[i + 1]} << 8) | p[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += digits[(v >> s) & 63];
  }
  if (i < n) {
    uint32_t v = uint32_t{p[i]} << 16;
    if (i + 1 < n) v |= uint32_t{p[i + 1]} << 8;
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < n ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
}

VtkLayout vtk_layout(const Particles& P, VtkKind kind, uint64_t total) {
  const auto& c = P.core();
  const std::size_t n = P.size();
  const bool poly = kind == VtkKind::polydata;
  const char* type = poly ? "PolyData" : "UnstructuredGrid";
  VtkLayout L;
  std::string text = fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"{}\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt32\">\n  <{}>\n",
      type, type);
  text += poly ? fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\">\n", total, total)
               : fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", total, total);
  text += "      <PointData>\n";
  // Each array's text is what follows the one before, then its own tag.
  auto add = [&](const char* t, const std::string& name, int components, std::size_t row,
                 std::function<std::string(uint64_t)> rows) {
    L.arrays.push_back({text + tag(t, name, components), row, std::move(rows)});
    text = kClose;
  };
  add("Float32", "velocity", 3, 12,
      [&P, &c](uint64_t) { return interleaved(P.f32(c.vx), P.f32(c.vy), P.f32(c.vz)); });
  for (AttrId a = 0; a < P.attributes().size(); ++a) {
    const AttrInfo& info = P.attributes()[a];
    if (!info.exported || a == c.x || a == c.y || a == c.z) continue;
    switch (info.type) {
      case AttrType::f32: add("Float32", info.name, 1, 4, [&P, a](uint64_t) { return bytes_of(P.f32(a)); }); break;
      case AttrType::u32: add("UInt32", info.name, 1, 4, [&P, a](uint64_t) { return bytes_of(P.u32(a)); }); break;
      case AttrType::u8: add("UInt8", info.name, 1, 1, [&P, a](uint64_t) { return bytes_of(P.u8(a)); }); break;
    }
  }
  text += "      </PointData>\n      <Points>\n";
  add("Float32", "Points", 3, 12, [&P, &c](uint64_t) { return interleaved(P.f32(c.x), P.f32(c.y), P.f32(c.z)); });
  text += "      </Points>\n";
  // One vertex cell per particle, so that viewers draw the points.
  text += poly ? "      <Verts>\n" : "      <Cells>\n";
  add("Int32", "connectivity", 1, 4, [n](uint64_t first) { return indices(n, first, 0); });
  add("Int32", "offsets", 1, 4, [n](uint64_t first) { return indices(n, first, 1); });
  if (!poly) add("UInt8", "types", 1, 1, [n](uint64_t) { return std::string(n, '\1'); });  // VTK_VERTEX
  text += poly ? "      </Verts>\n" : "      </Cells>\n";
  L.tail = text + fmt::format("    </Piece>\n  </{}>\n</VTKFile>\n", type);
  return L;
}

std::string encode_vtk(const Particles& P, VtkKind kind) {
  const VtkLayout layout = vtk_layout(P, kind, P.size());
  std::string out;
  for (const VtkArray& a : layout.arrays) {
    out += a.before;
    append_base64(out, vtk_array_head(P.size() * a.row_bytes) + a.rows(0));
  }
  return out + layout.tail;
}

std::string encode_pvd(const std::vector<std::pair<double, std::string>>& steps) {
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& [t, file] : steps) {
    out += fmt::format("    <DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", t, file);
  }
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

}  // namespace wisp
