#include "render/WorkbenchWindow.h"

#include <SDL.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "render/Layout.h"
#include "render/OverlayTexture.h"
#include "render/Plots.h"
#include "render/Theme.h"
#include "core/world/MapSummary.h"

namespace eurosim::render {
namespace {

using workbench::Panel;

ImVec2 im(double x, double y) { return ImVec2(static_cast<float>(x), static_cast<float>(y)); }
ImVec4 im4(Rgba c) { return ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f); }

constexpr Rgba kErrorText{255, 110, 100};
constexpr Rgba kWarningText{240, 200, 90};
constexpr Rgba kOkText{120, 220, 120};
/// Fill of the Q-value bars in the plan stepper; the screenshot tests count its rows by this colour.
constexpr Rgba kQBar{86, 156, 214};
constexpr Rgba kChosenBar{235, 160, 40};

/// Key presses by SDL scancode: the ImGui 1.86 SDL backend indexes io.KeysDown by scancode.
bool key_pressed(SDL_Scancode key, bool repeat = false) { return ImGui::IsKeyPressed(static_cast<int>(key), repeat); }

const char* const kOpponents[] = {"static", "patrol", "random", "rival"};
const char* const kPanelNames[] = {"Map", "Match", "Plan", "Editor", "Training", "Live"};
constexpr Panel kPanelOrder[] = {Panel::Map, Panel::Match, Panel::Plan, Panel::Editor, Panel::Training, Panel::Live};

/// Every .json under `dir` (sorted), for the open dialog's list.
std::vector<std::string> json_files_under(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (std::filesystem::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && it->path().extension() == ".json") out.push_back(it->path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// A horizontal bar in the current table cell: `value` of `scale`, `colour`. Centred bars grow both ways
/// from the middle (signed values); others grow from the left edge.
void value_bar(double value, double scale, Rgba colour, float height = 0.0f, bool centred = true) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float w = std::max(ImGui::GetContentRegionAvail().x, 20.0f);
  const float h = height > 0.0f ? height : ImGui::GetTextLineHeight();
  ImGui::Dummy(ImVec2(w, h));
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  if (!centred) {
    const float len = std::max(3.0f, static_cast<float>(std::clamp(value / scale, 0.0, 1.0)) * w);
    dl.AddRectFilled(ImVec2(std::floor(at.x), std::floor(at.y + 2)), ImVec2(std::floor(at.x + len), std::floor(at.y + h - 2)),
                     packed_abgr(colour));
    return;
  }
  const float mid = at.x + w / 2.0f;
  const float len = std::isfinite(value) && scale > 0.0 ? static_cast<float>(std::clamp(value / scale, -1.0, 1.0)) * (w / 2.0f) : 0.0f;
  // At least 3 px, so that every rated row shows a bar.
  const float x0 = len >= 0.0f ? mid : mid + std::min(len, -3.0f);
  const float x1 = len >= 0.0f ? mid + std::max(len, 3.0f) : mid;
  dl.AddRectFilled(ImVec2(x0, at.y + 2), ImVec2(x1, at.y + h - 2), packed_abgr(colour));
}

}  // namespace

/// Window-only state: dialogs, the editor's tool and selection, training form values.
struct WorkbenchWindow::Ui {
  // Dialogs.
  bool open_dialog = false;
  bool open_is_policy = false;
  std::string open_path;
  std::vector<std::string> map_files;
  bool save_as_dialog = false;
  std::string save_as_path;
  enum class Pending : std::uint8_t { None, Quit, Open, NewField, NewGrid } pending = Pending::None;
  std::string pending_path;
  std::optional<Panel> tab_shown;  ///< the tab ImGui shows
  std::string live_endpoint = "tcp://127.0.0.1:5556";
  std::string record_path = "live-recording.jsonl";
  std::string replay_path = "live-recording.jsonl";
  OverlayTexture board_cache;  ///< the field, elements and NavMesh overlay of the shown tick
  // Match form.
  int seed = 1;
  int opponent = 0;
  char plan_path[512] = "plan.json";  ///< the plan file the Match tab plays (eurosim solve -o)
  // Editor.
  enum class Tool : std::uint8_t { Select, AddElement, AddWaypoint, Paint, AddObstacle, AddZone } tool = Tool::Select;
  int zone_role = 0;
  int zone_team = 0;
  float new_size_mm[2] = {200.0f, 200.0f};
  bool dragging = false;
  int add_type = 0;
  int add_team = 0;
  int paint_kind = 1;
  std::string grid_preset = "medium";
  int grid_seed = 1;
  // Training form.
  std::string train_maps = "maps/thesis/medium_1.json maps/thesis/medium_2.json";
  std::string train_features = "ActionStates+Time+StaticThreat";
  int train_weights = 1;
  int train_params = 3;
  int train_episodes = 3000;
  int train_runs = 4;
  int train_seed = 1;
  int train_approximator = 0;  // linear, neural
  std::string train_hidden = "32x32";
  int train_select_every = 0;
  learn::SarsaParams params;
  bool params_loaded = false;
  std::string save_policy_path = "policies/trained.json";
  std::string eval_policies = "assets/policies/default.json";
  std::string eval_maps = "maps/thesis/medium_1.json maps/thesis/medium_2.json maps/thesis/medium_3.json";
};

WorkbenchWindow::WorkbenchWindow(workbench::WorkbenchModel& model, std::string settings_path, const Theme& theme,
                                 WorkbenchData data)
    : model_(model), settings_path_(std::move(settings_path)), theme_(theme), data_(std::move(data)), board_(theme),
      ui_(std::make_unique<Ui>()) {
  if (!data_.maps_dir.empty()) {
    const std::string thesis = data_.maps_dir + "/thesis/";
    ui_->train_maps = thesis + "medium_1.json " + thesis + "medium_2.json";
    ui_->eval_maps = thesis + "medium_1.json " + thesis + "medium_2.json " + thesis + "medium_3.json";
  }
  if (!data_.default_policy.empty()) ui_->eval_policies = data_.default_policy;
  if (!settings_path_.empty()) {
    std::string error;
    if (!workbench::load_settings(settings_path_, settings_, error)) model_.report(true, error);
    model_.layers = settings_.layers;
    if (auto p = workbench::parse_panel(settings_.panel)) model_.panel = *p;
    if (model_.session()) model_.session()->set_speed(settings_.speed);
    model_.editor().set_snap_step_mm(settings_.snap_mm);
  }
  remember_map(model_.editor().path());
  if (model_.session()) ui_->seed = static_cast<int>(model_.session()->config().seed);
}

WorkbenchWindow::~WorkbenchWindow() = default;

void WorkbenchWindow::remember_map(const std::string& path) { workbench::remember(settings_.recent_maps, path); }

void WorkbenchWindow::save_settings() {
  if (settings_path_.empty()) return;
  settings_.layers = model_.layers;
  settings_.panel = workbench::to_string(model_.panel);
  if (model_.session()) settings_.speed = model_.session()->speed();
  settings_.snap_mm = model_.editor().snap_step_mm();
  const WriteResult w = workbench::save_settings(settings_path_, settings_);
  if (!w.ok) model_.report(true, "cannot save the workbench settings: " + w.error);
}

void WorkbenchWindow::request_quit() {
  quit_requested_ = true;
  if (!model_.editor().needs_save_prompt()) {
    quit_confirmed_ = true;
    return;
  }
  ui_->pending = Ui::Pending::Quit;
}

void WorkbenchWindow::frame(double width_px, double height_px, double dt_s, bool interactive) {
  model_.sync();
  if (workbench::MatchSession* s = model_.session()) s->update(dt_s);
  model_.update_live(dt_s);
  const GuiLayout layout = layout_for(width_px, height_px);
  if (interactive) shortcuts();
  menu_bar();
  side_panel(layout.side_panel);
  board_frame(layout.board, interactive);
  messages_overlay(layout.board);
  if (model_.help_open) help_overlay();
  if (interactive) {
    open_dialog();
    prompts();
  }
}

// ---- Keys and menus ----------------------------------------------------------------------------------------------

void WorkbenchWindow::shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (key_pressed(SDL_SCANCODE_F1)) model_.help_open = !model_.help_open;
  if (io.KeyCtrl && key_pressed(SDL_SCANCODE_Q)) request_quit();
  if (io.KeyCtrl && key_pressed(SDL_SCANCODE_S)) {
    const std::string error = model_.command("save");
    if (!error.empty()) model_.report(true, error);
  }
  if (io.KeyCtrl && key_pressed(SDL_SCANCODE_O)) {
    ui_->open_dialog = true;
    ui_->open_is_policy = false;
  }
  if (io.KeyCtrl && key_pressed(SDL_SCANCODE_Z, true)) model_.command(io.KeyShift ? "redo" : "undo");
  if (io.WantCaptureKeyboard) return;
  if (key_pressed(SDL_SCANCODE_F)) board_.request_fit();
  if (workbench::MatchSession* s = model_.session()) {
    if (key_pressed(SDL_SCANCODE_SPACE)) s->toggle_play();
    if (key_pressed(SDL_SCANCODE_RIGHT, true)) s->step();
    if (key_pressed(SDL_SCANCODE_LEFT, true)) s->step_back();
    if (key_pressed(SDL_SCANCODE_N)) s->step_to_next_decision();
  }
  if (key_pressed(SDL_SCANCODE_DELETE) && model_.selection && model_.selection->kind == workbench::PickKind::Element) {
    model_.command("edit delete " + model_.selection->name);
    model_.selection.reset();
  }
}

void WorkbenchWindow::menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open map...", "Ctrl+O")) {
      ui_->open_dialog = true;
      ui_->open_is_policy = false;
    }
    if (ImGui::BeginMenu("Open recent", !settings_.recent_maps.empty())) {
      for (const std::string& p : settings_.recent_maps) {
        if (ImGui::MenuItem(p.c_str())) {
          ui_->pending_path = p;
          ui_->pending = model_.editor().needs_save_prompt() ? Ui::Pending::Open : Ui::Pending::None;
          if (ui_->pending == Ui::Pending::None && model_.open_map(p)) remember_map(p);
        }
      }
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save map", "Ctrl+S")) {
      const std::string error = model_.command("save");
      if (!error.empty()) model_.report(true, error);
    }
    if (ImGui::MenuItem("Save map as...")) {
      ui_->save_as_dialog = true;
      ui_->save_as_path = model_.editor().path();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Load policy...")) {
      ui_->open_dialog = true;
      ui_->open_is_policy = true;
    }
    if (ImGui::MenuItem("No policy (A* goal by goal)", nullptr, false, model_.policy() != nullptr)) model_.load_policy("");
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) request_quit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const auto undo = model_.editor().undo_labels();
    const auto redo = model_.editor().redo_labels();
    const std::string u = undo.empty() ? "Undo" : "Undo " + undo.back();
    const std::string r = redo.empty() ? "Redo" : "Redo " + redo.back();
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, !undo.empty())) model_.command("undo");
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, !redo.empty())) model_.command("redo");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Sensor rays", nullptr, &model_.layers.sensors);
    ImGui::MenuItem("Path and target", nullptr, &model_.layers.path);
    ImGui::MenuItem("Planned route", nullptr, &model_.layers.route);
    ImGui::MenuItem("Trails", nullptr, &model_.layers.trails);
    ImGui::MenuItem("NavMesh overlay", nullptr, &model_.layers.navmesh);
    ImGui::Separator();
    if (ImGui::MenuItem("Fit board", "F")) board_.request_fit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Shortcuts and workflows", "F1", &model_.help_open);
    ImGui::EndMenu();
  }
  const std::string title = model_.editor().map().name + (model_.editor().dirty() ? " *" : "");
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 20);
  ImGui::TextUnformatted(title.c_str());
  ImGui::EndMainMenuBar();
}

// ---- Side panel ----------------------------------------------------------------------------------------------

void WorkbenchWindow::side_panel(const Viewport& area) {
  ImGui::SetNextWindowPos(im(area.x_px, area.y_px));
  ImGui::SetNextWindowSize(im(area.width_px, area.height_px));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                 ImGuiWindowFlags_NoTitleBar;
  if (ImGui::Begin("Workbench", nullptr, flags) && ImGui::BeginTabBar("panels")) {
    // The model's panel selects the tab (scripts, settings, the first frame); clicking a tab changes the
    // model. A selection asked for takes effect on the next frame, so clicks count only when none is pending.
    const bool forcing = !ui_->tab_shown || *ui_->tab_shown != model_.panel;
    for (std::size_t i = 0; i < std::size(kPanelOrder); ++i) {
      const Panel p = kPanelOrder[i];
      const ImGuiTabItemFlags f = forcing && model_.panel == p ? ImGuiTabItemFlags_SetSelected : 0;
      if (!ImGui::BeginTabItem(kPanelNames[i], nullptr, f)) continue;
      if (!forcing) model_.panel = p;
      if (!forcing || p == model_.panel) ui_->tab_shown = p;
      switch (p) {
        case Panel::Map: map_tab(); break;
        case Panel::Match: match_tab(); break;
        case Panel::Plan: plan_tab(); break;
        case Panel::Editor: editor_tab(); break;
        case Panel::Training: training_tab(); break;
        case Panel::Live: live_tab(); break;
      }
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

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
    ImGui::Text("best Gs %.0f, best Pf %.1f", summary.grid_bound.game_score, summary.grid_bound.performance);
  }
  ImGui::Separator();
  ImGui::Text("zoom %.0f %%", board_.zoom() * 100.0);
  if (const auto p = board_.cursor_field()) {
    ImGui::Text(map.kind == MapKind::Field ? "cursor (%.0f, %.0f) mm" : "cursor (%.1f, %.1f) cells", p->x, p->y);
  }
  if (ImGui::Button("Fit (F)")) board_.request_fit();
  ImGui::TextDisabled("wheel: zoom, right/middle drag: pan, F1: help");
}

void WorkbenchWindow::match_tab() {
  workbench::MatchSession* s = model_.session();
  if (s == nullptr) {
    const workbench::GridEpisode* e = model_.grid_episode();
    if (e == nullptr) {
      ImGui::TextWrapped("Grid maps have no match. Load a policy (File > Load policy) to see its greedy episode here; "
                         "train and evaluate policies in the Training tab.");
      return;
    }
    ImGui::Text("greedy episode of the policy: %zu decisions, Gs %.0f, Pf %.1f", e->decisions(), e->final_game_score(),
                e->final_performance());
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
  ImGui::Text("t = %6.2f s of %.0f s", t.t, s->config().duration_s);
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
      std::snprintf(line, sizeof line, "%6.2f %-8s %-14s %s##%zu", e.t, e.robot.c_str(), e.kind.c_str(), e.detail.c_str(), i);
      if (ImGui::Selectable(line, false)) s->seek(e.t);
    }
    if (s->playing()) ImGui::SetScrollHereY(1.0f);
  }
  ImGui::EndChild();
}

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
  ImGui::Text("decision %d of %zu: %s at %.2f s", d + 1, known, dec.robot.c_str(), dec.t);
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
      ImGui::Text("%5.1f +%4.1f s", step.start_time, step.duration);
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
        ImGui::Text("bias %.3f", c.bias);
        for (const auto& term : c.terms) ImGui::Text("%-24s %.2f x %.3f = %.3f", term.feature.c_str(), term.value, term.weight, term.contribution);
        ImGui::EndTooltip();
      }
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(c.target.c_str());
      ImGui::TableNextColumn();
      if (std::isfinite(c.q)) ImGui::Text("%.2f", c.q);
      else ImGui::TextDisabled("-");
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
  ImGui::Text("%s %s: Q = bias %.2f + contributions", goap::to_string(c.action.kind), c.target.c_str(), c.bias);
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
      ImGui::Text("%.2f x %.2f", term.value, term.weight);
      ImGui::TableNextColumn();
      value_bar(term.contribution, cs, term.contribution >= 0 ? theme_.colour_for(DrawRole::Stand, Team::Green)
                                                                : theme_.colour_for(DrawRole::SensorRay, Team::Common));
    }
    ImGui::EndTable();
  }
}

// ---- Editor ---------------------------------------------------------------------------------------------------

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
        ImGui::Text("%s, %s, at (%.0f, %.0f) mm", to_string(e.type), to_string(e.team), e.position_mm.x, e.position_mm.y);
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

// ---- Training -------------------------------------------------------------------------------------------------

void WorkbenchWindow::training_tab() {
  Ui& u = *ui_;
  const workbench::TrainingJob* job = model_.training();
  const bool running = job != nullptr && !job->done();
  ImGui::TextUnformatted("Train a policy (SARSA(lambda), linear or neural value function)");
  ImGui::BeginDisabled(running);
  ImGui::InputText("maps", &u.train_maps);
  ImGui::InputText("features", &u.train_features);
  ImGui::SetNextItemWidth(110);
  ImGui::Combo("weights", &u.train_weights, "single\0per-action\0");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  static const char* const kParamNames[] = {"normal", "multi", "initial", "tuned", "stable", "stable-neural"};
  if (ImGui::Combo("params", &u.train_params, "normal\0multi\0initial\0tuned\0stable\0stable-neural\0") ||
      !u.params_loaded) {
    u.params = *learn::find_params_preset(kParamNames[u.train_params]);  // a preset fills in the values
    u.params_loaded = true;
  }
  ImGui::SetNextItemWidth(80);
  ImGui::InputDouble("alpha", &u.params.alpha, 0.0, 0.0, "%.3f");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  ImGui::InputDouble("gamma", &u.params.gamma, 0.0, 0.0, "%.3f");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  ImGui::InputDouble("rho", &u.params.rho, 0.0, 0.0, "%.3f");
  ImGui::SetNextItemWidth(110);
  ImGui::Combo("value function", &u.train_approximator, "linear\0neural\0");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  ImGui::BeginDisabled(u.train_approximator == 0);
  ImGui::InputText("hidden", &u.train_hidden);
  ImGui::EndDisabled();
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("keep best every", &u.train_select_every, 50, 250);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Every N episodes the greedy policy is played on the training maps and the best snapshot is kept (0: off)");
  }
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("episodes", &u.train_episodes, 1000, 10000);
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("runs", &u.train_runs);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::InputInt("seed##train", &u.train_seed);
  ImGui::EndDisabled();
  if (!running && ImGui::Button("Train")) {
    std::string error;
    workbench::TrainingSpec spec;
    std::istringstream words(u.train_maps);
    for (std::string w; words >> w;) spec.map_paths.push_back(w);
    const auto features = learn::parse_feature_set(u.train_features, error);
    static const char* const kParams[] = {"normal", "multi", "initial", "tuned", "stable", "stable-neural"};
    std::vector<int> hidden;
    if (!features) {
      model_.report(true, "features: " + error);
    } else if (u.train_approximator == 1 && !learn::parse_hidden_layers(u.train_hidden, hidden, error)) {
      model_.report(true, "hidden: " + error);
    } else if (spec.map_paths.empty()) {
      model_.report(true, "training needs at least one grid map file");
    } else {
      spec.config.features = *features;
      spec.config.weights = u.train_weights == 1 ? learn::WeightsMode::PerAction : learn::WeightsMode::Single;
      if (u.train_approximator == 1) {
        spec.config.approximator = learn::Approximator::Neural;
        spec.config.hidden = hidden;
      }
      spec.config.select_every = std::clamp(u.train_select_every, 0, 10'000'000);
      spec.config.params = u.params;  // the job checks the ranges and fails with a message when they are off
      const learn::SarsaParams preset = *learn::find_params_preset(kParams[u.train_params]);
      const bool edited = preset.alpha != u.params.alpha || preset.gamma != u.params.gamma || preset.rho != u.params.rho;
      spec.config.params_name = edited ? std::string("custom") : std::string(kParams[u.train_params]);
      spec.config.episodes = std::clamp(u.train_episodes, 1, 10'000'000);
      spec.config.seed = static_cast<std::uint64_t>(std::max(0, u.train_seed));
      spec.runs = std::clamp(u.train_runs, 1, 64);
      spec.threads = 2;
      model_.start_training(std::move(spec));
      job = model_.training();
    }
  }
  if (running && ImGui::Button("Cancel")) model_.command("cancel-training");
  if (job == nullptr) {
    ImGui::TextDisabled("no training yet");
  } else {
    const workbench::JobSnapshot snap = job->snapshot();
    const float done = snap.episodes_total > 0 ? static_cast<float>(snap.episodes_done) / static_cast<float>(snap.episodes_total) : 0.0f;
    char overlay[96];
    std::snprintf(overlay, sizeof overlay, "%lld / %lld episodes", static_cast<long long>(snap.episodes_done),
                  static_cast<long long>(snap.episodes_total));
    ImGui::ProgressBar(done, ImVec2(-FLT_MIN, 0), overlay);
    ImGui::Text("%s, %d of %zu runs finished", workbench::to_string(snap.state), snap.runs_finished, snap.runs.size());
    if (!snap.message.empty()) {
      ImGui::TextColored(im4(snap.state == workbench::JobState::Failed ? kErrorText : kOkText), "%s", snap.message.c_str());
    }
    ImGui::TextUnformatted("learning curve: mean Pf per bucket, moving average bold");
    const double per_point = static_cast<double>(job->spec().config.episodes) / std::max(1, job->spec().config.curve_points);
    line_chart("curve", learning_curves(snap.runs, per_point), 170.0f, {"episodes", ""}, {"mean Pf", "points"});
    if (job->spec().config.approximator == learn::Approximator::Neural) {
      ImGui::TextDisabled("a neural value function has no weight table: plans explain it by gradient x input");
    } else {
      ImGui::TextUnformatted("weights: features x runs (thesis figure 5.1)");
    }
    std::vector<std::string> columns;
    for (int c : snap.weights.column_runs) columns.push_back("run " + std::to_string(c));
    std::vector<double> values;
    for (Eigen::Index r = 0; r < snap.weights.values.rows(); ++r) {
      for (Eigen::Index c = 0; c < snap.weights.values.cols(); ++c) values.push_back(snap.weights.values(r, c));
    }
    heat_map("weights", snap.weights.row_names, columns, values, 12.0f, "weight");
    if (!snap.policies.empty()) {
      ImGui::SetNextItemWidth(220);
      ImGui::InputText("##savepolicy", &u.save_policy_path);
      ImGui::SameLine();
      if (ImGui::Button("Save best run")) model_.save_best_policy(u.save_policy_path);
    }
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Compare policies on maps (greedy play beside the optimum)");
  ImGui::InputText("policies", &u.eval_policies);
  ImGui::InputText("maps##eval", &u.eval_maps);
  if (ImGui::Button("Evaluate")) {
    std::vector<std::string> policies;
    std::vector<std::string> maps;
    std::istringstream p(u.eval_policies);
    for (std::string w; p >> w;) policies.push_back(w);
    std::istringstream m(u.eval_maps);
    for (std::string w; m >> w;) maps.push_back(w);
    model_.evaluate(policies, maps);
  }
  if (const auto& evaluation = model_.evaluation()) {
    const auto& names = model_.evaluation_names();
    std::vector<chart::BoxItem> boxes;
    for (std::size_t i = 0; i < evaluation->policies.size(); ++i) boxes.push_back({names[i], evaluation->policies[i].gap});
    ImGui::TextUnformatted("gap to the optimum per policy, across maps (figure 5.2)");
    box_plot("gaps", boxes, 170.0f, {"gap to the optimum", "points"}, 0.0, "optimum");
    if (ImGui::BeginTable("eval", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
      for (const char* h : {"policy", "map", "score", "gap"}) ImGui::TableSetupColumn(h);
      ImGui::TableHeadersRow();
      for (std::size_t i = 0; i < evaluation->policies.size(); ++i) {
        for (std::size_t m = 0; m < evaluation->map_names.size(); ++m) {
          const learn::PolicyOnMap& r = evaluation->policies[i].maps[m];
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(names[i].c_str());
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(evaluation->map_names[m].c_str());
          ImGui::TableNextColumn();
          ImGui::Text("%.1f", r.score);
          ImGui::TableNextColumn();
          ImGui::Text("%.1f", r.gap);
        }
      }
      ImGui::EndTable();
    }
  }
}

// ---- Live mode and replay ---------------------------------------------------------------------------------------

void WorkbenchWindow::live_tab() {
  Ui& u = *ui_;
  using Mode = workbench::WorkbenchModel::BoardMode;
  int mode = static_cast<int>(model_.board_mode);
  ImGui::TextUnformatted("board shows:");
  ImGui::SameLine();
  ImGui::RadioButton("match", &mode, 0);
  ImGui::SameLine();
  if (model_.live()) {
    ImGui::RadioButton("live", &mode, 1);
    ImGui::SameLine();
  }
  if (model_.replay()) ImGui::RadioButton("replay", &mode, 2);
  model_.board_mode = static_cast<Mode>(mode);
  ImGui::Separator();
  ImGui::SetNextItemWidth(240);
  ImGui::InputText("##endpoint", &u.live_endpoint);
  ImGui::SameLine();
  if (!model_.live()) {
    if (ImGui::Button("Connect")) model_.connect_live(u.live_endpoint);
  } else if (ImGui::Button("Disconnect")) {
    model_.disconnect_live();
  }
  if (workbench::LiveView* live = model_.live()) {
    const telemetry::LinkStatus status = live->state().status(live->now());
    const Rgba colour = status == telemetry::LinkStatus::Connected ? kOkText : kErrorText;
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(im4(colour), "%s", live->status_line().c_str());
    ImGui::PopTextWrapPos();
    if (!live->state().last_error().empty()) ImGui::TextDisabled("last rejected: %s", live->state().last_error().c_str());
    // The robot says its colour in its match messages: one set up for the other colour shows at once.
    if (const auto& m = live->state().match(); m && !m->team.empty()) {
      const std::string ours = to_string(model_.team());
      if (m->team == ours) {
        ImGui::TextColored(im4(kOkText), "the robot plays %s", m->team.c_str());
      } else {
        ImGui::TextColored(im4(kWarningText), "the robot plays %s, the workbench %s (Match tab: team)", m->team.c_str(),
                           ours.c_str());
      }
    }
    ImGui::SetNextItemWidth(240);
    ImGui::InputText("##recordpath", &u.record_path);
    ImGui::SameLine();
    if (!live->recording()) {
      if (ImGui::Button("Record") && !live->start_recording(u.record_path, "workbench")) model_.report(true, live->error());
    } else if (ImGui::Button("Stop recording")) {
      live->stop_recording();
    }
    live_details(live->state(), live->ghosts());
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Replay a recording or a match record (eurosim sim --record)");
  ImGui::SetNextItemWidth(240);
  ImGui::InputText("##replaypath", &u.replay_path);
  ImGui::SameLine();
  if (ImGui::Button("Open")) model_.open_replay(u.replay_path);
  if (workbench::ReplaySession* r = model_.replay()) {
    ImGui::TextDisabled("%s: %zu frames, %.1f s", model_.replay_path().c_str(), r->frames().size(), r->end_s() - r->start_s());
    if (ImGui::Button(r->playing() ? "Pause##replay" : "Play##replay")) r->toggle_play();
    ImGui::SameLine();
    float speed = static_cast<float>(r->speed());
    ImGui::SetNextItemWidth(140);
    if (ImGui::SliderFloat("speed##replay", &speed, 0.1f, 100.0f, "%.1fx", ImGuiSliderFlags_Logarithmic)) r->set_speed(speed);
    float t = static_cast<float>(r->cursor_s() - r->start_s());
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (ImGui::SliderFloat("##replaytime", &t, 0.0f, static_cast<float>(r->end_s() - r->start_s()), "%.2f s")) {
      r->seek(r->start_s() + t);
    }
    ImGui::TextDisabled("%zu of %zu frames applied", r->frames_applied(), r->frames().size());
    live_details(r->state(), r->ghosts());
  }
}

void WorkbenchWindow::live_details(const telemetry::LiveState& state, const std::vector<workbench::Ghost>& ghosts) {
  const telemetry::LinkCounters& c = state.counters();
  if (c.invalid > 0 || c.bad_framing > 0) {
    std::string by;
    for (int p = 1; p < telemetry::kProblemCount; ++p) {
      if (c.invalid_by_problem[static_cast<std::size_t>(p)] == 0) continue;
      by += std::string(by.empty() ? "" : ", ") + telemetry::to_string(static_cast<telemetry::Problem>(p)) + " " +
            std::to_string(c.invalid_by_problem[static_cast<std::size_t>(p)]);
    }
    if (c.bad_framing > 0) by += std::string(by.empty() ? "" : ", ") + "bad framing " + std::to_string(c.bad_framing);
    ImGui::TextColored(im4(kErrorText), "rejected: %s", by.c_str());
  }
  if (const auto& m = state.match()) ImGui::Text("match t = %.2f s, score %d : %d", m->time_s, m->score, m->opponent_score);
  if (ImGui::BeginTable("robots", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    for (const char* h : {"robot", "pose (mm, deg)", "state", "ghost drift"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const telemetry::RobotView& r : state.robots()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(r.name.c_str());
      ImGui::TableNextColumn();
      if (r.pose) {
        const double deg = std::remainder(r.pose->pose.theta_rad, 2.0 * 3.14159265358979323846) * 180.0 / 3.14159265358979323846;
        ImGui::Text("%.0f, %.0f, %.0f", r.pose->pose.position_mm.x, r.pose->pose.position_mm.y, deg);
      }
      ImGui::TableNextColumn();
      if (r.controller) ImGui::Text("%s %s", r.controller->state.c_str(), r.controller->target.c_str());
      ImGui::TableNextColumn();
      for (const workbench::Ghost& g : ghosts) {
        if (g.robot == r.name) ImGui::Text("%.0f mm", g.drift_mm);
      }
    }
    ImGui::EndTable();
  }
}

// ---- Board ------------------------------------------------------------------------------------------------------

void WorkbenchWindow::board_frame(const Viewport& area, bool interactive) {
  using Mode = workbench::WorkbenchModel::BoardMode;
  if (model_.panel != Panel::Editor && model_.board_mode == Mode::Live && model_.live() != nullptr) {
    const workbench::LiveView* live = model_.live();
    board_.frame(model_.editor().map(), area, interactive, [&](DrawSink& sink) { live->draw(model_.layers, sink); }, false);
    return;
  }
  if (model_.panel != Panel::Editor && model_.board_mode == Mode::Replay && model_.replay() != nullptr) {
    const workbench::ReplaySession* replay = model_.replay();
    board_.frame(model_.editor().map(), area, interactive, [&](DrawSink& sink) { replay->draw(model_.layers, sink); }, false);
    return;
  }
  const workbench::MatchSession* s = model_.session();
  if (const workbench::GridEpisode* e = model_.grid_episode(); e != nullptr && model_.panel != Panel::Editor) {
    board_.frame(model_.editor().map(), area, interactive, [&](DrawSink& sink) { e->draw(model_.grid_step, model_.layers, sink); }, false);
    return;
  }
  const bool editing = model_.panel == Panel::Editor || s == nullptr;
  const Map& map = editing ? model_.editor().map() : s->map();
  if (editing) {
    const std::optional<Shape> selected = model_.selection_outline();
    board_.frame(map, area, interactive, [&](DrawSink& sink) {
      draw_map(map, sink);
      if (!selected) return;
      if (const auto* d = std::get_if<Disc>(&*selected)) {
        sink.circle(d->center, d->radius + 25.0, DrawRole::Target, Team::Common, false);
      } else {
        sink.polygon(outline(*selected), DrawRole::Target, Team::Common, false);
      }
    }, true);
    editor_mouse();
    return;
  }
  const std::vector<Vec2> preview = model_.preview();
  // Hover tooltips show the elements and robots where they are now: a copy of the map with the shown tick's
  // positions, made only while the cursor is over the board.
  const bool hovering = interactive && board_.cursor_field().has_value();
  Map shown;
  if (hovering) shown = s->shown_map();
  board_.frame(hovering ? shown : map, area, interactive, [&](DrawSink& sink) {
    // The field, the elements and the NavMesh overlay change only when a robot acts or the view moves: they
    // are drawn into a texture then and shown as one quad (see OverlayTexture); the rest is drawn each frame.
    const ViewTransform& view = board_.view();
    const Vec2 a = view.to_screen({0.0, 0.0});
    const Vec2 b = view.to_screen({s->map().field.width_mm, s->map().field.height_mm});
    const double x0 = std::floor(std::max(area.x_px, std::min(a.x, b.x)));
    const double y0 = std::floor(std::max(area.y_px, std::min(a.y, b.y)));
    const double x1 = std::ceil(std::min(area.x_px + area.width_px, std::max(a.x, b.x)));
    const double y1 = std::ceil(std::min(area.y_px + area.height_px, std::max(a.y, b.y)));
    if (x1 > x0 && y1 > y0) {
      const Viewport table{x0, y0, x1 - x0, y1 - y0};
      std::uint64_t version = s->navmesh_version() * 2 + (model_.layers.navmesh ? 1 : 0);
      for (double v : {a.x, a.y, view.scale_px_per_unit()}) version = version * 1099511628211ull ^ std::hash<double>{}(v);
      ui_->board_cache.draw(*ImGui::GetBackgroundDrawList(), table, version, [&](ImDrawList& list) {
        DrawListSink inner(list, view, table, theme_);
        inner.set_table_cleared(true);
        s->draw_board_layer(model_.layers.navmesh, inner);
      });
    }
    workbench::MatchLayers dynamic = model_.layers;
    dynamic.board = false;
    s->draw(dynamic, preview, sink, [] {});  // the overlay is in the cached picture
  }, hovering);
}

// ---- Overlays and dialogs -----------------------------------------------------------------------------------------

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

void WorkbenchWindow::messages_overlay(const Viewport& area) {
  const auto& msgs = model_.messages();
  if (msgs.empty()) return;
  ImGui::SetNextWindowPos(im(area.x_px + 10, area.y_px + area.height_px - 10), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowBgAlpha(0.9f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("##messages", nullptr, flags)) {
    const std::size_t from = msgs.size() > 4 ? msgs.size() - 4 : 0;
    for (std::size_t i = from; i < msgs.size(); ++i) {
      ImGui::PushTextWrapPos(static_cast<float>(area.width_px * 0.8));
      ImGui::TextColored(im4(msgs[i].error ? kErrorText : kOkText), "%s", msgs[i].text.c_str());
      ImGui::PopTextWrapPos();
    }
    if (ImGui::SmallButton("dismiss")) model_.clear_messages();
  }
  ImGui::End();
}

void WorkbenchWindow::open_dialog() {
  Ui& u = *ui_;
  if (u.open_dialog) {
    ImGui::OpenPopup(u.open_is_policy ? "Load policy" : "Open map");
    u.map_files = json_files_under(u.open_is_policy ? "policies" : "maps");
    u.open_dialog = false;
  }
  for (const char* title : {"Open map", "Load policy"}) {
    if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) continue;
    const bool policy = std::string(title) == "Load policy";
    ImGui::SetNextItemWidth(420);
    const bool enter = ImGui::InputText("path", &u.open_path, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::BeginListBox("##files", ImVec2(420, 200))) {
      const auto& recent = policy ? settings_.recent_policies : settings_.recent_maps;
      for (const std::string& f : recent) {
        if (ImGui::Selectable(("recent: " + f).c_str(), u.open_path == f)) u.open_path = f;
      }
      for (const std::string& f : u.map_files) {
        if (ImGui::Selectable(f.c_str(), u.open_path == f)) u.open_path = f;
      }
      ImGui::EndListBox();
    }
    if (ImGui::Button("Open") || enter) {
      if (policy) {
        if (model_.load_policy(u.open_path)) workbench::remember(settings_.recent_policies, u.open_path);
      } else if (model_.editor().needs_save_prompt()) {
        u.pending = Ui::Pending::Open;
        u.pending_path = u.open_path;
      } else if (model_.open_map(u.open_path)) {
        remember_map(u.open_path);
      }
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (u.save_as_dialog) {
    ImGui::OpenPopup("Save map as");
    u.save_as_dialog = false;
  }
  if (ImGui::BeginPopupModal("Save map as", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::SetNextItemWidth(420);
    const bool enter = ImGui::InputText("path", &u.save_as_path, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button("Save") || enter) {
      const workbench::EditResult r = model_.editor().save_as(u.save_as_path);
      model_.report(!r.ok, r.ok ? "saved " + u.save_as_path : r.message);
      if (r.ok) remember_map(u.save_as_path);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void WorkbenchWindow::prompts() {
  Ui& u = *ui_;
  if (u.pending == Ui::Pending::None) return;
  workbench::MapEditor& ed = model_.editor();
  const auto carry_out = [&] {
    switch (u.pending) {
      case Ui::Pending::Quit: quit_confirmed_ = true; break;
      case Ui::Pending::Open:
        if (model_.open_map(u.pending_path)) remember_map(u.pending_path);
        break;
      case Ui::Pending::NewField: {
        const workbench::EditResult r = ed.new_from_template(data_.template_map);
        if (!r.ok) model_.report(true, r.message);
        break;
      }
      case Ui::Pending::NewGrid: {
        workbench::NewGridOptions o;
        o.preset = u.grid_preset;
        o.seed = static_cast<std::uint64_t>(std::max(0, u.grid_seed));
        const workbench::EditResult r = ed.new_grid(o);
        if (!r.ok) model_.report(true, r.message);
        break;
      }
      case Ui::Pending::None: break;
    }
    u.pending = Ui::Pending::None;
    model_.selection.reset();
  };
  if (!ed.needs_save_prompt()) {
    carry_out();
    return;
  }
  ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", ed.path().empty() ? "The untitled map" : ed.path().c_str());
    if (ImGui::Button("Save")) {
      const workbench::EditResult r = ed.path().empty() ? workbench::EditResult{false, "the map is untitled: use Save as", {}} : ed.save();
      if (r.ok) {
        carry_out();
      } else {
        model_.report(true, r.message);
        u.pending = Ui::Pending::None;
        quit_requested_ = false;
      }
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      carry_out();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      u.pending = Ui::Pending::None;
      quit_requested_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace eurosim::render
