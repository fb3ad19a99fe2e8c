#include "viewer/controls.h"

#include <imgui.h>

#include <utility>
#include <vector>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace wisp::viewer {

namespace {

// One window a process: the presses of the keys below since read_keys().
std::vector<int> g_pressed;
GLFWkeyfun g_next = nullptr;

void on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
  if (action == GLFW_PRESS || (action == GLFW_REPEAT && key == GLFW_KEY_S)) g_pressed.push_back(key);
  if (g_next != nullptr) g_next(window, key, scancode, action, mods);
}

}  // namespace

void queue_key_presses(GLFWwindow* window) { g_next = glfwSetKeyCallback(window, on_key); }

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
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return false;
  bool moved = false;
  const ImVec2 d = io.MouseDelta;
  // MouseDelta is huge (or NaN) on the first frame the cursor is seen.
  const bool has_delta = (d.x != 0 || d.y != 0) && d.x > -1e4f && d.x < 1e4f && d.y > -1e4f && d.y < 1e4f;
  if (has_delta && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    camera.orbit(d.x, d.y);
    moved = true;
  } else if (has_delta && (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle))) {
    camera.pan(d.x, d.y, static_cast<int>(static_cast<float>(viewport.height) / scale));
    moved = true;
  }
  if (io.MouseWheel != 0) {
    camera.zoom(io.MouseWheel);
    moved = true;
  }
  return moved;
}

}  // namespace wisp::viewer
