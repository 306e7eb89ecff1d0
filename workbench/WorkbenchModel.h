#pragma once
/// Everything the workbench window shows and every command a user has, without the window: the map being
/// edited (MapEditor), the match being watched (MatchSession), the policy, layers, the selected decision and
/// candidate, the open panel and the messages for the user. The GUI draws this model and turns clicks and
/// keys into its commands; scripts (`eurosim gui --script`) and tests call the same commands by name.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/learn/Evaluation.h"
#include "core/learn/PolicyFile.h"
#include "workbench/GridEpisode.h"
#include "workbench/LiveView.h"
#include "workbench/MapEditor.h"
#include "workbench/TrainingJob.h"
#include "workbench/MatchSession.h"
#include "workbench/TeleopSession.h"

namespace eurosim::workbench {

enum class Panel : std::uint8_t { Map, Match, Plan, Editor, Training, Live };
const char* to_string(Panel p);
std::optional<Panel> parse_panel(const std::string& name);

/// A line for the user: what failed (bad file, failed training) or what happened (saved).
struct UserMessage {
  bool error = false;
  std::string text;
};

class WorkbenchModel {
 public:
  /// Opens `map` (already loaded; `path` may be empty) with `policy_path` ("" for none) for the match.
  WorkbenchModel(Map map, std::string path, std::string policy_path = {});
  ~WorkbenchModel();
  WorkbenchModel(const WorkbenchModel&) = delete;
  WorkbenchModel& operator=(const WorkbenchModel&) = delete;

  // ---- Documents --------------------------------------------------------------------------------------------
  MapEditor& editor() { return editor_; }
  const MapEditor& editor() const { return editor_; }
  /// Opens a map file (the editor and the match switch to it); false with a message on failure.
  bool open_map(const std::string& path);
  /// Loads the policy our robot (and the rival) plans with; "" removes it (A* goal by goal). The match restarts.
  bool load_policy(const std::string& path);
  const std::string& policy_path() const { return policy_path_; }
  const learn::Policy* policy() const { return policy_ ? &*policy_ : nullptr; }

  // ---- The match ----------------------------------------------------------------------------------------------
  /// The match on the last valid version of the edited field map; null for grid maps.
  MatchSession* session() { return session_.get(); }
  const MatchSession* session() const { return session_.get(); }
  /// Starts the match again with `config`'s seed and opponent (the policy stays).
  void restart(std::uint64_t seed, match::OpponentKind opponent);
  /// How our robot plans (match::Strategy): policy needs a field policy, plan a plan file (eurosim solve -o);
  /// false with a message otherwise. The match restarts.
  bool set_strategy(match::Strategy strategy, const std::string& plan_path = "");
  match::Strategy strategy() const { return strategy_; }
  /// Our colour: the match restarts with our robot on `team` (the map's robot and opponent change sides; the
  /// engine plays the mirror image, world/TeamFrame.h). False with a message when the map cannot be played so.
  bool set_team(Team team);
  /// Our colour in the match (the map's, unless set_team chose the other).
  Team team() const;
  const std::string& plan_path() const { return plan_path_; }
  /// Call once per frame (and after edits): restarts the match when the edited map changed and is valid.
  void sync();
  /// On grid maps with a policy: its greedy episode, shown at decision `grid_step` (0: the start).
  const GridEpisode* grid_episode() const { return grid_episode_.get(); }
  std::size_t grid_step = 0;
  /// True when the match shows an older map than the editor because the edited one has problems.
  bool match_is_stale() const { return stale_; }

  MatchLayers layers;
  Panel panel = Panel::Match;
  bool help_open = false;
  /// The decision whose candidates the plan stepper shows: -1 follows the one being carried out.
  int selected_decision = -1;
  /// The candidate whose path is previewed on the board, -1 for none.
  int selected_candidate = -1;
  /// What the editor has selected (it is highlighted on the board; drags move it).
  std::optional<PickHit> selection;
  /// The selection's outline on the board: a disc or polygon in map units (none without a selection).
  std::optional<Shape> selection_outline() const;
  /// The decision the plan stepper shows now (selected or current), -1 before the first.
  int shown_decision() const;
  /// The previewed path of the selected candidate (empty when none).
  std::vector<Vec2> preview() const;

  // ---- Training and comparison ------------------------------------------------------------------------------
  /// Starts a training job in the background; false (with a message) while another one runs.
  bool start_training(TrainingSpec spec);
  TrainingJob* training() { return training_.get(); }
  const TrainingJob* training() const { return training_.get(); }
  /// Saves the finished run with the best greedy Pf; false with a message when there is none or saving fails.
  bool save_best_policy(const std::string& path);
  /// Evaluates policy files on grid map files beside the optimum; false with a message naming the bad file.
  bool evaluate(const std::vector<std::string>& policy_paths, const std::vector<std::string>& map_paths);
  const std::optional<learn::Evaluation>& evaluation() const { return evaluation_; }
  /// Short names of the evaluated policies (file stems), in order.
  const std::vector<std::string>& evaluation_names() const { return evaluation_names_; }

  // ---- Live mode and replay -----------------------------------------------------------------------------------
  /// What the board shows: the simulated match, the live robot, or a replayed recording.
  enum class BoardMode : std::uint8_t { Match, Live, Replay };
  BoardMode board_mode = BoardMode::Match;
  /// Opens a telemetry::FrameSource for an endpoint (app wires in the network one; tests a fake).
  using LiveConnector = std::function<std::unique_ptr<telemetry::FrameSource>(const std::string& endpoint, std::string& error)>;
  void set_live_connector(LiveConnector connector) { connector_ = std::move(connector); }
  /// The clock live receive times are on (the GUI gives the network's; tests a fake). [Units: s]
  void set_live_clock(std::function<double()> clock) { live_clock_ = std::move(clock); }
  /// Connects the live view to `endpoint` on the current field map; false with a message on failure.
  bool connect_live(const std::string& endpoint);
  void disconnect_live();
  LiveView* live() { return live_.get(); }
  const LiveView* live() const { return live_.get(); }
  /// Opens a recording or match record for replay; false with the reader's message (FILE:LINE: what).
  bool open_replay(const std::string& path);
  /// True while the picture changes without the user doing anything: a match or a replay playing, a
  /// training job running, a live link open. The window redraws then at its frame rate, otherwise only on
  /// input (and a few times a second).
  bool animating() const;
  ReplaySession* replay() { return replay_.get(); }
  const ReplaySession* replay() const { return replay_.get(); }
  const std::string& replay_path() const { return replay_path_; }
  /// Per frame: polls the live view with the live clock, advances the replay by `wall_s`.
  void update_live(double wall_s);

  // ---- Teleop (docs/workbench.md, "Teleop") -------------------------------------------------------------------
  /// Opens a telemetry::CommandLink to a MotorController endpoint (app wires in net's ZeroMQ worker, with the
  /// CURVE keys of the command line; tests a fake).
  using TeleopConnector =
      std::function<std::unique_ptr<telemetry::CommandLink>(const std::string& endpoint, std::string& error)>;
  void set_teleop_connector(TeleopConnector connector) { teleop_connector_ = std::move(connector); }
  /// Starts driving the robot at `endpoint` by hand, with the current field map's robot's limits; false with a
  /// message when there is no network layer, no field map with a robot, or the endpoint is unusable.
  bool connect_teleop(const std::string& endpoint);
  /// Stops a robot being driven, then closes the link.
  void disconnect_teleop();
  TeleopSession* teleop() { return teleop_.get(); }
  const TeleopSession* teleop() const { return teleop_.get(); }
  /// Per frame (update_live calls it): refuses driving while the Match tab's match plays, updates the session.
  void update_teleop();
  /// The clock teleop runs on (steady, seconds). [Units: s]
  static double teleop_clock_s();

  // ---- Messages -----------------------------------------------------------------------------------------------
  const std::vector<UserMessage>& messages() const { return messages_; }
  void report(bool error, std::string text);
  void clear_messages() { messages_.clear(); }

  // ---- Commands by name (scripts) -----------------------------------------------------------------------------
  /// Runs one script line ("play 12", "layer navmesh on", "edit move stand.yellow.1 400 300", ...; the
  /// commands are the table of workbench/ScriptCommands.h, listed in docs/workbench.md). Returns an empty
  /// string on success, else what was wrong with the line.
  std::string command(const std::string& line);
  /// Runs a script: every non-empty line not starting with '#'. Stops at the first failing line and returns
  /// `SOURCE:LINE: message`; empty when all lines ran.
  std::string run_script(const std::string& text, const std::string& source);

 private:
  /// Plays valid_map_ anew with our robot on team_ (the match restarts with the current configuration).
  void play_valid_map();
  void start_session(const match::MatchConfig& config);
  match::MatchConfig base_config() const;

  MapEditor editor_;
  std::string policy_path_;
  std::optional<learn::Policy> policy_;
  match::Strategy strategy_ = match::Strategy::Auto;
  std::string plan_path_;
  std::vector<goap::PlanAction> plan_;
  Map match_map_;                     ///< the map the session plays (a copy: editing does not disturb it); the
                                      ///< mirror image of table_map_ when our robot is green
  Map valid_map_;                     ///< the edited map as it last was valid
  Map table_map_;                     ///< valid_map_ with our robot on team_ (table coordinates)
  std::optional<Team> team_;          ///< chosen colour; none: the map's
  bool mirrored_ = false;
  std::string match_text_;            ///< its canonical text
  std::unique_ptr<MatchSession> session_;
  std::unique_ptr<GridEpisode> grid_episode_;
  bool stale_ = false;
  std::vector<UserMessage> messages_;
  std::unique_ptr<TrainingJob> training_;
  LiveConnector connector_;
  std::function<double()> live_clock_;
  std::unique_ptr<LiveView> live_;
  Map live_map_;                      ///< the field the live view and the replay draw on
  std::unique_ptr<ReplaySession> replay_;
  std::string replay_path_;
  TeleopConnector teleop_connector_;
  std::unique_ptr<TeleopSession> teleop_;
  std::optional<learn::Evaluation> evaluation_;
  std::vector<std::string> evaluation_names_;
};

}  // namespace eurosim::workbench
