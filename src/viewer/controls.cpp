#include "viewer/controls.h"

#include <imgui.h>

#include <utility>
#include <vector>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace wisp::viewer {

namespace {

// One window a process: what arrived since the last frame read it. Keys and
// drags are queued as their events arrive, not read from the state at the
// next frame, so that a key tapped or a drag made between two slow frames
// (500k particles draw at a few frames a second in software) still counts.
std::vector<int> g_pressed;

struct Drag {
  bool left = false;    // the left button went down over the 3D view
  bool other = false;   // the right or middle one did
  bool seen = false;    // x, y hold a cursor position
  double x = 0, y = 0;  // window pixels
  double orbit_x = 0, orbit_y = 0, pan_x = 0, pan_y = 0;
};
Drag g_drag;

GLFWkeyfun g_next_key = nullptr;
GLFWmousebuttonfun g_next_button = nullptr;
GLFWcursorposfun g_next_cursor = nullptr;

void on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
  if (action == GLFW_PRESS || (action == GLFW_REPEAT && key == GLFW_KEY_S)) g_pressed.push_back(key);
  if (g_next_key != nullptr) g_next_key(window, key, scancode, action, mods);
}

void on_button(GLFWwindow* window, int button, int action, int mods) {
  // ImGui's wish from the last frame: the cursor was over the panel then.
  const bool over_view = !ImGui::GetIO().WantCaptureMouse;
  const bool down = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) g_drag.left = down && over_view;
  if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) g_drag.other = down && over_view;
  if (g_next_button != nullptr) g_next_button(window, button, action, mods);
}

void on_cursor(GLFWwindow* window, double x, double y) {
  if (g_drag.seen) {
    const double dx = x - g_drag.x, dy = y - g_drag.y;
    if (g_drag.left) {
      g_drag.orbit_x += dx;
      g_drag.orbit_y += dy;
    } else if (g_drag.other) {
      g_drag.pan_x += dx;
      g_drag.pan_y += dy;
    }
  }
  g_drag.seen = true;
  g_drag.x = x;
  g_drag.y = y;
  if (g_next_cursor != nullptr) g_next_cursor(window, x, y);
}

}  // namespace

void queue_input(GLFWwindow* window) {
  g_next_key = glfwSetKeyCallback(window, on_key);
  g_next_button = glfwSetMouseButtonCallback(window, on_button);
  g_next_cursor = glfwSetCursorPosCallback(window, on_cursor);
}

KeyActions read_keys() {
  KeyActions k;
  const std::vector<int> pressed = std::exchange(g_pressed, {});
  if (ImGui::GetIO().WantCaptureKeyboard) return k;
  for (int key : pressed) {
    k.play_pause |= key == GLFW_KEY_SPACE;
    k.step |= key == GLFW_KEY_S;
    k.reset |= key == GLFW_KEY_R;
    k.frame_smoke |= key == GLFW_KEY_F;
    k.screenshot |= key == GLFW_KEY_P;
  }
  return k;
}

bool drive_camera(OrbitCamera& camera, const Viewport& viewport, float scale) {
  // A drag's motion counts only when it began over the view (on_button).
  const Drag drag = g_drag;
  g_drag.orbit_x = g_drag.orbit_y = g_drag.pan_x = g_drag.pan_y = 0;
  bool moved = false;
  if (drag.orbit_x != 0 || drag.orbit_y != 0) {
    camera.orbit(static_cast<float>(drag.orbit_x), static_cast<float>(drag.orbit_y));
    moved = true;
  }
  if (drag.pan_x != 0 || drag.pan_y != 0) {
    camera.pan(static_cast<float>(drag.pan_x), static_cast<float>(drag.pan_y),
               static_cast<int>(static_cast<float>(viewport.height) / scale));
    moved = true;
  }
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureMouse && io.MouseWheel != 0) {
    camera.zoom(io.MouseWheel);
    moved = true;
  }
  return moved;
}

}  // namespace wisp::viewer
