#include "core/match/Match.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/goap/FieldPolicyRater.h"
#include "core/match/NavTravel.h"

namespace eurosim::match {
namespace {

constexpr double kEpsS = 1e-9;

RobotSpec rival_spec(const OpponentSpec& o, const RobotSpec& ours) {
  RobotSpec r = ours;
  r.name = o.name;
  r.team = o.team;
  r.start = o.start;
  r.radius_mm = o.radius_mm;
  r.max_speed_mm_s = o.speed_mm_s;
  return r;
}

}  // namespace

goap::FieldPlanningConfig planning_config(const motion::MotionParams& m, double match_s) {
  goap::FieldPlanningConfig c;
  c.match_s = match_s;
  c.pick_stand_s = m.pick_stand_s();
  c.pick_bulb_s = m.pick_bulb_s();
  c.build_s = m.build_s();
  c.pick_cup_s = m.pick_cup_s();
  c.collect_popcorn_s = m.collect_popcorn_s();
  c.deliver_cup_s = m.deliver_cup_s();
  c.empty_popcorn_s = m.empty_popcorn_s();
  c.flip_clapper_s = m.flip_clapper_s();
  c.lay_carpet_s = m.lay_carpet_s();
  c.climb_s = m.climb_s();
  return c;
}

const char* to_string(ControllerState s) {
  switch (s) {
    case ControllerState::Ready: return "Ready";
    case ControllerState::CalculatePlan: return "CalculatePlan";
    case ControllerState::PerformPlan: return "PerformPlan";
    case ControllerState::EmergencyStop: return "EmergencyStop";
    case ControllerState::Done: return "Done";
  }
  return "?";
}

const char* to_string(OpponentKind k) {
  switch (k) {
    case OpponentKind::Static: return "static";
    case OpponentKind::Patrol: return "patrol";
    case OpponentKind::RandomWalk: return "random";
    case OpponentKind::Rival: return "rival";
  }
  return "?";
}

const char* to_string(Strategy s) {
  switch (s) {
    case Strategy::Auto: return "auto";
    case Strategy::Policy: return "policy";
    case Strategy::AStar: return "astar";
    case Strategy::Admissible: return "admissible";
    case Strategy::Plan: return "plan";
    case Strategy::External: return "external";
  }
  return "?";
}

std::optional<Strategy> parse_strategy(const std::string& name) {
  for (Strategy s : {Strategy::Auto, Strategy::Policy, Strategy::AStar, Strategy::Admissible, Strategy::Plan,
                     Strategy::External}) {
    if (name == to_string(s)) return s;
  }
  return std::nullopt;
}

std::optional<OpponentKind> parse_opponent_kind(const std::string& name) {
  if (name == "static") return OpponentKind::Static;
  if (name == "patrol") return OpponentKind::Patrol;
  if (name == "random") return OpponentKind::RandomWalk;
  if (name == "rival") return OpponentKind::Rival;
  return std::nullopt;
}

/// One robot run by the controller FSM of section 4.1: plans with the GOAP planner, drives along NavMesh
/// paths with the motion model, acts on the board, and stops when the opponent is in the way.
class Match::Robot {
 public:
  Robot(Match& m, const RobotSpec& spec, std::unique_ptr<Navigator> nav, Strategy strategy, const PolicyRef& policy,
        Motors* motors = nullptr)
      : m_(m), spec_(spec), motion_(motion::MotionParams::from(spec)), travel_(std::move(nav), motion_), motors_(motors),
        pose_(spec.start) {
    domain_ = std::make_unique<goap::FieldDomain>(m.map_, spec_, planning_config(motion_, m.config_.duration_s), &travel_);
    if (policy.q != nullptr) rater_ = std::make_unique<goap::FieldPolicyRater>(*domain_, *policy.q, policy.features);
    strategy_ = strategy == Strategy::Auto ? (rater_ ? Strategy::Policy : Strategy::AStar) : strategy;
    if (strategy_ == Strategy::Policy && !rater_) strategy_ = Strategy::AStar;  // documented: no policy, no values
    ws_ = domain_->initial_state();
    for (std::size_t i = 0; i < m.map_.elements.size(); ++i) {
      const Element& e = m.map_.elements[i];
      if (e.type == ElementType::Carpet && e.held_by == spec_.name) carpets_.push_back({static_cast<std::uint32_t>(i)});
    }
  }

  const std::string& name() const { return spec_.name; }
  const goap::FieldDomain& domain() const { return *domain_; }
  Team team() const { return spec_.team; }
  double radius() const { return spec_.radius_mm; }
  Pose pose() const { return pose_; }
  ControllerState state() const { return state_; }

  /// Step 1..5 of one controller update at time t, with the other robot as `other`.
  void tick(double t, const Disc& other, const SensorReadings& sensors) {
    switch (state_) {
      case ControllerState::Ready: transition(t, ControllerState::CalculatePlan, "start cord pulled"); break;
      case ControllerState::CalculatePlan: calculate_plan(t, other); break;
      case ControllerState::PerformPlan: perform(t, other, sensors); break;
      case ControllerState::EmergencyStop:
        if (t + kEpsS >= stop_until_) transition(t, ControllerState::CalculatePlan, "resume after emergency stop");
        break;
      case ControllerState::Done: break;
    }
  }

  /// At the end of the match: an action that is done by then still takes effect; then freeze where the
  /// robot is and kill every actuator.
  void kill(double t) {
    if (motors_ == nullptr && state_ == ControllerState::PerformPlan && phase_ != Phase::None) {
      double handling_start = phase_start_;
      if (phase_ == Phase::Travel) handling_start += motion_plan_.duration_s();
      const double done = handling_start + handling_s(current_action());
      if (done <= t + kEpsS) {
        pose_ = motion_plan_.end_pose();
        finish_step(done);
      }
    }
    if (motors_ != nullptr) {
      motors_->stop();
    } else if (phase_ == Phase::Travel) {
      pose_ = motion_plan_.pose_at(t - phase_start_);
    }
    phase_ = Phase::None;
    if (state_ != ControllerState::Done) transition(t, ControllerState::Done, "90 s: drives and actuators killed");
  }

  void advance_pose(double t) {
    if (motors_ != nullptr) {
      poll_motors(t);
    } else if (phase_ == Phase::Travel) {
      pose_ = motion_plan_.pose_at(t - phase_start_);
    }
    // Carried elements ride on the robot.
    for (ElementId id : carried_) m_.board_.elements[id.index].position_mm = pose_.position_mm;
    for (ElementId id : carpets_) m_.board_.elements[id.index].position_mm = pose_.position_mm;
    if (bulb_) m_.board_.elements[bulb_->index].position_mm = pose_.position_mm;
    if (cup_) m_.board_.elements[cup_->index].position_mm = pose_.position_mm;
  }

  RobotSnapshot snapshot(double t) const {
    RobotSnapshot s;
    s.name = spec_.name;
    s.team = spec_.team;
    s.pose = pose_;
    s.radius_mm = spec_.radius_mm;
    s.state = state_;
    s.moving = motors_ != nullptr ? remote_moving_ : phase_ == Phase::Travel && t - phase_start_ < motion_plan_.duration_s();
    s.gripper_closed = !carried_.empty() || bulb_.has_value();
    const bool final_drive = phase_ == Phase::Travel && t - phase_start_ + kEpsS >= final_start_s_;
    s.final_drive = final_drive;
    s.arm_out = (phase_ == Phase::Handling || final_drive) && current_action().kind == goap::ActionKind::FlipClapper;
    if (state_ == ControllerState::PerformPlan && step_ < plan_.steps.size()) {
      s.target = plan_.steps[step_].target;
      s.decision = decision_;
      s.plan_step = static_cast<int>(step_);
    }
    if (phase_ == Phase::Travel) s.path = remaining_path_;
    return s;
  }

 private:
  enum class Phase : std::uint8_t { None, Travel, Handling };

  goap::PlanAction current_action() const { return plan_.steps.at(step_).action; }

  void transition(double t, ControllerState to, const std::string& why) {
    state_ = to;
    m_.events_.push_back({t, spec_.name, "state", std::string(match::to_string(to)) + ": " + why});
  }

  void refresh_world(double t) {
    domain_->sync(ws_, m_.board_);
    ws_.time = t;
    ws_.robot = pose_.position_mm;
    ws_.heading_rad = pose_.theta_rad;
  }

  void set_avoidance(std::optional<Disc> opponent) { travel_.set_opponent(opponent); }

  void calculate_plan(double t, const Disc& other) {
    // Elements that left the table since the last plan are no longer in the way.
    travel_.sync_elements(m_.board_);
    if (avoid_) set_avoidance(Disc{other.center, other.radius + m_.config_.opponent_margin_mm});
    refresh_world(t);
    if (rater_) rater_->set_opponent(other.center);
    plan_ = make_plan(t, other.center);
    step_ = 0;
    if (plan_.steps.empty() && avoid_) {
      // Nothing reachable round the opponent: wait, then plan again as if the way were clear (the emergency
      // stop still guards the drive).
      avoid_ = false;
      set_avoidance(std::nullopt);
      stop_until_ = t + m_.config_.emergency_wait_s;
      transition(t, ControllerState::EmergencyStop, "nothing reachable round the opponent: waiting");
      return;
    }
    if (plan_.steps.empty()) {
      transition(t, ControllerState::Done, std::string("nothing left to plan (") + goap::to_string(plan_.status) + ")");
      return;
    }
    m_.events_.push_back({t, spec_.name, "replan", std::to_string(plan_.steps.size()) + " steps, " +
                                                       goap::to_string(plan_.status)});
    decision_ = -1;
    if (m_.config_.record_decisions) {
      MatchDecision d{t, spec_.name, plan_, pose_, ws_, std::nullopt};
      if (rater_) {
        goap::PlanExplanation e = goap::explain(*domain_, *rater_, ws_, plan_);
        if (!e.decisions.empty()) d.explanation = std::move(e.decisions.front());
      }
      decision_ = static_cast<int>(m_.decisions_.size());
      m_.decisions_.push_back(std::move(d));
    }
    transition(t, ControllerState::PerformPlan, "plan ready");
  }

  /// Policy: the thesis's planner to the end of the match. Admissible: A* to the end of the match within the
  /// budget. Plan: the fixed plan's remaining steps. AStar: A* goal by goal in priority order.
  goap::PlanResult make_plan(double t, Vec2 opponent) {
    goap::PlanRequest req;
    req.budget.max_expanded = m_.config_.plan_budget;
    req.rater = rater_.get();  // Q-values in every plan when there is a policy
    if (strategy_ == Strategy::Policy) {
      req.heuristic = goap::HeuristicKind::Policy;
      req.lookahead = m_.config_.policy_lookahead;
      return goap::plan(*domain_, ws_, req);
    }
    if (strategy_ == Strategy::Admissible) return goap::plan(*domain_, ws_, req);
    if (strategy_ == Strategy::Plan) return fixed_plan(t);
    if (strategy_ == Strategy::External) return external_plan(opponent);
    for (goap::Goal::Kind g : {goap::Goal::Kind::BuildTower, goap::Goal::Kind::DeliverPopcorn,
                               goap::Goal::Kind::FlipClapperboards, goap::Goal::Kind::LayCarpets}) {
      req.goal.kind = g;
      goap::PlanResult r = goap::plan(*domain_, ws_, req);
      if (!r.steps.empty() && r.status != goap::PlanStatus::NoPlan) return r;
    }
    return {};
  }

  /// One step, chosen by the decider among the candidates (none: the robot is done).
  goap::PlanResult external_plan(Vec2 opponent) {
    goap::PlanResult r;
    std::vector<goap::PlanAction> candidates;
    domain_->candidates(ws_, candidates);
    if (candidates.empty() || m_.config_.decider == nullptr) return r;
    const goap::PlanAction a = m_.config_.decider->choose(m_, *domain_, ws_, candidates, opponent);
    goap::PlanStep step;
    step.action = a;
    step.target = domain_->target_name(a);
    step.start_time = ws_.time;
    step.duration = domain_->duration(ws_, a);
    step.reward = domain_->points(ws_, a);
    r.status = goap::PlanStatus::Found;
    r.reward = step.reward;
    r.steps.push_back(step);
    return r;
  }

  /// The fixed plan from its next step on: the steps that apply in turn; the others are skipped for good.
  goap::PlanResult fixed_plan(double t) {
    goap::PlanResult r;
    r.status = goap::PlanStatus::Found;
    fixed_index_.clear();
    goap::WorldState s = ws_;
    const std::vector<goap::PlanAction>& all = m_.config_.plan;
    for (std::size_t i = fixed_next_; i < all.size(); ++i) {
      if (!domain_->applicable(s, all[i])) {
        // While the opponent is an obstacle it may be all that is in the way: no plan now makes the robot
        // wait and try again without it (calculate_plan); only a step that fails then is dropped.
        if (r.steps.empty() && avoid_) break;
        if (r.steps.empty()) {  // not even the first remaining step applies: it is dropped
          m_.events_.push_back({t, spec_.name, "skip", domain_->target_name(all[i]) + " (" + goap::to_string(all[i].kind) + ") no longer applies"});
          fixed_next_ = i + 1;
          continue;
        }
        break;  // later steps may apply again once this one is replanned
      }
      goap::PlanStep step;
      step.action = all[i];
      step.target = domain_->target_name(all[i]);
      step.start_time = s.time;
      if (rater_) step.q = rater_->q(s, all[i]);
      const goap::ActionOutcome o = domain_->apply(s, all[i]);
      step.duration = o.duration;
      step.reward = o.reward;
      r.reward += o.reward;
      r.steps.push_back(step);
      fixed_index_.push_back(i);
    }
    if (r.steps.empty()) r.status = goap::PlanStatus::NoPlan;
    return r;
  }

  void perform(double t, const Disc& other, const SensorReadings& sensors) {
    if (phase_ == Phase::None) {
      start_step(t);
      return;
    }
    if (phase_ == Phase::Travel && motors_ != nullptr) {
      // Real drives: the robot says when it has arrived (stopped, nothing queued).
      if (m_.config_.emergency_stop && remote_moving_ && sensors[0] < m_.config_.stop_distance_mm) {
        emergency_stop(t, other);
        return;
      }
      trim_path();
      if (remote_moving_ || !remote_started_) return;
      phase_ = Phase::Handling;
      phase_start_ = t;
    }
    if (phase_ == Phase::Travel) {
      const double local = t - phase_start_;
      const bool driving = motion_plan_.driving_at(local) > 0;
      if (m_.config_.emergency_stop && driving && sensors[0] < m_.config_.stop_distance_mm) {
        emergency_stop(t, other);
        return;
      }
      trim_path();
      if (local + kEpsS < motion_plan_.duration_s()) return;
      // Arrived between two ticks: handling starts at the exact arrival time, not at this tick.
      pose_ = motion_plan_.end_pose();
      phase_ = Phase::Handling;
      phase_start_ += motion_plan_.duration_s();
    }
    const double done = phase_start_ + handling_s(current_action());
    if (t + kEpsS < done) return;
    finish_step(done);
    // Simulated drives go on with the next step at the exact time the last one ended, as the planner's
    // times assume (real drives start it at the next controller update).
    if (motors_ == nullptr && step_ < plan_.steps.size()) {
      start_step(done);
      if (phase_ == Phase::Travel) advance_pose(t);
    }
  }

  void start_step(double t) {
    if (step_ >= plan_.steps.size()) {
      transition(t, ControllerState::CalculatePlan, "plan completed");
      return;
    }
    refresh_world(t);
    const goap::PlanAction a = current_action();
    if (!domain_->applicable(ws_, a)) {  // the opponent took it, or time is short: plan again
      m_.events_.push_back({t, spec_.name, "replan", "step " + plan_.steps[step_].target + " no longer applies"});
      transition(t, ControllerState::CalculatePlan, "plan invalid");
      return;
    }
    const Vec2 goal = domain_->target_point(ws_, a);
    const NavTravel::Leg& path = travel_.leg(pose_.position_mm, goal);
    if (!path.reachable) {
      m_.events_.push_back({t, spec_.name, "no_path", plan_.steps[step_].target});
      transition(t, ControllerState::CalculatePlan, "no path");
      return;
    }
    // The path ends at the approach point; the final straight drive (into the target, along the border
    // with the arm out, or up the stairs) follows without stopping the plan.
    remaining_path_ = path.waypoints;
    final_start_s_ = motion::travel_time(motion_, pose_, remaining_path_);
    const Vec2 finish = domain_->finish_point(ws_, a);
    if (distance(goal, finish) > 1e-9) remaining_path_.push_back(finish);
    motion_plan_ = motion::MotionPlan(motion_, pose_, remaining_path_);
    if (motors_ != nullptr) {
      remote_started_ = false;
      if (!motors_->drive(remaining_path_)) m_.events_.push_back({t, spec_.name, "motors", "drive refused: " + motors_->error()});
    }
    phase_ = Phase::Travel;
    phase_start_ = t;
    action_start_ = t;
    estimate_s_ = domain_->duration(ws_, a);
  }

  void trim_path() {
    while (!remaining_path_.empty() && distance(pose_.position_mm, remaining_path_.front()) < 1.0) {
      remaining_path_.erase(remaining_path_.begin());
    }
  }

  double handling_s(goap::PlanAction a) const { return domain_->config().handling_s(a.kind); }

  void emergency_stop(double t, const Disc& other) {
    if (motors_ != nullptr) {
      motors_->stop();
    } else {
      pose_ = motion_plan_.pose_at(t - phase_start_);
    }
    phase_ = Phase::None;
    stop_until_ = t + m_.config_.emergency_wait_s;
    avoid_ = true;
    ++m_.emergency_stops_;
    m_.events_.push_back({t, spec_.name, "emergency_stop", "opponent ahead at " +
                                                               std::to_string(static_cast<int>(distance(pose_.position_mm, other.center) - other.radius)) + " mm"});
    transition(t, ControllerState::EmergencyStop, "threat in the direction of travel");
  }

  /// The action's effect on the board and on the planner's state (step 4 of a controller update: act).
  void finish_step(double t) {
    const goap::PlanAction a = current_action();
    m_.timings_.push_back({spec_.name, goap::to_string(a.kind), estimate_s_, t - action_start_});
    act_on_board(t, a, plan_.steps[step_].target);
    domain_->apply(ws_, a);
    if (strategy_ == Strategy::Plan && step_ < fixed_index_.size()) fixed_next_ = fixed_index_[step_] + 1;
    ++m_.board_revision_;
    if (avoid_) {
      avoid_ = false;
      set_avoidance(std::nullopt);
    }
    phase_ = Phase::None;
    ++step_;
  }

  void act_on_board(double t, goap::PlanAction a, const std::string& target) {
    BoardState& b = m_.board_;
    const auto take = [&](ElementId id) {
      b.elements[id.index].held_by = spec_.name;
      m_.events_.push_back({t, spec_.name, "pick", target});
    };
    switch (a.kind) {
      case goap::ActionKind::PickStand:
        take(domain_->element_of(a));
        carried_.push_back(domain_->element_of(a));
        break;
      case goap::ActionKind::PickBulb:
        take(domain_->element_of(a));
        bulb_ = domain_->element_of(a);
        break;
      case goap::ActionKind::PickCup:
        take(domain_->element_of(a));
        cup_ = domain_->element_of(a);
        break;
      case goap::ActionKind::CollectPopcorn: collect_popcorn(t, a, target); break;
      case goap::ActionKind::BuildSpotlight: build(t, a, target); break;
      case goap::ActionKind::DeliverCup:
      case goap::ActionKind::EmptyPopcorn: set_cup_down(t, a, target); break;
      case goap::ActionKind::FlipClapper:
        b.elements[domain_->element_of(a).index].closed = true;
        m_.events_.push_back({t, spec_.name, "flip", target});
        break;
      case goap::ActionKind::LayCarpet: lay_carpet(t, a, target); break;
      case goap::ActionKind::Climb:
        ++b.team(spec_.team).robots_on_stairs;
        m_.events_.push_back({t, spec_.name, "climb", target});
        break;
      case goap::ActionKind::PickBox:
      case goap::ActionKind::DeliverGoods: break;
    }
  }

  void collect_popcorn(double t, goap::PlanAction a, const std::string& target) {
    if (!cup_) return;
    ElementState& machine = m_.board_.elements[domain_->element_of(a).index];
    ElementState& cup = m_.board_.elements[cup_->index];
    const int taken = std::min(machine.popcorn, spec_.capabilities.cup_capacity_popcorn - cup.popcorn);
    machine.popcorn -= std::max(0, taken);
    cup.popcorn += std::max(0, taken);
    m_.events_.push_back({t, spec_.name, "collect", std::to_string(std::max(0, taken)) + " popcorn from " + target});
  }

  /// The stack goes down on the zone's next slot, the bulb on top when the robot holds it.
  void build(double t, goap::PlanAction a, const std::string& target) {
    BoardState& b = m_.board_;
    const Vec2 at = domain_->drop_point(ws_, a);
    const int stack = m_.next_stack_++;
    std::vector<ElementId> levels = carried_;
    if (bulb_) levels.push_back(*bulb_);
    for (std::size_t i = 0; i < levels.size(); ++i) {
      ElementState& e = b.elements[levels[i].index];
      e.held_by.clear();
      e.position_mm = at;
      e.stack = stack;
      e.level = static_cast<int>(i);
      e.upright = true;
    }
    m_.events_.push_back({t, spec_.name, "deliver",
                          std::to_string(carried_.size()) + " stands" + (bulb_ ? " and the bulb" : "") + " to " + target});
    carried_.clear();
    bulb_.reset();
  }

  /// DeliverCup: the cup stands in the cinema. EmptyPopcorn: its popcorn goes into the basket and the empty
  /// cup is left in front of it.
  void set_cup_down(double t, goap::PlanAction a, const std::string& target) {
    if (!cup_) return;
    ElementState& cup = m_.board_.elements[cup_->index];
    cup.held_by.clear();
    cup.placed = true;
    cup.position_mm = domain_->drop_point(ws_, a);
    if (a.kind == goap::ActionKind::EmptyPopcorn) {
      m_.board_.team(spec_.team).popcorn_in_basket += cup.popcorn;
      m_.events_.push_back({t, spec_.name, "empty", std::to_string(cup.popcorn) + " popcorn into " + target});
      cup.popcorn = 0;
    } else {
      m_.events_.push_back({t, spec_.name, "deliver", "cup to " + target});
    }
    cup_.reset();
  }

  void lay_carpet(double t, goap::PlanAction a, const std::string& target) {
    if (carpets_.empty()) return;
    ElementState& c = m_.board_.elements[carpets_.back().index];
    carpets_.pop_back();
    c.held_by.clear();
    const Rect w = bounds(m_.map_.zones[static_cast<std::size_t>(domain_->target(a).zone)].shapes.front());
    c.position_mm = {(w.min.x + w.max.x) / 2.0, (w.min.y + w.max.y) / 2.0};
    c.walkway = domain_->stairway_index(a);
    c.steps_covered = 4;
    m_.events_.push_back({t, spec_.name, "carpet", target});
  }

  /// Reads the real robot: its pose, whether it moves; one event per lost contact.
  void poll_motors(double t) {
    Pose p;
    bool moving = false;
    if (!motors_->poll(p, moving)) {
      if (motors_ok_) m_.events_.push_back({t, spec_.name, "motors", "robot unreachable: " + motors_->error()});
      motors_ok_ = false;
      return;
    }
    if (!motors_ok_) m_.events_.push_back({t, spec_.name, "motors", "robot reachable again"});
    motors_ok_ = true;
    pose_ = p;
    remote_moving_ = moving;
    remote_started_ = remote_started_ || moving || (!remaining_path_.empty() && distance(p.position_mm, remaining_path_.back()) < 1.0);
  }

  Match& m_;
  RobotSpec spec_;
  motion::MotionParams motion_;
  NavTravel travel_;            ///< the planner's estimates come from the same paths and motion model as execution
  Motors* motors_ = nullptr;     ///< real drives (ours only), else the motion model
  bool remote_moving_ = false;   ///< the real robot's last report
  bool remote_started_ = false;  ///< it reported moving (or being there) since the last drive
  bool motors_ok_ = true;
  std::unique_ptr<goap::FieldDomain> domain_;
  std::unique_ptr<goap::FieldPolicyRater> rater_;
  goap::WorldState ws_;
  ControllerState state_ = ControllerState::Ready;
  goap::PlanResult plan_;
  std::size_t step_ = 0;
  Phase phase_ = Phase::None;
  double phase_start_ = 0.0;
  double final_start_s_ = 0.0;  ///< when the final drive of the current action begins, from phase_start_
  motion::MotionPlan motion_plan_;
  std::vector<Vec2> remaining_path_;
  Pose pose_;
  std::vector<ElementId> carried_;   ///< stands in the grippers, bottom first
  std::optional<ElementId> bulb_;    ///< the bulb on top of them
  std::optional<ElementId> cup_;
  std::vector<ElementId> carpets_;   ///< preloaded carpets not laid yet
  double stop_until_ = 0.0;
  double action_start_ = 0.0;
  double estimate_s_ = 0.0;
  bool avoid_ = false;
  int decision_ = -1;  ///< index into the match's decisions of the current plan (when recorded)
  Strategy strategy_ = Strategy::AStar;
  std::size_t fixed_next_ = 0;           ///< Strategy::Plan: the first step of the fixed plan not done or skipped
  std::vector<std::size_t> fixed_index_;  ///< Strategy::Plan: the fixed plan's index of each step of plan_
};

Match::Match(const Map& map, MatchConfig config, const NavigatorFactory& navigators)
    : map_(map), config_(std::move(config)), board_(initial_board(map)), rng_(config_.seed) {
  const RobotSpec& our_spec = map.robots.at(0);
  record_.reserve(static_cast<std::size_t>(config_.duration_s / config_.tick_s) + 2);
  ours_ = std::make_unique<Robot>(*this, our_spec, navigators(map, our_spec.radius_mm, our_spec.team), config_.strategy,
                                  config_.policy, config_.motors.get());
  const OpponentSpec opp = map.opponent.value_or(OpponentSpec{});
  opp_pose_ = opp.start;
  if (config_.opponent == OpponentKind::Rival) {
    const RobotSpec spec = rival_spec(opp, our_spec);
    const PolicyRef& policy = config_.opponent_policy.q != nullptr ? config_.opponent_policy : config_.policy;
    rival_ = std::make_unique<Robot>(*this, spec, navigators(map, spec.radius_mm, spec.team), Strategy::Auto, policy);
  } else if (config_.opponent != OpponentKind::Static) {
    opp_nav_ = navigators(map, opp.radius_mm, opp.team);
  }
  record_tick();
}

Match::~Match() = default;

bool Match::finished() const { return ended_; }

Team Match::our_team() const { return ours_->team(); }

const goap::FieldDomain& Match::domain_of(const std::string& robot) const {
  return rival_ && robot == rival_->name() ? rival_->domain() : ours_->domain();
}

Disc Match::disc_of(const Robot& r) const { return Disc{r.pose().position_mm, r.radius()}; }

void Match::update_opponent() {
  if (rival_ || config_.opponent == OpponentKind::Static) return;
  const OpponentSpec opp = map_.opponent.value_or(OpponentSpec{});
  if (t_ - opp_motion_start_ + kEpsS < opp_motion_.duration_s()) {
    // The opponent has its own obstacle avoidance (the rules demand it): it waits, by shifting its timeline
    // one tick, whenever its next pose would come closer to our robot than contact plus the stop distance.
    const double local = t_ - opp_motion_start_;
    const Pose next = opp_motion_.pose_at(local);
    const double contact = ours_->radius() + opp.radius_mm;
    const double now_d = distance(opp_pose_.position_mm, ours_->pose().position_mm);
    const double next_d = distance(next.position_mm, ours_->pose().position_mm);
    if (next_d < now_d && next_d < contact + config_.stop_distance_mm) {
      opp_motion_start_ += config_.tick_s;
      opp_waited_s_ += config_.tick_s;
      // Waiting does not end a deadlock in a corner: after a while it gives way, on a new leg round us.
      if (opp_waited_s_ + kEpsS < config_.opponent_give_way_s) return;
    } else {
      opp_waited_s_ = 0.0;
      opp_pose_ = next;
      return;
    }
  }
  const bool give_way = opp_waited_s_ > 0.0;
  opp_waited_s_ = 0.0;
  if (!give_way) opp_pose_ = opp_motion_.segments().empty() ? opp_pose_ : opp_motion_.end_pose();
  // The next leg: the next patrol waypoint, or a random free point for the random walk.
  Vec2 goal;
  if (config_.opponent == OpponentKind::Patrol && !opp.waypoints_mm.empty()) {
    goal = opp.waypoints_mm[opp_waypoint_++ % opp.waypoints_mm.size()];
  } else {
    goal = opp_nav_->nearest_free({rng_.uniform() * map_.field.width_mm, rng_.uniform() * map_.field.height_mm});
  }
  opp_nav_->sync_elements(board_);
  if (give_way) opp_nav_->set_opponent(Disc{ours_->pose().position_mm, ours_->radius() + config_.opponent_margin_mm});
  const NavPath p = opp_nav_->path(opp_pose_.position_mm, goal);
  if (give_way) opp_nav_->set_opponent(std::nullopt);
  motion::MotionParams mp;
  mp.max_speed_mm_s = opp.speed_mm_s;
  opp_motion_ = motion::MotionPlan(mp, opp_pose_, p.found ? p.waypoints : std::vector<Vec2>{});
  opp_motion_start_ = t_;
}

void Match::step() {
  if (ended_) return;
  // Step 1. Time; at the end of the match everything is killed.
  const double next = t_ + config_.tick_s;
  if (next + kEpsS >= config_.duration_s) {
    t_ = config_.duration_s;
    ours_->advance_pose(t_);
    ours_->kill(t_);
    if (rival_) {
      rival_->advance_pose(t_);
      rival_->kill(t_);
    }
    ended_ = true;
    events_.push_back({t_, "match", "end", "our score " + std::to_string(score(ours_->team()).total)});
    record_tick();
    return;
  }
  t_ = next;
  // Step 2. Move: robots along their motion plans, the scripted opponent along its route.
  ours_->advance_pose(t_);
  if (rival_) rival_->advance_pose(t_);
  update_opponent();
  // Step 3. Sense and decide.
  const Disc opponent = rival_ ? disc_of(*rival_) : Disc{opp_pose_.position_mm, map_.opponent ? map_.opponent->radius_mm : 150.0};
  last_sensors_ = read_sensors(config_.sensors, ours_->pose(), opponent, rng_);
  ours_->tick(t_, opponent, last_sensors_);
  if (rival_) {
    const Disc us = disc_of(*ours_);
    rival_->tick(t_, us, read_sensors(config_.sensors, rival_->pose(), us, rng_));
  }
  // Step 4. Contacts between the robots, then the record.
  check_collision();
  record_tick();
}

void Match::run() {
  while (!ended_) step();
}

void Match::check_collision() {
  const Vec2 opp = rival_ ? rival_->pose().position_mm : opp_pose_.position_mm;
  const double r = rival_ ? rival_->radius() : (map_.opponent ? map_.opponent->radius_mm : 150.0);
  const bool contact = distance(ours_->pose().position_mm, opp) < ours_->radius() + r;
  if (contact && !in_contact_) {
    ++collisions_;
    events_.push_back({t_, "match", "collision", "robots touch"});
  }
  in_contact_ = contact;
}

ScoreBreakdown Match::score(Team team) const { return score_eurobot2015(map_, board_, team); }

static bool same_state(const ElementState& a, const ElementState& b) {
  return a.position_mm.x == b.position_mm.x && a.position_mm.y == b.position_mm.y && a.held_by == b.held_by &&
         a.upright == b.upright && a.popcorn == b.popcorn && a.closed == b.closed && a.stack == b.stack && a.level == b.level &&
         a.walkway == b.walkway && a.steps_covered == b.steps_covered && a.placed == b.placed;
}

static bool same_score(const ScoreBreakdown& a, const ScoreBreakdown& b) { return a.rows() == b.rows() && a.total == b.total; }

void Match::log_board_changes() {
  if (!logged_once_) logged_board_ = initial_board(map_);
  for (std::size_t i = 0; i < board_.elements.size() && i < logged_board_.elements.size(); ++i) {
    if (same_state(board_.elements[i], logged_board_.elements[i])) continue;
    element_changes_.push_back({t_, i, board_.elements[i]});
    logged_board_.elements[i] = board_.elements[i];
  }
  for (Team team : {Team::Yellow, Team::Green}) {
    const ScoreBreakdown now = score(team);
    ScoreBreakdown& last = logged_scores_[static_cast<std::size_t>(team)];
    if (logged_once_ && same_score(now, last)) continue;
    score_changes_.push_back({t_, team, now});
    last = now;
  }
  logged_once_ = true;
}

void Match::record_tick() {
  TickRecord r;
  r.t = t_;
  r.ours = ours_->snapshot(t_);
  if (rival_) {
    r.opponent = rival_->snapshot(t_);
  } else {
    r.opponent.name = map_.opponent ? map_.opponent->name : "opponent";
    r.opponent.team = map_.opponent ? map_.opponent->team : opposite(ours_->team());
    r.opponent.pose = opp_pose_;
    r.opponent.radius_mm = map_.opponent ? map_.opponent->radius_mm : 150.0;
  }
  r.sensors = last_sensors_;
  // The board changes only when a robot picks, delivers or flips: score then, not every tick.
  if (scored_revision_ != board_revision_) {
    score_ours_ = score(ours_->team()).total;
    score_opponent_ = score(opposite(ours_->team())).total;
    scored_revision_ = board_revision_;
    log_board_changes();
  }
  r.score_ours = score_ours_;
  r.score_opponent = score_opponent_;
  record_.push_back(std::move(r));
}

}  // namespace eurosim::match
