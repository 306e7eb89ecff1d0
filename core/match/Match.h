#pragma once
/// A full 90 s match on the 2015 field (sections 4.1, 4.4–4.6): our robot driven by the controller FSM and
/// the GOAP planner, an opponent with a selectable behaviour, sensors, the emergency stop, board effects and
/// Eurobot 2015 scoring. A Match owns all of its state: several run side by side in one process.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/goap/Explanation.h"
#include "core/goap/FieldDomain.h"
#include "core/goap/Planner.h"
#include "core/learn/QFunction.h"
#include "core/learn/Features.h"
#include "core/match/Motors.h"
#include "core/match/Navigator.h"
#include "core/match/Sensors.h"
#include "core/motion/MotionModel.h"
#include "core/world/BoardState.h"
#include "core/world/Scoring.h"

namespace eurosim::match {

enum class ControllerState : std::uint8_t { Ready, CalculatePlan, PerformPlan, EmergencyStop, Done };
enum class OpponentKind : std::uint8_t { Static, Patrol, RandomWalk, Rival };

/// How our robot chooses its actions at every CalculatePlan.
enum class Strategy : std::uint8_t {
  Auto,        ///< Policy when a policy is given, else AStar
  Policy,      ///< the thesis's planner: depth first along the highest Q to the end of the match
  AStar,       ///< A* goal by goal: the next stack, then a cup, the clapperboards, the carpets
  Admissible,  ///< A* for the most points to the end of the match, within the node budget (best plan so far)
  Plan,        ///< a fixed plan (MatchConfig::plan, e.g. the solver's): its steps in order, those that no
               ///< longer apply skipped
  External,    ///< one action at a time from MatchConfig::decider (a learner exploring; not on the CLI)
};

const char* to_string(ControllerState s);
const char* to_string(OpponentKind k);
const char* to_string(Strategy s);
std::optional<OpponentKind> parse_opponent_kind(const std::string& name);
std::optional<Strategy> parse_strategy(const std::string& name);

/// The planner's handling times: the motion model's actuator timings, for a match of `match_s` seconds.
goap::FieldPlanningConfig planning_config(const motion::MotionParams& m, double match_s);

/// A trained policy for the planner (optional: without one the planner uses A* goal by goal).
struct PolicyRef {
  const learn::QFunction* q = nullptr;
  learn::FeatureSet features;
};

class Match;

/// Chooses our robot's next action one decision at a time (Strategy::External). Called at every
/// CalculatePlan with the candidates that apply (never empty) and where the opponent is.
class Decider {
 public:
  virtual ~Decider() = default;
  virtual goap::PlanAction choose(const Match& m, const goap::FieldDomain& domain, const goap::WorldState& s,
                                  const std::vector<goap::PlanAction>& candidates, Vec2 opponent) = 0;
};

struct MatchConfig {
  double tick_s = 0.06;                 ///< controller period (section 4.1.1) [Units: s]
  double duration_s = 90.0;             ///< at this time every drive and actuator is killed [Units: s]
  OpponentKind opponent = OpponentKind::Static;
  std::uint64_t seed = 1;               ///< random walk, sensor noise
  bool emergency_stop = true;
  double stop_distance_mm = 250.0;      ///< front reading that triggers the emergency stop
  double emergency_wait_s = 1.0;        ///< how long the robot stays stopped before replanning [Units: s]
  double opponent_give_way_s = 2.0;     ///< a scripted opponent that waited this long for us takes a new leg [Units: s]
  double opponent_margin_mm = 250.0;    ///< added around the opponent on the NavMesh after an emergency stop: its
                                        ///< clearance, at least the stop distance so that driving round it does not stop again
  SensorConfig sensors;
  PolicyRef policy;                     ///< our robot's policy
  PolicyRef opponent_policy;            ///< the rival's (it plays the other colour); none: the same as ours
  Strategy strategy = Strategy::Auto;   ///< ours; the rival plays Auto
  std::vector<goap::PlanAction> plan;   ///< the fixed plan of Strategy::Plan
  Decider* decider = nullptr;           ///< Strategy::External; must outlive the match
  std::uint64_t plan_budget = 20000;    ///< nodes per planning call
  /// Policy strategy: how many of the best-rated first actions the planner follows to the end before
  /// choosing (goap::PlanRequest::lookahead; 0 or 1: the policy's plan alone). 2 costs about twice the
  /// planning time and gains points on boards the policy was not trained on (docs/planner.md).
  int policy_lookahead = 2;
  bool record_decisions = false;        ///< keep every plan and its explanation (the workbench's plan stepper)
  /// Our robot's drives; null: simulated with the motion model. With real motors, call step() every tick_s of
  /// wall time: travel ends when the robot reports it stopped, not by the motion model's clock.
  std::shared_ptr<Motors> motors;
};

/// One CalculatePlan of a robot, kept when MatchConfig::record_decisions is set.
struct MatchDecision {
  double t = 0.0;
  std::string robot;
  goap::PlanResult plan;
  Pose pose;                                    ///< where the robot was when it planned
  goap::WorldState state;                       ///< the planner's state it planned from
  /// The policy's view of the first decision: every candidate with its Q-value and feature terms (only
  /// with a policy; the A* planner without one has no values to show).
  std::optional<goap::DecisionExplanation> explanation;
};

struct MatchEvent {
  double t = 0.0;
  std::string robot;   ///< "main", "opponent"
  std::string kind;    ///< "state", "pick", "deliver", "collect", "empty", "flip", "carpet", "climb", "emergency_stop",
                       ///< "collision", "replan", "skip", "no_path", "motors", "end"
  std::string detail;
};

/// An executed action: the planner's estimate beside the time execution took (emergency stops interrupt an
/// action, so interrupted ones are not listed).
struct ActionTiming {
  std::string robot;
  std::string action;
  double estimated_s = 0.0;
  double actual_s = 0.0;
};

/// What a robot looks like at one moment (for records, the GUI and tests).
struct RobotSnapshot {
  std::string name;
  Team team = Team::Yellow;
  Pose pose;
  double radius_mm = 150.0;
  ControllerState state = ControllerState::Ready;
  std::string target;                  ///< what the current action goes for
  std::vector<Vec2> path;              ///< waypoints still to drive
  bool moving = false;
  bool gripper_closed = false;
  bool arm_out = false;
  bool final_drive = false;            ///< on the last straight drive of an action (into the target, or a sweep)
  int decision = -1;                   ///< index into Match::decisions() of the plan being performed
  int plan_step = -1;                  ///< its step being performed
};

struct TickRecord {
  double t = 0.0;
  RobotSnapshot ours;
  RobotSnapshot opponent;
  SensorReadings sensors{};
  int score_ours = 0;
  int score_opponent = 0;
};

/// One element's new state, logged whenever the board changes (the element topic of records and telemetry).
struct ElementChange {
  double t = 0.0;
  std::size_t element = 0;  ///< index into the map's elements
  ElementState state;
};

/// A team's score per rule after it changed (the score topic).
struct ScoreChange {
  double t = 0.0;
  Team team = Team::Yellow;
  ScoreBreakdown score;
};

class Match {
 public:
  /// `navigators` makes a navigator for a robot radius and team (one per robot). The map must outlive the match.
  using NavigatorFactory = std::function<std::unique_ptr<Navigator>(const Map& map, double radius_mm, Team team)>;
  Match(const Map& map, MatchConfig config, const NavigatorFactory& navigators);
  ~Match();
  Match(const Match&) = delete;
  Match& operator=(const Match&) = delete;

  /// Advances one tick (config.tick_s). Does nothing after the end.
  void step();
  /// Runs until the end of the match.
  void run();
  bool finished() const;
  double time() const { return t_; }

  const BoardState& board() const { return board_; }
  ScoreBreakdown score(Team team) const;
  const std::vector<MatchEvent>& events() const { return events_; }
  const std::vector<TickRecord>& record() const { return record_; }
  /// Every element change and score change so far, in time order (the first tick logs both teams' scores).
  const std::vector<ElementChange>& element_changes() const { return element_changes_; }
  const std::vector<ScoreChange>& score_changes() const { return score_changes_; }
  int collisions() const { return collisions_; }
  int emergency_stops() const { return emergency_stops_; }
  const std::vector<ActionTiming>& action_timings() const { return timings_; }
  const std::vector<MatchDecision>& decisions() const { return decisions_; }
  /// Increases whenever a robot changes the board (pick, delivery, flip).
  std::uint64_t board_revision() const { return board_revision_; }
  const MatchConfig& config() const { return config_; }
  /// The planning domain of our robot (approach and finish points of its actions) and of the rival.
  const goap::FieldDomain& domain_of(const std::string& robot) const;
  /// Our robot's team.
  Team our_team() const;
  const Map& map() const { return map_; }

 private:
  class Robot;
  void update_opponent();
  void check_collision();
  void record_tick();
  void log_board_changes();  // element_changes_ and score_changes_ after the board changed
  Disc disc_of(const Robot& r) const;

  const Map& map_;
  MatchConfig config_;
  BoardState board_;
  double t_ = 0.0;
  bool ended_ = false;
  std::unique_ptr<Robot> ours_;
  std::unique_ptr<Robot> rival_;       // the opponent, when it plays with the AI
  // Scripted opponents (static, patrol, random walk):
  Pose opp_pose_;
  motion::MotionPlan opp_motion_;
  double opp_motion_start_ = 0.0;
  std::size_t opp_waypoint_ = 0;
  double opp_waited_s_ = 0.0;  // how long the scripted opponent has been waiting for us
  std::unique_ptr<Navigator> opp_nav_;
  Rng rng_;
  std::vector<MatchEvent> events_;
  std::vector<TickRecord> record_;
  std::vector<ElementChange> element_changes_;
  std::vector<ScoreChange> score_changes_;
  BoardState logged_board_;                      // the board as element_changes_ last left it
  std::array<ScoreBreakdown, 2> logged_scores_{};
  bool logged_once_ = false;
  std::vector<ActionTiming> timings_;
  std::vector<MatchDecision> decisions_;
  int collisions_ = 0;
  bool in_contact_ = false;
  int emergency_stops_ = 0;
  int next_stack_ = 0;
  std::uint64_t board_revision_ = 0;
  std::uint64_t scored_revision_ = UINT64_MAX;
  int score_ours_ = 0;
  int score_opponent_ = 0;
  SensorReadings last_sensors_{800.0, 400.0, 400.0};
  friend class Robot;
};

}  // namespace eurosim::match
