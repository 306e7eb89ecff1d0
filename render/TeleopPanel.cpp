// The Live tab's teleop section: connect to a MotorController, the emergency stop, the keys (armed only by
// the checkbox; never while a text field takes the keyboard), the robot's reported state and its actuators.
// The rules are TeleopSession's and TeleopController's; this file turns keys and clicks into its input.
#include "render/WorkbenchWindow.h"

#include <SDL.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <string>

#include "render/TeleopKeys.h"
#include "render/Widgets.h"
#include "render/WorkbenchUi.h"

namespace eurosim::render {
namespace {

/// The emergency stop button's fill (the screenshot test looks for it).
constexpr Rgba kEstopRed{200, 30, 30};

/// The ImGui 1.86 SDL backend indexes io.KeysDown by SDL scancode.
bool down(SDL_Scancode key) { return ImGui::IsKeyDown(static_cast<int>(key)); }

/// This frame's teleop keys (Esc: pressed now, not repeated).
TeleopKeys keys_now() {
  TeleopKeys k;
  k.space = down(SDL_SCANCODE_SPACE);
  k.up = down(SDL_SCANCODE_UP);
  k.down = down(SDL_SCANCODE_DOWN);
  k.left = down(SDL_SCANCODE_LEFT);
  k.right = down(SDL_SCANCODE_RIGHT);
  k.w = down(SDL_SCANCODE_W);
  k.a = down(SDL_SCANCODE_A);
  k.s = down(SDL_SCANCODE_S);
  k.d = down(SDL_SCANCODE_D);
  k.escape_pressed = ImGui::IsKeyPressed(static_cast<int>(SDL_SCANCODE_ESCAPE), false);
  return k;
}

}  // namespace

std::optional<telemetry::TeleopInput> teleop_input_from_keys(const TeleopKeys& k, bool armed, bool typing) {
  if (!armed || typing) return std::nullopt;
  telemetry::TeleopInput in;
  in.deadman = k.space;
  in.forward = (k.up || k.w ? 1.0 : 0.0) - (k.down || k.s ? 1.0 : 0.0);
  in.turn = (k.left || k.a ? 1.0 : 0.0) - (k.right || k.d ? 1.0 : 0.0);
  in.estop = k.escape_pressed;
  return in;
}

void WorkbenchWindow::teleop_section() {
  Ui& u = *ui_;
  ImGui::Separator();
  ImGui::TextUnformatted("Teleop: drive the robot by hand (MotorController endpoint)");
  ImGui::SetNextItemWidth(240);
  ImGui::InputText("##teleopendpoint", &u.teleop_endpoint);
  ImGui::SameLine();
  workbench::TeleopSession* t = model_.teleop();
  if (t == nullptr) {
    if (ImGui::Button("Connect##teleop")) model_.connect_teleop(u.teleop_endpoint);
    return;
  }
  if (ImGui::Button("Disconnect##teleop")) {
    model_.disconnect_teleop();
    return;
  }
  using Phase = workbench::TeleopSession::Phase;
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(im4(t->phase() == Phase::Connected ? kOkText : kErrorText), "%s", t->status_line().c_str());
  if (!t->robot_message().empty()) ImGui::TextColored(im4(kErrorText), "robot: %s", t->robot_message().c_str());
  const std::string why = t->not_driving_reason();
  if (!why.empty()) ImGui::TextColored(im4(t->estopped() ? kErrorText : kWarningText), "not driving: %s", why.c_str());
  ImGui::PopTextWrapPos();

  // The emergency stop: big, red, always there; latched until Reset.
  ImGui::PushStyleColor(ImGuiCol_Button, im4(kEstopRed));
  ImGui::PushStyleColor(ImGuiCol_ButtonHovered, im4(kEstopRed));
  ImGui::PushStyleColor(ImGuiCol_ButtonActive, im4(kEstopRed));
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 1, 1, 1));
  const bool estop_clicked = ImGui::Button(t->estopped() ? "EMERGENCY STOP (latched)##estop" : "EMERGENCY STOP  (Esc)##estop",
                                           ImVec2(-FLT_MIN, 48.0f));
  ImGui::PopStyleColor(4);
  if (estop_clicked) t->estop();
  if (t->estopped() && ImGui::Button("Reset##estop")) t->reset_estop();

  // The keys act only while armed, and never while a text field takes them (typing an endpoint).
  ImGui::Checkbox("drive with the keys: hold Space (dead-man) + arrows/WASD", &t->keys_armed);
  if (const auto input = teleop_input_from_keys(keys_now(), t->keys_armed, ImGui::GetIO().WantTextInput)) t->set_input(*input);
  const telemetry::TeleopLimits& limits = t->limits();
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("limits (map robot): %s mm/s, %s rad/s; one step of %s s queued at a time", num(limits.max_speed_mm_s, 0).c_str(),
                      num(limits.max_turn_rad_s, 1).c_str(), num(limits.lookahead_s, 2).c_str());
  ImGui::PopTextWrapPos();
  ImGui::Text("dead-man: %s", t->holding() ? "held" : "released");

  // What the robot reports (get_state).
  if (const auto& r = t->robot()) {
    const double deg = std::remainder(r->pose.theta_rad, 2.0 * 3.14159265358979323846) * 180.0 / 3.14159265358979323846;
    ImGui::Text("robot at %s, %s mm, %s deg; %s, queue %d", num(r->pose.position_mm.x, 0).c_str(), num(r->pose.position_mm.y, 0).c_str(),
                num(deg, 0).c_str(), r->driving ? "driving" : "standing", r->queue_length);
    // Actuators the robot reports: a toggle each (on: 90 degrees, off: 0).
    for (const auto& [name, angle] : r->actuators) {
      bool on = std::abs(angle) > 0.5 * workbench::kActuatorOnRad;
      if (ImGui::Checkbox((name + "##act").c_str(), &on)) {
        const std::string error = t->set_actuator(name, on ? workbench::kActuatorOnRad : 0.0);
        if (!error.empty()) model_.report(true, error);
      }
      ImGui::SameLine();
      ImGui::TextDisabled("%s rad", num(angle, 2).c_str());
    }
  }
  // Any actuator by name (a robot reports only those it was told about).
  ImGui::SetNextItemWidth(120);
  ImGui::InputText("##actname", &u.teleop_actuator);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(100);
  ImGui::InputFloat("rad##actangle", &u.teleop_angle_rad, 0.1f, 0.5f, "%.2f");
  ImGui::SameLine();
  if (ImGui::Button("Set##actuator")) {
    const std::string error = t->set_actuator(u.teleop_actuator, u.teleop_angle_rad);
    if (!error.empty()) model_.report(true, error);
  }
}

}  // namespace eurosim::render
