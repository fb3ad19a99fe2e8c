#pragma once
// The window and its OpenGL 3.3 core context. Opening it is where a machine
// without a display, or without OpenGL 3.3, is found out: both become an
// Error that says what to do, never a crash.

#include <memory>
#include <string>

#include "wisp/error.h"

struct GLFWwindow;

namespace wisp::viewer {

class Window {
 public:
  static Expected<std::unique_ptr<Window>> open(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool should_close() const;
  void swap() const;
  // Framebuffer pixels, and framebuffer pixels per window pixel.
  void framebuffer_size(int& width, int& height) const;
  float content_scale() const;
  // Drawing as fast as possible (benchmarks) or once per display refresh.
  void set_vsync(bool on) const;

 private:
  explicit Window(GLFWwindow* w) : window_(w) {}
  GLFWwindow* window_;
};

}  // namespace wisp::viewer
