#pragma once
// Dear ImGui on the window: its context and the GLFW and OpenGL 3 backends.

#include <memory>

#include "wisp/error.h"

struct GLFWwindow;

namespace wisp::viewer {

class Gui {
 public:
  static Expected<std::unique_ptr<Gui>> create(GLFWwindow* window);
  ~Gui();
  Gui(const Gui&) = delete;
  Gui& operator=(const Gui&) = delete;

  void begin_frame() const;
  // Draws what the frame's widgets built, over the 3D view.
  void end_frame() const;

 private:
  Gui() = default;
  bool glfw_backend_ = false, gl_backend_ = false;
};

}  // namespace wisp::viewer
