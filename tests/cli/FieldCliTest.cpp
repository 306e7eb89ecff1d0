// The field game from the command line: solve, play a plan, every strategy, training on the field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/cli/CliRun.h"

namespace {

using eurosim::test::CliRun;
using eurosim::test::run_eurosim;

const std::string kMap = std::string(EUROSIM_MAPS_DIR) + "/eurobot2015.json";
const std::string kPolicy = std::string(EUROSIM_TEST_DATA_DIR) + "/../../assets/policies/default.json";

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("eurosim_fieldcli_" + std::to_string(::getpid()) + "_" + name)).string();
}

nlohmann::json json_of(const CliRun& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

}  // namespace

TEST(FieldCli, SolveProvesAShortMatchAndSimPlaysItsPlanToTheSameScore) {
  const std::string plan = temp_path("plan30.json");
  const nlohmann::json s = json_of(run_eurosim("solve --map " + kMap + " --duration 30 --json -o " + plan));
  EXPECT_EQ(s["status"], "optimal");
  EXPECT_EQ(s["bound"], s["points"]);
  EXPECT_GE(s["points"].get<double>(), 30.0);
  EXPECT_EQ(s["match"]["score"].get<double>(), s["points"].get<double>() + 5.0);  // confirmed in the match engine
  const nlohmann::json m = json_of(run_eurosim("sim --map " + kMap + " --plan " + plan + " --duration 30 --json"));
  EXPECT_EQ(m["score"]["total"], s["match"]["score"]);
  std::filesystem::remove(plan);
}

TEST(FieldCli, AFullMatchPlanIsReproducedBySimWithinAPoint) {
  const std::string plan = temp_path("plan90.json");
  const nlohmann::json s = json_of(run_eurosim("solve --map " + kMap + " --time-limit 3 --json -o " + plan));
  EXPECT_GE(s["bound"].get<double>(), s["points"].get<double>());
  EXPECT_FALSE(s["relaxation"].get<std::string>().empty());
  const nlohmann::json m = json_of(run_eurosim("sim --map " + kMap + " --plan " + plan + " --json"));
  EXPECT_LE(std::abs(m["score"]["total"].get<double>() - (s["points"].get<double>() + 5.0)), 1.0);
  // Against an opponent in the way, a step is never dropped because of the opponent: after an emergency
  // stop the robot first waits and tries without it (a step is skipped only when it fails then).
  int stops = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    const nlohmann::json r = json_of(run_eurosim("sim --map " + kMap + " --plan " + plan + " --opponent random --json --seed " + std::to_string(seed)));
    std::string last_stop;  // detail of the last EmergencyStop transition
    for (const nlohmann::json& e : r["events"]) {
      const std::string kind = e["kind"], detail = e["detail"];
      if (kind == "state" && detail.rfind("EmergencyStop", 0) == 0) last_stop = detail, ++stops;
      if (kind == "state" && detail.rfind("PerformPlan", 0) == 0) last_stop.clear();
      if (kind == "skip") {
        EXPECT_EQ(last_stop.find("threat in the direction of travel"), std::string::npos) << seed << " " << detail;
      }
    }
  }
  EXPECT_GT(stops, 0);  // the opponent did get in the way
  std::filesystem::remove(plan);
}

TEST(FieldCli, EveryStrategyPlaysAndWrongCombinationsExitWithTwo) {
  for (const char* strategy : {"astar", "admissible"}) {
    const nlohmann::json m = json_of(run_eurosim("sim --map " + kMap + " --strategy " + strategy + " --json"));
    EXPECT_GT(m["score"]["total"].get<int>(), 5) << strategy;
  }
  const nlohmann::json p = json_of(run_eurosim("sim --map " + kMap + " --strategy policy --policy " + kPolicy + " --json"));
  EXPECT_GE(p["score"]["total"].get<int>(), 60);
  // Without --policy the policy strategy plays the shipped policy (found in the data folder).
  const nlohmann::json shipped = json_of(run_eurosim("sim --map " + kMap + " --strategy policy --json"));
  EXPECT_EQ(shipped["score"], p["score"]);
  EXPECT_EQ(shipped["events"], p["events"]);
  // And so does the default (auto, no option): `eurosim sim --map M` is the shipped play, not A* goal by goal.
  const nlohmann::json plain = json_of(run_eurosim("sim --map " + kMap + " --json"));
  EXPECT_EQ(plain["score"], p["score"]);
  const nlohmann::json astar = json_of(run_eurosim("sim --map " + kMap + " --strategy astar --json"));
  EXPECT_LT(astar["score"]["total"].get<int>(), plain["score"]["total"].get<int>());
  const CliRun no_plan = run_eurosim("sim --map " + kMap + " --strategy plan");
  EXPECT_EQ(no_plan.exit_code, 2);
  EXPECT_NE(no_plan.err.find("needs --plan"), std::string::npos) << no_plan.err;
  const std::string bad = temp_path("bad_plan.json");
  std::ofstream(bad) << R"({"format": "eurosim-plan", "version": 1, "map": "eurobot2015", "robot": "main", "team": "yellow",
    "duration_s": 90, "steps": [{"action": "pick_stand", "target": "stand.green.1"}]})";
  const CliRun wrong = run_eurosim("sim --map " + kMap + " --plan " + bad);
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("bad_plan.json: steps[0].target: robot \"main\" has no pick_stand target called \"stand.green.1\""),
            std::string::npos)
      << wrong.err;
  std::filesystem::remove(bad);
  EXPECT_EQ(run_eurosim("sim --map " + kMap + " --strategy wizard").exit_code, 2);
}

TEST(FieldCli, TrainsOnTheFieldAndRejectsGridPoliciesThere) {
  const std::string out = temp_path("field_policy.json");
  const CliRun t = run_eurosim("train --map " + kMap + " --episodes 40 --opponent static --opponent rival --duration 60 -o " + out);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const nlohmann::json p = nlohmann::json::parse(eurosim::test::read_text(out));
  EXPECT_EQ(p["features"], "Field+Opponent");
  EXPECT_EQ(p["training"]["opponents"], (nlohmann::json{"static", "rival"}));
  EXPECT_TRUE(p["weights"].contains("lay_carpet"));
  EXPECT_EQ(json_of(run_eurosim("sim --map " + kMap + " --policy " + out + " --json"))["opponent"], "static");
  const std::string grid = temp_path("grid_policy.json");
  ASSERT_EQ(run_eurosim("train --map " + std::string(EUROSIM_MAPS_DIR) + "/thesis/small_1.json --features ActionStates --episodes 10 -o " + grid).exit_code, 0);
  const CliRun r = run_eurosim("sim --map " + kMap + " --policy " + grid);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("features: features \"ActionStates\" are grid features"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pick_bulb"), std::string::npos) << r.err;
  EXPECT_EQ(run_eurosim("train --map " + kMap + " --features ActionStates -o " + out).exit_code, 2);
  std::filesystem::remove(out);
  std::filesystem::remove(grid);
}

TEST(FieldCli, EitherColourPlaysTheSameMatchAndPlansRefuseTheOtherColour) {
  const nlohmann::json y = json_of(run_eurosim("sim --map " + kMap + " --opponent random --seed 5 --json"));
  const nlohmann::json g = json_of(run_eurosim("sim --map " + kMap + " --team green --opponent random --seed 5 --json"));
  EXPECT_EQ(y["team"], "yellow");
  EXPECT_EQ(g["team"], "green");
  EXPECT_EQ(g["score"], y["score"]);
  ASSERT_EQ(g["events"].size(), y["events"].size());
  EXPECT_EQ(g["events"][3]["t"], y["events"][3]["t"]);
  EXPECT_EQ(y["events"][3]["detail"], "walkway.yellow.2");
  EXPECT_EQ(g["events"][3]["detail"], "walkway.green.2");
  // The plan of one colour is refused by the other, naming the fix.
  const std::string plan = temp_path("green30.json");
  const nlohmann::json s = json_of(run_eurosim("solve --map " + kMap + " --team green --duration 30 --json -o " + plan));
  EXPECT_EQ(s["team"], "green");
  const nlohmann::json played = json_of(run_eurosim("sim --map " + kMap + " --team green --plan " + plan + " --duration 30 --json"));
  EXPECT_EQ(played["score"]["total"], s["match"]["score"]);
  const CliRun wrong = run_eurosim("sim --map " + kMap + " --plan " + plan + " --duration 30");
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("team: the plan is for the green robot, this match plays yellow (eurosim solve --team yellow"),
            std::string::npos)
      << wrong.err;
  std::filesystem::remove(plan);
  const CliRun bad = run_eurosim("sim --map " + kMap + " --team blue");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--team"), std::string::npos) << bad.err;
  for (const char* cmd : {"plan", "solve", "train", "robot"}) {
    EXPECT_EQ(run_eurosim(std::string(cmd) + " --map " + kMap + " --team purple").exit_code, 2) << cmd;
  }
}

TEST(FieldCli, TheRivalPlaysItsOwnPolicyWhenGiven) {
  const std::string weak = temp_path("weak_policy.json");
  ASSERT_EQ(run_eurosim("train --map " + kMap + " --episodes 5 --seed 2 -o " + weak).exit_code, 0);
  const nlohmann::json same = json_of(run_eurosim("sim --map " + kMap + " --opponent rival --json"));
  const nlohmann::json own = json_of(run_eurosim("sim --map " + kMap + " --opponent rival --opponent-policy " + weak + " --json"));
  EXPECT_NE(own["opponent_score"], same["opponent_score"]);  // the rival played differently
  const CliRun scripted = run_eurosim("sim --map " + kMap + " --opponent static --opponent-policy " + weak);
  EXPECT_EQ(scripted.exit_code, 2);
  EXPECT_NE(scripted.err.find("only the rival plays with a policy"), std::string::npos) << scripted.err;
  std::filesystem::remove(weak);
}

TEST(FieldCli, MapCheckWarnsOfPartsWithoutAMirrorImageAndStillAccepts) {
  EXPECT_EQ(run_eurosim("map check " + kMap).err, "");  // the shipped field: every part has its image
  std::ifstream in(kMap);
  nlohmann::json m = nlohmann::json::parse(in);
  m["elements"][0]["x_mm"] = 130;  // stand.yellow.1 moved 40 mm
  const std::string moved = temp_path("asymmetric.json");
  std::ofstream(moved) << m.dump();
  const CliRun r = run_eurosim("map check " + moved);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: element stand.yellow.1 has no mirror image for the other team"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("warning: element stand.green.1 has no mirror image"), std::string::npos) << r.err;
  const CliRun green = run_eurosim("sim --map " + moved + " --team green --json");
  EXPECT_EQ(green.exit_code, 0) << green.err;
  EXPECT_NE(green.err.find("2 parts have no mirror image"), std::string::npos) << green.err;
  std::filesystem::remove(moved);
}
