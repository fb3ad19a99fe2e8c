#pragma once
// OpenGL errors as wisp errors: what failed, in words, never a silent black
// window.

#include <epoxy/gl.h>

#include <string>

#include "wisp/error.h"

namespace wisp::viewer {

// GL_INVALID_OPERATION and friends by name.
std::string gl_error_name(GLenum e);
// Drains the GL error queue; an Error naming `what` when anything was queued.
Status gl_check(const std::string& what);
// A linked program from vertex and fragment sources; the compiler's log on failure.
Expected<GLuint> build_program(const std::string& name, const char* vertex_source, const char* fragment_source);
// A uniform's location; an error when the linked program lacks it (a typo
// would otherwise leave it silently unset).
Expected<GLint> uniform(GLuint program, const std::string& program_name, const char* name);

}  // namespace wisp::viewer
