// Previews (wisp/render.h): the renderer's cheap preset. Particles splatted
// as soft discs through the renderer's camera (default_framing() of the
// domain), coloured by temperature (blue below ambient, grey at ambient,
// orange to yellow above) or by the aerosol they carry, with the domain box
// and colliders drawn as lines, into an Image that the one PNG writer tone
// maps with ToneMap::preview. A glance at what happened; render_particles()
// makes images that look like smoke.
#include <algorithm>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

#include "core/fixed_point.h"
#include "wisp/render.h"

namespace wisp {
namespace {

// Particles nearer the eye than this are not drawn: their discs would cover the image.
constexpr float kNearest = 1e-4f;  // m

void add(Image& img, int x, int y, Vec3 c, float a) {
  float* p = img.pixel(x, y);
  if (p == nullptr) return;
  p[0] += c.x * a; p[1] += c.y * a; p[2] += c.z * a;
}

void blend(Image& img, int x, int y, Vec3 c, float a) {
  float* p = img.pixel(x, y);
  if (p == nullptr) return;
  p[0] += (c.x - p[0]) * a; p[1] += (c.y - p[1]) * a; p[2] += (c.z - p[2]) * a;
}

// Projects p for a preview: in front of the camera and not nearer than kNearest.
bool project(const Camera& cam, Vec3 p, float& px, float& py, float& depth) {
  return cam.project(p, px, py, depth) && depth > kNearest;
}

void draw_line(Image& img, const Camera& cam, Vec3 a, Vec3 b, Vec3 color) {
  float ax, ay, ad, bx, by, bd;
  if (!project(cam, a, ax, ay, ad) || !project(cam, b, bx, by, bd)) return;
  // A line far longer than the image (a plane seen edge-on) is not drawn.
  const float span = std::max(std::abs(bx - ax), std::abs(by - ay));
  if (!(span < 20000.0f)) return;
  const int steps = static_cast<int>(span) + 1;
  for (int k = 0; k <= steps; ++k) {
    const float t = static_cast<float>(k) / static_cast<float>(steps);
    blend(img, static_cast<int>(ax + (bx - ax) * t), static_cast<int>(ay + (by - ay) * t), color, 0.8f);
  }
}

void draw_box(Image& img, const Camera& cam, Vec3 lo, Vec3 hi, Vec3 color) {
  const Vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z},
                     {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}};
  const int e[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (const auto& k : e) draw_line(img, cam, c[k[0]], c[k[1]], color);
}

void draw_collider(Image& img, const Camera& cam, const ColliderDef& col, const SceneDef& s) {
  const Vec3 grey{0.55f, 0.6f, 0.65f};
  const ShapeDef& sh = col.shape;
  switch (sh.type) {
    case ShapeType::box: draw_box(img, cam, sh.center - sh.size * 0.5f, sh.center + sh.size * 0.5f, grey); break;
    case ShapeType::sphere:
      for (int ring = 0; ring < 3; ++ring) {
        for (int k = 0; k < 64; ++k) {
          const float a0 = 6.2831853f * static_cast<float>(k) / 64, a1 = 6.2831853f * static_cast<float>(k + 1) / 64;
          auto pt = [&](float a) {
            const float c = std::cos(a) * sh.radius, d = std::sin(a) * sh.radius;
            return sh.center + (ring == 0 ? Vec3{c, d, 0} : ring == 1 ? Vec3{c, 0, d} : Vec3{0, c, d});
          };
          draw_line(img, cam, pt(a0), pt(a1), grey);
        }
      }
      break;
    case ShapeType::plane: {
      // The plane's trace on the domain box, as a grid of lines through the point.
      const Vec3 ext = s.domain.max - s.domain.min;
      Vec3 t1 = normalized(cross(sh.normal, std::abs(sh.normal.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
      Vec3 t2 = cross(sh.normal, t1);
      const float r = 0.5f * length(ext);
      for (int k = -4; k <= 4; ++k) {
        const float o = r * static_cast<float>(k) / 4;
        draw_line(img, cam, sh.center + t1 * o - t2 * r, sh.center + t1 * o + t2 * r, grey * 0.7f);
        draw_line(img, cam, sh.center + t2 * o - t1 * r, sh.center + t2 * o + t1 * r, grey * 0.7f);
      }
      break;
    }
    default: break;
  }
}

Vec3 temperature_color(float T, float ambient, PreviewRange r) {
  const Vec3 cold{0.25f, 0.5f, 1.0f}, mid{0.75f, 0.75f, 0.78f}, warm{1.0f, 0.45f, 0.1f}, hot{1.0f, 0.95f, 0.4f};
  if (T < ambient) {
    const float s = std::clamp((ambient - T) / std::max(ambient - r.t_lo, 1e-3f), 0.0f, 1.0f);
    return mid + (cold - mid) * s;
  }
  const float s = std::clamp((T - ambient) / std::max(r.t_hi - ambient, 1e-3f), 0.0f, 1.0f);
  return s < 0.5f ? mid + (warm - mid) * (2 * s) : warm + (hot - warm) * (2 * s - 1);
}

// A collider as dots on its surface, where it is now.
void draw_surface(Image& img, const Camera& cam, const std::vector<Vec3>& points) {
  const Vec3 grey{0.55f, 0.6f, 0.65f};
  for (const Vec3& p : points) draw_line(img, cam, p, p, grey * 0.6f);
}

}  // namespace

PreviewRange preview_range(const SceneDef& s) {
  PreviewRange r{s.ambient.temperature, s.ambient.temperature};
  for (const auto& e : s.emitters) {
    r.t_lo = std::min(r.t_lo, e.temperature);
    r.t_hi = std::max(r.t_hi, e.temperature);
  }
  return r;
}

Image render_preview(const Particles& P, const SceneDef& s, PreviewRange range,
                     const std::vector<std::vector<Vec3>>& surfaces, const PieceJoin* join) {
  const int w = s.output.preview_width, h = s.output.preview_height;
  const Camera cam = framed_camera(default_framing(s.domain.min, s.domain.max), w, h);
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);

  const auto& c = P.core();
  const auto x = P.f32(c.x), y = P.f32(c.y), z = P.f32(c.z), T = P.f32(c.temperature);
  const auto comp = P.u8(c.composition);
  const float spacing = s.solver.particle_spacing;
  // By composition: each particle in the colour of the aerosol it carries
  // (mixed by mass where compositions have mixed), or of its composition
  // when it carries none, and as visible as its fade leaves it.
  const bool by_composition = s.output.preview_color == PreviewColor::composition;
  std::vector<std::pair<std::span<const float>, Vec3>> aerosols;
  for (const auto& cd : s.compositions) {
    const AttrId a = P.find("aerosol_" + cd.name);
    if (a < P.attributes().size()) aerosols.emplace_back(P.f32(a), cd.color);
  }
  const AttrId vis_attr = P.find("visibility");
  const bool has_vis = vis_attr < P.attributes().size();
  // How much aerosol a particle carries, against the most any particle of
  // the frame carries: smoke diluted by entrained air or evaporated fades.
  auto aerosol_of = [&](std::size_t i) {
    float a = 0;
    for (const auto& af : aerosols) a += std::max(af.first[i], 0.0f);
    return a;
  };
  // Air mode's air is the medium, not the smoke: previews leave it out but
  // for the aerosol the smoke has mixed into it, drawn as its share of the
  // densest whatever colours the particles (mixing leaves traces everywhere).
  const int air = s.air_composition();
  float most = 0;
  if (by_composition || air >= 0) {
    for (std::size_t i = 0; i < P.size(); ++i) most = std::max(most, aerosol_of(i));
  }
  if (join != nullptr && join->max) join->max(std::span<float>(&most, 1));
  auto opacity = [&](std::size_t i) {
    if (air >= 0 && comp[i] == air) return most > 0 ? aerosol_of(i) / most : 0.0f;
    if (!by_composition) return 1.0f;
    const float fade = has_vis ? P.f32(vis_attr)[i] : 1.0f;
    return most > 0 ? fade * aerosol_of(i) / most : fade;
  };
  auto color_of = [&](std::size_t i) {
    if (!by_composition) return temperature_color(T[i], s.ambient.temperature, range);
    Vec3 mix{0, 0, 0};
    float total = 0;
    for (const auto& [f, col] : aerosols) {
      const float a = std::max(f[i], 0.0f);
      mix += col * a;
      total += a;
    }
    const Vec3 own = comp[i] < s.compositions.size() ? s.compositions[comp[i]].color : Vec3{0.8f, 0.8f, 0.8f};
    return total > 0 ? mix * (1.0f / total) : own;
  };
  // The particles' light, in whole units of 2^-31 (a disc adds at most
  // 0.35 of its colour to a pixel), so that it sums to the same bits however
  // the particles are spread over processes.
  const FixedUnit unit = FixedUnit::below(256.0);
  std::vector<int64_t> light(pixels * 3, 0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    float px, py, depth;
    if (comp[i] == air && aerosol_of(i) <= 0) continue;
    if (!project(cam, {x[i], y[i], z[i]}, px, py, depth)) continue;
    const float rad = std::clamp(cam.focal * spacing / depth, 0.75f, 12.0f);
    const Vec3 col = color_of(i);
    // Smaller discs are brighter per pixel so that total light tracks particle count.
    const float alpha = std::min(0.35f, 0.6f / (rad * rad)) * opacity(i);
    const int r = static_cast<int>(std::ceil(rad));
    const double q[3] = {unit.scaled(col.x * alpha), unit.scaled(col.y * alpha), unit.scaled(col.z * alpha)};
    for (int dy = -r; dy <= r; ++dy) {
      const int at_y = static_cast<int>(py) + dy;
      if (at_y < 0 || at_y >= h) continue;
      for (int dx = -r; dx <= r; ++dx) {
        const int at_x = static_cast<int>(px) + dx;
        if (at_x < 0 || at_x >= w) continue;
        const float d2 = (static_cast<float>(dx * dx + dy * dy)) / (rad * rad);
        if (d2 >= 1.0f) continue;
        const double fall = static_cast<double>((1.0f - d2) * (1.0f - d2));
        int64_t* l =
            light.data() + 3 * (static_cast<std::size_t>(at_y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(at_x));
        for (int ch = 0; ch < 3; ++ch) l[ch] += FixedUnit::whole(q[ch] * fall);
      }
    }
  }
  if (join != nullptr && join->sum) join->sum(light);
  if (join != nullptr && !join->first) return Image{};

  Image img{w, h, std::vector<float>(pixels * 3)};
  for (int py = 0; py < h; ++py) {  // a dark vertical gradient
    const float g = 0.04f + 0.06f * static_cast<float>(py) / static_cast<float>(h);
    for (int px = 0; px < w; ++px) add(img, px, py, {g, g, g * 1.3f}, 1.0f);
  }
  draw_box(img, cam, s.domain.min, s.domain.max, {0.35f, 0.35f, 0.4f});
  for (std::size_t k = 0; k < s.colliders.size(); ++k) {
    const bool plane = s.colliders[k].shape.type == ShapeType::plane;
    if (k < surfaces.size() && !plane) {
      draw_surface(img, cam, surfaces[k]);
    } else {
      draw_collider(img, cam, s.colliders[k], s);
    }
  }
  for (std::size_t k = 0; k < light.size(); ++k) img.rgb[k] += static_cast<float>(unit.value(light[k]));
  return img;
}

std::string encode_preview_png(const Particles& particles, const SceneDef& scene, PreviewRange range,
                               const std::vector<std::vector<Vec3>>& surfaces) {
  return encode_png(render_preview(particles, scene, range, surfaces), ToneMap::preview);
}

Status write_preview(const std::string& path, const Particles& particles, const SceneDef& scene,
                     PreviewRange range, const std::vector<std::vector<Vec3>>& surfaces) {
  return write_png(path, render_preview(particles, scene, range, surfaces), ToneMap::preview);
}

}  // namespace wisp
