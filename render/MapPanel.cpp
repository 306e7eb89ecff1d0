// The Map tab: the map's name, kind, element counts, bounds, zoom and cursor.
#include "render/WorkbenchWindow.h"

#include <imgui.h>

#include "render/Widgets.h"
#include "render/WorkbenchUi.h"
#include "core/world/MapSummary.h"

namespace eurosim::render {

void WorkbenchWindow::map_tab() {
  const Map& map = model_.editor().map();
  const MapSummary summary = summarize_map(map);
  ImGui::TextUnformatted(map.name.c_str());
  ImGui::TextDisabled("%s", model_.editor().path().empty() ? "untitled" : model_.editor().path().c_str());
  ImGui::Text("%s map, rules %s", to_string(summary.kind), to_string(summary.rules));
  if (!map.description.empty()) ImGui::TextWrapped("%s", map.description.c_str());
  ImGui::Separator();
  if (map.kind == MapKind::Field) {
    ImGui::Text("%d elements, %d obstacles, %zu zones", summary.total_elements, static_cast<int>(summary.obstacles.size()),
                map.zones.size());
    if (ImGui::BeginTable("elements", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      for (const char* head : {"element", "yellow", "green", "common"}) ImGui::TableSetupColumn(head);
      ImGui::TableHeadersRow();
      for (int t = 0; t < kElementTypeCount; ++t) {
        const auto type = static_cast<ElementType>(t);
        if (summary.elements(type) == 0) continue;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(to_string(type));
        for (Team team : {Team::Yellow, Team::Green, Team::Common}) {
          ImGui::TableNextColumn();
          ImGui::Text("%d", summary.elements(type, team));
        }
      }
      ImGui::EndTable();
    }
    for (const std::string& r : summary.robots) ImGui::BulletText("%s", r.c_str());
    if (!summary.opponent.empty()) ImGui::BulletText("%s", summary.opponent.c_str());
    ImGui::Text("max score: yellow %d, green %d", summary.max_score[0].total, summary.max_score[1].total);
  } else {
    const GridSpec& g = map.grid;
    ImGui::Text("%d x %d cells, %zu blocked", g.width_cells, g.height_cells, g.blocked.size());
    ImGui::Text("%zu boxes, %zu stands, capacity %d", g.boxes.size(), g.stands.size(), g.capacity);
    ImGui::Text("best Gs %s, best Pf %s", num(summary.grid_bound.game_score, 0).c_str(), num(summary.grid_bound.performance, 1).c_str());
  }
  ImGui::Separator();
  ImGui::Text("zoom %s %%", num(board_.zoom() * 100.0, 0).c_str());
  if (const auto p = board_.cursor_field()) {
    const bool field = map.kind == MapKind::Field;
    ImGui::Text("cursor (%s, %s) %s", num(p->x, field ? 0 : 1).c_str(), num(p->y, field ? 0 : 1).c_str(), field ? "mm" : "cells");
  }
  if (ImGui::Button("Fit (F)")) board_.request_fit();
  ImGui::TextDisabled("wheel: zoom, right/middle drag: pan, F1: help");
}

}  // namespace eurosim::render
