#pragma once
// One camera ray's radiance: through the smoke to the first surface (or the
// background), in front-to-back order.

#include "render/lighting.h"
#include "render/medium.h"
#include "render/surfaces.h"
#include "wisp/render.h"

namespace wisp::render {

// Everything a frame's rays read; built once per frame, then shared by the
// threads, read-only.
struct FrameSetup {
  Camera camera;
  Medium medium;
  Surfaces surfaces;
  Lighting lighting;
  Vec3 background{0, 0, 0};
  Vec3 ground_color{0, 0, 0};
  float step = 1;            // m, of the march
};

// threads >= 1: the light pass's.
FrameSetup setup_frame(const VolumeGrid& grid, const SceneGeometry& geometry, const SceneDef& scene,
                       const RenderDef& render, int threads);

// The radiance arriving at o from direction -d (d unit). `jitter` in [0, 1)
// places the samples within each step: a fixed value per pixel, so that
// neighbouring pixels sample at different depths and no banding shows.
Vec3 radiance(const FrameSetup& f, Vec3 o, Vec3 d, float jitter);

}  // namespace wisp::render
