// The Match tab: playback, the match's configuration (seed, opponent, team, strategy), the score and the events;
// for a grid map the policy's greedy episode.
#include "render/WorkbenchWindow.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "render/Widgets.h"
#include "render/WorkbenchUi.h"

namespace eurosim::render {
namespace {

const char* const kOpponents[] = {"static", "patrol", "random", "rival"};

}  // namespace

void WorkbenchWindow::match_tab() {
  workbench::MatchSession* s = model_.session();
  if (s == nullptr) {
    const workbench::GridEpisode* e = model_.grid_episode();
    if (e == nullptr) {
      ImGui::TextWrapped("Grid maps have no match. Load a policy (File > Load policy) to see its greedy episode here; "
                         "train and evaluate policies in the Training tab.");
      return;
    }
    ImGui::Text("greedy episode of the policy: %zu decisions, Gs %s, Pf %s", e->decisions(), num(e->final_game_score(), 0).c_str(),
                num(e->final_performance(), 1).c_str());
    int k = static_cast<int>(model_.grid_step);
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (ImGui::SliderInt("##gridstep", &k, 0, static_cast<int>(e->decisions()), "decision %d")) {
      model_.grid_step = static_cast<std::size_t>(k);
    }
    if (ImGui::Button("<")) model_.command("grid-step back");
    ImGui::SameLine();
    if (ImGui::Button(">")) model_.command("grid-step next");
    const grid::GridState& st = e->state(model_.grid_step);
    ImGui::Text("robot at (%d, %d), carrying %d, %d updates", st.robot.x, st.robot.y, st.carried, st.updates);
    if (model_.grid_step < e->decisions()) {
      const grid::GridAction a = e->action(model_.grid_step);
      ImGui::Text("next: %s %d", a.kind == grid::GridAction::Kind::PickBox ? "PickBox" : "Deliver", a.target);
    }
    return;
  }
  if (model_.match_is_stale()) {
    ImGui::TextColored(im4(kErrorText), "The edited map has problems (see Editor): the match plays the last valid one.");
  }
  const match::TickRecord& t = s->tick();
  ImGui::Text("t = %s s of %s s", num(t.t, 2, 6).c_str(), num(s->config().duration_s, 0).c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("tick %zu / %zu", s->cursor(), s->recorded() - 1);
  ImGui::ProgressBar(static_cast<float>(t.t / s->config().duration_s), ImVec2(-FLT_MIN, 4), "");
  if (ImGui::Button(s->playing() ? "Pause" : "Play")) s->toggle_play();
  ImGui::SameLine();
  if (ImGui::Button("<")) s->step_back();
  ImGui::SameLine();
  if (ImGui::Button(">")) s->step();
  ImGui::SameLine();
  if (ImGui::Button("Next decision")) s->step_to_next_decision();
  ImGui::SameLine();
  if (ImGui::Button("End")) model_.command("end");
  bool fast = s->speed() == 0.0;
  float speed = static_cast<float>(fast ? 100.0 : s->speed());
  ImGui::SetNextItemWidth(180);
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 100.0f, "%.1fx", ImGuiSliderFlags_Logarithmic) && !fast) s->set_speed(speed);
  ImGui::SameLine();
  if (ImGui::Checkbox("max", &fast)) s->set_speed(fast ? 0.0 : 1.0);
  float scrub = static_cast<float>(t.t);
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::SliderFloat("##time", &scrub, 0.0f, static_cast<float>(s->config().duration_s), "seek %.2f s")) s->seek(scrub);

  ImGui::Separator();
  ImGui::SetNextItemWidth(90);
  ImGui::InputInt("seed", &ui_->seed);
  ImGui::SameLine();
  ui_->opponent = static_cast<int>(s->config().opponent);
  ImGui::SetNextItemWidth(90);
  int opponent = ui_->opponent;
  if (ImGui::Combo("opponent", &opponent, kOpponents, 4)) {
    model_.restart(static_cast<std::uint64_t>(std::max(0, ui_->seed)), static_cast<match::OpponentKind>(opponent));
  }
  ImGui::SameLine();
  if (ImGui::Button("Restart")) {
    model_.restart(static_cast<std::uint64_t>(std::max(0, ui_->seed)), s->config().opponent);
  }
  s = model_.session();
  // Our colour: the map serves both; green plays the mirror image (the board shows the table as it is).
  static const char* kTeams[] = {"yellow", "green"};
  int team = model_.team() == Team::Green ? 1 : 0;
  ImGui::SetNextItemWidth(90);
  if (ImGui::Combo("team", &team, kTeams, 2)) model_.command(std::string("team ") + kTeams[team]);
  s = model_.session();
  // How our robot plans: the policy's planner, A* goal by goal, A* to the end, or a solver's plan file.
  static const char* kStrategies[] = {"auto", "policy", "astar", "admissible", "plan"};
  int strategy = static_cast<int>(model_.strategy());
  ImGui::SetNextItemWidth(110);
  if (ImGui::Combo("strategy", &strategy, kStrategies, 5) && strategy != static_cast<int>(match::Strategy::Plan)) {
    model_.set_strategy(static_cast<match::Strategy>(strategy));
  }
  if (strategy == static_cast<int>(match::Strategy::Plan)) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(150);
    ImGui::InputText("##plan", ui_->plan_path, sizeof(ui_->plan_path));
    ImGui::SameLine();
    if (ImGui::Button("Play plan")) model_.set_strategy(match::Strategy::Plan, ui_->plan_path);
  }
  s = model_.session();
  ImGui::TextDisabled("policy: %s", model_.policy_path().empty() ? "none (A* goal by goal)" : model_.policy_path().c_str());
  ImGui::Text("ours: %s  %s", match::to_string(s->tick().ours.state), s->tick().ours.target.c_str());

  ImGui::Separator();
  const ScoreBreakdown ours = s->score(s->tick().ours.team);
  const ScoreBreakdown theirs = s->score(s->tick().opponent.team);
  if (ImGui::BeginTable("score", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("score");
    ImGui::TableSetupColumn(to_string(s->table_team(s->tick().ours.team)));
    ImGui::TableSetupColumn(to_string(s->table_team(s->tick().opponent.team)));
    ImGui::TableHeadersRow();
    const auto a = ours.rows();
    const auto b = theirs.rows();
    for (std::size_t i = 0; i < a.size(); ++i) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(a[i].first.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%d", a[i].second);
      ImGui::TableNextColumn();
      ImGui::Text("%d", b[i].second);
    }
    ImGui::EndTable();
  }
  int stops = 0;
  int collisions = 0;
  const std::size_t shown = s->events_shown();
  for (std::size_t i = 0; i < shown; ++i) {
    stops += s->events()[i].kind == "emergency_stop";
    collisions += s->events()[i].kind == "collision";
  }
  ImGui::Text("emergency stops %d, collisions %d", stops, collisions);

  ImGui::Separator();
  ImGui::TextUnformatted("Events (click to jump)");
  if (ImGui::BeginChild("events", ImVec2(0, 0), true)) {
    for (std::size_t i = 0; i < shown; ++i) {
      const match::MatchEvent& e = s->events()[i];
      char line[256];
      std::snprintf(line, sizeof line, "%s %-8s %-14s %s##%zu", num(e.t, 2, 6).c_str(), e.robot.c_str(), e.kind.c_str(),
                    e.detail.c_str(), i);
      if (ImGui::Selectable(line, false)) s->seek(e.t);
    }
    if (s->playing()) ImGui::SetScrollHereY(1.0f);
  }
  ImGui::EndChild();
}

}  // namespace eurosim::render
