#include "viewer/surface_renderer.h"

#include "viewer/gl_util.h"
#include "viewer/shaders.h"

namespace wisp::viewer {

Mat4 model_matrix(const ColliderPlacement& p) {
  // world = pivot + translation + R (rest - pivot) = R rest + (pivot + translation - R pivot)
  const Vec3 ex = rotate(p.rotation, {1, 0, 0}), ey = rotate(p.rotation, {0, 1, 0}), ez = rotate(p.rotation, {0, 0, 1});
  return rigid_transform(ex, ey, ez, p.pivot + p.translation - rotate(p.rotation, p.pivot));
}

Expected<std::unique_ptr<SurfaceRenderer>> SurfaceRenderer::create(const std::vector<SurfaceMesh>& meshes,
                                                                   const std::vector<bool>& cut_away) {
  std::unique_ptr<SurfaceRenderer> r(new SurfaceRenderer());
  auto program = build_program("collider surface", shaders::surface_vertex, shaders::surface_fragment);
  if (!program) return program.error();
  r->program_ = *program;
  struct Named {
    GLint* at;
    const char* name;
  };
  for (Named u : {Named{&r->u_view_projection_, "u_view_projection"}, Named{&r->u_model_, "u_model"},
                  Named{&r->u_color_, "u_color"}, Named{&r->u_light_direction_, "u_light_direction"}}) {
    auto at = uniform(r->program_, "collider surface", u.name);
    if (!at) return at.error();
    *u.at = *at;
  }
  // Positions and normals in buffers of their own: each attribute then
  // starts at offset 0, as the meshes store them.
  auto upload = [](GLuint buffer, GLuint attribute, const std::vector<Vec3>& v) {
    static_assert(sizeof(Vec3) == 3 * sizeof(float));
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vec3)), v.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(attribute);
    glVertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const SurfaceMesh& m = meshes[k];
    Mesh g;
    g.cut_away = k < cut_away.size() && cut_away[k];
    glGenVertexArrays(1, &g.vao);
    glGenBuffers(1, &g.positions);
    glGenBuffers(1, &g.normals);
    glGenBuffers(1, &g.ibo);
    glBindVertexArray(g.vao);
    upload(g.positions, 0, m.positions);
    if (m.normals.size() == m.positions.size()) {
      upload(g.normals, 1, m.normals);
    } else {
      glVertexAttrib3f(1, 0, 1, 0);  // a mesh without normals: lit as if facing up
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * sizeof(uint32_t)),
                 m.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    g.indices = static_cast<GLsizei>(m.indices.size());
    r->meshes_.push_back(g);
  }
  if (auto e = gl_check("uploading the collider surfaces")) return *e;
  return r;
}

SurfaceRenderer::~SurfaceRenderer() {
  for (Mesh& m : meshes_) {
    glDeleteBuffers(1, &m.ibo);
    glDeleteBuffers(1, &m.normals);
    glDeleteBuffers(1, &m.positions);
    glDeleteVertexArrays(1, &m.vao);
  }
  glDeleteProgram(program_);
}

void SurfaceRenderer::draw(const Mat4& view_projection, std::span<const ColliderPlacement> placements) const {
  if (meshes_.empty()) return;
  glUseProgram(program_);
  glUniformMatrix4fv(u_view_projection_, 1, GL_FALSE, view_projection.data());
  const Vec3 light = normalized(Vec3{-0.4f, -1.0f, -0.3f});
  glUniform3f(u_light_direction_, light.x, light.y, light.z);
  glUniform3f(u_color_, 0.55f, 0.6f, 0.66f);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  for (std::size_t c = 0; c < meshes_.size(); ++c) {
    if (meshes_[c].indices == 0) continue;
    const Mat4 model = c < placements.size() ? model_matrix(placements[c]) : Mat4::identity();
    glUniformMatrix4fv(u_model_, 1, GL_FALSE, model.data());
    // The meshes wind counter-clockwise seen from outside (SurfaceMesh).
    if (meshes_[c].cut_away) {
      glEnable(GL_CULL_FACE);
      glFrontFace(GL_CCW);
      glCullFace(GL_FRONT);
    }
    glBindVertexArray(meshes_[c].vao);
    glDrawElements(GL_TRIANGLES, meshes_[c].indices, GL_UNSIGNED_INT, nullptr);
    if (meshes_[c].cut_away) glDisable(GL_CULL_FACE);
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

std::size_t SurfaceRenderer::triangles() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes_) n += static_cast<std::size_t>(m.indices) / 3;
  return n;
}

}  // namespace wisp::viewer
