#pragma once
/// The workbench window's own state, shared by the shell (WorkbenchWindow.cpp) and the panel files
/// (*Panel.cpp); internal to render/.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/ChartModel.h"
#include "render/OverlayTexture.h"
#include "render/WorkbenchWindow.h"

namespace eurosim::render {

/// Signal charts as drawn (x relative to a start), kept between frames while the series they came from stay
/// (a 100,000-frame replay's series are not copied again every frame).
struct SignalCharts {
  std::uint64_t revision = 0;  ///< workbench::ReplaySession::signals_revision() they were built from
  double t0_s = 0.0;
  std::vector<std::vector<chart::Series>> charts;
};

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
  std::optional<workbench::Panel> tab_shown;  ///< the tab ImGui shows
  bool metrics_open = false;                  ///< Help > ImGui metrics: ImGui's own metrics window
  std::string live_endpoint = "tcp://127.0.0.1:5556";
  std::string record_path = "live-recording.jsonl";
  std::string replay_path = "live-recording.jsonl";
  std::string signals_csv_path = "signals.csv";
  std::string live_signals_csv_path = "live-signals.csv";
  /// The replay's signal charts as drawn, rebuilt only when the chosen signals change.
  SignalCharts replay_signal_charts;
  bool live_signals_all_history = false;  ///< the live signals' time axis: all the history, not the last 30 s
  std::string teleop_endpoint = "tcp://127.0.0.1:5557";  ///< render/TeleopPanel.cpp
  std::string teleop_actuator = "arm";
  float teleop_angle_rad = 0.0f;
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

}  // namespace eurosim::render
