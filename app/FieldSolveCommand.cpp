// `eurosim solve` on a field map: the field's best plan (beam search, then branch and bound) and its bound,
// the plan confirmed by playing it in the match engine, and the plan file `eurosim sim --plan` plays.
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/Cli.h"
#include "core/world/TeamFrame.h"
#include "app/ExitCodes.h"
#include "core/common/Hash.h"
#include "core/field/FieldModel.h"
#include "core/field/FieldSolver.h"
#include "core/field/PlanFile.h"
#include "core/learn/PolicyFile.h"
#include "core/match/Match.h"
#include "core/match/NavMeshNavigator.h"
#include "core/world/MapFile.h"

namespace eurosim::app {
namespace {

struct Clock {
  std::chrono::steady_clock::time_point deadline;
  bool tty = false;
};

bool out_of_time(void* user) { return std::chrono::steady_clock::now() >= static_cast<Clock*>(user)->deadline; }

void progress(void* user, std::uint64_t nodes, double best, double bound) {
  if (!static_cast<Clock*>(user)->tty) return;
  std::cerr << "\r  searching: " << nodes << " nodes, best " << best << " points, bound " << bound << "   " << std::flush;
}

/// Plays the plan in the match engine against `opponent` and returns our robot's match score.
std::unique_ptr<match::Match> play(const Map& map, const std::vector<goap::PlanAction>& plan, match::OpponentKind opponent,
                                   double duration_s, match::NavMeshNavigatorFactory& navigators) {
  match::MatchConfig c;
  c.strategy = match::Strategy::Plan;
  c.plan = plan;
  c.opponent = opponent;
  c.duration_s = duration_s;
  auto m = std::make_unique<match::Match>(map, c, std::ref(navigators));
  m->run();
  return m;
}

}  // namespace

void add_field_solve_options(CLI::App* solve, FieldSolveOptions& o) {
  solve->add_option("--duration", o.duration_s, "Field maps: match length in seconds")->check(CLI::Range(1.0, 90.0))->capture_default_str();
  solve->add_option("--opponent", o.opponent, "Field maps: the opponent the plan is confirmed against in the match engine "
                                              "(static, patrol, random, rival)")
      ->check(CLI::IsMember({"static", "patrol", "random", "rival"}))
      ->capture_default_str();
  solve->add_option("-o,--out", o.out, "Field maps: write the plan file (eurosim sim --plan plays it)");
}

int solve_field_map(const std::string& path, const Map& table, const FieldSolveOptions& o) {
  // The solver plays our robot as yellow: green is solved on the mirror image (target names stay the table's).
  const OwnFrame frame = own_frame(table);
  const Map& map = frame.map;
  if (map.robots.empty()) {
    std::cerr << path << ": robots: the field solver needs a robot\n";
    return kExitBadInput;
  }
  const match::OpponentKind opponent = *match::parse_opponent_kind(o.opponent);
  if (opponent == match::OpponentKind::Patrol && (!map.opponent || map.opponent->waypoints_mm.empty())) {
    std::cerr << path << ": opponent.waypoints_mm: a patrolling opponent needs waypoints in the map\n";
    return kExitBadInput;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const field::FieldModel model(map, 0, o.duration_s);
  Clock clock{t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(o.time_limit_s)),
              ::isatty(STDERR_FILENO) != 0};
  field::FieldSolveConfig config;
  if (o.time_limit_s > 0.0) config.out_of_time = out_of_time;  // 0: no limit but the node budget
  config.progress = progress;
  config.user = &clock;
  config.beam_width = o.beam_width;
  const field::FieldSolution s = field::solve_field(model.domain(), model.domain().initial_state(), config);
  if (clock.tty) std::cerr << "\r" << std::string(80, ' ') << "\r";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<goap::PlanAction> actions;
  for (const goap::PlanStep& st : s.steps) actions.push_back(st.action);
  match::NavMeshNavigatorFactory navigators;
  const std::unique_ptr<match::Match> match = play(map, actions, opponent, o.duration_s, navigators);
  const match::Match& played = *match;
  const Team team = table.robots[0].team;
  const ScoreBreakdown score = played.score(map.robots[0].team);
  field::PlanFile file = field::make_plan_file(model.domain(), content_hash(serialize_map(table)), s.steps);
  file.team = team;
  file.bound = s.bound;
  file.optimal = s.optimal;
  file.method = "beam search, then branch and bound";
  if (!o.out.empty()) {
    const WriteResult w = field::save_plan_file(o.out, file);
    if (!w.ok) {
      std::cerr << w.error << "\n";
      return kExitFailure;
    }
  }
  const double gap = s.bound > 0 ? 100.0 * (s.bound - s.points) / s.bound : 0.0;
  if (o.json) {
    nlohmann::ordered_json j{{"map", map.name}, {"robot", map.robots[0].name}, {"team", to_string(team)},
                             {"duration_s", o.duration_s}, {"status", s.optimal ? "optimal" : "best known"},
                             {"points", s.points}, {"bound", s.bound}, {"gap_percent", gap},
                             {"relaxation", "every remaining action charged only its cheapest way in (NavMesh leg, "
                                            "rotation included when the heading is known) and its handling; a cup its "
                                            "delivery, a stand its share of a stack's; fractional knapsack over the time left"},
                             {"beam_points", s.beam_points}, {"root_bound", s.root_bound}, {"nodes", s.nodes},
                             {"stopped", s.stopped}, {"seconds", seconds},
                             {"match", {{"opponent", o.opponent}, {"score", score.total}, {"emergency_stops", played.emergency_stops()}}},
                             {"steps", nlohmann::ordered_json::array()}};
    for (const auto& [name, pts] : score.rows()) j["match"]["breakdown"][name] = pts;
    for (const field::PlanFileStep& st : file.steps) {
      j["steps"].push_back({{"action", st.action}, {"target", st.target}, {"start_s", st.start_s},
                            {"duration_s", st.duration_s}, {"points", st.points}});
    }
    if (!o.out.empty()) j["plan_file"] = o.out;
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::ostringstream head;
  head << std::fixed << std::setprecision(1);
  head << (s.optimal ? "optimal" : "best known") << ": " << s.points << " points";
  if (!s.optimal) head << " (bound " << s.bound << ", gap " << gap << "%)";
  head << " in a " << o.duration_s << " s match for " << map.robots[0].name << " (" << to_string(team) << ")\n"
       << "  search: beam " << s.beam_points << " points, bound at the start " << s.root_bound << "; branch and bound "
       << s.nodes << " nodes (" << s.pruned_by_bound << " cut by the bound, " << s.pruned_by_dominance
       << " dominated) in " << seconds << " s" << (s.stopped.empty() ? "" : ", stopped: " + s.stopped) << "\n\n";
  std::cout << head.str();
  std::cout << "  step  action            target                   start   time  points\n";
  for (std::size_t i = 0; i < file.steps.size(); ++i) {
    const field::PlanFileStep& st = file.steps[i];
    std::cout << "  " << std::setw(4) << i + 1 << "  " << std::left << std::setw(18) << st.action << std::setw(22) << st.target
              << std::right << std::fixed << std::setprecision(1) << std::setw(8) << st.start_s << std::setw(7) << st.duration_s
              << std::setprecision(0) << std::setw(8) << st.points << std::defaultfloat << "\n";
  }
  std::cout << "\n  played in the match engine against a " << o.opponent << " opponent: our score " << score.total << " ("
            << std::lround(s.points) << " planned + " << score.bonus << " for not forfeiting), " << played.emergency_stops()
            << " emergency stops\n";
  if (!o.out.empty()) {
    std::cout << "  plan written to " << o.out << " (eurosim sim --plan " << o.out
              << (frame.mirrored ? " --team green" : "") << ")\n";
  }
  return kExitOk;
}

}  // namespace eurosim::app
