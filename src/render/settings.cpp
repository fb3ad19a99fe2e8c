// The checks on render settings, made once before anything renders: the
// scene loader's and the command line's values meet here.
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "wisp/render.h"

namespace wisp {
namespace {

Error bad(const std::string& key, const std::string& message) {
  return Error{Error::Kind::invalid_input, "output.render." + key, message};
}

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool non_negative(Vec3 v) { return finite(v) && v.x >= 0 && v.y >= 0 && v.z >= 0; }

}  // namespace

Status validate_render(const RenderDef& r) {
  // 16384 px a side: a PNG row and the float image stay far from any size limit.
  constexpr int kMaxSide = 16384;
  if (r.width < 1 || r.width > kMaxSide) return bad("width", fmt::format("must be 1 to {} px, not {}", kMaxSide, r.width));
  if (r.height < 1 || r.height > kMaxSide) {
    return bad("height", fmt::format("must be 1 to {} px, not {}", kMaxSide, r.height));
  }
  if (r.every < 1) return bad("every", fmt::format("must be 1 or more, not {}", r.every));
  if (r.camera.set) {
    if (!finite(r.camera.position) || !finite(r.camera.target)) {
      return bad("camera", "position and target must be finite");
    }
    if (length(r.camera.target - r.camera.position) < 1e-6f) {
      return bad("camera", "the target must differ from the position (the camera looks from one to the other)");
    }
    if (!(r.camera.fov > 0 && r.camera.fov < 180)) {
      return bad("camera.fov", fmt::format("must be between 0 and 180 degrees, not {:g}", r.camera.fov));
    }
  }
  if (r.light == LightType::directional && !(finite(r.light_direction) && length(r.light_direction) > 1e-6f)) {
    return bad("light_direction", "must be a non-zero, finite vector");
  }
  if (!finite(r.light_position)) return bad("light_position", "must be finite");
  if (!non_negative(r.light_color)) return bad("light_color", "must be finite and >= 0 in each channel");
  if (!(r.light_intensity >= 0 && std::isfinite(r.light_intensity))) {
    return bad("light_intensity", fmt::format("must be >= 0, not {:g}", r.light_intensity));
  }
  if (!non_negative(r.sky_color)) return bad("sky_color", "must be finite and >= 0 in each channel");
  if (!(r.sky_intensity >= 0 && std::isfinite(r.sky_intensity))) {
    return bad("sky_intensity", fmt::format("must be >= 0, not {:g}", r.sky_intensity));
  }
  if (!non_negative(r.background)) return bad("background", "must be finite and >= 0 in each channel");
  if (!non_negative(r.ground_color)) return bad("ground_color", "must be finite and >= 0 in each channel");
  if (!(r.voxel >= 0 && std::isfinite(r.voxel))) {
    return bad("voxel", fmt::format("must be >= 0 m (0 = half the particle spacing), not {:g}", r.voxel));
  }
  // Below 0.05 voxels a step costs twenty samples a voxel for no visible gain.
  if (!(r.step >= 0.05f && r.step <= 4.0f)) {
    return bad("step", fmt::format("must be 0.05 to 4 voxels, not {:g}", r.step));
  }
  if (!r.video.empty() && r.video != "mp4" && r.video != "gif") {
    return bad("video", fmt::format("must be \"mp4\", \"gif\" or \"\" (none), not \"{}\"", r.video));
  }
  return std::nullopt;
}

}  // namespace wisp
