#pragma once
// The viewer's orbit camera: a target, the direction it is seen from (yaw,
// pitch) and a distance. Pure maths, no GL, header-only: the headless test
// projects particle positions with exactly these matrices to know which
// pixels the smoke must cover.

#include <algorithm>
#include <cmath>

#include "viewer/mat4.h"
#include "wisp/camera.h"
#include "wisp/vec3.h"

namespace wisp::viewer {

constexpr float kDefaultFovDegrees = 40.0f;  // vertical
constexpr float kPi = 3.14159265358979f;
// Just short of straight up or down, where "up" would be undefined.
constexpr float kMaxPitch = 89.0f * kPi / 180.0f;

// A rectangle of the framebuffer in pixels, y counted down from the top as
// in images (OpenGL counts up from the bottom; the renderer converts).
struct Viewport {
  int x = 0, y = 0, width = 1, height = 1;
  float aspect() const { return static_cast<float>(width) / static_cast<float>(std::max(height, 1)); }
};

struct OrbitCamera {
  Vec3 target{0, 0, 0};       // m, what it orbits and looks at
  float yaw = 0;              // rad, about +y; 0 looks from +z toward -z
  float pitch = 0;            // rad, above the target's horizon
  float distance = 1;         // m, from the target
  float fov_y = kDefaultFovDegrees * kPi / 180.0f;  // rad
  float scene_radius = 1;     // m, of what is drawn: sets the far plane

  Vec3 direction() const {  // unit, from the target toward the eye
    return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
  }
  Vec3 eye() const { return target + direction() * distance; }
  Mat4 view() const { return look_at(eye(), target, Vec3{0, 1, 0}); }
  // Near and far follow the distance so that depth precision is spent where
  // the scene is, whether the camera is a centimetre or a kilometre away.
  float z_near() const { return std::max(distance * 0.01f, 1e-5f); }
  float z_far() const { return distance + 4.0f * scene_radius + 1.0f; }
  Mat4 projection(float aspect) const { return perspective(fov_y, aspect, z_near(), z_far()); }
  Mat4 view_projection(float aspect) const { return projection(aspect) * view(); }

  // Mouse gestures, in pixels of motion.
  void orbit(float dx_px, float dy_px) {
    yaw -= dx_px * 0.008f;
    pitch = std::clamp(pitch + dy_px * 0.008f, -kMaxPitch, kMaxPitch);
  }
  // Moves the target with the cursor: a pixel is the size of one pixel at
  // the target's distance, so the point under the cursor stays under it.
  void pan(float dx_px, float dy_px, int viewport_height) {
    const float world_per_px = 2.0f * distance * std::tan(0.5f * fov_y) / static_cast<float>(std::max(viewport_height, 1));
    const Vec3 fwd = -direction();
    const Vec3 right = normalized(cross(fwd, Vec3{0, 1, 0}));
    const Vec3 up = cross(right, fwd);
    target += (right * -dx_px + up * dy_px) * world_per_px;
  }
  // One scroll notch is 10% closer or further.
  void zoom(float notches) { distance = std::clamp(distance * std::pow(0.9f, notches), 1e-4f, 1e6f); }
};

// A camera at `eye` looking at `target` (they must differ).
inline OrbitCamera camera_looking(Vec3 eye, Vec3 target, float scene_radius) {
  OrbitCamera c;
  c.target = target;
  const Vec3 d = eye - target;
  c.distance = std::max(length(d), 1e-4f);
  c.pitch = std::clamp(std::asin(std::clamp(d.y / c.distance, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
  c.yaw = std::atan2(d.x, d.z);
  c.scene_radius = scene_radius;
  return c;
}

// Keeps the direction and moves target and distance so that the sphere
// around the box fills the narrower field of view.
inline void frame_box(OrbitCamera& c, Vec3 lo, Vec3 hi, float aspect) {
  c.target = (lo + hi) * 0.5f;
  const float radius = std::max(0.5f * length(hi - lo), 1e-3f);
  const float half_y = 0.5f * c.fov_y;
  const float half_x = std::atan(std::tan(half_y) * aspect);
  c.distance = radius / std::sin(std::min(half_x, half_y)) * 1.05f;
}

// The view previews and renders have of the box (wisp::default_framing), so
// that the viewer opens on the picture a run's previews show. A window
// narrower than it is tall would cut the box's sides off, so there the
// camera steps back until the box fits across.
inline OrbitCamera domain_camera(Vec3 lo, Vec3 hi, float aspect) {
  const Framing f = default_framing(lo, hi);
  OrbitCamera c = camera_looking(f.eye, f.target, 0.5f * length(hi - lo));
  c.fov_y = f.fov;
  if (aspect < 1) frame_box(c, lo, hi, aspect);
  return c;
}

// Where p lands in the viewport, in framebuffer pixels from its top-left
// corner; false when p is behind the camera or beyond its near/far planes.
inline bool project(const Mat4& view_projection, Viewport vp, Vec3 p, float& px, float& py) {
  const Vec4 clip = view_projection * Vec4{p.x, p.y, p.z, 1.0f};
  if (clip.w <= 0 || std::abs(clip.z) > clip.w) return false;
  const float nx = clip.x / clip.w, ny = clip.y / clip.w;
  px = static_cast<float>(vp.x) + (nx * 0.5f + 0.5f) * static_cast<float>(vp.width);
  py = static_cast<float>(vp.y) + (0.5f - ny * 0.5f) * static_cast<float>(vp.height);
  return true;
}

}  // namespace wisp::viewer
