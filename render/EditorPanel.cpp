// The Editor tab and the editor's mouse on the board: tools, the selection, the live map check and the
// history.
#include "render/WorkbenchWindow.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <string>

#include "render/Widgets.h"
#include "render/WorkbenchUi.h"

namespace eurosim::render {

using workbench::Panel;

void WorkbenchWindow::editor_tab() {
  workbench::MapEditor& ed = model_.editor();
  const Map& map = ed.map();
  ImGui::Text("%s%s", ed.path().empty() ? "untitled" : ed.path().c_str(), ed.dirty() ? "  (unsaved)" : "");
  if (ImGui::Button("Save")) {
    const std::string error = model_.command("save");
    model_.report(!error.empty(), error.empty() ? "saved " + ed.path() : error);
  }
  ImGui::SameLine();
  if (ImGui::Button("Save as...")) {
    ui_->save_as_dialog = true;
    ui_->save_as_path = ed.path();
  }
  ImGui::SameLine();
  if (ImGui::Button("Undo") && ed.can_undo()) model_.command("undo");
  ImGui::SameLine();
  if (ImGui::Button("Redo") && ed.can_redo()) model_.command("redo");
  if (ImGui::Button("New field map")) ui_->pending = Ui::Pending::NewField;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  ImGui::InputText("##preset", &ui_->grid_preset);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::InputInt("##gseed", &ui_->grid_seed);
  ImGui::SameLine();
  if (ImGui::Button("New grid map")) ui_->pending = Ui::Pending::NewGrid;
  float snap = static_cast<float>(ed.snap_step_mm());
  ImGui::SetNextItemWidth(100);
  if (ImGui::InputFloat("snap (mm, 0 off)", &snap, 5.0f, 10.0f, "%.0f")) ed.set_snap_step_mm(snap);

  ImGui::Separator();
  int tool = static_cast<int>(ui_->tool);
  if (map.kind == MapKind::Field) {
    ImGui::RadioButton("select / drag", &tool, 0);
    ImGui::SameLine();
    ImGui::RadioButton("add element", &tool, 1);
    ImGui::SameLine();
    ImGui::RadioButton("add waypoint", &tool, 2);
    ImGui::RadioButton("add obstacle", &tool, 4);
    ImGui::SameLine();
    ImGui::RadioButton("add zone", &tool, 5);
    if (tool == 4 || tool == 5) {
      ImGui::SetNextItemWidth(160);
      ImGui::InputFloat2("size (mm)", ui_->new_size_mm, "%.0f");
    }
    if (tool == 5) {
      ImGui::SetNextItemWidth(140);
      ImGui::Combo("role", &ui_->zone_role, "starting_area\0cinema\0building_area\0basket\0stairway\0forbidden\0");
      ImGui::SameLine();
      ImGui::SetNextItemWidth(90);
      ImGui::Combo("team##zone", &ui_->zone_team, "yellow\0green\0common\0");
    }
    if (tool == 1) {
      static const char* const kTypes[] = {"stand", "cup", "bulb", "popcorn", "popcorn_machine", "clapperboard", "carpet"};
      static const char* const kTeams[] = {"yellow", "green", "common"};
      ImGui::SetNextItemWidth(140);
      ImGui::Combo("type", &ui_->add_type, kTypes, 7);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(90);
      ImGui::Combo("team", &ui_->add_team, kTeams, 3);
    }
    if (map.opponent) {
      int b = map.opponent->behaviour == OpponentBehaviour::Patrol ? 1 : 0;
      ImGui::SetNextItemWidth(120);
      if (ImGui::Combo("opponent behaviour", &b, "static\0patrol\0")) {
        model_.command(std::string("edit behaviour ") + (b == 1 ? "patrol" : "static"));
      }
      ImGui::TextDisabled("%zu patrol waypoints (drag them; add with the tool)", map.opponent->waypoints_mm.size());
    }
  } else {
    ImGui::RadioButton("select", &tool, 0);
    ImGui::SameLine();
    ImGui::RadioButton("paint", &tool, 3);
    if (tool == 3) {
      ImGui::SetNextItemWidth(120);
      ImGui::Combo("cell", &ui_->paint_kind, "free\0blocked\0box\0stand\0start\0opponent\0");
    }
  }
  ui_->tool = static_cast<Ui::Tool>(tool);

  ImGui::Separator();
  if (model_.selection) {
    const workbench::PickHit& h = *model_.selection;
    ImGui::Text("selected: %s %s", h.name.empty() ? "waypoint" : h.name.c_str(),
                h.kind == workbench::PickKind::Waypoint ? std::to_string(h.index).c_str() : "");
    if (h.kind == workbench::PickKind::Element) {
      const ElementId id = map.find_element(h.name);
      if (id.index < map.elements.size()) {
        const Element& e = map.element(id);
        ImGui::Text("%s, %s, at (%s, %s) mm", to_string(e.type), to_string(e.team), num(e.position_mm.x, 0).c_str(),
                    num(e.position_mm.y, 0).c_str());
      }
      if (ImGui::Button("Mirror to the other team")) model_.command("edit mirror " + h.name);
      ImGui::SameLine();
      if (ImGui::Button("Delete (Del)")) {
        model_.command("edit delete " + h.name);
        model_.selection.reset();
      }
    } else if ((h.kind == workbench::PickKind::Obstacle || h.kind == workbench::PickKind::Zone) &&
               ImGui::Button(h.kind == workbench::PickKind::Obstacle ? "Delete obstacle" : "Delete zone")) {
      model_.command((h.kind == workbench::PickKind::Obstacle ? "edit obstacle-delete " : "edit zone-delete ") + h.name);
      model_.selection.reset();
    } else if (h.kind == workbench::PickKind::Zone && ImGui::Button("Mirror zone to the other team")) {
      model_.command("edit mirror " + h.name);
    } else if (h.kind == workbench::PickKind::RobotStart || h.kind == workbench::PickKind::Opponent) {
      // The start heading, in degrees.
      Pose start = map.opponent && h.kind == workbench::PickKind::Opponent ? map.opponent->start : Pose{};
      for (const RobotSpec& r : map.robots) {
        if (h.kind == workbench::PickKind::RobotStart && r.name == h.name) start = r.start;
      }
      float deg = static_cast<float>(start.theta_rad * 180.0 / 3.14159265358979323846);
      ImGui::SetNextItemWidth(200);
      if (ImGui::SliderFloat("heading (deg)", &deg, -180.0f, 180.0f, "%.0f")) {
        start.theta_rad = deg * 3.14159265358979323846 / 180.0;
        if (h.kind == workbench::PickKind::Opponent) ed.set_opponent_start(start);
        else ed.set_robot_start(h.name, start);
      }
    } else if (h.kind == workbench::PickKind::Waypoint && ImGui::Button("Delete waypoint")) {
      model_.command("edit waypoint-delete " + std::to_string(h.index));
      model_.selection.reset();
    }
  } else {
    ImGui::TextDisabled("click on the board to select, drag to move");
  }

  ImGui::Separator();
  const std::vector<std::string> problems = ed.diagnostic_lines();
  if (problems.empty()) {
    ImGui::TextColored(im4(kOkText), "map check: valid");
  } else {
    ImGui::TextColored(im4(kErrorText), "map check: %zu problem(s)", problems.size());
    for (const std::string& p : problems) ImGui::TextWrapped("%s", p.c_str());
  }
  // Not errors: such a map plays, but not the same for both colours (Mirror to the other team fixes a part).
  const std::vector<std::string> lonely = ed.mirror_warnings();
  if (!lonely.empty()) {
    ImGui::TextColored(im4(kWarningText), "mirror check: %zu warning(s)", lonely.size());
    for (const std::string& w : lonely) ImGui::TextWrapped("%s", w.c_str());
  }
  ImGui::Separator();
  const auto labels = ed.undo_labels();
  ImGui::TextDisabled("history (%zu):", labels.size());
  for (std::size_t i = labels.size(); i-- > 0 && labels.size() - i <= 8;) ImGui::BulletText("%s", labels[i].c_str());
}

void WorkbenchWindow::editor_mouse() {
  if (model_.panel != Panel::Editor) return;
  workbench::MapEditor& ed = model_.editor();
  const BoardView::LeftButton& left = board_.left();
  const auto at = board_.mouse_field();
  if (!at) return;
  const double tolerance = 8.0 / board_.view().scale_px_per_unit();
  const Map& map = ed.map();
  if (left.pressed) {
    switch (ui_->tool) {
      case Ui::Tool::Select: {
        const auto hits = ed.pick(*at, tolerance);
        model_.selection = hits.empty() ? std::nullopt : std::optional<workbench::PickHit>(hits.front());
        ui_->dragging = model_.selection.has_value() && map.kind == MapKind::Field;
        if (ui_->dragging) ed.begin_group("drag " + (model_.selection->name.empty() ? std::string("waypoint") : model_.selection->name));
        break;
      }
      case Ui::Tool::AddElement: {
        static const ElementType kTypes[] = {ElementType::Stand, ElementType::Cup, ElementType::Bulb, ElementType::Popcorn,
                                             ElementType::PopcornMachine, ElementType::Clapperboard, ElementType::Carpet};
        static const Team kTeams[] = {Team::Yellow, Team::Green, Team::Common};
        const workbench::EditResult r = ed.add_element(kTypes[ui_->add_type], kTeams[ui_->add_team], *at);
        if (!r.ok) model_.report(true, r.message);
        break;
      }
      case Ui::Tool::AddWaypoint: {
        const workbench::EditResult r = ed.add_waypoint(*at);
        if (!r.ok) model_.report(true, r.message);
        break;
      }
      case Ui::Tool::AddObstacle:
      case Ui::Tool::AddZone: {
        static const ZoneRole kRoles[] = {ZoneRole::StartingArea, ZoneRole::Cinema, ZoneRole::BuildingArea,
                                          ZoneRole::Basket, ZoneRole::Stairway, ZoneRole::Forbidden};
        static const Team kTeams[] = {Team::Yellow, Team::Green, Team::Common};
        const Vec2 size{ui_->new_size_mm[0], ui_->new_size_mm[1]};
        const workbench::EditResult r = ui_->tool == Ui::Tool::AddObstacle
                                            ? ed.add_obstacle(*at, size)
                                            : ed.add_zone(kRoles[ui_->zone_role], kTeams[ui_->zone_team], *at, size);
        if (!r.ok) model_.report(true, r.message);
        break;
      }
      case Ui::Tool::Paint: {
        const Cell c{static_cast<int>(std::floor(at->x)), static_cast<int>(std::floor(at->y))};
        workbench::EditResult r;
        if (ui_->paint_kind <= 3) r = ed.paint_cell(c, static_cast<workbench::GridCellKind>(ui_->paint_kind));
        else if (ui_->paint_kind == 4) r = ed.set_start_cell(c);
        else r = ed.set_grid_opponent(c);
        if (!r.ok) model_.report(true, r.message);
        break;
      }
    }
  }
  if (ui_->dragging && left.down && model_.selection) {
    const workbench::PickHit& h = *model_.selection;
    switch (h.kind) {
      case workbench::PickKind::Element: ed.move_element(h.name, *at); break;
      case workbench::PickKind::Obstacle: ed.move_obstacle(h.name, *at); break;
      case workbench::PickKind::Zone: ed.move_zone(h.name, *at); break;
      case workbench::PickKind::Waypoint: ed.move_waypoint(h.index, *at); break;
      case workbench::PickKind::Opponent: ed.set_opponent_start({*at, map.opponent ? map.opponent->start.theta_rad : 0.0}); break;
      case workbench::PickKind::RobotStart: {
        const RobotSpec* r = nullptr;
        for (const RobotSpec& spec : map.robots) r = spec.name == h.name ? &spec : r;
        ed.set_robot_start(h.name, {*at, r ? r->start.theta_rad : 0.0});
        break;
      }
      default: break;
    }
  }
  if (ui_->dragging && left.released) {
    ed.end_group();
    ui_->dragging = false;
  }
}

}  // namespace eurosim::render
