// The `eurosim` executable as a user runs it: exit codes and what it prints.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "../core/TestUtil.h"

namespace {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `eurosim ARGS` with no display, capturing stdout and stderr.
CliRun run_eurosim(const std::string& args) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string out = (dir / ("eurosim_cli_out_" + tag)).string();
  const std::string err = (dir / ("eurosim_cli_err_" + tag)).string();
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(EUROSIM_BINARY) + " " + args + " >" +
                          out + " 2>" + err + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = eurosim::test::read_text(out);
  r.err = eurosim::test::read_text(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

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
                           "popcorn_machine        0       0       4       4", "starting_area   2", "cinema          6",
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
