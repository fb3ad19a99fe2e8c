#pragma once
// Collider surfaces: each tessellated once, in its rest frame, and placed
// every frame by a model matrix from its ColliderPlacement, so a moving
// collider moves without re-uploading anything. A container is drawn cut
// away: only its walls facing away from the camera (the far side of what it
// holds), as the renderer draws it.

#include <epoxy/gl.h>

#include <memory>
#include <span>
#include <vector>

#include "viewer/mat4.h"
#include "wisp/error.h"
#include "wisp/geometry.h"

namespace wisp::viewer {

// The matrix that takes rest-frame points where `p` puts them.
Mat4 model_matrix(const ColliderPlacement& p);

class SurfaceRenderer {
 public:
  // cut_away[c]: mesh c is a container's, drawn without the walls that face
  // the camera, so that what it holds shows.
  static Expected<std::unique_ptr<SurfaceRenderer>> create(const std::vector<SurfaceMesh>& meshes,
                                                           const std::vector<bool>& cut_away);
  ~SurfaceRenderer();
  SurfaceRenderer(const SurfaceRenderer&) = delete;
  SurfaceRenderer& operator=(const SurfaceRenderer&) = delete;

  // One placement per mesh; a mesh without one stays at rest.
  void draw(const Mat4& view_projection, std::span<const ColliderPlacement> placements) const;
  std::size_t triangles() const;

 private:
  SurfaceRenderer() = default;
  struct Mesh {
    GLuint vao = 0, positions = 0, normals = 0, ibo = 0;
    GLsizei indices = 0;
    bool cut_away = false;
  };
  GLuint program_ = 0;
  GLint u_view_projection_ = -1, u_model_ = -1, u_color_ = -1, u_light_direction_ = -1;
  std::vector<Mesh> meshes_;
};

}  // namespace wisp::viewer
