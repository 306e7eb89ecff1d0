// The `eurosim` executable as a user runs it: exit codes and what it prints.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/cli/CliRun.h"

namespace {
using eurosim::test::CliRun;
using eurosim::test::run_eurosim;
const std::string kMap = std::string(EUROSIM_MAPS_DIR) + "/eurobot2015.json";
}  // namespace

TEST(Cli, HelpDocumentsSubcommandsAndExitCodes) {
  const CliRun r = run_eurosim("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("map"), std::string::npos);
  EXPECT_NE(r.out.find("gui"), std::string::npos);
  EXPECT_NE(r.out.find("2 bad input"), std::string::npos);
}

TEST(Cli, NoArgumentsWithoutDisplayPrintsHelp) {
  const CliRun r = run_eurosim("");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("Subcommands:"), std::string::npos);
}

TEST(Cli, VersionPrintsTheProgramVersion) {
  const CliRun r = run_eurosim("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("eurosim 0."), std::string::npos) << r.out;
}

TEST(Cli, MapCheckAcceptsTheEurobotMap) {
  const CliRun r = run_eurosim("map check " + kMap);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(": ok"), std::string::npos);
}

TEST(Cli, MapCheckRejectsEveryBadMapWithExitCodeTwoAndTheFieldName) {
  const auto expected =
      nlohmann::json::parse(eurosim::test::read_text(eurosim::test::data_dir() + "/bad_maps_expected.json"));
  for (const auto& item : expected.items()) {
    SCOPED_TRACE(item.key());
    const CliRun r = run_eurosim("map check " + eurosim::test::data_dir() + "/bad_maps/" + item.key());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const std::string where = item.value()["where"].get<std::string>();
    EXPECT_NE(r.err.find(where.empty() ? item.value()["what"].get<std::string>() : where + ": "), std::string::npos)
        << r.err;
  }
}

TEST(Cli, MapCheckListsEveryFileAndFailsIfAnyIsBad) {
  const CliRun r = run_eurosim("map check " + kMap + " " + eurosim::test::data_dir() + "/bad_maps/negative_x.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("eurobot2015.json: ok"), std::string::npos);
  EXPECT_NE(r.err.find("negative_x.json: elements[0].x_mm: expected a number in [0, 3000], got -12"),
            std::string::npos)
      << r.err;
}

TEST(Cli, MapShowSummarisesTheField) {
  const CliRun r = run_eurosim("map show " + kMap);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line : {"stand                  8       8       0      16", "cup                    0       0       5       5",
                           "bulb                   0       0       4       4", "clapperboard           3       3       0       6",
                           "popcorn_machine        2       2       0       4", "starting_area   2",
                           "can do stacks of 4 stands, the bulb, a cup (14 popcorn), popcorn machines and basket, clapperboards, 2 carpets", "cinema          6",
                           "Obstacles: stairs", "building.common (common): building_area", "total                            139     139"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << "missing \"" << line << "\" in\n" << r.out;
  }
}

TEST(Cli, MapShowOfAGridMap) {
  const CliRun r = run_eurosim("map show " + eurosim::test::data_dir() + "/tiny_grid.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("10 x 10 cells"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("game score Gs"), std::string::npos) << r.out;
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run_eurosim("no-such-command").exit_code, 2);
  EXPECT_EQ(run_eurosim("map").exit_code, 2);
  EXPECT_EQ(run_eurosim("map check").exit_code, 2);
  EXPECT_EQ(run_eurosim("map show /no/such/file.json").exit_code, 2);
  EXPECT_EQ(run_eurosim("gui --frames 0 --screenshot x.png").exit_code, 2);
  const CliRun r = run_eurosim("gui --frames -3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
}

TEST(Cli, MapFormatRewritesCanonicallyAndKeepsInvalidFilesUntouched) {
  const auto dir = std::filesystem::temp_directory_path() / ("eurosim_fmt_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto good = dir / "tiny.json";
  const auto bad = dir / "bad.json";
  std::filesystem::copy_file(eurosim::test::data_dir() + "/tiny_field.json", good);
  std::filesystem::copy_file(eurosim::test::data_dir() + "/bad_maps/negative_x.json", bad);
  const std::string bad_before = eurosim::test::read_text(bad.string());
  EXPECT_EQ(run_eurosim("map format " + good.string() + " " + bad.string()).exit_code, 2);
  EXPECT_EQ(eurosim::test::read_text(bad.string()), bad_before);
  const eurosim::Map m = eurosim::test::load_valid(good.string());
  EXPECT_EQ(eurosim::serialize_map(m), eurosim::test::read_text(good.string()));
  std::filesystem::remove_all(dir);
}

namespace {
std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("eurosim_cli_" + std::to_string(::getpid()) + "_" + name)).string();
}
const std::string kThesis = std::string(EUROSIM_MAPS_DIR) + "/thesis/";
}  // namespace

TEST(Cli, GenerateIsReproducibleAndValid) {
  const std::string a = temp_path("gen_a.json");
  const std::string b = temp_path("gen_b.json");
  ASSERT_EQ(run_eurosim("map generate --preset medium --seed 9 --time-limit 120 --opponent -o " + a).exit_code, 0);
  ASSERT_EQ(run_eurosim("map generate --preset medium --seed 9 --time-limit 120 --opponent -o " + b).exit_code, 0);
  EXPECT_EQ(eurosim::test::read_text(a), eurosim::test::read_text(b));
  EXPECT_EQ(run_eurosim("map check " + a).exit_code, 0);
  const eurosim::Map m = eurosim::test::load_valid(a);
  EXPECT_EQ(m.grid.boxes.size(), 14u);
  EXPECT_EQ(*m.grid.time_limit_updates, 120);
  EXPECT_TRUE(m.grid.opponent.has_value());
  EXPECT_EQ(run_eurosim("map generate --preset huge -o " + a).exit_code, 2);
  EXPECT_EQ(run_eurosim("map generate --preset small --blocked 99 -o " + a).exit_code, 2);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(Cli, SolveReportsTheOptimumAndItsSequence) {
  const CliRun r = run_eurosim("solve --map " + kThesis + "edge_b.json --objective gs --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "optimal");
  EXPECT_EQ(j["score"], 90.0);  // case B: delivering the three carried boxes now; any pick runs out of time
  ASSERT_GE(j["actions"].size(), 1u);
  EXPECT_EQ(j["actions"][0]["kind"], "deliver");
  EXPECT_EQ(run_eurosim("solve --map " + kThesis + "small_1.json --objective speed").exit_code, 2);
}

TEST(Cli, TrainingIsIdenticalWhateverTheNumberOfJobs) {
  const std::string one = temp_path("jobs1.json");
  const std::string two = temp_path("jobs2.json");
  const std::string common = "train --map " + kThesis + "small_1.json --episodes 3000 --runs 3 --seed 4 ";
  ASSERT_EQ(run_eurosim(common + "--jobs 1 -o " + one).exit_code, 0);
  ASSERT_EQ(run_eurosim(common + "--jobs 2 -o " + two).exit_code, 0);
  for (int r = 0; r < 3; ++r) {
    const std::string suffix = ".run" + std::to_string(r) + ".json";
    const std::string a = one.substr(0, one.size() - 5) + suffix;
    const std::string b = two.substr(0, two.size() - 5) + suffix;
    EXPECT_EQ(eurosim::test::read_text(a), eurosim::test::read_text(b)) << "run " << r;
    std::filesystem::remove(a);
    std::filesystem::remove(b);
  }
  EXPECT_EQ(eurosim::test::read_text(one), eurosim::test::read_text(two));
  const CliRun ev = run_eurosim("eval --policy " + one + " --map " + kThesis + "small_1.json " + kThesis + "medium_1.json");
  EXPECT_EQ(ev.exit_code, 0) << ev.err;
  EXPECT_NE(ev.out.find("small_1"), std::string::npos);
  EXPECT_NE(ev.out.find("optimum Pf"), std::string::npos);
  std::filesystem::remove(one);
  std::filesystem::remove(two);
}

TEST(Cli, BadPolicyFilesAndTrainingValuesExitWithTwo) {
  const std::string bad = temp_path("bad_policy.json");
  {
    std::ofstream(bad) << R"({"format": "eurosim-policy", "version": 1, "features": "ActionStates"})";
  }
  const CliRun r = run_eurosim("eval --policy " + bad + " --map " + kThesis + "small_1.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad_policy.json: feature_names: missing required key"), std::string::npos) << r.err;
  std::filesystem::remove(bad);
  const std::string m = "--map " + kThesis + "small_1.json -o " + temp_path("never.json");
  EXPECT_EQ(run_eurosim("train " + m + " --episodes 0").exit_code, 2);
  EXPECT_EQ(run_eurosim("train " + m + " --gamma 1.5").exit_code, 2);
  EXPECT_EQ(run_eurosim("train " + m + " --params fast").exit_code, 2);
  const CliRun f = run_eurosim("train " + m + " --features Telepathy");
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.err.find("--features"), std::string::npos) << f.err;
  EXPECT_EQ(run_eurosim("train --map " + kMap + " --features PosBoard -o " + temp_path("never.json")).exit_code, 2);
}

TEST(Cli, PlanPrintsTheOptimalPlanAndExplainsPolicyDecisions) {
  const CliRun r = run_eurosim("plan --map " + kThesis + "small_1.json --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "found");
  EXPECT_EQ(j["heuristic"], "admissible");
  const CliRun solve = run_eurosim("solve --map " + kThesis + "small_1.json --json");
  EXPECT_DOUBLE_EQ(j["reward"].get<double>(), nlohmann::json::parse(solve.out)["score"].get<double>());

  const std::string policy = temp_path("plan_policy.json");
  ASSERT_EQ(run_eurosim("train --map " + kThesis + "small_1.json --episodes 2000 -o " + policy).exit_code, 0);
  const CliRun e = run_eurosim("plan --map " + kThesis + "small_1.json --policy " + policy + " --explain --json");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto ej = nlohmann::json::parse(e.out);
  EXPECT_EQ(ej["heuristic"], "policy");
  ASSERT_EQ(ej["explanation"]["decisions"].size(), ej["steps"].size());
  EXPECT_GT(ej["explanation"]["decisions"][0]["candidates"].size(), 1u);
  const CliRun table = run_eurosim("plan --map " + kThesis + "small_1.json --policy " + policy + " --explain");
  EXPECT_NE(table.out.find("Decision 1 at t = 0"), std::string::npos) << table.out;
  std::filesystem::remove(policy);
}

TEST(Cli, ANeuralPolicyTrainsEvaluatesAndPlansLikeALinearOne) {
  const std::string policy = temp_path("neural_policy.json");
  const CliRun t = run_eurosim("train --map " + kThesis + "small_1.json --approximator neural --hidden 8x8 --weights "
                               "per-action --params stable-neural --features ActionStates+Rollout --episodes 300 "
                               "--select-every 100 -o " + policy);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto pj = nlohmann::json::parse(eurosim::test::read_text(policy));
  EXPECT_EQ(pj["approximator"], "neural");
  EXPECT_EQ(pj["network"]["hidden"], nlohmann::json::parse("[8, 8]"));
  EXPECT_EQ(pj["selection"]["every"], 100);
  const CliRun ev = run_eurosim("eval --policy " + policy + " --map " + kThesis + "small_1.json --json");
  ASSERT_EQ(ev.exit_code, 0) << ev.err;
  // The kept snapshot is the one that scored best on the training map, and eval replays it exactly.
  EXPECT_EQ(nlohmann::json::parse(ev.out)[0]["pf"].get<double>(), pj["selection"]["pf"].get<double>());
  const CliRun e = run_eurosim("plan --map " + kThesis + "small_1.json --policy " + policy + " --explain --json");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto ej = nlohmann::json::parse(e.out);
  EXPECT_EQ(ej["heuristic"], "policy");
  ASSERT_FALSE(ej["explanation"]["decisions"].empty());
  const CliRun table = run_eurosim("plan --map " + kThesis + "small_1.json --policy " + policy + " --explain");
  EXPECT_NE(table.out.find("GreedyRollout"), std::string::npos) << table.out;
  std::filesystem::remove(policy);

  const std::string m = "--map " + kThesis + "small_1.json -o " + temp_path("never.json");
  for (const char* bad : {"0x4", "8x", "1x2x3x4", "999"}) {
    const CliRun h = run_eurosim("train " + m + " --approximator neural --hidden " + bad);
    EXPECT_EQ(h.exit_code, 2) << bad;
    EXPECT_NE(h.err.find("--hidden"), std::string::npos) << h.err;
  }
  EXPECT_EQ(run_eurosim("train " + m + " --approximator cubic").exit_code, 2);
  EXPECT_EQ(run_eurosim("train " + m + " --select-every -3").exit_code, 2);
  const CliRun sm = run_eurosim("train " + m + " --select-every 10 --select-map " + kMap);
  EXPECT_EQ(sm.exit_code, 2);
  EXPECT_NE(sm.err.find("needs a grid map"), std::string::npos) << sm.err;
}

TEST(Cli, PlanOnTheEurobotFieldForEachGoal) {
  for (const char* goal : {"end", "tower", "popcorn", "clappers"}) {
    const CliRun r = run_eurosim("plan --map " + kMap + " --goal " + goal + " --budget 20000 --json");
    ASSERT_EQ(r.exit_code, 0) << goal << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["steps"].empty()) << goal;
    const auto& last = j["steps"].back();
    EXPECT_LE(last["start"].get<double>() + last["duration"].get<double>(), 90.0) << goal;
  }
  const CliRun c = run_eurosim("plan --map " + kMap + " --goal clappers --json");
  const auto j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j["status"], "found");
  EXPECT_EQ(j["reward"], 15.0);
  EXPECT_EQ(j["steps"].size(), 3u);
}

TEST(Cli, PlanFromAMidGameStateAndItsErrors) {
  const std::string state = temp_path("state.json");
  {
    std::ofstream(state) << R"({"format": "eurosim-state", "version": 1, "robot_cell": [4, 4], "updates": 10,
                               "carried": 2, "picked": 2, "boxes_taken": [0, 1]})";
  }
  const CliRun r = run_eurosim("plan --map " + kThesis + "small_1.json --state " + state + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j["steps"].empty());
  EXPECT_EQ(j["steps"][0]["start"], 10.0);
  {
    std::ofstream(state) << R"({"format": "eurosim-state", "version": 1, "robot_cell": [4, 40], "boxes_taken": [9]})";
  }
  const CliRun bad = run_eurosim("plan --map " + kThesis + "small_1.json --state " + state);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("robot_cell[1]: expected an integer in [0, 9], got 40"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("boxes_taken[0]: expected an integer in [0, 5], got 9"), std::string::npos) << bad.err;
  EXPECT_EQ(run_eurosim("plan --map " + kThesis + "small_1.json --heuristic policy").exit_code, 2);
  EXPECT_EQ(run_eurosim("plan --map " + kMap + " --state " + state).exit_code, 2);  // state files are for grids
  std::filesystem::remove(state);
}

TEST(Cli, SimPrintsTheTimelineAndTheScoreBreakdown) {
  const CliRun r = run_eurosim("sim --map " + kMap);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"PerformPlan", "pick", "deliver", "match     end", "stands", "not forfeit", "total"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  }
  const std::string rec = temp_path("match.jsonl");
  const CliRun j = run_eurosim("sim --map " + kMap + " --opponent rival --seed 3 --json --record " + rec);
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto js = nlohmann::json::parse(j.out);
  EXPECT_GE(js["score"]["total"].get<int>(), 5);
  EXPECT_EQ(js["collisions"], 0);
  const std::string text = eurosim::test::read_text(rec);
  const auto header = nlohmann::json::parse(text.substr(0, text.find('\n')));
  EXPECT_EQ(header["format"], "eurosim-record");
  EXPECT_EQ(header["seed"], 3);
  EXPECT_NE(text.find("\"topic\":\"pose\""), std::string::npos);
  EXPECT_NE(text.find("\"topic\":\"event\""), std::string::npos);
  std::filesystem::remove(rec);
  const CliRun stats = run_eurosim("sim --map " + kMap + " --opponent random --runs 5 --json");
  ASSERT_EQ(stats.exit_code, 0) << stats.err;
  EXPECT_EQ(nlohmann::json::parse(stats.out)["runs"], 5);
}

TEST(Cli, TheWindowOpensTheDefaultMapOfTheCli) {
  // gui and replay take default_map_path() as sim does: $EUROSIM_MAP, else the shipped field. Headless, the
  // map is loaded before the window would open, so a broken $EUROSIM_MAP is reported by name with exit 2.
  const std::string bad = temp_path("gui_default_map.json");
  std::ofstream(bad) << "{\"format\": \"eurosim-map\"}";
  for (const std::string command : {"sim", "gui", "replay record.jsonl"}) {
    EXPECT_NE(run_eurosim(command + " --help", "EUROSIM_MAP=" + bad).out.find("--map TEXT=" + bad), std::string::npos)
        << command;
  }
  for (const std::string command : {"gui", "replay record.jsonl"}) {
    const CliRun r = run_eurosim(command + " --screenshot " + temp_path("never.png"), "EUROSIM_MAP=" + bad);
    if (r.err.find("this build has no GUI") != std::string::npos) continue;  // -DEUROSIM_GUI=OFF: no window, no map
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_EQ(r.err.rfind(bad + ": ", 0), 0u) << command << ": " << r.err;
  }
  std::filesystem::remove(bad);
}

TEST(Cli, SimRejectsImpossibleValues) {
  EXPECT_EQ(run_eurosim("sim --map " + kMap + " --opponent ghost").exit_code, 2);
  EXPECT_EQ(run_eurosim("sim --map " + kMap + " --runs 0").exit_code, 2);
  const CliRun p = run_eurosim("sim --map " + eurosim::test::data_dir() + "/field_without_patrol.json --opponent patrol");
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("waypoints"), std::string::npos) << p.err;
  EXPECT_EQ(run_eurosim("sim --map " + kThesis + "small_1.json").exit_code, 2);
}

TEST(Cli, NoInputFileMakesACommandDieBySignal) {
  // Every fuzz seed and regression input, given to the command that reads that kind of file: it is accepted
  // (0) or rejected as bad input (2) with a message naming the file, never a crash.
  namespace fs = std::filesystem;
  struct Reader {
    const char* target;
    std::string command;  // FILE is replaced by the input's path
  };
  const std::vector<Reader> readers = {
      {"map", "map check FILE"},
      {"policy", "eval --policy FILE --map " + std::string(EUROSIM_MAPS_DIR) + "/thesis/small_1.json"},
      {"recording", "replay FILE --summary"},
      {"state", "plan --map " + std::string(EUROSIM_MAPS_DIR) + "/thesis/small_1.json --state FILE"},
  };
  int inputs = 0;
  for (const Reader& r : readers) {
    for (const char* folder : {"corpus", "regressions"}) {
      const fs::path dir = fs::path(EUROSIM_FUZZ_DIR) / folder / r.target;
      if (!fs::is_directory(dir)) continue;
      for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        std::string cmd = r.command;
        cmd.replace(cmd.find("FILE"), 4, "'" + e.path().string() + "'");
        const CliRun run = run_eurosim(cmd);
        ++inputs;
        EXPECT_TRUE(run.exit_code == 0 || run.exit_code == 2) << cmd << " exited " << run.exit_code << "\n" << run.err;
        if (run.exit_code == 2) {
          EXPECT_NE(run.err.find(e.path().string()), std::string::npos) << cmd << "\n" << run.err;
        }
      }
    }
  }
  EXPECT_GT(inputs, 70);
}
