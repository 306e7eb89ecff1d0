#pragma once
/// The outputs of an experiment, built from its job results only (so `run` and `merge` agree byte for byte):
/// a CSV with one row per run and evaluation map, a Markdown report with the thesis's tables — our mean and
/// best beside the thesis's figure, the optimum or best known of each map and our gap to it, the stability of
/// each variant — and the data of the figures, which the app draws (core draws nothing).
#include <map>
#include <string>
#include <vector>

#include "core/common/AtomicFile.h"
#include "core/common/ChartModel.h"
#include "core/experiment/Runner.h"
#include "core/grid/GridSolver.h"

namespace eurosim::experiment {

/// The reference solutions of one evaluation map under the experiment's scoring.
struct Optimum {
  double score = 0.0;         ///< optimum (exact) or best known (beam search)
  double upper_bound = 0.0;   ///< == score when exact
  bool exact = true;
  double greedy = 0.0;        ///< the nearest-box greedy baseline
};
using Optima = std::map<std::string, Optimum>;

/// Solves every evaluation map of `e` (grid::solve_best with `search` beyond the exact solver, and
/// solve_greedy). Deterministic.
Optima solve_optima(const ExperimentSpec& e, const MapSet& maps, const grid::SearchOptions& search = {});

/// The search budget of a report: the default, or in fast mode a small beam and 2,000 moves (a first look).
grid::SearchOptions report_search(const Settings& s);

/// Checks that the maps the jobs were trained on are the maps in `maps` (content hashes in the policies);
/// returns an empty string or one line per mismatch.
std::string check_training_maps(const std::vector<JobResult>& jobs, const MapSet& maps);

// Figures: plain data for a plotting module.

using BoxItem = chart::BoxItem;  ///< a label, the five numbers and the mean of one box
struct BoxPanel {
  std::string title;
  std::vector<BoxItem> boxes;
  double reference = kNoValue;   ///< e.g. the optimum, drawn as a line
  std::string reference_label;
};
struct CurveLine {
  std::string label;
  std::vector<double> x;         ///< episodes
  std::vector<double> mean, lo, hi;  ///< across runs: mean, minimum, maximum
};
struct CurvePanel {
  std::string title;
  std::vector<CurveLine> lines;
};
struct StackPanel {
  std::string title;
  std::vector<std::string> bars;       ///< variants
  std::vector<std::string> segments;   ///< options
  std::vector<std::vector<double>> shares;  ///< [bar][segment] in [0, 1]
};

struct FigureData {
  enum class Kind : std::uint8_t { BoxPlot, WeightHeatMap, LearningCurves, ChoiceBars };
  Kind kind = Kind::BoxPlot;
  std::string file;       ///< PNG file name inside the output folder
  std::string title;
  std::string caption;    ///< one line under the figure in the report
  std::string y_label;
  std::vector<BoxPanel> boxes;        ///< BoxPlot
  learn::WeightMatrix weights;    ///< WeightHeatMap: features × runs
  std::vector<CurvePanel> curves;     ///< LearningCurves
  std::vector<StackPanel> stacks;     ///< ChoiceBars
};

struct Report {
  std::string csv;          ///< results.csv: one row per job and evaluation map; deterministic
  std::string timing_csv;   ///< timing.csv: wall-clock training time per job (not deterministic)
  std::string markdown;     ///< report.md; deterministic
  std::vector<FigureData> figures;
};

/// Builds the outputs from the complete job list of one run (job order, as load_job_dirs returns it).
Report build_report(const ExperimentSpec& e, const Settings& s, const std::vector<JobResult>& jobs,
                    const Optima& optima);

/// Writes results.csv, timing.csv and report.md into `dir` (atomically, each); the first failure is returned.
WriteResult write_report_files(const std::string& dir, const Report& r);

/// Statistics of one table cell over the runs.
struct CellStats {
  std::vector<double> scores;          ///< per run, in run order
  FiveNumberSummary five;
  double mean = 0.0;
  double best = 0.0;
  int within_5_percent = 0;            ///< runs scoring at least best − 5% of |best|
};
CellStats cell_stats(std::vector<double> scores);

}  // namespace eurosim::experiment
