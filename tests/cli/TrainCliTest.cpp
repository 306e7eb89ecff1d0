// `eurosim train` recipes: a preset is what it says (the same policy as the experiment runner's), only the
// options a user gives override it, the default is the best recipe, and the README's recipe command holds.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/cli/CliRun.h"
#include "core/experiment/Runner.h"
#include "core/learn/PolicyFile.h"
#include "core/learn/Recipes.h"

namespace {
namespace fs = std::filesystem;
using eurosim::test::read_text;
using eurosim::test::CliRun;
using eurosim::test::run_eurosim;
const std::string kMaps = EUROSIM_MAPS_DIR;
const std::string kMedium1 = kMaps + "/thesis/medium_1.json";

std::string temp_file(const std::string& name) {
  return (fs::temp_directory_path() / ("eurosim_train_cli_" + name + "_" + std::to_string(::getpid()) + ".json")).string();
}

nlohmann::json train_json(const std::string& args, const std::string& name) {
  const std::string out = temp_file(name);
  const CliRun r = run_eurosim("train --map " + kMedium1 + " " + args + " -o " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_text(out));
  fs::remove(out);
  return j;
}

}  // namespace

TEST(TrainCli, ARecipeThroughTheCliGivesTheRunnersPolicyByteForByte) {
  using namespace eurosim::experiment;
  const ExperimentSpec& e = *find_experiment("stability");
  const eurosim::Loaded<MapSet> maps = load_maps(e, kMaps + "/thesis");
  ASSERT_TRUE(maps.ok()) << maps.error;
#ifdef EUROSIM_SANITIZED_BUILD
  const int episodes = 40;
#else
  const int episodes = 400;
#endif
  // The stability experiment's learners on Medium 1 and the recipe each of them is trained with.
  for (const auto& [variant, recipe] : std::vector<std::pair<std::string, std::string>>{
           {"thesis.medium_1", "normal"}, {"linear.medium_1", "stable"}, {"neural.medium_1", "stable-neural"}}) {
    SCOPED_TRACE(recipe);
    const std::string out = temp_file(recipe);
    const CliRun r = run_eurosim("train --map " + kMedium1 + " --params " + recipe + " --seed 5 --episodes " +
                                 std::to_string(episodes) + " -o " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Settings s = resolve(e, {});
    const JobSpec job{0, variant, 0, eurosim::learn::run_seed(5, 0), episodes};
    const JobResult runner = run_job(e, s, job, *maps.value);
    EXPECT_EQ(read_text(out), eurosim::learn::serialize_policy(runner.policy));
    fs::remove(out);
  }
}

TEST(TrainCli, OnlyTheOptionsGivenOverrideTheRecipe) {
  // --alpha given: the recipe's normalised step, discount and exploration stay.
  nlohmann::json p = train_json("--params stable --alpha 0.1 --episodes 20", "alpha");
  EXPECT_EQ(p["params"]["preset"], "stable");
  EXPECT_EQ(p["params"]["alpha"], 0.1);
  EXPECT_EQ(p["params"]["gamma"], 1.0);
  EXPECT_EQ(p["params"]["rho"], 0.1);
  EXPECT_EQ(p["params"]["normalised_step"], true);
  EXPECT_EQ(p["features"], "ActionStates+Rollout");
  EXPECT_EQ(p["selection"]["every"], 250);
  // A switch can be turned off as well as on.
  p = train_json("--params stable --no-normalised-step --episodes 20", "no_step");
  EXPECT_FALSE(p["params"].contains("normalised_step"));
  // The network's TD-error clip survives other options.
  p = train_json("--params stable-neural --hidden 4 --episodes 10", "neural");
  EXPECT_EQ(p["params"]["delta_clip"], 1.0);
  EXPECT_EQ(p["approximator"], "neural");
  // The thesis's preset is its own: single weights, ActionStates, no selection, unless told otherwise.
  p = train_json("--params normal --features PosBoard --episodes 20", "normal");
  EXPECT_EQ(p["features"], "PosBoard");
  EXPECT_TRUE(p["weights"].contains("all"));
  EXPECT_EQ(p["params"]["alpha"], 0.1);
  EXPECT_EQ(p["params"]["gamma"], 0.6);
  EXPECT_FALSE(p.contains("selection"));
}

TEST(TrainCli, PlainTrainTrainsTheBestRecipeAndHelpListsEveryRecipe) {
  const nlohmann::json p = train_json("--episodes 30", "default");
  EXPECT_EQ(p["params"]["preset"], eurosim::learn::kDefaultRecipe);
  EXPECT_EQ(p["features"], "ActionStates+Rollout");
  EXPECT_EQ(p["params"]["normalised_step"], true);
  const CliRun help = run_eurosim("train --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const eurosim::learn::Recipe& r : eurosim::learn::recipes()) {
    EXPECT_NE(help.out.find(r.name + ": " + eurosim::learn::describe(r)), std::string::npos) << r.name << "\n" << help.out;
  }
  for (const char* addon : {"+Stand", "+Rollout", "+Gap", "+Density"}) EXPECT_NE(help.out.find(addon), std::string::npos);
}

TEST(TrainCli, TheReadmesStableRecipeCommandReachesTheOptimumOnMedium1) {
#ifdef EUROSIM_SANITIZED_BUILD
  GTEST_SKIP() << "30,000 episodes: Release only";
#endif
  // README.md, "A tour of the command line": plain train (the stable recipe), exactly as written there, then
  // with --seed 2..5 (seed 1 is the default): ">= 99.7% of the optimum (seeds 1-5)".
  for (int seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const std::string out = temp_file("readme");
    const CliRun r = run_eurosim("train --map " + kMedium1 + " -o " + out + (seed == 1 ? "" : " --seed " + std::to_string(seed)));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const CliRun eval = run_eurosim("eval --policy " + out + " --map " + kMedium1 + " --json");
    ASSERT_EQ(eval.exit_code, 0) << eval.err;
    const nlohmann::json rows = nlohmann::json::parse(eval.out);
    EXPECT_EQ(rows[0]["optimum_pf"], 370.5);
    EXPECT_GE(rows[0]["pf"].get<double>(), 0.997 * 370.5);
    fs::remove(out);
  }
}
