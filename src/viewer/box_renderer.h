#pragma once
// The domain's box as GL_LINES, so the smoke has a frame of reference.

#include <epoxy/gl.h>

#include <memory>

#include "viewer/mat4.h"
#include "wisp/error.h"

namespace wisp::viewer {

class BoxRenderer {
 public:
  static Expected<std::unique_ptr<BoxRenderer>> create();
  ~BoxRenderer();
  BoxRenderer(const BoxRenderer&) = delete;
  BoxRenderer& operator=(const BoxRenderer&) = delete;

  void set_box(Vec3 lo, Vec3 hi);
  void draw(const Mat4& view_projection) const;

 private:
  BoxRenderer() = default;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0;
  GLint u_view_projection_ = -1, u_color_ = -1;
};

}  // namespace wisp::viewer
