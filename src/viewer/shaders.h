#pragma once
// The viewer's GLSL 3.30 programs.

namespace wisp::viewer::shaders {

extern const char* const particle_vertex;
extern const char* const particle_fragment;
extern const char* const surface_vertex;
extern const char* const surface_fragment;
extern const char* const line_vertex;
extern const char* const line_fragment;

}  // namespace wisp::viewer::shaders
