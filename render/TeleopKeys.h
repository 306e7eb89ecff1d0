#pragma once
/// The teleop keys of the Live tab (render/TeleopPanel.cpp), as a rule apart from ImGui so that a test can hold
/// it to its contract: hold Space (the dead-man) and drive with the arrows or WASD; Esc is the emergency stop.
#include <optional>

#include "core/telemetry/Teleop.h"

namespace eurosim::render {

/// The keys held (or, for Esc, pressed) in one frame.
struct TeleopKeys {
  bool space = false;
  bool up = false, down = false, left = false, right = false;
  bool w = false, a = false, s = false, d = false;
  bool escape_pressed = false;
};

/// The operator's input from the keys: none unless the section is armed and no text field has the keyboard
/// (`typing`: ImGui's WantTextInput). Up/W ahead, Down/S back, Left/A counter-clockwise, Right/D clockwise
/// (each pair cancels), Space the dead-man, Esc the emergency stop.
std::optional<telemetry::TeleopInput> teleop_input_from_keys(const TeleopKeys& keys, bool armed, bool typing);

}  // namespace eurosim::render
