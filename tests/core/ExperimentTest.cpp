// The experiment runner: the thesis's tables as specs, job planning and seeds, deterministic jobs on any
// number of threads, job files (round trip, validation, merging) and the report built from them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>

#include "tests/core/TestUtil.h"
#include "core/experiment/Report.h"
#include "core/grid/MapGenerator.h"

using namespace eurosim;
using namespace eurosim::experiment;

namespace {

const std::string kThesisMaps = test::maps_dir() + "/thesis";

const MapSet& maps_for(const ExperimentSpec& e) {
  static std::map<std::string, MapSet> cache;
  auto it = cache.find(e.name);
  if (it == cache.end()) {
    Loaded<MapSet> m = load_maps(e, kThesisMaps);
    EXPECT_TRUE(m.ok()) << m.error;
    it = cache.emplace(e.name, m.ok() ? *m.value : MapSet{}).first;
  }
  return it->second;
}

Settings tiny(const ExperimentSpec& e, int runs = 2, int episodes = 120) {
  Settings s;
  s.runs = runs;
  s.episodes = episodes;
  s.seed = 7;
  return resolve(e, s);
}

/// A job's results without its wall-clock time, for comparisons.
std::string results_of(JobResult r) {
  r.train_seconds = 0.0;
  return serialize_job(r);
}

std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("eurosim_experiment_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

}  // namespace

TEST(ExperimentSpecs, EveryExperimentOfChapterFiveIsThere) {
  std::vector<std::string> names;
  for (const ExperimentSpec& e : experiments()) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"feature-extractors", "multi-map", "multi-weights", "variants",
                                             "delivery-on-time", "avoid-opponent", "edge-cases", "stability",
                                             "generalisation", "ablation"}));
  std::set<std::string> tables;
  for (const ExperimentSpec& e : experiments()) {
    for (const TableSpec& t : e.tables) tables.insert(t.id);
  }
  for (int i = 3; i <= 17; ++i) EXPECT_TRUE(tables.count("5." + std::to_string(i))) << "table 5." << i;
}

TEST(ExperimentSpecs, CellsReferToVariantsEvaluatedOnTheirMaps) {
  for (const ExperimentSpec& e : experiments()) {
    const MapSet& maps = maps_for(e);
    for (const Variant& v : e.variants) {
      std::string error;
      EXPECT_TRUE(learn::parse_feature_set(v.features, error)) << v.id << ": " << error;
      EXPECT_TRUE(learn::find_params_preset(v.params)) << v.id;
      for (const std::string& m : v.train_maps) EXPECT_TRUE(maps.count(m)) << e.name << " " << m;
    }
    for (const TableSpec& t : e.tables) {
      for (const TableRow& r : t.rows) {
        ASSERT_EQ(r.cells.size(), t.columns.size()) << e.name << " table " << t.id << " row " << r.label;
        for (const experiment::Cell& c : r.cells) {
          const Variant* v = e.find_variant(c.variant);
          ASSERT_TRUE(v) << c.variant;
          const std::string& map = t.kind == TableKind::Choice ? t.choice_map : c.map;
          // A group's cell needs every map of the group.
          const MapGroup* g = e.find_group(map);
          for (const std::string& m : g ? g->maps : std::vector<std::string>{map}) {
            EXPECT_NE(std::find(v->eval_maps.begin(), v->eval_maps.end(), m), v->eval_maps.end())
                << e.name << " " << c.variant << " is not evaluated on " << m;
          }
        }
      }
    }
  }
}

TEST(ExperimentSpecs, GeneratedMapsAndMapGroups) {
  const ExperimentSpec& g = *find_experiment("generalisation");
  const MapSet& maps = maps_for(g);
  const Variant& v = g.variants.at(2);
  EXPECT_EQ(v.train_maps.size(), 100u);
  EXPECT_EQ(v.select_maps.size(), 10u);
  // Training, selection and held-out maps are disjoint: the held-out seeds are never trained or selected on.
  std::set<std::string> seen(v.train_maps.begin(), v.train_maps.end());
  for (const std::string& m : v.select_maps) EXPECT_TRUE(seen.insert(m).second) << m;
  const MapGroup* held = g.find_group("held-out");
  ASSERT_TRUE(held);
  ASSERT_EQ(held->maps.size(), 20u);
  for (const std::string& m : held->maps) EXPECT_TRUE(seen.insert(m).second) << m;
  // A generated map is the generator's map of that preset and seed.
  const Map direct = grid::generate_grid_map({*grid::find_preset("medium"), 3001, std::nullopt, false, 0});
  EXPECT_EQ(maps.at("gen-medium-3001").grid.boxes, direct.grid.boxes);
  EXPECT_EQ(maps.at("gen-medium-3001").name, "gen-medium-3001");
  // The group's optimum is the mean of its maps' optima (three of them, to keep the test quick).
  ExperimentSpec small = g;
  small.variants.resize(1);
  small.variants[0].eval_maps = {"gen-medium-3001", "gen-medium-3002", "gen-medium-3003"};
  small.map_groups = {{"three", small.variants[0].eval_maps}};
  const Optima optima = solve_optima(small, maps);
  double sum = 0.0;
  for (const std::string& m : small.map_groups[0].maps) sum += optima.at(m).score;
  EXPECT_NEAR(optima.at("three").score, sum / 3.0, 1e-9);
  EXPECT_TRUE(optima.at("three").exact);
  // Names that look generated but are not are named in the error.
  ExperimentSpec bad = g;
  bad.variants.resize(1);
  bad.variants[0].eval_maps = {"gen-huge-1", "gen-medium-x"};
  const auto loaded = load_maps(bad, EUROSIM_MAPS_DIR);
  EXPECT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error.find("gen-huge-1: expected a generated map gen-PRESET-SEED"), std::string::npos) << loaded.error;
  EXPECT_NE(loaded.error.find("gen-medium-x"), std::string::npos) << loaded.error;
}

// The ablation's untrained learner: 0 episodes planned and trained, its policy is its initial weights (1 on
// GreedyRollout), and greedy over that feature never loses to the nearest-first baseline. Cheap enough for
// the sanitizer build, where the fast experiment run leaves the ablation out.
TEST(Ablation, TheUntrainedRolloutHeuristicIsPlannedWithoutEpisodesAndPlaysItsInitialWeights) {
  const ExperimentSpec& e = *find_experiment("ablation");
  Settings s;
  s.runs = 1;
  s.episodes = 60;
  s.seed = 3;
  s = resolve(e, s);
  const std::vector<JobSpec> jobs = plan_jobs(e, s);
  ASSERT_EQ(jobs.size(), e.variants.size());
  for (const JobSpec& j : jobs) EXPECT_EQ(j.episodes, j.variant == "rollout-only" ? 0 : 60) << j.variant;
  ExperimentSpec only = e;
  only.variants = {*e.find_variant("rollout-only")};
  only.variants[0].eval_maps = {"gen-medium-3001", "gen-medium-4001"};
  const MapSet& maps = maps_for(e);
  const JobResult r = run_job(only, s, jobs.front(), maps);
  ASSERT_EQ(r.job.variant, "rollout-only");
  EXPECT_EQ(r.policy.episodes, 0);
  EXPECT_EQ(r.decisions, 0u);
  ASSERT_EQ(r.policy.q.parameters().size(), 1u);
  const Eigen::VectorXd& w = r.policy.q.parameters()[0];
  ASSERT_EQ(w.size(), 9);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(w[i], 0.0) << i;
  EXPECT_EQ(w[8], 1.0);
  for (const std::string& m : only.variants[0].eval_maps) {
    const MapResult* on = r.on(m);
    ASSERT_TRUE(on) << m;
    const grid::GridEnv env(maps.at(m).grid);
    EXPECT_GE(on->pf, grid::solve_greedy(env, grid::Objective::Performance).score) << m;
  }
}

// Issue 17, item 5: without the Rollout feature, the geometry recipe learns a policy that reaches 97% of the
// optimum on the 20 held-out generated Medium maps, here for the first two seeds of the committed ablation run
// (docs/experiments/ablation: the mean of 20 seeds). The greedy baseline is printed beside it: on these maps
// it is already at 97.1%, which is what the note and docs/learning.md say.
TEST(Ablation, TheGeometryRecipeWithoutRolloutReaches97PercentOnHeldOutMaps) {
#ifdef EUROSIM_SANITIZED_BUILD
  GTEST_SKIP() << "30,000 training episodes: Release only (the fast experiment run covers the sanitizer build)";
#endif
  const ExperimentSpec& e = *find_experiment("ablation");
  const MapGroup* held = e.find_group("held-out");
  ASSERT_TRUE(held);
  Settings s;
  s.runs = 2;
  s.seed = 1;
  s = resolve(e, s);
  ASSERT_EQ(s.episodes, 30000);
  const MapSet& maps = maps_for(e);
  ExperimentSpec only = e;
  only.variants = {*e.find_variant("geometry")};
  only.variants[0].eval_maps = held->maps;
  only.map_groups = {*held};
  const Optima optima = solve_optima(only, maps);
  ASSERT_TRUE(optima.at("held-out").exact);
  const double optimum = optima.at("held-out").score;
  double greedy = 0.0;
  for (const std::string& m : held->maps) greedy += optima.at(m).greedy / static_cast<double>(held->maps.size());
  int checked = 0;
  for (const JobSpec& job : plan_jobs(e, s)) {
    if (job.variant != "geometry") continue;
    const JobResult r = run_job(e, s, job, maps);
    EXPECT_EQ(r.policy.features.name, "NoPosition+Stand+Gap+Density");
    double mean = 0.0;
    for (const std::string& m : held->maps) {
      const MapResult* on = r.on(m);
      ASSERT_TRUE(on) << m;
      mean += on->pf / static_cast<double>(held->maps.size());
    }
    EXPECT_GE(mean, 0.97 * optimum) << "run " << job.run << ": " << mean << " of " << optimum << " (greedy " << greedy << ")";
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

TEST(ExperimentSpecs, TablesHaveTheThesisRowsAndColumns) {
  const ExperimentSpec& fx = *find_experiment("feature-extractors");
  const TableSpec& t3 = fx.tables.at(0);
  EXPECT_EQ(t3.id, "5.3");
  EXPECT_EQ(t3.columns, (std::vector<std::string>{"Small 1", "Small 2", "Medium 1", "Medium 2", "Large 1", "Large 2"}));
  ASSERT_EQ(t3.rows.size(), 3u);
  EXPECT_EQ(t3.rows[1].label, "ActionStates");
  EXPECT_EQ(t3.rows[1].cells[5].thesis, 444);  // ActionStates on Large 2, table 5.3

  const ExperimentSpec& opp = *find_experiment("avoid-opponent");
  std::set<std::string> rows;
  for (const TableRow& r : opp.tables.at(0).rows) rows.insert(r.label);
  for (const char* thesis_row : {"SMSF-NoDetect", "SMSF", "SMSF-static", "MMSF", "MMSF-static", "SMMF-static", "MMMF",
                                 "MMMF-static"}) {
    EXPECT_TRUE(rows.count(thesis_row)) << thesis_row;
  }
  const ExperimentSpec& v = *find_experiment("variants");
  EXPECT_TRUE(v.tables.at(0).total);
  EXPECT_EQ(v.tables.at(0).rows.at(1).thesis_total, 1865.4);
}

TEST(ExperimentSpecs, EdgeCaseMapsMakeTheBadOptionsBad) {
  // The letters of the options are the maps' box order; a bad first decision must cost points.
  const ExperimentSpec& e = *find_experiment("edge-cases");
  const MapSet& maps = maps_for(e);
  for (const EdgeCase& c : e.edge_cases) {
    const grid::GridEnv env(maps.at(c.map).grid);
    const double best = grid::solve_exact(env, grid::Objective::GameScore).score;
    for (const std::string& option : c.options) {
      grid::GridState s = env.initial_state();
      const grid::GridAction first = option == "Deliver" ? grid::GridAction{grid::GridAction::Kind::Deliver, 0}
                                                         : grid::GridAction{grid::GridAction::Kind::PickBox, option[4] - 'A'};
      env.step(s, first);
      // Best Gs still reachable after the first decision: solve from that state by trying every order.
      double after = game_score(s.outcome);
      std::vector<grid::GridAction> legal;
      std::function<void(const grid::GridState&)> search = [&](const grid::GridState& st) {
        after = std::max(after, game_score(st.outcome));
        if (env.is_terminal(st)) return;
        env.legal_actions(st, legal);
        for (const grid::GridAction a : std::vector<grid::GridAction>(legal)) {
          grid::GridState next = st;
          env.step(next, a);
          search(next);
        }
      };
      search(s);
      const bool bad = std::find(c.bad.begin(), c.bad.end(), option) != c.bad.end();
      if (bad) {
        EXPECT_LT(after, best) << c.label << " " << option;
      } else {
        EXPECT_EQ(after, best) << c.label << " " << option;
      }
    }
  }
}

TEST(ExperimentPlan, JobsAndSeeds) {
  const ExperimentSpec& mm = *find_experiment("multi-map");
  const Settings s = tiny(mm, 3, 3000);
  const std::vector<JobSpec> jobs = plan_jobs(mm, s);
  ASSERT_EQ(jobs.size(), mm.variants.size() * 3);
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(jobs[i].index, static_cast<int>(i));
    seeds.insert(jobs[i].seed);
  }
  EXPECT_EQ(seeds.size(), jobs.size());
  // Episodes scale with the thesis's: Multiple 60k trains 6,000 when --episodes is 3,000.
  for (const JobSpec& j : jobs) {
    const int want = j.variant == "MMSF.60k" ? 6000 : j.variant == "MMSF.20k" ? 2000 : 3000;
    EXPECT_EQ(j.episodes, want) << j.variant;
  }
  // The same configuration in two experiments is the same job: table 5.9 repeats tables 5.5 and 5.7.
  const std::vector<JobSpec> overview = plan_jobs(*find_experiment("variants"), tiny(mm, 3, 3000));
  auto seed_of = [](const std::vector<JobSpec>& js, const std::string& id) {
    for (const JobSpec& j : js) {
      if (j.variant == id && j.run == 1) return j.seed;
    }
    return std::uint64_t{0};
  };
  EXPECT_EQ(seed_of(jobs, "SMSF.medium_1"), seed_of(overview, "SMSF.medium_1"));
  EXPECT_NE(seed_of(jobs, "SMSF.medium_1"), seed_of(jobs, "SMSF.medium_2"));
  Settings other = s;
  other.seed = 8;
  EXPECT_NE(plan_jobs(mm, other)[0].seed, jobs[0].seed);
}

TEST(ExperimentPlan, BeyondTheThesisLearnersShareTheirSeeds) {
  const ExperimentSpec& e = *find_experiment("stability");
  const std::vector<JobSpec> jobs = plan_jobs(e, resolve(e, {}));
  std::map<std::string, std::uint64_t> seed_of;  // "map|run" -> seed
  std::set<std::uint64_t> seeds;
  for (const JobSpec& j : jobs) {
    const std::string key = e.find_variant(j.variant)->train_maps.front() + "|" + std::to_string(j.run);
    const auto [it, fresh] = seed_of.emplace(key, j.seed);
    EXPECT_EQ(it->second, j.seed) << j.variant << " run " << j.run;  // every learner: the same seed
    if (fresh) seeds.insert(j.seed);
  }
  EXPECT_EQ(seed_of.size(), 4u * 20u);
  EXPECT_EQ(seeds.size(), seed_of.size());  // different maps and runs: different seeds
}

TEST(ExperimentPlan, FastModeAndDefaults) {
  const ExperimentSpec& e = *find_experiment("edge-cases");
  EXPECT_EQ(resolve(e, {}).runs, 100);
  EXPECT_EQ(resolve(e, {}).episodes, 30000);
  Settings fast;
  fast.fast = true;
  EXPECT_EQ(resolve(e, fast).runs, 3);
  EXPECT_EQ(resolve(e, fast).episodes, 300);
  fast.runs = 5;
  EXPECT_EQ(resolve(e, fast).runs, 5);
}

TEST(ExperimentJobs, DeterministicOnAnyNumberOfThreads) {
  const ExperimentSpec& e = *find_experiment("delivery-on-time");
  const Settings s = tiny(e, 2, 150);
  const std::vector<JobSpec> jobs = plan_jobs(e, s);
  const std::vector<JobResult> one = run_jobs(e, s, jobs, maps_for(e), 1);
  const std::vector<JobResult> two = run_jobs(e, s, jobs, maps_for(e), 2);
  ASSERT_EQ(one.size(), jobs.size());
  ASSERT_EQ(two.size(), jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(results_of(one[i]), results_of(two[i])) << "job " << i;
    EXPECT_EQ(one[i].maps.size(), 6u);
    EXPECT_GT(one[i].decisions, 0u);
  }
  // Different runs of a variant are different policies.
  EXPECT_NE(one[0].policy.q.parameters()[0], one[1].policy.q.parameters()[0]);
}

TEST(ExperimentJobs, CancelSkipsJobsNotStarted) {
  const ExperimentSpec& e = *find_experiment("variants");
  const Settings s = tiny(e, 2, 100);
  std::atomic<bool> cancel{true};
  EXPECT_TRUE(run_jobs(e, s, plan_jobs(e, s), maps_for(e), 2, {}, &cancel).empty());
}

TEST(ExperimentJobs, JobFilesRoundTripAndNameBadFields) {
  const ExperimentSpec& e = *find_experiment("avoid-opponent");
  const Settings s = tiny(e, 1, 100);
  const JobResult r = run_job(e, s, plan_jobs(e, s).at(2), maps_for(e));
  const std::string text = serialize_job(r);
  Loaded<JobResult> back = parse_job(text, "job.json");
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(serialize_job(*back.value), text);

  std::string bad = text;
  const std::string pf = "\"pf\": ";
  const std::size_t at = bad.find(pf) + pf.size();
  bad.replace(at, bad.find(',', at) - at, "\"x\"");
  Loaded<JobResult> broken = parse_job(bad, "job.json");
  EXPECT_FALSE(broken.ok());
  EXPECT_NE(broken.error.find("job.json: maps[0].pf: expected a number"), std::string::npos) << broken.error;

  Loaded<JobResult> policy_file = parse_job(learn::serialize_policy(r.policy), "p.json");
  EXPECT_FALSE(policy_file.ok());
  EXPECT_NE(policy_file.error.find("p.json"), std::string::npos) << policy_file.error;
  EXPECT_FALSE(parse_job("{\"format\": \"eurosim-experiment-job\"", "cut.json").ok());
}

TEST(ExperimentJobs, MergeNeedsEveryJobOfOneRun) {
  const ExperimentSpec& e = *find_experiment("edge-cases");
  const Settings s = tiny(e, 2, 100);
  const std::vector<JobSpec> jobs = plan_jobs(e, s);
  const std::vector<JobResult> results = run_jobs(e, s, jobs, maps_for(e), 2);
  const std::string a = temp_dir("merge_a");
  const std::string b = temp_dir("merge_b");
  for (std::size_t i = 0; i < results.size(); ++i) {
    ASSERT_TRUE(write_job_file(i % 2 ? b : a, results[i]).ok);
  }
  Loaded<std::vector<JobResult>> only_a = load_job_dirs({a});
  EXPECT_FALSE(only_a.ok());
  EXPECT_NE(only_a.error.find("4 of 8 jobs are missing: job 1 (SMSF run 1)"), std::string::npos) << only_a.error;

  Loaded<std::vector<JobResult>> both = load_job_dirs({a, b});
  ASSERT_TRUE(both.ok()) << both.error;
  ASSERT_EQ(both.value->size(), jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(results_of((*both.value)[i]), results_of(results[i]));
  EXPECT_TRUE(load_job_dirs({a, b, a}).ok());  // the same files twice are the same results

  // A job of another run (other settings) is named.
  Settings other = s;
  other.seed = 99;
  JobResult stranger = run_job(e, other, plan_jobs(e, other)[0], maps_for(e));
  ASSERT_TRUE(write_job_file(temp_dir("merge_c"), stranger).ok);
  Loaded<std::vector<JobResult>> mixed =
      load_job_dirs({a, b, (std::filesystem::temp_directory_path() / ("eurosim_experiment_merge_c_" + std::to_string(::getpid()))).string()});
  EXPECT_FALSE(mixed.ok());
  EXPECT_NE(mixed.error.find("belongs to another run"), std::string::npos) << mixed.error;
  EXPECT_FALSE(load_job_dirs({temp_dir("empty")}).ok());
}

TEST(ExperimentReport, TablesOptimaAndCsv) {
  const ExperimentSpec& e = *find_experiment("feature-extractors");
  const Settings s = tiny(e, 2, 150);
  const std::vector<JobResult> jobs = run_jobs(e, s, plan_jobs(e, s), maps_for(e), 2);
  const Optima optima = solve_optima(e, maps_for(e));
  EXPECT_TRUE(optima.at("small_1").exact);
  EXPECT_EQ(optima.at("small_1").score, 193.5);
  EXPECT_FALSE(optima.at("large_1").exact);
  EXPECT_GE(optima.at("large_1").upper_bound, optima.at("large_1").score);
  EXPECT_EQ(check_training_maps(jobs, maps_for(e)), "");

  const Report r = build_report(e, s, jobs, optima);
  EXPECT_EQ(build_report(e, s, jobs, optima).markdown, r.markdown);
  // One CSV row per job and evaluation map, after the header.
  EXPECT_EQ(static_cast<std::size_t>(std::count(r.csv.begin(), r.csv.end(), '\n')), 1 + jobs.size());
  EXPECT_NE(r.markdown.find("## Table 5.3"), std::string::npos);
  EXPECT_NE(r.markdown.find("| Feature extractor | Small 1 | Small 2 | Medium 1 | Medium 2 | Large 1 | Large 2 |"),
            std::string::npos);
  EXPECT_NE(r.markdown.find("| *optimum* | 193.5 |"), std::string::npos) << r.markdown;
  EXPECT_NE(r.markdown.find("(444)"), std::string::npos);  // a thesis figure beside ours
  EXPECT_EQ(r.markdown.find("train_seconds"), std::string::npos);
  // Figures: box plots, learning curves, one weight heat map per variant.
  EXPECT_EQ(r.figures.size(), 2 + e.variants.size());
  EXPECT_EQ(r.figures[0].boxes.size(), 6u);
  EXPECT_EQ(r.figures[0].boxes[0].boxes.size(), 3u);  // three extractors on small_1
  EXPECT_EQ(r.figures[2].weights.values.cols(), 2);
}

TEST(ExperimentReport, CellStatisticsAndStability) {
  const CellStats st = cell_stats({100, 96, 94, 50});
  EXPECT_EQ(st.mean, 85);
  EXPECT_EQ(st.best, 100);
  EXPECT_EQ(st.within_5_percent, 2);  // 100 and 96 are within 5 of 100, 94 is not
  EXPECT_EQ(st.five.median, 95);
  EXPECT_EQ(cell_stats({-10, -10.4, -11}).within_5_percent, 2);
}

TEST(ExperimentReport, EdgeCaseChoicesAreCountedPerOption) {
  const ExperimentSpec& e = *find_experiment("edge-cases");
  const Settings s = tiny(e, 3, 100);
  std::vector<JobResult> jobs = run_jobs(e, s, plan_jobs(e, s), maps_for(e), 2);
  // Force the choices of SMSF's three runs on case A: Deliver, Box A, Deliver.
  const std::vector<std::string> forced = {"Deliver", "Box A", "Deliver"};
  for (JobResult& j : jobs) {
    if (j.job.variant != "SMSF") continue;
    for (MapResult& m : j.maps) {
      if (m.map == "edge_a") m.choice = forced[static_cast<std::size_t>(j.job.run)];
    }
  }
  const Report r = build_report(e, s, jobs, solve_optima(e, maps_for(e)));
  EXPECT_NE(r.markdown.find("| SMSF | 33% (0%) | 0% (0%) | 0% (0%) | 67% (100%) |"), std::string::npos) << r.markdown;
  EXPECT_NE(r.markdown.find("| *optimum* | 100 | 100 | 100 | 100 | 240 | 640 (700) |"), std::string::npos)
      << r.markdown;
  EXPECT_EQ(r.figures[0].kind, FigureData::Kind::ChoiceBars);
  EXPECT_EQ(r.figures[0].stacks.size(), 4u);
  EXPECT_DOUBLE_EQ(r.figures[0].stacks[0].shares[0][3], 2.0 / 3.0);
}
