// The field solver against exhaustive search on reduced fields and short matches, its bound never below what
// a plan can score, and plan files.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "tests/core/PlannerUtil.h"
#include "tests/core/TestUtil.h"
#include "core/common/Random.h"
#include "core/field/FieldModel.h"
#include "core/field/FieldSolver.h"
#include "core/field/PlanFile.h"

using namespace eurosim;
using namespace eurosim::goap;

namespace {

const Map& shipped() { return test::eurobot2015(); }

/// The shipped field with only the named elements of ours (and every element of the other team).
Map reduced(const std::vector<std::string>& keep) {
  Map m = shipped();
  std::vector<Element> elements;
  for (const Element& e : m.elements) {
    const bool ours_or_common = e.team != Team::Green;
    if (!ours_or_common || std::find(keep.begin(), keep.end(), e.name) != keep.end()) elements.push_back(e);
  }
  m.elements = elements;
  int carpets = 0;
  for (const Element& e : m.elements) carpets += e.type == ElementType::Carpet && e.held_by == "main" ? 1 : 0;
  m.robots[0].capabilities.carpets = carpets;
  return m;
}

/// The most points any plan scores from `s`: every legal sequence, tried.
double exhaustive(const FieldDomain& d, const WorldState& s, std::uint64_t& nodes) {
  ++nodes;
  std::vector<PlanAction> c;
  d.candidates(s, c);
  double best = s.score;
  for (const PlanAction a : c) {
    WorldState t = s;
    d.apply(t, a);
    best = std::max(best, exhaustive(d, t, nodes));
  }
  return best;
}

}  // namespace

TEST(FieldSolver, EqualsExhaustiveSearchOnReducedFields) {
  struct Case {
    std::vector<std::string> keep;
    double match_s;
  };
  const std::vector<Case> cases = {
      {{"stand.yellow.1", "stand.yellow.2", "bulb.1", "clapperboard.yellow.1"}, 40.0},
      {{"stand.yellow.4", "stand.yellow.6", "cup.2", "popcorn_machine.1", "carpet.yellow.1"}, 45.0},
      {{"stand.yellow.7", "stand.yellow.8", "cup.1", "clapperboard.yellow.1", "clapperboard.yellow.2", "bulb.1"}, 40.0},
      {{"stand.yellow.5", "cup.3", "carpet.yellow.1", "carpet.yellow.2", "clapperboard.yellow.2"}, 35.0},
  };
  for (const Case& c : cases) {
    const Map map = reduced(c.keep);
    const field::FieldModel model(map, 0, c.match_s);
    const FieldDomain& d = model.domain();
    std::uint64_t nodes = 0;
    const double best = exhaustive(d, d.initial_state(), nodes);
    const field::FieldSolution s = field::solve_field(d, d.initial_state());
    EXPECT_TRUE(s.optimal) << c.keep.front();
    EXPECT_EQ(s.points, best) << c.keep.front() << " (" << nodes << " plans tried)";
    EXPECT_EQ(s.bound, s.points);
    EXPECT_GE(s.root_bound, best - 1e-9);
    double replayed = 0.0;
    for (const PlanStep& step : s.steps) replayed += step.reward;
    EXPECT_EQ(replayed, s.points);  // the plan scores what the solver says
  }
}

TEST(FieldSolver, TheBoundIsNeverBelowWhatCanStillBeScored) {
  // From random mid-game states of a reduced field, the relaxation's bound is at least the exhaustive best.
  const Map map = reduced({"stand.yellow.1", "stand.yellow.2", "stand.yellow.3", "bulb.1", "cup.2", "popcorn_machine.2",
                           "clapperboard.yellow.1", "carpet.yellow.1"});
  const field::FieldModel model(map, 0, 45.0);
  const FieldDomain& d = model.domain();
  Rng rng(3);
  for (int i = 0; i < 25; ++i) {
    const WorldState s = test::random_state(d, rng, static_cast<int>(rng.below(5)));
    std::uint64_t nodes = 0;
    const double best = exhaustive(d, s, nodes) - s.score;
    EXPECT_GE(field::remaining_points_bound(d, s), best - 1e-9) << "state " << i;
  }
}

TEST(FieldSolver, AShortMatchOnTheShippedFieldIsSolvedExactly) {
  const field::FieldModel model(shipped(), 0, 20.0);
  const FieldDomain& d = model.domain();
  std::uint64_t nodes = 0;
  const double best = exhaustive(d, d.initial_state(), nodes);
  const field::FieldSolution s = field::solve_field(d, d.initial_state());
  EXPECT_TRUE(s.optimal);
  EXPECT_EQ(s.points, best);
  EXPECT_GE(best, 24.0);  // both carpets fit into 20 s
}

TEST(FieldSolver, AFullMatchGivesAPlanAndABoundAboveIt) {
  const field::FieldModel model(shipped());
  const FieldDomain& d = model.domain();
  field::FieldSolveConfig c;
  c.max_nodes = 20000;
  const field::FieldSolution s = field::solve_field(d, d.initial_state(), c);
  EXPECT_GE(s.points, s.beam_points);
  EXPECT_GE(s.bound, s.points);
  EXPECT_LE(s.bound, s.root_bound + 1e-9);
  EXPECT_GE(s.points, 60.0);
  EXPECT_EQ(s.stopped, "node limit");
  int failed = 0;
  std::vector<PlanAction> actions;
  for (const PlanStep& step : s.steps) actions.push_back(step.action);
  EXPECT_EQ(field::replay(d, d.initial_state(), actions, &failed).size(), actions.size());
  EXPECT_EQ(failed, -1);
}

TEST(FieldSolver, PlanFilesRoundTripAndNameWhatTheMapDoesNotHave) {
  const field::FieldModel model(shipped(), 0, 30.0);
  const field::FieldSolution s = field::solve_field(model.domain(), model.domain().initial_state());
  field::PlanFile f = field::make_plan_file(model.domain(), "0123456789abcdef", s.steps);
  f.bound = s.bound;
  f.optimal = s.optimal;
  const std::string text = field::serialize_plan(f);
  const field::PlanLoadResult r = field::parse_plan(text);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(field::serialize_plan(*r.plan), text);
  Diagnostics problems;
  const auto actions = field::resolve_plan(*r.plan, model.domain(), problems);
  ASSERT_TRUE(actions.has_value());
  ASSERT_EQ(actions->size(), s.steps.size());
  for (std::size_t i = 0; i < actions->size(); ++i) EXPECT_EQ((*actions)[i], s.steps[i].action);
  field::PlanFile bad = f;
  bad.steps.push_back({"pick_stand", "stand.green.1", 0, 0, 0});
  bad.steps.push_back({"juggle", "bulb.1", 0, 0, 0});
  Diagnostics p2;
  EXPECT_FALSE(field::resolve_plan(bad, model.domain(), p2).has_value());
  ASSERT_EQ(p2.size(), 2u);
  EXPECT_EQ(p2.items()[0].where, "steps[" + std::to_string(f.steps.size()) + "].target");
  EXPECT_NE(p2.items()[0].what.find("no pick_stand target called \"stand.green.1\""), std::string::npos) << p2.items()[0].what;
  EXPECT_EQ(p2.items()[1].where, "steps[" + std::to_string(f.steps.size() + 1) + "].action");
  const field::PlanLoadResult broken = field::parse_plan(R"({"format": "eurosim-plan", "version": 1, "map": "m", "robot": "main",
    "team": "yellow", "duration_s": 120, "steps": [{"action": "fly", "target": "x"}]})");
  EXPECT_FALSE(broken.ok());
  ASSERT_EQ(broken.problems.size(), 2u);
  EXPECT_EQ(broken.problems.items()[0].where, "duration_s");
  EXPECT_EQ(broken.problems.items()[1].where, "steps[0].action");
}
