#pragma once
// Particles as GL_POINTS sprites: positions and colours uploaded once per
// snapshot (the buffer orphaned, so the GPU never waits on a frame still
// drawing from it), drawn additively or alpha blended back to front through
// an index buffer that is rebuilt when the camera or the particles move.

#include <epoxy/gl.h>

#include <cstdint>
#include <memory>
#include <span>

#include "viewer/mat4.h"
#include "viewer/camera.h"
#include "wisp/error.h"

namespace wisp::viewer {

enum class Blend : uint8_t { additive, alpha };

struct ParticleDraw {
  Mat4 view, projection;
  Viewport viewport;
  float world_size = 0.02f;  // m, sprite diameter
  float opacity = 1.0f;      // multiplies each particle's own
  Blend blend = Blend::alpha;
};

class ParticleRenderer {
 public:
  static Expected<std::unique_ptr<ParticleRenderer>> create();
  ~ParticleRenderer();
  ParticleRenderer(const ParticleRenderer&) = delete;
  ParticleRenderer& operator=(const ParticleRenderer&) = delete;

  // xyz triples and one RGBA8 per particle.
  void upload(std::span<const float> xyz, std::span<const uint32_t> rgba);
  // The draw order for alpha blending (indices into the uploaded particles).
  void upload_order(std::span<const uint32_t> order);
  void draw(const ParticleDraw& d) const;
  std::size_t count() const { return count_; }

 private:
  ParticleRenderer() = default;

  GLuint program_ = 0, vao_ = 0, position_vbo_ = 0, color_vbo_ = 0, order_ibo_ = 0;
  GLint u_view_ = -1, u_projection_ = -1, u_world_size_ = -1, u_viewport_height_ = -1, u_max_point_size_ = -1,
        u_opacity_ = -1;
  float max_point_size_ = 64;
  std::size_t count_ = 0, order_count_ = 0;
};

}  // namespace wisp::viewer
