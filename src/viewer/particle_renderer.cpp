#include "viewer/particle_renderer.h"

#include "viewer/gl_util.h"
#include "viewer/shaders.h"

namespace wisp::viewer {

Expected<std::unique_ptr<ParticleRenderer>> ParticleRenderer::create() {
  std::unique_ptr<ParticleRenderer> r(new ParticleRenderer());
  auto program = build_program("particle", shaders::particle_vertex, shaders::particle_fragment);
  if (!program) return program.error();
  r->program_ = *program;
  struct Named {
    GLint* at;
    const char* name;
  };
  for (Named u : {Named{&r->u_view_, "u_view"}, Named{&r->u_projection_, "u_projection"},
                  Named{&r->u_world_size_, "u_world_size"}, Named{&r->u_viewport_height_, "u_viewport_height"},
                  Named{&r->u_max_point_size_, "u_max_point_size"}, Named{&r->u_opacity_, "u_opacity"}}) {
    auto at = uniform(r->program_, "particle", u.name);
    if (!at) return at.error();
    *u.at = *at;
  }
  GLfloat range[2] = {1, 64};
  glGetFloatv(GL_POINT_SIZE_RANGE, range);
  r->max_point_size_ = range[1];

  glGenVertexArrays(1, &r->vao_);
  glGenBuffers(1, &r->position_vbo_);
  glGenBuffers(1, &r->color_vbo_);
  glGenBuffers(1, &r->order_ibo_);
  glBindVertexArray(r->vao_);
  glBindBuffer(GL_ARRAY_BUFFER, r->position_vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, r->color_vbo_);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, nullptr);
  // The element buffer binding is part of the vertex array's state.
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->order_ibo_);
  glBindVertexArray(0);
  if (auto e = gl_check("creating the particle buffers")) return *e;
  return r;
}

ParticleRenderer::~ParticleRenderer() {
  glDeleteBuffers(1, &order_ibo_);
  glDeleteBuffers(1, &color_vbo_);
  glDeleteBuffers(1, &position_vbo_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

void ParticleRenderer::upload(std::span<const float> xyz, std::span<const uint32_t> rgba) {
  count_ = std::min(xyz.size() / 3, rgba.size());
  // glBufferData with fresh storage each time: the driver hands back a new
  // block while draws still in flight keep the old one.
  glBindBuffer(GL_ARRAY_BUFFER, position_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count_ * 3 * sizeof(float)), xyz.data(), GL_STREAM_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, color_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count_ * sizeof(uint32_t)), rgba.data(), GL_STREAM_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  order_count_ = 0;  // indices of the previous particles mean nothing now
}

void ParticleRenderer::upload_order(std::span<const uint32_t> order) {
  order_count_ = std::min(order.size(), count_);
  glBindVertexArray(vao_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(order_count_ * sizeof(uint32_t)), order.data(),
               GL_STREAM_DRAW);
  glBindVertexArray(0);
}

void ParticleRenderer::draw(const ParticleDraw& d) const {
  if (count_ == 0) return;
  glUseProgram(program_);
  glUniformMatrix4fv(u_view_, 1, GL_FALSE, d.view.data());
  glUniformMatrix4fv(u_projection_, 1, GL_FALSE, d.projection.data());
  glUniform1f(u_world_size_, d.world_size);
  glUniform1f(u_viewport_height_, static_cast<float>(d.viewport.height));
  glUniform1f(u_max_point_size_, max_point_size_);
  glUniform1f(u_opacity_, d.opacity);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glEnable(GL_BLEND);
  // Sprites are hidden by collider surfaces but do not hide each other.
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glBindVertexArray(vao_);
  if (d.blend == Blend::alpha && order_count_ == count_) {
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDrawElements(GL_POINTS, static_cast<GLsizei>(order_count_), GL_UNSIGNED_INT, nullptr);
  } else {
    glBlendFunc(GL_ONE, GL_ONE);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(count_));
  }
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glUseProgram(0);
}

}  // namespace wisp::viewer
