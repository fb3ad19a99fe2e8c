#include "viewer/box_renderer.h"

#include <array>

#include "viewer/gl_util.h"
#include "viewer/shaders.h"

namespace wisp::viewer {

Expected<std::unique_ptr<BoxRenderer>> BoxRenderer::create() {
  std::unique_ptr<BoxRenderer> r(new BoxRenderer());
  auto program = build_program("domain box", shaders::line_vertex, shaders::line_fragment);
  if (!program) return program.error();
  r->program_ = *program;
  auto vp = uniform(r->program_, "domain box", "u_view_projection");
  if (!vp) return vp.error();
  auto color = uniform(r->program_, "domain box", "u_color");
  if (!color) return color.error();
  r->u_view_projection_ = *vp;
  r->u_color_ = *color;
  glGenVertexArrays(1, &r->vao_);
  glGenBuffers(1, &r->vbo_);
  glBindVertexArray(r->vao_);
  glBindBuffer(GL_ARRAY_BUFFER, r->vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindVertexArray(0);
  if (auto e = gl_check("creating the domain box")) return *e;
  return r;
}

BoxRenderer::~BoxRenderer() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

void BoxRenderer::set_box(Vec3 lo, Vec3 hi) {
  const std::array<Vec3, 8> c = {Vec3{lo.x, lo.y, lo.z}, Vec3{hi.x, lo.y, lo.z}, Vec3{lo.x, hi.y, lo.z},
                                 Vec3{hi.x, hi.y, lo.z}, Vec3{lo.x, lo.y, hi.z}, Vec3{hi.x, lo.y, hi.z},
                                 Vec3{lo.x, hi.y, hi.z}, Vec3{hi.x, hi.y, hi.z}};
  constexpr int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  std::array<float, 12 * 2 * 3> v{};
  std::size_t k = 0;
  for (const auto& e : edges) {
    for (int end : e) {
      v[k++] = c[static_cast<std::size_t>(end)].x;
      v[k++] = c[static_cast<std::size_t>(end)].y;
      v[k++] = c[static_cast<std::size_t>(end)].z;
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sizeof(v)), v.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void BoxRenderer::draw(const Mat4& view_projection) const {
  glUseProgram(program_);
  glUniformMatrix4fv(u_view_projection_, 1, GL_FALSE, view_projection.data());
  glUniform3f(u_color_, 0.38f, 0.4f, 0.46f);
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(vao_);
  glDrawArrays(GL_LINES, 0, 24);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace wisp::viewer
