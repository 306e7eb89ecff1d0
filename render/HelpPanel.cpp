// The help window (F1): shortcuts and workflows.
#include "render/WorkbenchWindow.h"

#include <imgui.h>

#include "render/Widgets.h"
#include "render/WorkbenchUi.h"

namespace eurosim::render {

void WorkbenchWindow::help_overlay() {
  ImGui::SetNextWindowPos(ImVec2(40, 60), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(520, 460), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Help (F1)", &model_.help_open)) {
    ImGui::TextUnformatted("Shortcuts");
    ImGui::BulletText("Space: play / pause    Right / Left: one tick forward / back    N: next decision");
    ImGui::BulletText("Ctrl+Z / Ctrl+Shift+Z: undo / redo an edit    Ctrl+S: save the map    Ctrl+O: open");
    ImGui::BulletText("F: fit the board    wheel: zoom    right or middle drag: pan    Del: delete selection");
    ImGui::BulletText("F1: this help    Ctrl+Q: quit (asks about unsaved changes)");
    ImGui::Separator();
    ImGui::TextUnformatted("Workflows");
    ImGui::TextWrapped("Watch a match: Match tab, Play. Change seed or opponent and Restart. Click an event to jump to it.");
    ImGui::TextWrapped("Step through plans: Plan tab. The plan of the current decision, the candidates with their Q-values; "
                       "click a candidate to preview its path; arrows go to earlier decisions.");
    ImGui::TextWrapped("Edit the map: Editor tab. Click to select, drag to move elements, robots, the opponent and its "
                       "waypoints. The map is checked live; the match replays the edited map when it is valid.");
    ImGui::TextWrapped("Train: Training tab. Pick grid maps and features, Train, watch the curve and the weight heat map, "
                       "Save the best run, then compare policies against the optimum.");
  }
  ImGui::End();
}

}  // namespace eurosim::render
