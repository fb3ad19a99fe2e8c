#include "viewer/controls.h"

#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace wisp::viewer {

KeyActions read_keys() {
  KeyActions k;
  if (ImGui::GetIO().WantCaptureKeyboard) return k;
  // The GLFW backend of this ImGui keeps key state indexed by GLFW key codes.
  k.play_pause = ImGui::IsKeyPressed(GLFW_KEY_SPACE, false);
  k.step = ImGui::IsKeyPressed(GLFW_KEY_S, true);
  k.reset = ImGui::IsKeyPressed(GLFW_KEY_R, false);
  k.frame_smoke = ImGui::IsKeyPressed(GLFW_KEY_F, false);
  k.screenshot = ImGui::IsKeyPressed(GLFW_KEY_P, false);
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
