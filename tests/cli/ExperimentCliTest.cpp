// `eurosim experiment`: every experiment in fast mode with its CSV, report and figures; the report's tables in
// the thesis's shape; byte-identical reruns; plan + separate runs + merge equal to run; errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "tests/cli/CliRun.h"

namespace {
namespace fs = std::filesystem;
using eurosim::test::CliRun;
using eurosim::test::read_text;
using eurosim::test::run_eurosim;

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("eurosim_exp_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d.string();
}

struct MdTable {
  std::vector<std::string> header;
  std::vector<std::string> row_labels;
};

std::vector<std::string> split_row(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line.substr(1));
  std::string cell;
  while (std::getline(in, cell, '|')) {
    const auto b = cell.find_first_not_of(' ');
    const auto e = cell.find_last_not_of(' ');
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return cells;
}

/// The first Markdown table after the heading that starts with `heading`.
MdTable table_after(const std::string& md, const std::string& heading) {
  MdTable t;
  std::stringstream in(md.substr(std::min(md.size(), md.find(heading))));
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      if (in_table) break;
      continue;
    }
    if (!in_table) {
      t.header = split_row(line);
      in_table = true;
    } else if (line.rfind("|---", 0) != 0) {
      t.row_labels.push_back(split_row(line).front());
    }
  }
  return t;
}

/// The thesis's tables as printed in chapter 5: header and row labels (EuroSim spells the thesis's
/// "ActionState max", "MMMMF" and "m2 120s" consistently; avoid-opponent adds the 4 combinations the
/// thesis did not run; score tables end with the optimum and the greedy baseline).
struct ThesisTable {
  std::string experiment, id;
  std::vector<std::string> header, rows;
};

const std::vector<std::string> kStatic = {"Medium 1", "Medium 2", "Medium 3", "Medium 4", "Large 1", "Large 2"};

std::vector<std::string> with(std::string first, std::vector<std::string> rest) {
  rest.insert(rest.begin(), std::move(first));
  return rest;
}

std::vector<ThesisTable> thesis_tables() {
  const std::vector<std::string> fx_cols = {"Small 1", "Small 2", "Medium 1", "Medium 2", "Large 1", "Large 2"};
  const std::vector<std::string> fx_rows = {"PosBoard", "ActionStates", "NoPosition", "*optimum*", "*greedy*"};
  const std::vector<std::string> mm_rows = {"Medium 1", "Medium 2", "Medium 3",     "Medium 4",     "Large 1",
                                            "Large 2",  "Multiple 60k", "Multiple 20k", "*optimum*", "*greedy*"};
  const std::vector<std::string> mw_rows = {"Medium 1", "Medium 2", "Medium 3", "Multiple", "*optimum*", "*greedy*"};
  std::vector<std::string> t9 = with("Variation", kStatic);
  t9.push_back("Total");
  const std::vector<std::string> time_cols = {"M1 70s", "M1 120s", "M1 160s", "M2 70s", "M2 120s", "M2 160s"};
  const std::vector<std::string> time_rows = {"SM-SF", "SM-MF",  "SM-SF-Bonus", "SM-MF-Bonus",
                                              "MM-SF", "MM-MF", "*optimum*",   "*greedy*"};
  const std::vector<std::string> opp_cols = {"map1_1", "map1_2", "map2_1", "map2_2", "map3_1", "map3_2"};
  const std::vector<std::string> opp_rows = {"SMSF-NoDetect", "SMSF",        "SMSF-static", "SMMF-NoDetect", "SMMF",
                                             "SMMF-static",   "MMSF-NoDetect", "MMSF",      "MMSF-static",   "MMMF-NoDetect",
                                             "MMMF",          "MMMF-static", "*optimum*",   "*greedy*"};
  const std::vector<std::string> edge_rows = {"SMSF", "MMSF", "SMMF", "MMMF"};
  const std::vector<std::string> beyond_rows = {"Thesis SARSA(0)", "Per-action, tuned", "+ snapshot selection",
                                                "Stable linear",   "Stable neural",     "*optimum*", "*greedy*"};
  const std::vector<std::string> general_rows = {"Thesis SARSA(0)", "+ snapshot selection", "Stable linear",
                                                 "Stable neural",   "*optimum*",            "*greedy*"};
  const std::vector<std::string> ablation_rows = {"Rollout heuristic (untrained)", "Stable linear",
                                                  "Stable linear, no Rollout",     "Stable neural",
                                                  "Stable neural, no Rollout",     "Geometry (no Rollout)",
                                                  "*optimum*",                     "*greedy*"};
  const std::vector<std::string> four = {"Variation", "Box A", "Box B", "Box C", "Deliver"};
  const std::vector<std::string> three = {"Variation", "Box A", "Box B", "Box C"};
  return {
      {"feature-extractors", "5.3", with("Feature extractor", fx_cols), fx_rows},
      {"feature-extractors", "5.4", with("Feature extractor", fx_cols), fx_rows},
      {"multi-map", "5.5", with("Trained on", kStatic), mm_rows},
      {"multi-map", "5.6", with("Trained on", kStatic), mm_rows},
      {"multi-weights", "5.7", with("Trained on", kStatic), mw_rows},
      {"multi-weights", "5.8", with("Trained on", kStatic), mw_rows},
      {"variants", "5.9", t9, {"SMSF M1", "SMSF M2", "MMSF", "SMMF", "MMMF", "*optimum*", "*greedy*"}},
      {"delivery-on-time", "5.10", with("Setup", time_cols), time_rows},
      {"delivery-on-time", "5.11", with("Setup", time_cols), time_rows},
      {"avoid-opponent", "5.12", with("Variation", opp_cols), opp_rows},
      {"avoid-opponent", "5.13", with("Variation", opp_cols), opp_rows},
      {"stability", "S.1", {"Learner", "Medium 1", "Medium 2", "Large 1", "Large 2"}, beyond_rows},
      {"generalisation", "G.1", with("Learner", with("Held-out (20 maps)", kStatic)), general_rows},
      {"ablation", "A.1", {"Learner", "Held-out (20 maps)", "Fresh (20 maps)", "Large 1", "Large 2"}, ablation_rows},
      {"edge-cases", "5.14", four, edge_rows},
      {"edge-cases", "5.15", four, edge_rows},
      {"edge-cases", "5.16", three, edge_rows},
      {"edge-cases", "5.17", three, edge_rows},
  };
}

#ifndef EUROSIM_EXPERIMENT_FAST_ARGS
#define EUROSIM_EXPERIMENT_FAST_ARGS "--fast"
#endif
/// Fast mode; sanitizer builds (10-20x slower) train 2 runs of 60 episodes.
const std::string kFast = EUROSIM_EXPERIMENT_FAST_ARGS;

const std::vector<std::string> kExperiments = {"feature-extractors", "multi-map",      "multi-weights", "variants",
                                               "delivery-on-time",   "avoid-opponent", "edge-cases",    "stability",
                                               "generalisation",     "ablation"};

bool is_png(const std::string& path) {
  std::string text;
  std::string error;
  return eurosim::read_whole_file(path, text, error) && text.rfind("\x89PNG\r\n\x1a\n", 0) == 0 && text.size() > 1000;
}

}  // namespace

TEST(ExperimentCli, EveryExperimentRunsFastWithItsOutputsAndRerunsByteForByte) {
  const std::string base = fresh_dir("fast");
  std::map<std::string, std::string> reports;
  for (const std::string& name : kExperiments) {
    SCOPED_TRACE(name);
#ifdef EUROSIM_SANITIZED_BUILD
    // 40 generated maps solved exactly and every learner evaluated on them: about 3 min there. Its
    // untrained learner is covered by Ablation.TheUntrainedRolloutHeuristic... (tests/core/ExperimentTest.cpp).
    // The three slowest of the others there (15-25 s of CPU each) run the same runner and report code as
    // the rest and run in full in Release.
    if (name == "ablation" || name == "stability" || name == "generalisation" || name == "avoid-opponent") continue;
#endif
    const std::string dir = base + "/" + name;
    const CliRun r = run_eurosim("experiment run " + name + " " + kFast + " --jobs 2 --out " + dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("wrote " + dir + "/report.md"), std::string::npos) << r.out;
    const std::string md = read_text(dir + "/report.md");
    reports[name] = md;
    // Every figure the report shows exists as a PNG.
    const std::regex image(R"re((?:!\[[^\]]*\]\(|<img src=")([^)"]+\.png))re");
    int figures = 0;
    for (auto it = std::sregex_iterator(md.begin(), md.end(), image); it != std::sregex_iterator(); ++it, ++figures) {
      EXPECT_TRUE(is_png(dir + "/" + (*it)[1].str())) << (*it)[1].str();
    }
    EXPECT_GE(figures, 4);  // box plots, curves and weight heat maps (one per variant)
    // CSV: a header and one row per job and evaluation map.
    const std::string csv = read_text(dir + "/results.csv");
    EXPECT_EQ(csv.rfind("experiment,variant,train_maps,run,seed,episodes,map,scoring,score,", 0), 0u);
    EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 3);
    EXPECT_TRUE(fs::exists(dir + "/timing.csv"));

    // The same command again gives the same CSV and report, byte for byte (sanitizer builds: two of them).
#ifdef EUROSIM_SANITIZED_BUILD
    if (name != "delivery-on-time" && name != "edge-cases") continue;
#endif
    const std::string again = base + "/" + name + "-again";
    ASSERT_EQ(run_eurosim("experiment run " + name + " " + kFast + " --jobs 1 --out " + again).exit_code, 0);
    EXPECT_EQ(read_text(again + "/results.csv"), csv);
    EXPECT_EQ(read_text(again + "/report.md"), md);
  }
  for (const ThesisTable& t : thesis_tables()) {
    SCOPED_TRACE("table " + t.id);
    if (!reports.count(t.experiment)) continue;  // left out in this build (above)
    const MdTable got = table_after(reports[t.experiment], "## Table " + t.id + " ");
    EXPECT_EQ(got.header, t.header);
    EXPECT_EQ(got.row_labels, t.rows);
  }
  EXPECT_NE(reports["edge-cases"].find("## Edge-case performance score"), std::string::npos);
  fs::remove_all(base);
}

TEST(ExperimentCli, PlanRunSeparatelyAndMergeGivesTheSameReport) {
  const std::string base = fresh_dir("plan");
  const std::string whole = base + "/whole";
  const std::string settings = " --fast --runs 2 --seed 5";
  ASSERT_EQ(run_eurosim("experiment run variants" + settings + " --out " + whole).exit_code, 0);

  const CliRun plan = run_eurosim("experiment plan variants" + settings + " --out " + base + "/parts");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  std::stringstream lines(plan.out);
  std::string line;
  std::vector<std::string> commands;
  while (std::getline(lines, line)) {
    if (!line.empty() && line[0] != '#') commands.push_back(line);
  }
  ASSERT_EQ(commands.size(), 10u);  // 5 variants x 2 runs
  // Each command on its own, into its own folder, as on separate machines.
  std::string dirs;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    std::string c = commands[i];
    ASSERT_EQ(c.rfind("eurosim experiment run variants ", 0), 0u) << c;
    const std::string part = base + "/part" + std::to_string(i);
    c = std::regex_replace(c, std::regex("--out [^ ]+"), "--out " + part);
    const CliRun r = run_eurosim(c.substr(std::string("eurosim ").size()));
    ASSERT_EQ(r.exit_code, 0) << c << "\n" << r.err;
    dirs += " " + part;
  }
  const CliRun merged = run_eurosim("experiment merge" + dirs + " --out " + base + "/merged");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(read_text(base + "/merged/report.md"), read_text(whole + "/report.md"));
  EXPECT_EQ(read_text(base + "/merged/results.csv"), read_text(whole + "/results.csv"));

  // A part missing: the merge names what is missing and how many.
  const CliRun partial = run_eurosim("experiment merge " + base + "/part0 " + base + "/part3 --out " + base + "/m2");
  EXPECT_EQ(partial.exit_code, 2);
  EXPECT_NE(partial.err.find("8 of 10 jobs are missing: job 1 (SMSF.medium_1 run 1)"), std::string::npos) << partial.err;
  fs::remove_all(base);
}

TEST(ExperimentCli, ResumeSkipsFinishedJobsAndBadInputIsNamed) {
  const std::string base = fresh_dir("bad");
  const CliRun unknown = run_eurosim("experiment run thesis-everything --fast");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown experiment \"thesis-everything\"; expected one of feature-extractors"),
            std::string::npos)
      << unknown.err;
  const CliRun out_of_range = run_eurosim("experiment run edge-cases --fast --job 12 --out " + base);
  EXPECT_EQ(out_of_range.exit_code, 2);
  EXPECT_NE(out_of_range.err.find("--job 12: edge-cases has jobs 0..11"), std::string::npos) << out_of_range.err;
  EXPECT_EQ(run_eurosim("experiment run edge-cases --runs 0").exit_code, 2);
  EXPECT_EQ(run_eurosim("experiment run edge-cases --fast --maps " + base + "/nowhere").exit_code, 2);

  ASSERT_EQ(run_eurosim("experiment run edge-cases --fast --job 0 --job 5 --out " + base).exit_code, 0);
  const CliRun resumed = run_eurosim("experiment run edge-cases --fast --resume --out " + base);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("edge-cases: 2 of 12 jobs already done"), std::string::npos) << resumed.err;

  // A damaged job file is named with the field that is wrong, and nothing is written.
  const std::string job = base + "/jobs/SMSF.run0000.json";
  std::string text = read_text(job);
  text.replace(text.find("\"updates\": "), 11, "\"updates\": -");
  ASSERT_TRUE(eurosim::write_file_atomically(job, text).ok);
  const CliRun merged = run_eurosim("experiment merge " + base + " --out " + base + "/report");
  EXPECT_EQ(merged.exit_code, 2);
  EXPECT_NE(merged.err.find(job + ": maps[0].updates"), std::string::npos) << merged.err;
  EXPECT_FALSE(fs::exists(base + "/report/report.md"));

  const CliRun list = run_eurosim("experiment list");
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_NE(list.out.find("edge-cases          5.4.3   4         100    400"), std::string::npos) << list.out;
  fs::remove_all(base);
}

namespace {

TEST(ExperimentCli, PlannedCommandsCarryNoPathOfThisMachineUnlessGiven) {
  // The shipped maps are the default: the printed commands leave --maps out, so that the program on the
  // machine that runs them uses its own data folder.
  const CliRun plan = run_eurosim("experiment plan edge-cases --fast --out parts");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_EQ(plan.out.find("--maps"), std::string::npos) << plan.out;
  EXPECT_EQ(plan.out.find(EUROSIM_MAPS_DIR), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("eurosim experiment run edge-cases --runs 3 --episodes 300 --seed 1 --fast --jobs 1 "
                          "--out parts --job 11\n"),
            std::string::npos)
      << plan.out;
  const CliRun given = run_eurosim("experiment plan edge-cases --fast --maps 'my maps' --out parts");
  EXPECT_NE(given.out.find("--maps 'my maps' --out parts --job 0\n"), std::string::npos) << given.out;
}

TEST(ExperimentCli, PlanWritesASlurmArrayJobAndItsDependentMerge) {
  const std::string base = fresh_dir("slurm");
  const CliRun plan = run_eurosim("experiment plan edge-cases --fast --seed 4 --scheduler slurm --out " + base);
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_NE(plan.out.find("submit with: bash " + base + "/slurm/submit.sh"), std::string::npos) << plan.out;
  const std::string array = read_text(base + "/slurm/edge-cases.array.sbatch");
  EXPECT_NE(array.find("#SBATCH --array=0-11\n"), std::string::npos) << array;
  EXPECT_NE(array.find("#SBATCH --output=" + base + "/slurm/logs/edge-cases-%A_%a.out\n"), std::string::npos) << array;
  EXPECT_NE(array.find("exec \"${EUROSIM:-eurosim}\" experiment run edge-cases --runs 3 --episodes 300 --seed 4 --fast "
                       "--jobs 1 --out " + base + " --resume --job \"$SLURM_ARRAY_TASK_ID\"\n"),
            std::string::npos)
      << array;
  const std::string merge = read_text(base + "/slurm/edge-cases.merge.sbatch");
  EXPECT_NE(merge.find("exec \"${EUROSIM:-eurosim}\" experiment merge " + base + " --out " + base + "\n"),
            std::string::npos)
      << merge;
  const std::string submit = read_text(base + "/slurm/submit.sh");
  EXPECT_NE(submit.find("--dependency=afterok:\"$array\" " + base + "/slurm/edge-cases.merge.sbatch"),
            std::string::npos)
      << submit;
  EXPECT_TRUE(fs::is_directory(base + "/slurm/logs"));
  EXPECT_NE(fs::status(base + "/slurm/submit.sh").permissions() & fs::perms::owner_exec, fs::perms::none);

  // `all`: one array and one merge per experiment, each into its own folder.
  const CliRun all = run_eurosim("experiment plan all --fast --scheduler slurm --out " + base + "/all");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const std::string all_submit = read_text(base + "/all/slurm/submit.sh");
  for (const char* name : {"variants", "edge-cases", "stability"}) {
    EXPECT_NE(all_submit.find(base + "/all/slurm/" + name + ".array.sbatch"), std::string::npos) << name;
    EXPECT_NE(read_text(base + "/all/slurm/" + name + ".array.sbatch").find("--out " + base + "/all/" + name + " "),
              std::string::npos)
        << name;
  }
  fs::remove_all(base);
}

TEST(ExperimentCli, PlanWritesAGnuParallelJobFile) {
  const std::string base = fresh_dir("parallel");
  const CliRun plan = run_eurosim("experiment plan edge-cases --fast --scheduler parallel --out " + base);
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  std::stringstream jobs(read_text(base + "/parallel/jobs.txt"));
  std::string line;
  int n = 0;
  while (std::getline(jobs, line)) {
    EXPECT_EQ(line, "\"${EUROSIM:-eurosim}\" experiment run edge-cases --runs 3 --episodes 300 --seed 1 --fast --jobs 1 "
                    "--out " + base + " --resume --job " + std::to_string(n));
    ++n;
  }
  EXPECT_EQ(n, 12);
  const std::string run = read_text(base + "/parallel/run.sh");
  EXPECT_NE(run.find("parallel --jobs \"${JOBS:-100%}\" --halt soon,fail=1 --joblog " + base + "/parallel/joblog :::: " +
                     base + "/parallel/jobs.txt\n"),
            std::string::npos)
      << run;
  EXPECT_NE(run.find("\"${EUROSIM:-eurosim}\" experiment merge " + base + " --out " + base + "\n"), std::string::npos) << run;
  fs::remove_all(base);
}

TEST(ExperimentCli, SchedulerScriptsNeedAFolderAndAKnownScheduler) {
  const CliRun no_out = run_eurosim("experiment plan edge-cases --scheduler slurm");
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_NE(no_out.err.find("--scheduler needs --out"), std::string::npos) << no_out.err;
  const CliRun unknown = run_eurosim("experiment plan edge-cases --scheduler pbs --out x");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("pbs"), std::string::npos) << unknown.err;
  const CliRun blocked = run_eurosim("experiment plan edge-cases --scheduler slurm --out /dev/null/x");
  EXPECT_EQ(blocked.exit_code, 1);
  EXPECT_NE(blocked.err.find("cannot create the folder /dev/null/x/slurm/logs"), std::string::npos) << blocked.err;
}

TEST(Doctor, TheBuildTreeFindsItsDataBesideTheProgram) {
  const CliRun d = run_eurosim("doctor");
  EXPECT_EQ(d.exit_code, 0) << d.out << d.err;
  const std::string staged = fs::path(EUROSIM_BINARY).parent_path().parent_path().string() + "/share/eurosim";
  EXPECT_NE(d.out.find("1. beside the program  " + staged + "\n"), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("found: in use"), std::string::npos) << d.out;
  for (const char* item : {"default map", "experiment maps", "default policy", "board theme", "icon", "plot font"}) {
    EXPECT_NE(d.out.find(std::string("  ") + item), std::string::npos) << item;
  }
  EXPECT_NE(d.out.find("everything found"), std::string::npos) << d.out;
  EXPECT_EQ(run_eurosim("--paths").out, d.out);
  // What it reports is what the commands use.
  EXPECT_NE(run_eurosim("sim --help").out.find("--map TEXT=" + staged + "/maps/eurobot2015.json"), std::string::npos);
}

TEST(Doctor, ABrokenDefaultIsAProblemWithExitCode1) {
  const std::string dir = fresh_dir("doctor");
  fs::create_directories(dir);
  const std::string bad = dir + "/bad.json";
  std::ofstream(bad) << "{\"format\": \"eurosim-map\"}";
  const CliRun d = run_eurosim("doctor", "EUROSIM_MAP=" + bad);
  EXPECT_EQ(d.exit_code, 1) << d.out;
  EXPECT_NE(d.out.find(bad + "\n                   PROBLEM: invalid: "), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("(from $EUROSIM_MAP)"), std::string::npos) << d.out;
  fs::remove_all(dir);
}

}  // namespace
