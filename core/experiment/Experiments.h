#pragma once
/// The thesis's chapter 5 experiments as data: which policies are trained (variants), on which maps they are
/// evaluated, and the tables 5.3–5.17 with the thesis's own figures, so that a report can put ours beside
/// them. Nothing here trains or reads files; `Runner.h` runs the jobs and `Report.h` writes the results.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/learn/QFunction.h"

namespace eurosim::experiment {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

/// What a greedy episode is scored in: Pf (eq. 5.1, the static experiments of 5.3) or Gs (eq. 5.2, the
/// changing-environment experiments of 5.4).
enum class Scoring : std::uint8_t { Performance, GameScore };
const char* to_string(Scoring s);

/// One training configuration (a row of a thesis table): R runs of it are trained, each with its own seed,
/// and every run's greedy policy is played once on every evaluation map.
struct Variant {
  std::string id;                        ///< unique within the experiment, file-name safe ("SMSF.medium_1")
  std::string label;                     ///< as in the thesis's tables ("SMSF M1")
  std::vector<std::string> train_maps;   ///< map names (files NAME.json in the maps folder); several:
                                         ///< a random one per episode
  std::string features;                  ///< extractor spec, e.g. "ActionStates+StaticThreat+Time"
  learn::WeightsMode weights = learn::WeightsMode::Single;
  std::string params = "normal";         ///< SARSA preset (learn::find_params_preset)
  double full_stand_bonus = 0.0;         ///< the thesis's "bonus" variants (reward per full delivery)
  int thesis_episodes = 30000;           ///< episodes in the thesis; scaled by Settings::episodes / 30000;
                                         ///< 0: not trained (the initial weights are the policy)
  std::vector<std::string> eval_maps;    ///< where its policies are evaluated
  // Beyond the thesis (issue "learning beyond the thesis"); the defaults are the thesis's linear SARSA.
  learn::Approximator approximator = learn::Approximator::Linear;
  std::vector<int> hidden = {32, 32};    ///< network layers (neural only)
  int select_every = 0;                  ///< snapshot selection every N episodes (learn::TrainConfig)
  std::vector<std::string> select_maps;  ///< its maps (empty: the training maps)
  std::vector<double> initial_weights;   ///< linear: every head starts from [w0, w1..wn] (learn::TrainConfig)
};

/// Map names of the form "gen-PRESET-SEED" ("gen-medium-1001") are generated maps (grid::generate_grid_map
/// of the preset and seed, no time limit, no opponent) instead of files of the maps folder.
bool is_generated_map(const std::string& name);

/// Several evaluation maps summarised as one table column or figure panel: a run's score on the group is its
/// mean over the maps, the group's optimum the mean of theirs.
struct MapGroup {
  std::string name;                   ///< used as a map name in table cells ("held-out")
  std::vector<std::string> maps;
};

/// One cell of a thesis table: the variant and evaluation map it summarises, and the thesis's figure.
struct Cell {
  std::string variant;     ///< Variant::id
  std::string map;         ///< evaluation map name; for choice tables the option ("Box A", "Deliver")
  double thesis = kNoValue;
};

struct TableRow {
  std::string label;
  std::vector<Cell> cells;          ///< one per column
  double thesis_total = kNoValue;   ///< TableSpec::total only
};

enum class TableKind : std::uint8_t {
  Mean,    ///< mean score of the runs
  Best,    ///< best run
  Choice,  ///< share of runs whose first decision on `choice_map` is the column's option, in percent
};

struct TableSpec {
  std::string id;                    ///< "5.3"
  std::string caption;               ///< what the thesis's table shows, in our words
  TableKind kind = TableKind::Mean;
  std::string row_header;            ///< first column's header ("Feature extractor")
  std::vector<std::string> columns;  ///< the thesis's column headers
  std::vector<TableRow> rows;
  bool total = false;                ///< a Total column: the sum of the row's cells (table 5.9)
  std::string choice_map;            ///< Choice tables: the edge-case map
};

/// An edge case of section 5.4.3: the options of the first decision and which of them are bad.
struct EdgeCase {
  std::string label;                 ///< "Case A"
  std::string map;                   ///< edge_a
  std::vector<std::string> options;  ///< "Box A", "Box B", "Box C"[, "Deliver"] — box letters follow the
                                     ///< map's box order, "Deliver" is any delivery
  std::vector<std::string> bad;      ///< options that score 0 in the edge-case performance score
};

struct ExperimentSpec {
  std::string name;                  ///< command-line name: "feature-extractors"
  std::string section;               ///< thesis section: "5.3.1"
  std::string title;
  std::string description;           ///< what is trained and evaluated, and the choices the thesis left open
  Scoring scoring = Scoring::Performance;
  int default_runs = 20;
  std::vector<Variant> variants;
  std::vector<TableSpec> tables;
  std::vector<EdgeCase> edge_cases;  ///< edge-cases only
  std::string static_case_map;       ///< edge-cases: case E, scored in Gs and added to the case points
  /// edge-cases: the thesis's mean performance score per variant label (it reports SMSF's only) and the
  /// maximum it scores against
  std::vector<std::pair<std::string, double>> thesis_edge_scores;
  double thesis_edge_maximum = kNoValue;
  std::vector<MapGroup> map_groups;
  /// Run r of every variant with the same training maps gets the same seed (learners compared on the same
  /// seeds); otherwise seeds follow the variant's whole training configuration (the thesis experiments).
  bool shared_seeds = false;

  /// The group called `name`, or null.
  const MapGroup* find_group(const std::string& name) const;

  const Variant* find_variant(const std::string& id) const;
};

/// Every experiment, in thesis order.
const std::vector<ExperimentSpec>& experiments();
/// The experiment called `name`, or null.
const ExperimentSpec* find_experiment(const std::string& name);

/// Every map name an experiment trains or evaluates on, sorted, without duplicates.
std::vector<std::string> maps_of(const ExperimentSpec& e);

/// Label of a first decision for the edge-case tables: "Box A".. for PickBox(0).., "Deliver" for any delivery,
/// "none" when the episode had no decision.
std::string choice_label(const std::vector<grid::GridAction>& actions);

}  // namespace eurosim::experiment
