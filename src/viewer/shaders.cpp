#include "viewer/shaders.h"

namespace wisp::viewer::shaders {

// Point sprites sized as spheres of u_world_size metres: a length s at view
// depth z covers s * P[1][1] * (H / 2) / z pixels. A sprite that would be
// under a pixel is drawn at one pixel with its opacity scaled by the area it
// should have covered, so distant smoke thins instead of flickering.
const char* const particle_vertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform float u_world_size;
uniform float u_viewport_height;
uniform float u_max_point_size;
uniform float u_opacity;
out vec4 v_color;
void main() {
  vec4 eye = u_view * vec4(a_position, 1.0);
  gl_Position = u_projection * eye;
  float size = u_world_size * u_projection[1][1] * 0.5 * u_viewport_height / max(-eye.z, 1e-6);
  gl_PointSize = clamp(size, 1.0, u_max_point_size);
  float coverage = min(size * size, 1.0);
  v_color = vec4(a_color.rgb, a_color.a * u_opacity * coverage);
}
)";

// A soft round falloff, (1 - r^2)^2, so overlapping sprites read as a
// continuous medium rather than discs. The output is premultiplied, which
// serves both blend modes: (ONE, ONE) adds, (ONE, ONE_MINUS_SRC_ALPHA) layers.
const char* const particle_fragment = R"(#version 330 core
in vec4 v_color;
out vec4 o_color;
void main() {
  vec2 d = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(d, d);
  if (r2 >= 1.0) discard;
  float falloff = (1.0 - r2) * (1.0 - r2);
  float a = v_color.a * falloff;
  o_color = vec4(v_color.rgb * a, a);
}
)";

// Collider surfaces in their rest frame, placed by u_model (a rigid motion,
// so its upper 3x3 also turns the normals).
const char* const surface_vertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view_projection;
uniform mat4 u_model;
out vec3 v_normal;
void main() {
  gl_Position = u_view_projection * u_model * vec4(a_position, 1.0);
  v_normal = mat3(u_model) * a_normal;
}
)";

// Lambert plus ambient from a fixed light; both faces lit alike, since open
// meshes and shells show their inside.
const char* const surface_fragment = R"(#version 330 core
in vec3 v_normal;
uniform vec3 u_color;
uniform vec3 u_light_direction;
out vec4 o_color;
void main() {
  float lambert = abs(dot(normalize(v_normal), -u_light_direction));
  o_color = vec4(u_color * (0.3 + 0.7 * lambert), 1.0);
}
)";

const char* const line_vertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_view_projection;
void main() { gl_Position = u_view_projection * vec4(a_position, 1.0); }
)";

const char* const line_fragment = R"(#version 330 core
uniform vec3 u_color;
out vec4 o_color;
void main() { o_color = vec4(u_color, 1.0); }
)";

}  // namespace wisp::viewer::shaders
