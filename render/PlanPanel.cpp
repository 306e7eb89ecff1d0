// The Plan tab: the plan stepper (a decision's plan, its candidates with their Q-values, a candidate's
// feature contributions).
#include "render/WorkbenchWindow.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/Widgets.h"
#include "render/WorkbenchUi.h"

namespace eurosim::render {

void WorkbenchWindow::plan_tab() {
  workbench::MatchSession* s = model_.session();
  if (s == nullptr) {
    ImGui::TextWrapped("The plan stepper follows a match: open a field map.");
    return;
  }
  const std::size_t known = s->decisions_shown();
  const int d = model_.shown_decision();
  if (d < 0) {
    ImGui::TextWrapped("No decision yet. Press > or Next decision (N).");
    return;
  }
  const match::MatchDecision& dec = s->decisions()[static_cast<std::size_t>(d)];
  if (ImGui::ArrowButton("prev", ImGuiDir_Left) && d > 0) {
    model_.selected_decision = d - 1;
    model_.selected_candidate = -1;
  }
  ImGui::SameLine();
  if (ImGui::ArrowButton("next", ImGuiDir_Right) && static_cast<std::size_t>(d + 1) < known) {
    model_.selected_decision = d + 1;
    model_.selected_candidate = -1;
  }
  ImGui::SameLine();
  ImGui::Text("decision %d of %zu: %s at %s s", d + 1, known, dec.robot.c_str(), num(dec.t).c_str());
  bool follow = model_.selected_decision < 0;
  if (ImGui::Checkbox("follow the current decision", &follow)) {
    model_.selected_decision = follow ? -1 : d;
    model_.selected_candidate = -1;
  }
  ImGui::TextDisabled("%s, %zu steps, %llu nodes expanded", goap::to_string(dec.plan.status), dec.plan.steps.size(),
                      static_cast<unsigned long long>(dec.plan.stats.expanded));
  // The plan, with the step being executed.
  const match::RobotSnapshot& ours = s->tick().ours;
  const int executing = ours.decision == d ? ours.plan_step : -1;
  if (ImGui::BeginTable("plan", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp,
                        ImVec2(0, 170))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const char* h : {"#", "action", "target", "start / dur"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < dec.plan.steps.size(); ++i) {
      const goap::PlanStep& step = dec.plan.steps[i];
      ImGui::TableNextRow();
      if (static_cast<int>(i) == executing) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, packed_abgr(theme_.colour_for(DrawRole::Path, Team::Common)));
      ImGui::TableNextColumn();
      ImGui::Text("%zu", i + 1);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(goap::to_string(step.action.kind));
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(step.target.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%s +%s s", num(step.start_time, 1, 5).c_str(), num(step.duration, 1, 4).c_str());
    }
    ImGui::EndTable();
  }
  ImGui::Separator();
  if (!dec.explanation) {
    ImGui::TextWrapped("No policy: the A* planner has no Q-values to show. Load a policy (File > Load policy).");
    return;
  }
  const goap::DecisionExplanation& e = *dec.explanation;
  ImGui::Text("%zu candidates at the first step (click to preview the path)", e.candidates.size());
  // Q bars span the candidates' range: the lowest rated one gets the shortest bar, the best the longest.
  double q_lo = std::numeric_limits<double>::infinity();
  double q_hi = -q_lo;
  for (const goap::CandidateExplanation& c : e.candidates) {
    if (!std::isfinite(c.q)) continue;
    q_lo = std::min(q_lo, c.q);
    q_hi = std::max(q_hi, c.q);
  }
  if (ImGui::BeginTable("candidates", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("action");
    ImGui::TableSetupColumn("target");
    ImGui::TableSetupColumn("Q", ImGuiTableColumnFlags_WidthFixed, 50.0f);
    ImGui::TableSetupColumn("Q bar", ImGuiTableColumnFlags_WidthStretch, 1.2f);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < e.candidates.size(); ++i) {
      const goap::CandidateExplanation& c = e.candidates[i];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const bool selected = model_.selected_candidate == static_cast<int>(i);
      char label[64];
      std::snprintf(label, sizeof label, "%s%s##c%zu", c.chosen ? "* " : "", goap::to_string(c.action.kind), i);
      if (ImGui::Selectable(label, selected, ImGuiSelectableFlags_SpanAllColumns)) {
        if (model_.selected_decision < 0) model_.selected_decision = d;
        model_.selected_candidate = selected ? -1 : static_cast<int>(i);
      }
      if (ImGui::IsItemHovered() && !c.terms.empty()) {
        ImGui::BeginTooltip();
        ImGui::Text("bias %s", num(c.bias, 3).c_str());
        for (const auto& term : c.terms) {
          ImGui::Text("%-24s %s x %s = %s", term.feature.c_str(), num(term.value).c_str(), num(term.weight, 3).c_str(),
                      num(term.contribution, 3).c_str());
        }
        ImGui::EndTooltip();
      }
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(c.target.c_str());
      ImGui::TableNextColumn();
      if (std::isfinite(c.q)) {
        ImGui::TextUnformatted(num(c.q).c_str());
      } else {
        ImGui::TextDisabled("-");  // the policy cannot rate the action
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("not rated: the policy cannot rate this action");
      }
      ImGui::TableNextColumn();
      const double share = std::isfinite(c.q) ? (q_hi > q_lo ? 0.1 + 0.9 * (c.q - q_lo) / (q_hi - q_lo) : 1.0) : 0.0;
      value_bar(share, 1.0, c.chosen ? kChosenBar : kQBar, 0.0f, false);
    }
    ImGui::EndTable();
  }
  // The selected (or chosen) candidate's feature contributions.
  const int shown = model_.selected_candidate >= 0 ? model_.selected_candidate : e.chosen;
  if (shown < 0 || static_cast<std::size_t>(shown) >= e.candidates.size()) return;
  const goap::CandidateExplanation& c = e.candidates[static_cast<std::size_t>(shown)];
  ImGui::Separator();
  ImGui::Text("%s %s: Q = bias %s + contributions", goap::to_string(c.action.kind), c.target.c_str(), num(c.bias).c_str());
  double cs = 1e-9;
  for (const auto& term : c.terms) cs = std::max(cs, std::abs(term.contribution));
  if (ImGui::BeginTable("terms", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("feature");
    ImGui::TableSetupColumn("F x w", ImGuiTableColumnFlags_WidthFixed, 110.0f);
    ImGui::TableSetupColumn("w F");
    ImGui::TableHeadersRow();
    for (const auto& term : c.terms) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(term.feature.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%s x %s", num(term.value).c_str(), num(term.weight).c_str());
      ImGui::TableNextColumn();
      value_bar(term.contribution, cs, term.contribution >= 0 ? theme_.colour_for(DrawRole::Stand, Team::Green)
                                                                : theme_.colour_for(DrawRole::SensorRay, Team::Common));
    }
    ImGui::EndTable();
  }
}

}  // namespace eurosim::render
