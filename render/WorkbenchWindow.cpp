// The workbench window's shell: the frame, shortcuts, the menu bar, the side panel and its tab bar, the board,
// messages, dialogs and prompts. Each tab's contents are in its own file (MapPanel.cpp, MatchPanel.cpp, ...).
#include "render/WorkbenchWindow.h"

#include <SDL.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "render/Layout.h"
#include "render/Theme.h"
#include "render/Widgets.h"
#include "render/WorkbenchUi.h"

namespace eurosim::render {
namespace {

using workbench::Panel;

/// Key presses by SDL scancode: the ImGui 1.86 SDL backend indexes io.KeysDown by scancode.
bool key_pressed(SDL_Scancode key, bool repeat = false) { return ImGui::IsKeyPressed(static_cast<int>(key), repeat); }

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

}  // namespace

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
  const GuiLayout layout = layout_for(width_px, height_px, settings_.panel_width_px);
  if (interactive) shortcuts();
  menu_bar();
  side_panel(layout.side_panel);
  // The user drags the panel's edge; the width is remembered (settings) within what the window and the
  // settings file allow.
  if (interactive && drag_left_edge("##panel edge", layout.side_panel, settings_.panel_width_px)) {
    settings_.panel_width_px = std::clamp(side_panel_width(width_px, settings_.panel_width_px), workbench::kMinPanelWidthPx,
                                          workbench::kMaxPanelWidthPx);
  }
  board_frame(layout.board, interactive);
  messages_overlay(layout.board);
  if (model_.help_open) help_overlay();
  if (ui_->metrics_open) ImGui::ShowMetricsWindow(&ui_->metrics_open);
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
  // Armed teleop keys (render/TeleopPanel.cpp) take Space and the arrows from the match.
  workbench::MatchSession* s = model_.teleop() && model_.teleop()->keys_armed ? nullptr : model_.session();
  if (s != nullptr) {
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
    ImGui::MenuItem("ImGui metrics", nullptr, &ui_->metrics_open);  // for developers: windows, draw calls, items
    ImGui::EndMenu();
  }
  const std::string title = model_.editor().map().name + (model_.editor().dirty() ? " *" : "");
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 20);
  ImGui::TextUnformatted(title.c_str());
  ImGui::EndMainMenuBar();
}

// ---- Side panel ----------------------------------------------------------------------------------------------

void WorkbenchWindow::side_panel(const Viewport& area) {
  panel_area_ = area;
  ImGui::SetNextWindowPos(im(area.x_px, area.y_px));
  ImGui::SetNextWindowSize(im(area.width_px, area.height_px));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBackground;  // cleared instead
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
      const Rgba backdrop = theme_.frame_clear();  // the table's colour: the picture is opaque, drawn without blending
      ui_->board_cache.draw(*ImGui::GetBackgroundDrawList(), table, version, [&](ImDrawList& list) {
        DrawListSink inner(list, view, table, theme_);
        inner.set_table_cleared(true);
        s->draw_board_layer(model_.layers.navmesh, inner);
      }, &backdrop);
    }
    workbench::MatchLayers dynamic = model_.layers;
    dynamic.board = false;
    s->draw(dynamic, preview, sink, [] {});  // the overlay is in the cached picture
  }, hovering);
}


// ---- Overlays and dialogs -----------------------------------------------------------------------------------------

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
