#include "viewer/gl_util.h"

#include <fmt/format.h>

#include <vector>

namespace wisp::viewer {
namespace {

Error gl_error(std::string message) { return Error{Error::Kind::invalid_input, "OpenGL", std::move(message)}; }

std::string info_log(GLuint object, bool program) {
  GLint length = 0;
  if (program) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
  if (program) {
    glGetProgramInfoLog(object, static_cast<GLsizei>(log.size()), nullptr, log.data());
  } else {
    glGetShaderInfoLog(object, static_cast<GLsizei>(log.size()), nullptr, log.data());
  }
  std::string text(log.data());
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  // One line: the CLI reports an error as one.
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  return text;
}

Expected<GLuint> compile(GLenum type, const std::string& name, const char* source) {
  const GLuint s = glCreateShader(type);
  if (s == 0) return gl_error(fmt::format("cannot create the {} shader", name));
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(s, false);
    glDeleteShader(s);
    return gl_error(fmt::format("the {} {} shader does not compile: {}", name,
                                type == GL_VERTEX_SHADER ? "vertex" : "fragment", log));
  }
  return s;
}

}  // namespace

std::string gl_error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY (the graphics memory is full: fewer particles may fit)";
    default: return fmt::format("0x{:04x}", e);
  }
}

Status gl_check(const std::string& what) {
  std::string names;
  // Bounded: a lost context can report errors forever.
  for (int k = 0; k < 16; ++k) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    if (!names.empty()) names += ", ";
    names += gl_error_name(e);
  }
  if (names.empty()) return std::nullopt;
  return gl_error(fmt::format("{} failed: {}", what, names));
}

Expected<GLuint> build_program(const std::string& name, const char* vertex_source, const char* fragment_source) {
  auto vs = compile(GL_VERTEX_SHADER, name, vertex_source);
  if (!vs) return vs.error();
  auto fs = compile(GL_FRAGMENT_SHADER, name, fragment_source);
  if (!fs) {
    glDeleteShader(*vs);
    return fs.error();
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, *vs);
  glAttachShader(p, *fs);
  glLinkProgram(p);
  // The program keeps what it needs; the shader objects can go.
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(p, true);
    glDeleteProgram(p);
    return gl_error(fmt::format("the {} shaders do not link: {}", name, log));
  }
  if (auto e = gl_check("building the " + name + " shaders")) {
    glDeleteProgram(p);
    return *e;
  }
  return p;
}

Expected<GLint> uniform(GLuint program, const std::string& program_name, const char* name) {
  const GLint at = glGetUniformLocation(program, name);
  if (at < 0) return gl_error(fmt::format("the {} shaders have no uniform \"{}\"", program_name, name));
  return at;
}

}  // namespace wisp::viewer
