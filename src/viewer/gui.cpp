#include "viewer/gui.h"

#include <epoxy/gl.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

namespace wisp::viewer {

Expected<std::unique_ptr<Gui>> Gui::create(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  std::unique_ptr<Gui> g(new Gui());
  ImGuiIO& io = ImGui::GetIO();
  // No imgui.ini left in whatever folder the viewer was started from.
  io.IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0;
  g->glfw_backend_ = ImGui_ImplGlfw_InitForOpenGL(window, true);
  if (!g->glfw_backend_) return Error{Error::Kind::invalid_input, "", "cannot start the panel's window input"};
  g->gl_backend_ = ImGui_ImplOpenGL3_Init("#version 330 core");
  if (!g->gl_backend_) return Error{Error::Kind::invalid_input, "OpenGL", "cannot start the panel's renderer"};
  return g;
}

Gui::~Gui() {
  if (gl_backend_) ImGui_ImplOpenGL3_Shutdown();
  if (glfw_backend_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void Gui::begin_frame() const {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Gui::end_frame() const {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace wisp::viewer
