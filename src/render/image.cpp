// A frame as tiles of 32 x 32 pixels, handed to the threads as they free up
// (tiles of smoke cost far more than tiles of sky). Every pixel depends on
// its coordinates alone, never on which thread took its tile or when, so
// the image is the same for any thread count.
#include <omp.h>

#include <algorithm>
#include <cstdint>

#include "render/ray_march.h"
#include "wisp/render.h"

namespace wisp {
namespace {

constexpr int kTile = 32;

// A fixed hash of the pixel (Wellons' lowbias32 on a mix of x and y) to
// [0, 1): the march's jitter, the same on every run.
float pixel_jitter(int x, int y) {
  uint32_t h = static_cast<uint32_t>(x) * 0x9E3779B1u ^ (static_cast<uint32_t>(y) + 0x7F4A7C15u) * 0x85EBCA77u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

}  // namespace

Image render_volume(const VolumeGrid& grid, const SceneGeometry& geometry, const SceneDef& scene,
                    const RenderDef& render, int threads) {
  const int nthreads = threads > 0 ? threads : omp_get_max_threads();
  const render::FrameSetup f = render::setup_frame(grid, geometry, scene, render, nthreads);
  Image img;
  img.width = render.width;
  img.height = render.height;
  img.rgb.assign(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 3, 0.0f);
  const int tiles_x = (img.width + kTile - 1) / kTile, tiles_y = (img.height + kTile - 1) / kTile;
#pragma omp parallel for schedule(dynamic, 1) num_threads(nthreads)
  for (int tile = 0; tile < tiles_x * tiles_y; ++tile) {
    const int x0 = (tile % tiles_x) * kTile, y0 = (tile / tiles_x) * kTile;
    const int x1 = std::min(x0 + kTile, img.width), y1 = std::min(y0 + kTile, img.height);
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const Vec3 d = f.camera.direction(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        const Vec3 L = render::radiance(f, f.camera.eye, d, pixel_jitter(x, y));
        float* out = &img.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 3];
        out[0] = L.x;
        out[1] = L.y;
        out[2] = L.z;
      }
    }
  }
  return img;
}

SplatOptions render_splat_options(const RenderDef& render) {
  SplatOptions opt;
  opt.voxel = render.voxel;
  opt.fields = false;
  // The medium keeps seven floats a voxel beside the grid's five: 16 M voxels is about 770 MB.
  opt.max_voxels = std::size_t{16} << 20;
  return opt;
}

Image render_particles(const Particles& particles, SceneGeometry& geometry, const SceneDef& scene,
                       const RenderDef& render, double time, int threads) {
  const VolumeGrid grid = splat(particles, scene, render_splat_options(render));
  geometry.set_time(time);
  return render_volume(grid, geometry, scene, render, threads);
}

}  // namespace wisp
