// `eurosim plan`: the GOAP planner on a grid map, as a readable table or JSON, with the explanation of every
// decision on request.
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/Cli.h"
#include "core/world/TeamFrame.h"
#include "app/ExitCodes.h"
#include "core/goap/Explanation.h"
#include "core/goap/FieldDomain.h"
#include "core/goap/FieldPolicyRater.h"
#include "core/goap/GridDomain.h"
#include "core/goap/GridPolicyRater.h"
#include "core/goap/StateFile.h"
#include "core/learn/PolicyFile.h"
#include "core/world/MapFile.h"

namespace eurosim::app {
namespace {

struct PlanArgs {
  std::string map;
  std::string team;
  std::string policy;
  std::string state;
  std::string heuristic;
  std::string goal = "end";
  std::uint64_t budget = 1'000'000;
  bool explain = false;
  bool json = false;
};

void print_plan(const goap::PlanResult& r, double seconds) {
  std::cout << "status " << goap::to_string(r.status) << ": " << r.steps.size() << " steps, reward "
            << r.reward << "; expanded " << r.stats.expanded << ", generated " << r.stats.generated << " in "
            << std::fixed << std::setprecision(3) << seconds * 1000.0 << " ms\n\n" << std::defaultfloat;
  std::cout << "  step  action            target                      start   time         Q\n";
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const goap::PlanStep& s = r.steps[i];
    std::cout << "  " << std::setw(4) << i + 1 << "  " << std::left << std::setw(18) << goap::to_string(s.action.kind)
              << std::setw(26) << s.target << std::right << std::fixed << std::setprecision(0) << std::setw(7)
              << s.start_time << std::setw(7) << s.duration << std::defaultfloat;
    if (std::isnan(s.q)) {  // not rated: no policy, or an action a grid-trained policy never saw
      std::cout << std::setw(10) << "-";
    } else {
      std::cout << std::setw(10) << std::fixed << std::setprecision(2) << s.q << std::defaultfloat;
    }
    std::cout << "\n";
  }
}

void print_explanation(const goap::PlanExplanation& e) {
  for (const goap::DecisionExplanation& d : e.decisions) {
    std::cout << "\nDecision " << d.step << " at t = " << d.time << ", carrying " << d.carried << ": "
              << d.candidates.size() << " candidates\n";
    for (const goap::CandidateExplanation& c : d.candidates) {
      std::cout << (c.chosen ? "  > " : "    ") << std::left << std::setw(16) << goap::to_string(c.action.kind)
                << std::setw(26) << c.target << std::right << " Q " << std::fixed << std::setprecision(2) << std::setw(9)
                << c.q << "   = " << c.bias;
      for (const auto& t : c.terms) {
        if (t.contribution != 0.0) std::cout << " + " << t.feature << " " << t.contribution;
      }
      std::cout << std::defaultfloat << "\n";
    }
  }
}

goap::Goal::Kind goal_kind(const std::string& name) {
  if (name == "tower") return goap::Goal::Kind::BuildTower;
  if (name == "popcorn") return goap::Goal::Kind::DeliverPopcorn;
  if (name == "clappers") return goap::Goal::Kind::FlipClapperboards;
  if (name == "carpets") return goap::Goal::Kind::LayCarpets;
  return goap::Goal::Kind::EndOfMatch;
}

/// The domain of the map's kind, and the policy's rater for it.
struct Planning {
  std::optional<grid::GridEnv> env;
  std::unique_ptr<goap::Domain> domain;
  std::unique_ptr<goap::ActionRater> rater;
};

bool set_up(const Map& map, const std::optional<learn::Policy>& policy, Planning& p) {
  if (map.kind == MapKind::Grid) {
    p.env.emplace(map.grid, policy ? policy->rewards : grid::GridRewardConfig{});
    auto domain = std::make_unique<goap::GridDomain>(*p.env);
    if (policy) p.rater = std::make_unique<goap::GridPolicyRater>(*domain, policy->q, policy->features);
    p.domain = std::move(domain);
    return true;
  }
  auto domain = std::make_unique<goap::FieldDomain>(map);
  if (policy) p.rater = std::make_unique<goap::FieldPolicyRater>(*domain, policy->q, policy->features);
  p.domain = std::move(domain);
  return true;
}

int run_plan(const PlanArgs& a) {
  std::optional<Map> table = load_map_for_team(a.map, a.team);
  if (!table) return kExitBadInput;
  // The planner plays our robot as yellow: green plans on the mirror image (target names stay the table's).
  std::optional<Map> map = own_frame(*table).map;
  std::optional<learn::Policy> policy;
  if (!load_policy_reporting(a.policy, policy)) return kExitBadInput;
  if (policy && !policy_fits_map(a.policy, *policy, *map)) return kExitBadInput;
  const std::string heuristic = a.heuristic.empty() ? (policy ? "policy" : "admissible") : a.heuristic;
  if ((heuristic == "policy" || a.explain) && !policy) {
    std::cerr << "eurosim plan: " << (a.explain ? "--explain" : "--heuristic policy") << " needs --policy\n";
    return kExitBadInput;
  }
  Planning p;
  set_up(*map, policy, p);
  goap::WorldState start = p.domain->initial_state();
  if (!a.state.empty()) {
    if (map->kind != MapKind::Grid) {
      std::cerr << "eurosim plan: --state: mid-game state files describe grid maps; " << a.map << " is a field map\n";
      return kExitBadInput;
    }
    goap::StateLoadResult sr = goap::load_grid_state(a.state, map->grid, start);
    if (!sr.ok()) {
      for (const std::string& line : sr.problems.format(a.state)) std::cerr << line << "\n";
      return kExitBadInput;
    }
    start = *sr.state;
  }
  goap::PlanRequest req;
  req.goal.kind = goal_kind(a.goal);
  req.heuristic = heuristic == "policy" ? goap::HeuristicKind::Policy : goap::HeuristicKind::Admissible;
  req.rater = p.rater.get();
  req.budget.max_expanded = a.budget;
  const auto t0 = std::chrono::steady_clock::now();
  const goap::PlanResult r = goap::plan(*p.domain, start, req);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::optional<goap::PlanExplanation> e;
  if (a.explain) {
    e = goap::explain(*p.domain, *p.rater, start, r);
    e->search_seconds = seconds;
  }
  if (a.json) {
    nlohmann::ordered_json j{{"status", goap::to_string(r.status)}, {"heuristic", heuristic}, {"goal", a.goal},
                             {"reward", r.reward}, {"cost", r.cost}, {"expanded", r.stats.expanded},
                             {"generated", r.stats.generated}, {"seconds", seconds},
                             {"steps", nlohmann::ordered_json::array()}};
    for (const goap::PlanStep& s : r.steps) {
      j["steps"].push_back({{"action", goap::to_string(s.action.kind)}, {"target", s.target}, {"start", s.start_time},
                            {"duration", s.duration}, {"reward", s.reward},
                            {"q", std::isnan(s.q) ? nlohmann::ordered_json() : nlohmann::ordered_json(s.q)}});
    }
    if (e) j["explanation"] = goap::to_json(*e);
    std::cout << j.dump(2) << "\n";
  } else {
    print_plan(r, seconds);
    if (e) print_explanation(*e);
  }
  return r.status == goap::PlanStatus::NoPlan ? kExitFailure : kExitOk;
}

}  // namespace

void add_plan_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan with the GOAP planner (grid or field map) and explain the decisions");
  cmd->add_option("--map", a->map, "Map file: a grid map or the field (maps/eurobot2015.json)")->required();
  add_team_option(cmd, a->team);
  cmd->add_option("--policy", a->policy, "Policy file: rates the actions (Q-values in the table)");
  cmd->add_option("--state", a->state, "Mid-game state file (format eurosim-state) to plan from");
  cmd->add_option("--heuristic", a->heuristic, "policy (rank by Q, as the thesis) or admissible (cost-optimal A*); "
                                               "default: policy when --policy is given")
      ->check(CLI::IsMember({"policy", "admissible"}));
  cmd->add_option("--goal", a->goal,
                  "end (most points until the end), tower (deliver one more load), popcorn (deliver a cup), "
                  "clappers (close every own clapperboard), carpets (lay every preloaded carpet)")
      ->check(CLI::IsMember({"end", "tower", "popcorn", "clappers", "carpets"}))
      ->capture_default_str();
  cmd->add_option("--budget", a->budget, "Nodes the search may expand")->check(CLI::Range(1, 100000000))->capture_default_str();
  cmd->add_flag("--explain", a->explain, "Every candidate of every decision: Q-value and feature contributions");
  cmd->add_flag("--json", a->json, "Print JSON");
  cmd->callback([&action, a] { action = [a] { return run_plan(*a); }; });
}

}  // namespace eurosim::app
