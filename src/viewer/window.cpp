#include "viewer/window.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <cstdlib>

namespace wisp::viewer {
namespace {

// GLFW reports why a call failed through a callback, not the return value.
std::string g_last_glfw_error;

extern "C" void remember_glfw_error(int code, const char* message) {
  (void)code;
  g_last_glfw_error = message != nullptr ? message : "unknown error";
}

Error window_error(const std::string& why) {
  return Error{Error::Kind::invalid_input, "", "cannot open a window: " + why};
}

constexpr const char* kNoDisplay = "no display (set DISPLAY, or run under xvfb-run)";

}  // namespace

Expected<std::unique_ptr<Window>> Window::open(int width, int height, const std::string& title) {
  glfwSetErrorCallback(remember_glfw_error);
  // Asked first: GLFW's own message for it names only its variable.
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
    return window_error(kNoDisplay);
  }
  if (glfwInit() != GLFW_TRUE) {
    const bool no_display = g_last_glfw_error.find("isplay") != std::string::npos;
    return window_error(no_display ? fmt::format("{}: {}", kNoDisplay, g_last_glfw_error) : g_last_glfw_error);
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  // Screenshots read the framebuffer back: no multisampling to resolve.
  glfwWindowHint(GLFW_SAMPLES, 0);
  GLFWwindow* w = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (w == nullptr) {
    const std::string why = g_last_glfw_error;
    glfwTerminate();
    return window_error(fmt::format("{} (the viewer needs OpenGL 3.3 core profile)", why));
  }
  glfwMakeContextCurrent(w);
  std::unique_ptr<Window> window(new Window(w));
  if (epoxy_gl_version() < 33) {
    return window_error(fmt::format("OpenGL {}.{} is available; the viewer needs 3.3 core profile",
                                    epoxy_gl_version() / 10, epoxy_gl_version() % 10));
  }
  return window;
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void Window::swap() const { glfwSwapBuffers(window_); }
void Window::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

float Window::content_scale() const {
  int fw = 0, fh = 0, ww = 0, wh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  glfwGetWindowSize(window_, &ww, &wh);
  return ww > 0 ? static_cast<float>(fw) / static_cast<float>(ww) : 1.0f;
}

void Window::set_vsync(bool on) const { glfwSwapInterval(on ? 1 : 0); }

}  // namespace wisp::viewer
