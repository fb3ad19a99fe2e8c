#pragma once
// Where light comes from: one light (directional or point) and a uniform
// sky; how much of it reaches a point through the smoke and past the
// surfaces; and what each voxel of the smoke scatters (light_medium).

#include "render/medium.h"
#include "render/surfaces.h"
#include "wisp/render.h"

namespace wisp::render {

constexpr float kPi = 3.14159265358979f;
// Henyey-Greenstein asymmetry of the smoke's phase function.
constexpr float kPhaseG = 0.3f;
// The light single scattering sends, times this, stands in for all orders of
// scattering (lighting.cpp): a thick white smoke facing the light is then as
// bright as a white surface facing it.
constexpr float kScatterGain = 8.0f;
// The sky's light reaches a point through the smoke above it, up to this many voxels.
constexpr int kSkyReachVoxels = 32;
// A shadow ray stops once its transmittance is below exp(-7) (< 1e-3).
constexpr float kOpaqueTau = 7.0f;

// Henyey-Greenstein, normalised to a mean of 1 over the sphere (4 pi times
// the density, which light_medium's sources carry as 1 / (4 pi)); cos_theta
// between the light's travel and the scattered ray.
inline float phase_hg(float cos_theta, float g = kPhaseG) {
  const float denom = 1.0f + g * g - 2.0f * g * cos_theta;
  return (1.0f - g * g) / (denom * std::sqrt(denom));
}

struct Light {
  bool point = false;
  Vec3 direction{0, -1, 0};  // unit, the way a directional light travels
  Vec3 position{0, 0, 0};    // m, a point light's
  Vec3 irradiance{1, 1, 1};  // colour times intensity, on a surface facing the light (at 1 m from a point light)

  // From p toward the light: unit direction, distance (infinite for a
  // directional light) and the light arriving there unobstructed.
  void toward(Vec3 p, Vec3& l, float& dist, Vec3& arriving) const;
};

Light make_light(const RenderDef& render);

// Everything a point is lit by, for surfaces and voxels alike.
struct Lighting {
  Light light;
  Vec3 sky{0, 0, 0};    // sky colour times intensity
  bool shadows = true;  // the smoke attenuates the light on its way
  float shadow_step = 1;  // m, of the march toward the light
};

Lighting make_lighting(const RenderDef& render, const Medium& medium, const SceneDef& scene);

// The fraction of the light reaching p along l (unit) over dist: 0 past a
// surface, else the smoke's transmittance (1 without shadows).
float light_visibility(const Lighting& lit, const Medium& m, const Surfaces& s, Vec3 p, Vec3 l, float dist);
// The fraction of the sky reaching p: the transmittance of the smoke above it.
float sky_visibility(const Medium& m, Vec3 p);

// Fills m.source from the grid's scattering: per voxel, the light arriving
// there (light_visibility) times kScatterGain / (4 pi), and the sky's (the
// optical depth over the kSkyReachVoxels above it), times the voxel's
// scattering coefficient. threads >= 1.
void light_medium(Medium& m, const VolumeGrid& grid, const Lighting& lit, const Surfaces& s, int threads);

}  // namespace wisp::render
