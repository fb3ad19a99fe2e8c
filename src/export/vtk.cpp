// VTK XML particle files (wisp/export.h). Arrays are "binary": base64 of a
// 32-bit byte count followed by the raw little-endian values, which every
// VTK reader takes and which keeps a 500k-particle frame compact.
#include <cstring>

#include <fmt/format.h>

#include "wisp/export.h"

namespace wisp {
namespace {

void base64(std::string& out, const std::string& bytes) {
  static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = bytes.size();
  out.reserve(out.size() + (n + 2) / 3 * 4);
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

// The array's bytes, prefixed by their count, as VTK's binary encoding wants.
template <class T>
std::string block(const std::vector<T>& values) {
  const auto count = static_cast<uint32_t>(values.size() * sizeof(T));
  std::string bytes(sizeof count + count, '\0');
  std::memcpy(bytes.data(), &count, sizeof count);
  if (count > 0) std::memcpy(bytes.data() + sizeof count, values.data(), count);
  return bytes;
}

template <class T>
void data_array(std::string& out, const char* type, const std::string& name, int components,
                const std::vector<T>& values) {
  out += fmt::format(R"(        <DataArray type="{}" Name="{}" NumberOfComponents="{}" format="binary">)", type, name,
                     components);
  out += '\n';
  base64(out, block(values));
  out += "\n        </DataArray>\n";
}

template <class T>
std::vector<T> column(std::span<const T> s) {
  return {s.begin(), s.end()};
}

}  // namespace

std::string encode_vtk(const Particles& P, VtkKind kind) {
  const auto& c = P.core();
  const std::size_t n = P.size();
  const bool poly = kind == VtkKind::polydata;
  const char* type = poly ? "PolyData" : "UnstructuredGrid";
  std::string out = fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"{}\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt32\">\n  <{}>\n",
      type, type);
  out += poly ? fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\">\n", n, n)
              : fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);

  std::vector<float> xyz(3 * n), vel(3 * n);
  const auto x = P.f32(c.x), y = P.f32(c.y), z = P.f32(c.z);
  const auto vx = P.f32(c.vx), vy = P.f32(c.vy), vz = P.f32(c.vz);
  for (std::size_t i = 0; i < n; ++i) {
    xyz[3 * i] = x[i], xyz[3 * i + 1] = y[i], xyz[3 * i + 2] = z[i];
    vel[3 * i] = vx[i], vel[3 * i + 1] = vy[i], vel[3 * i + 2] = vz[i];
  }
  out += "      <PointData>\n";
  data_array(out, "Float32", "velocity", 3, vel);
  for (AttrId a = 0; a < P.attributes().size(); ++a) {
    const AttrInfo& info = P.attributes()[a];
    if (!info.exported || a == c.x || a == c.y || a == c.z) continue;
    switch (info.type) {
      case AttrType::f32: data_array(out, "Float32", info.name, 1, column(P.f32(a))); break;
      case AttrType::u32: data_array(out, "UInt32", info.name, 1, column(P.u32(a))); break;
      case AttrType::u8: data_array(out, "UInt8", info.name, 1, column(P.u8(a))); break;
    }
  }
  out += "      </PointData>\n      <Points>\n";
  data_array(out, "Float32", "Points", 3, xyz);
  out += "      </Points>\n";

  // One vertex cell per particle, so that viewers draw the points.
  std::vector<int32_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<int32_t>(i);
    offsets[i] = static_cast<int32_t>(i + 1);
  }
  out += poly ? "      <Verts>\n" : "      <Cells>\n";
  data_array(out, "Int32", "connectivity", 1, connectivity);
  data_array(out, "Int32", "offsets", 1, offsets);
  if (!poly) data_array(out, "UInt8", "types", 1, std::vector<uint8_t>(n, 1));  // VTK_VERTEX
  out += poly ? "      </Verts>\n" : "      </Cells>\n";
  out += fmt::format("    </Piece>\n  </{}>\n</VTKFile>\n", type);
  return out;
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
