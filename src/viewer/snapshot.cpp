#include "viewer/snapshot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

namespace wisp::viewer {
namespace {

uint32_t pack_rgba(Vec3 c, float a) {
  auto byte = [](float v) { return static_cast<uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return byte(c.x) | byte(c.y) << 8 | byte(c.z) << 16 | byte(a) << 24;
}

// An attribute's values, or an empty span when the particles lack it (a
// frame file written by an older wisp).
std::span<const float> optional_f32(const Particles& P, std::string_view name) {
  const AttrId a = P.find(name);
  if (a >= P.attributes().size() || P.attributes()[a].type != AttrType::f32) return {};
  return P.f32(a);
}

void copy_or_zero(std::span<const float> from, std::vector<float>& to, std::size_t n) {
  to.resize(n);
  if (from.size() >= n) {
    std::copy_n(from.begin(), n, to.begin());
  } else {
    std::fill(to.begin(), to.end(), 0.0f);
  }
}

Range range_over(const std::vector<float>& v) {
  if (v.empty()) return {};
  Range r{std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest()};
  for (float x : v) {
    r.lo = std::min(r.lo, x);
    r.hi = std::max(r.hi, x);
  }
  return r;
}

// Each particle in the colour of the aerosol it carries (mixed by mass where
// compositions have mixed), or of its composition when it carries none, and
// as visible as the aerosol it carries against the most any particle holds,
// times its fade: the rule the previews follow, so both pictures agree.
void fill_composition(const Particles& P, const SceneDef& scene, std::vector<uint32_t>& out) {
  const std::size_t n = P.size();
  out.resize(n);
  struct Aerosol {
    std::span<const float> mass;
    Vec3 color;
  };
  std::vector<Aerosol> aerosols;  // one per composition: not per particle
  for (const auto& cd : scene.compositions) {
    const auto a = optional_f32(P, "aerosol_" + cd.name);
    if (a.size() >= n && n > 0) aerosols.push_back({a, cd.color});
  }
  const auto fade = optional_f32(P, "visibility");
  const AttrId comp_attr = P.find("composition");
  const bool has_comp = comp_attr < P.attributes().size() && P.attributes()[comp_attr].type == AttrType::u8;
  auto carried = [&](std::size_t i) {
    float a = 0;
    for (const Aerosol& ae : aerosols) a += std::max(ae.mass[i], 0.0f);
    return a;
  };
  float most = 0;
  for (std::size_t i = 0; i < n; ++i) most = std::max(most, carried(i));
  const Vec3 fallback{0.8f, 0.8f, 0.8f};
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 mix{0, 0, 0};
    float total = 0;
    for (const Aerosol& ae : aerosols) {
      const float a = std::max(ae.mass[i], 0.0f);
      mix += ae.color * a;
      total += a;
    }
    Vec3 own = fallback;
    if (has_comp) {
      const uint8_t k = P.u8(comp_attr)[i];
      if (k < scene.compositions.size()) own = scene.compositions[k].color;
    }
    const float f = fade.size() >= n ? std::clamp(fade[i], 0.0f, 1.0f) : 1.0f;
    const float opacity = most > 0 ? f * total / most : f;
    out[i] = pack_rgba(total > 0 ? mix * (1.0f / total) : own, opacity);
  }
}

}  // namespace

void fill_particles(const Particles& P, const SceneDef& scene, Snapshot& out) {
  const std::size_t n = P.size();
  out.count = n;
  const auto x = optional_f32(P, "x"), y = optional_f32(P, "y"), z = optional_f32(P, "z");
  out.position.resize(3 * n);
  Vec3 lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
  Vec3 hi = -lo;
  if (x.size() >= n && y.size() >= n && z.size() >= n) {
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 p{x[i], y[i], z[i]};
      out.position[3 * i] = p.x;
      out.position[3 * i + 1] = p.y;
      out.position[3 * i + 2] = p.z;
      lo = cwise_min(lo, p);
      hi = cwise_max(hi, p);
    }
  }
  out.lo = n > 0 ? lo : Vec3{};
  out.hi = n > 0 ? hi : Vec3{};

  // Fields are refilled in place, so that their storage is reused.
  std::size_t used = 0;
  auto next_field = [&](std::string_view name, std::string_view unit) -> ScalarField& {
    if (used == out.scalars.size()) out.scalars.emplace_back();
    ScalarField& f = out.scalars[used++];
    f.name = name;
    f.unit = unit;
    return f;
  };
  const auto vx = optional_f32(P, "vx"), vy = optional_f32(P, "vy"), vz = optional_f32(P, "vz");
  auto& speed = next_field("speed", attr_unit("vx")).values;
  speed.resize(n);
  const bool has_v = vx.size() >= n && vy.size() >= n && vz.size() >= n;
  for (std::size_t i = 0; i < n; ++i) {
    speed[i] = has_v ? std::sqrt(vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]) : 0.0f;
  }
  // The five fields every run's particles have are there even when a frame
  // file of an older wisp lacks one (as zeros), so that those modes always work.
  for (const char* name : {"temperature", "age", "density"}) {
    if (P.find(name) == P.attributes().size()) copy_or_zero({}, next_field(name, attr_unit(name)).values, n);
  }
  for (AttrId a = 0; a < P.attributes().size(); ++a) {
    const AttrInfo& info = P.attributes()[a];
    if (!info.exported || info.type != AttrType::f32) continue;
    copy_or_zero(P.f32(a), next_field(info.name, info.unit).values, n);
  }
  out.scalars.resize(used);
  for (ScalarField& f : out.scalars) f.range = range_over(f.values);
  fill_composition(P, scene, out.composition_rgba);
  out.air.clear();
  const AttrId c = P.find("composition");
  const bool has_comp = c < P.attributes().size() && P.attributes()[c].type == AttrType::u8;
  if (const int air = scene.air_composition(); air >= 0 && has_comp) {
    const auto comp = P.u8(c);
    out.air.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.air[i] = comp[i] == air ? 1 : 0;
  }
}

const ScalarField* Snapshot::scalar(std::string_view name) const {
  for (const ScalarField& f : scalars) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::shared_ptr<Snapshot> SnapshotChannel::acquire() {
  std::lock_guard lock(mutex_);
  // use_count 1: only the pool holds it, so neither the reader nor the
  // channel's latest can see it being refilled.
  for (auto& s : pool_) {
    if (s.use_count() == 1) return s;
  }
  pool_.push_back(std::make_shared<Snapshot>());
  return pool_.back();
}

void SnapshotChannel::publish(std::shared_ptr<Snapshot> s) {
  std::lock_guard lock(mutex_);
  s->serial = ++serial_;
  latest_ = std::move(s);
}

std::shared_ptr<const Snapshot> SnapshotChannel::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

}  // namespace wisp::viewer
