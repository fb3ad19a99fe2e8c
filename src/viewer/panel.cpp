#include "viewer/panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <array>
#include <string_view>
#include <utility>

#include "viewer/layout.h"
#include "viewer/legend.h"
#include "viewer/scene_editor.h"
#include "viewer/settings.h"
#include "viewer/widgets.h"
#include "wisp/io.h"
#include "wisp/scene_load.h"

namespace wisp::viewer {
namespace {

const ImVec4 kRed(1.0f, 0.42f, 0.38f, 1.0f);
const ImVec4 kYellow(1.0f, 0.85f, 0.35f, 1.0f);
const ImVec4 kGreen(0.55f, 0.9f, 0.55f, 1.0f);

void wrapped(const ImVec4& color, const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, color);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

}  // namespace

Panel::Panel(const SceneDef& scene, bool live) : edited_(scene), live_(live), save_path_(edited_scene_path(scene)) {}

PanelActions Panel::draw(const PanelInput& in, ViewSettings& view) {
  PanelActions act;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(kPanelWidth), io.DisplaySize.y));
  constexpr ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
  ImGui::Begin(live_ ? "wisp: live simulation" : "wisp: playback", nullptr, flags);
  ImGui::PushItemWidth(-170.0f);  // room for the labels, which carry units
  ImGui::TextWrapped("%s", edited_.name.c_str());
  draw_controls(in, act);
  draw_statistics(in);
  draw_view(in, view, act);
  draw_files(act);
  draw_settings();
  if (ImGui::CollapsingHeader("Keys and mouse")) {
    ImGui::TextWrapped(
        "space play/pause, S step, R reset, F frame the smoke, P screenshot.\n"
        "Left drag orbits, right or middle drag pans, the wheel zooms.");
  }
  ImGui::PopItemWidth();
  ImGui::End();
  return act;
}

void Panel::draw_controls(const PanelInput& in, PanelActions& act) {
  const bool playing = live_ ? (in.sim != nullptr && in.sim->playing) : in.playing;
  if (ImGui::Button(playing ? "Pause" : "Play", ImVec2(80, 0))) act.play_pause = true;
  ImGui::SameLine();
  if (live_) {
    if (ImGui::Button("Step", ImVec2(80, 0))) act.step = true;
    ImGui::SameLine();
    if (ImGui::Button("Reset", ImVec2(80, 0))) act.reset = true;
  }
  if (!live_ && in.frames != nullptr && !in.frames->empty()) {
    int index = static_cast<int>(in.frame_index);
    const int last = static_cast<int>(in.frames->size()) - 1;
    const int number = (*in.frames)[std::min(in.frame_index, in.frames->size() - 1)];
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::SliderInt("##timeline", &index, 0, last, ("frame " + std::to_string(number)).c_str(),
                         ImGuiSliderFlags_AlwaysClamp)) {
      act.seek = static_cast<std::size_t>(index);
    }
    if (!in.playback_error.empty()) wrapped(kRed, in.playback_error);
  }
  if (in.sim != nullptr) {
    const SimStatus& s = *in.sim;
    if (s.building) wrapped(kYellow, "building the world...");
    if (s.applying) wrapped(kYellow, "applying the edited settings...");
    if (s.error) wrapped(kRed, s.error->text() + " (R resets)");
    if (!s.notice.empty()) wrapped(s.reset_pending ? kYellow : kGreen, s.notice);
    for (const std::string& w : s.warnings) wrapped(kYellow, w);
  }
  if (!settings_error_.empty()) wrapped(kRed, "running on the previous settings: " + settings_error_);
}

void Panel::draw_statistics(const PanelInput& in) const {
  if (!ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const Snapshot* s = in.snapshot;
  if (s == nullptr) {
    ImGui::TextUnformatted("waiting for the first state...");
    return;
  }
  ImGui::Text("t = %.4f s   frame %d", s->time, s->frame);
  ImGui::Text("particles %zu", s->count);
  ImGui::Text("draw %.1f fps", in.draw_fps);
  if (!live_) return;
  ImGui::Text("dt = %.3g s   steps %llu", s->last_dt, static_cast<unsigned long long>(s->steps));
  ImGui::Text("%.1f steps/s   %.1f neighbours", s->steps_per_second, s->mean_neighbours);
  const Profile& p = s->profile;
  if (p.steps == 0 || !ImGui::BeginTable("stages", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    return;
  }
  ImGui::TableSetupColumn("stage");
  ImGui::TableSetupColumn("ms/step");
  ImGui::TableSetupColumn("share");
  ImGui::TableHeadersRow();
  const double total = std::max(p.total(), 1e-12);
  for (std::size_t k = 0; k < stage_names.size(); ++k) {
    const std::string name(stage_names[k]);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%.3f", 1e3 * p.seconds[k] / static_cast<double>(p.steps));
    ImGui::TableNextColumn();
    ImGui::ProgressBar(static_cast<float>(p.seconds[k] / total), ImVec2(-1.0f, 0.0f));
  }
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("step");
  ImGui::TableNextColumn();
  ImGui::Text("%.3f", 1e3 * total / static_cast<double>(p.steps));
  ImGui::EndTable();
}

void Panel::draw_view(const PanelInput& in, ViewSettings& view, PanelActions& act) const {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  std::vector<std::string_view> modes(kBasicColorModes.begin(), kBasicColorModes.end());
  if (in.snapshot != nullptr) modes = color_modes(*in.snapshot);
  const auto at = std::find(modes.begin(), modes.end(), view.color);
  int color = at == modes.end() ? -1 : static_cast<int>(at - modes.begin());
  if (widgets::choose("color by", color, modes)) view.color = std::string(modes[static_cast<std::size_t>(color)]);
  if (in.snapshot != nullptr && in.snapshot->count > 0) draw_legend(in.legend);
  if (in.snapshot != nullptr && !in.snapshot->air.empty()) ImGui::Checkbox("show air", &view.show_air);
  constexpr std::array<std::string_view, 2> blends = {"additive", "alpha (sorted)"};
  int blend = static_cast<int>(view.blend);
  if (widgets::choose("blending", blend, blends)) view.blend = static_cast<Blend>(blend);
  widgets::edit("size (spacings)", view.size, 0.1f, 20.0f, "%.2f");
  widgets::edit("opacity", view.opacity, 0.0f, 1.0f, "%.2f");
  if (ImGui::Button("Frame the smoke (F)")) act.frame_smoke = true;
}

void Panel::draw_files(PanelActions& act) {
  if (!ImGui::CollapsingHeader("Files", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (ImGui::Button("Save screenshot (P)")) act.screenshot = true;
  if (live_) {
    ImGui::InputText("##scene path", &save_path_);
    ImGui::SameLine();
    if (ImGui::Button("Save settings")) save_settings();
  }
  ImGui::InputText("##recording", &record_folder_);
  ImGui::SameLine();
  if (ImGui::Checkbox("Record", &recording_) && recording_) {
    message_ = "recording each new frame to " + record_folder_ + "/frame_NNNNN.png";
    message_is_error_ = false;
  }
  if (!message_.empty()) wrapped(message_is_error_ ? kRed : kGreen, message_);
}

void Panel::save_settings() {
  auto valid = validate_settings(edited_);
  if (!valid) {
    tell("not saved: " + valid.error().text(), true);
    return;
  }
  if (Status e = write_file_atomic(save_path_, scene_to_json(*valid))) {
    tell("not saved: " + e->text(), true);
    return;
  }
  tell("settings saved to " + save_path_, false);
}

void Panel::draw_settings() {
  if (!live_) ImGui::TextDisabled("the run's settings (read-only)");
  ImGui::BeginDisabled(!live_);
  bool changed = false;
  changed |= edit_solver(edited_.solver);
  changed |= edit_environment(edited_.ambient, edited_.domain);
  changed |= edit_compositions(edited_.compositions);
  changed |= edit_emitters(edited_.emitters, edited_.compositions);
  changed |= edit_materials(edited_.colliders);
  ImGui::EndDisabled();
  dirty_ |= changed && live_;
  // Checked once the drag or the typing ends: every world rebuilt for a
  // value on its way somewhere else would be thrown away.
  if (dirty_ && !ImGui::IsAnyItemActive()) {
    dirty_ = false;
    auto valid = validate_settings(edited_);
    if (valid) {
      settings_error_.clear();
      ready_ = std::move(*valid);
    } else {
      settings_error_ = valid.error().text();
    }
  }
}

std::optional<SceneDef> Panel::take_settings() { return std::exchange(ready_, std::nullopt); }

void Panel::tell(std::string message, bool error) {
  message_ = std::move(message);
  message_is_error_ = error;
}

void Panel::stop_recording(std::string why) {
  recording_ = false;
  tell(std::move(why), true);
}

}  // namespace wisp::viewer
