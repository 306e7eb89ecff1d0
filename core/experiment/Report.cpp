#include "core/experiment/Report.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "core/Version.h"
#include "core/common/JsonReader.h"
#include "core/grid/GridSolver.h"

namespace eurosim::experiment {
namespace fs = std::filesystem;
namespace {

std::string fixed(double v, int decimals = 1) {
  if (std::isnan(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// Thesis figures as printed there: 119.5, 610, 0.
std::string thesis_text(double v) { return std::isnan(v) ? "–" : format_number(v); }

std::string percent(double share) { return fixed(100.0 * share, 0) + "%"; }

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

/// A Markdown table: the first `left` columns left-aligned (labels), the others right-aligned (figures).
std::string md_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                     std::size_t left = 1) {
  std::string out = "| " + join(header, " | ") + " |\n|";
  for (std::size_t i = 0; i < header.size(); ++i) out += i < left ? "---|" : "---:|";
  out += "\n";
  for (const auto& r : rows) out += "| " + join(r, " | ") + " |\n";
  return out + "\n";
}

grid::Objective objective_of(Scoring s) {
  return s == Scoring::Performance ? grid::Objective::Performance : grid::Objective::GameScore;
}

/// The jobs of each variant, in run order.
using ByVariant = std::map<std::string, std::vector<const JobResult*>>;

ByVariant group(const std::vector<JobResult>& jobs) {
  ByVariant out;
  for (const JobResult& j : jobs) out[j.job.variant].push_back(&j);
  return out;
}

/// Each run's score on `map`, or its mean over the maps of a group of that name.
std::vector<double> scores_on(const ExperimentSpec& e, const std::vector<const JobResult*>& runs,
                              const std::string& map, Scoring s) {
  const MapGroup* g = e.find_group(map);
  std::vector<double> out;
  for (const JobResult* j : runs) {
    double sum = 0.0;
    for (const std::string& name : g ? g->maps : std::vector<std::string>{map}) {
      const MapResult* m = j->on(name);
      assert(m && "every job is evaluated on its variant's maps");
      sum += m->score(s);
    }
    out.push_back(g ? sum / static_cast<double>(g->maps.size()) : sum);
  }
  return out;
}

/// "medium_1, medium_2", or "100 maps: gen-medium-1001 … gen-medium-1100" for long lists.
std::string map_list(const std::vector<std::string>& maps, const std::string& sep) {
  if (maps.size() <= 6) return join(maps, sep);
  return std::to_string(maps.size()) + " maps: " + maps.front() + " … " + maps.back();
}

/// Edge-case performance score of each run: 100 per case whose first decision is not a bad one, plus Gs on
/// the static case.
std::vector<double> edge_scores(const ExperimentSpec& e, const std::vector<const JobResult*>& runs) {
  std::vector<double> out;
  for (const JobResult* j : runs) {
    double points = 0.0;
    for (const EdgeCase& c : e.edge_cases) {
      const std::string& choice = j->on(c.map)->choice;
      if (std::find(c.bad.begin(), c.bad.end(), choice) == c.bad.end()) points += 100.0;
    }
    points += j->on(e.static_case_map)->gs;
    out.push_back(points);
  }
  return out;
}

/// A run's score over the variant's evaluation maps (their mean), or its edge-case performance score: what
/// "stability" compares across seeds.
std::vector<double> variant_scores(const ExperimentSpec& e, const Variant& v, const std::vector<const JobResult*>& runs) {
  if (!e.edge_cases.empty()) return edge_scores(e, runs);
  std::vector<double> out(runs.size(), 0.0);
  for (const std::string& m : v.eval_maps) {
    const std::vector<double> s = scores_on(e, runs, m, e.scoring);
    for (std::size_t i = 0; i < s.size(); ++i) out[i] += s[i] / static_cast<double>(v.eval_maps.size());
  }
  return out;
}

double choice_share(const std::vector<const JobResult*>& runs, const std::string& map, const std::string& option) {
  if (runs.empty()) return 0.0;
  int n = 0;
  for (const JobResult* j : runs) n += j->on(map)->choice == option ? 1 : 0;
  return static_cast<double>(n) / static_cast<double>(runs.size());
}

std::string optimum_text(const Optimum& o) {
  if (o.exact) return format_number(o.score);
  return "≥ " + format_number(o.score) + " (≤ " + format_number(o.upper_bound) + ")";
}

// Report sections ---------------------------------------------------------------------------------------------

class ReportWriter {
 public:
  ReportWriter(const ExperimentSpec& e, const Settings& s, const std::vector<JobResult>& jobs, const Optima& optima)
      : e_(e), s_(s), jobs_(jobs), optima_(optima), by_variant_(group(jobs)) {}

  Report build() {
    Report r;
    r.csv = csv();
    r.timing_csv = timing_csv();
    figures(r.figures);
    r.markdown = markdown(r.figures);
    return r;
  }

 private:
  const std::vector<const JobResult*>& runs(const std::string& variant) const {
    static const std::vector<const JobResult*> none;
    const auto it = by_variant_.find(variant);
    return it == by_variant_.end() ? none : it->second;
  }

  std::string csv() const {
    std::string out =
        "experiment,variant,train_maps,run,seed,episodes,map,scoring,score,pf,gs,updates,picked,delivered,crashed,"
        "timed_out,choice,diverged,train_decisions\n";
    for (const JobResult& j : jobs_) {
      const Variant& v = *e_.find_variant(j.job.variant);
      for (const MapResult& m : j.maps) {
        const std::vector<std::string> cells = {
            e_.name, v.id, join(v.train_maps, ";"), std::to_string(j.job.run), std::to_string(j.job.seed),
            std::to_string(j.job.episodes), m.map, to_string(e_.scoring), format_number(m.score(e_.scoring)),
            format_number(m.pf), format_number(m.gs), std::to_string(m.updates), std::to_string(m.picked),
            std::to_string(m.delivered), m.crashed ? "1" : "0", m.timed_out ? "1" : "0", m.choice,
            j.policy.status == "diverged" ? "1" : "0", std::to_string(j.decisions)};
        out += join(cells, ",") + "\n";
      }
    }
    return out;
  }

  std::string timing_csv() const {
    std::string out = "experiment,variant,run,seed,episodes,train_decisions,train_seconds\n";
    for (const JobResult& j : jobs_) {
      out += join({e_.name, j.job.variant, std::to_string(j.job.run), std::to_string(j.job.seed),
                   std::to_string(j.job.episodes), std::to_string(j.decisions), fixed(j.train_seconds, 3)},
                  ",") +
             "\n";
    }
    return out;
  }

  // Markdown ------------------------------------------------------------------------------------------------

  /// False for EuroSim's own experiments, whose cells then carry no "(–)".
  bool has_thesis_figures() const {
    for (const TableSpec& t : e_.tables) {
      for (const TableRow& r : t.rows) {
        if (!std::isnan(r.thesis_total)) return true;
        for (const Cell& c : r.cells) {
          if (!std::isnan(c.thesis)) return true;
        }
      }
    }
    return !e_.edge_cases.empty();
  }

  std::string markdown(const std::vector<FigureData>& figs) const {
    std::string md = "# " + e_.title + "\n\n";
    md += "Thesis section " + e_.section + ". " + e_.description + "\n\n";
    md += run_line() + "\n\n";
    md += std::string(has_thesis_figures() ? "Reading the tables: every cell is our figure with the thesis's in brackets "
                                             "(– where the thesis has none). "
                                           : "Reading the tables: the thesis has no figures for this experiment; every "
                                             "cell is ours. ") +
          "The *optimum* row is the exact optimum of the map (dynamic programming) or, marked ≥, the best "
          "solution known (beam and local search) with a proven upper bound; *greedy* is the nearest-box baseline.\n\n";
    for (const TableSpec& t : e_.tables) md += table(t);
    if (!e_.edge_cases.empty()) md += edge_score_table();
    for (const TableSpec& t : e_.tables) {
      if (t.kind == TableKind::Mean) md += gap_table(t);
    }
    md += variant_table();
    md += "## Figures\n\n";
    std::vector<const FigureData*> weights;
    for (const FigureData& f : figs) {
      if (f.kind == FigureData::Kind::WeightHeatMap) {
        weights.push_back(&f);
      } else {
        md += "![" + f.title + "](" + f.file + ")\n\n*" + f.caption + "*\n\n";
      }
    }
    if (!weights.empty()) md += weight_gallery(weights);
    return md;
  }

  /// The weight heat maps, three to a row (HTML, which Markdown viewers render inline).
  static std::string weight_gallery(const std::vector<const FigureData*>& figs) {
    std::string md = "Weights of every variant's policies, one column per run (the layout of thesis figure 5.1): a "
                     "feature the runs agree on has one colour across its row.\n\n<table>\n";
    for (std::size_t i = 0; i < figs.size(); ++i) {
      if (i % 3 == 0) md += "<tr>\n";
      md += "<td><a href=\"" + figs[i]->file + "\"><img src=\"" + figs[i]->file + "\" width=\"300\" alt=\"" +
            figs[i]->title + "\"></a></td>\n";
      if (i % 3 == 2 || i + 1 == figs.size()) md += "</tr>\n";
    }
    return md + "</table>\n";
  }

  std::string run_line() const {
    const std::size_t variants = e_.variants.size();
    std::string line = "Run: " + std::to_string(s_.runs) + " runs of each of " + std::to_string(variants) +
                       " variants (" + std::to_string(jobs_.size()) + " jobs), " + std::to_string(s_.episodes) +
                       " training episodes where the thesis used 30,000 (scaled for the others), base seed " +
                       std::to_string(s_.seed) + ", scored in " + to_string(e_.scoring) +
                       (s_.fast ? ", fast mode (a smoke test, not a result)" : "") + ". EuroSim " + version_string() +
                       ". Reproduce: `eurosim experiment run " + e_.name + " --runs " + std::to_string(s_.runs) +
                       " --episodes " + std::to_string(s_.episodes) + " --seed " + std::to_string(s_.seed) + "`.";
    return line;
  }

  std::string caption(const TableSpec& t) const {
    const char* what = t.kind == TableKind::Mean ? "mean" : t.kind == TableKind::Best ? "best run" : "choices";
    return "## Table " + t.id + " — " + t.caption + " (" + what + ")\n\n";
  }

  std::string table(const TableSpec& t) const {
    std::vector<std::string> header = {t.row_header};
    header.insert(header.end(), t.columns.begin(), t.columns.end());
    if (t.total) header.push_back("Total");
    std::vector<std::vector<std::string>> rows;
    for (const TableRow& row : t.rows) {
      std::vector<std::string> cells = {row.label};
      double total = 0.0;
      for (const Cell& c : row.cells) {
        const std::vector<const JobResult*>& rs = runs(c.variant);
        if (t.kind == TableKind::Choice) {
          cells.push_back(percent(choice_share(rs, t.choice_map, c.map)) + " (" + thesis_text(c.thesis) + "%)");
          continue;
        }
        const CellStats st = cell_stats(scores_on(e_, rs, c.map, e_.scoring));
        const double v = t.kind == TableKind::Mean ? st.mean : st.best;
        total += v;
        cells.push_back(has_thesis_figures() ? fixed(v) + " (" + thesis_text(c.thesis) + ")" : fixed(v));
      }
      if (t.total) cells.push_back(fixed(total) + " (" + thesis_text(row.thesis_total) + ")");
      rows.push_back(std::move(cells));
    }
    if (t.kind != TableKind::Choice) reference_rows(t, rows);
    std::string out = caption(t);
    if (t.kind == TableKind::Choice) {
      out += "Share of the " + std::to_string(s_.runs) + " policies of each variant whose first decision on `" +
             t.choice_map + "` is the column's option.\n\n";
    }
    return out + md_table(header, rows);
  }

  void reference_rows(const TableSpec& t, std::vector<std::vector<std::string>>& rows) const {
    if (t.rows.empty()) return;
    std::vector<std::string> opt = {"*optimum*"};
    std::vector<std::string> greedy = {"*greedy*"};
    double opt_total = 0.0, greedy_total = 0.0;
    for (const Cell& c : t.rows.front().cells) {
      const Optimum& o = optima_.at(c.map);
      opt.push_back(optimum_text(o));
      greedy.push_back(format_number(o.greedy));
      opt_total += o.score;
      greedy_total += o.greedy;
    }
    if (t.total) {
      opt.push_back(format_number(opt_total));
      greedy.push_back(format_number(greedy_total));
    }
    rows.push_back(std::move(opt));
    rows.push_back(std::move(greedy));
  }

  std::string gap_table(const TableSpec& t) const {
    std::vector<std::string> header = {t.row_header};
    header.insert(header.end(), t.columns.begin(), t.columns.end());
    std::vector<std::vector<std::string>> rows;
    for (const TableRow& row : t.rows) {
      std::vector<std::string> cells = {row.label};
      for (const Cell& c : row.cells) {
        const CellStats st = cell_stats(scores_on(e_, runs(c.variant), c.map, e_.scoring));
        const Optimum& o = optima_.at(c.map);
        const double share = o.score != 0.0 ? st.mean / o.score : kNoValue;
        cells.push_back(fixed(o.score - st.mean) + " (" + fixed(100.0 * share, 0) + "%) · " +
                        std::to_string(st.within_5_percent) + "/" + std::to_string(st.scores.size()));
      }
      rows.push_back(std::move(cells));
    }
    return "## Gap to the optimum and stability (cells of table " + t.id +
           ")\n\nPer cell: the optimum (or best known) minus our mean, our mean as a share of it, and how many "
           "runs score within 5% of the cell's best run.\n\n" +
           md_table(header, rows);
  }

  std::string edge_score_table() const {
    std::vector<std::string> header = {"Variation"};
    for (const EdgeCase& c : e_.edge_cases) header.push_back(c.label + " (not " + join(c.bad, "/") + ")");
    header.insert(header.end(), {"Case E Gs", "score: mean", "best", "within 5% of best"});
    const Optimum& opt_e = optima_.at(e_.static_case_map);
    std::vector<std::vector<std::string>> rows;
    for (const Variant& v : e_.variants) {
      const std::vector<const JobResult*>& rs = runs(v.id);
      std::vector<std::string> cells = {v.label};
      for (const EdgeCase& c : e_.edge_cases) {
        double bad = 0.0;
        for (const std::string& b : c.bad) bad += choice_share(rs, c.map, b);
        cells.push_back(fixed(100.0 * (1.0 - bad), 0));
      }
      const CellStats gs = cell_stats(scores_on(e_, rs, e_.static_case_map, Scoring::GameScore));
      const CellStats total = cell_stats(edge_scores(e_, rs));
      cells.push_back(fixed(gs.mean));
      double thesis = kNoValue;
      for (const auto& [label, score] : e_.thesis_edge_scores) thesis = label == v.label ? score : thesis;
      cells.push_back(fixed(total.mean) + " (" + thesis_text(thesis) + ")");
      cells.push_back(fixed(total.best, 0));
      cells.push_back(std::to_string(total.within_5_percent) + "/" + std::to_string(total.scores.size()));
      rows.push_back(std::move(cells));
    }
    const double max_points = 100.0 * static_cast<double>(e_.edge_cases.size()) + opt_e.score;
    std::vector<std::string> best = {"*optimum*"};
    for (std::size_t i = 0; i < e_.edge_cases.size(); ++i) best.push_back("100");
    best.insert(best.end(),
                {optimum_text(opt_e), format_number(max_points) + " (" + thesis_text(e_.thesis_edge_maximum) + ")", "", ""});
    rows.push_back(std::move(best));
    return "## Edge-case performance score (figure 5.22)\n\nPoints per case: 100 times the share of policies "
           "whose first decision is not the bad one; Case E: mean Gs of the greedy episode on `" +
           e_.static_case_map + "`; the score of a policy is the sum. The thesis reports SMSF's mean, 630 of 700 "
           "(its case E held 10 boxes, ours 8).\n\n" +
           md_table(header, rows);
  }

  std::string variant_table() const {
    std::vector<std::vector<std::string>> rows;
    for (const Variant& v : e_.variants) {
      const std::vector<const JobResult*>& rs = runs(v.id);
      const CellStats st = cell_stats(variant_scores(e_, v, rs));
      int diverged = 0, episodes_played = 0, crashed = 0, timed_out = 0;
      for (const JobResult* j : rs) {
        diverged += j->policy.status == "diverged" ? 1 : 0;
        for (const MapResult& m : j->maps) {
          ++episodes_played;
          crashed += m.crashed ? 1 : 0;
          timed_out += m.timed_out ? 1 : 0;
        }
      }
      const auto share = [&](int n) {
        return percent(episodes_played ? static_cast<double>(n) / episodes_played : 0.0);
      };
      const int episodes = rs.empty() ? 0 : rs.front()->job.episodes;
      std::string how = std::string(learn::to_string(v.weights)) + ", " + v.params;
      if (v.thesis_episodes == 0) {
        how = std::string(learn::to_string(v.weights)) + ", untrained: weights";
        for (const double w : v.initial_weights) how += " " + format_number(w);
      }
      if (v.approximator == learn::Approximator::Neural) {
        how = "neural " + learn::Mlp(1, v.hidden).describe() + ", " + how;
      }
      if (v.select_every > 0) {
        how += ", best of every " + std::to_string(v.select_every) +
               (v.select_maps.empty() ? std::string(" (training maps)") : " on " + map_list(v.select_maps, ", "));
      }
      rows.push_back({v.label, "`" + v.id + "`", map_list(v.train_maps, ", "), v.features, how, std::to_string(episodes),
                      std::to_string(diverged), share(crashed), share(timed_out), fixed(st.mean), fixed(st.best),
                      std::to_string(st.within_5_percent) + "/" + std::to_string(st.scores.size()) + " (" +
                          percent(st.scores.empty() ? 0.0 : static_cast<double>(st.within_5_percent) /
                                                               static_cast<double>(st.scores.size())) +
                          ")"});
    }
    const std::string score = e_.edge_cases.empty() ? "mean " + std::string(to_string(e_.scoring)) +
                                                          " over its evaluation maps"
                                                    : "edge-case performance score";
    return "## Variants and their stability\n\nScore of a run: its " + score +
           ". Stable: the runs (seeds) within 5% of the variant's best run. Crashed and timed out: the share of "
           "the greedy evaluation episodes (every run on every evaluation map) that ended in a crash with the "
           "opponent or ran out of time.\n\n" +
           md_table({"Variant", "id", "trained on", "features", "weights, parameters", "episodes", "diverged",
                     "crashed", "timed out", "mean", "best", "within 5% of best"},
                    rows, 5);
  }

  // Figures -------------------------------------------------------------------------------------------------

  void figures(std::vector<FigureData>& out) const {
    if (e_.edge_cases.empty()) {
      out.push_back(box_plots());
    } else {
      out.push_back(choice_bars());
      out.push_back(edge_box_plot());
    }
    out.push_back(curves());
    for (const Variant& v : e_.variants) {
      // A network's parameters have no meaning per feature: no heat map (the planner explains by gradient × input).
      if (v.approximator == learn::Approximator::Linear && v.thesis_episodes > 0) out.push_back(weights(v));
    }
  }

  static FigureData figure(FigureData::Kind kind, std::string file, std::string title, std::string y_label,
                           std::string caption) {
    FigureData f;
    f.kind = kind;
    f.file = std::move(file);
    f.title = std::move(title);
    f.y_label = std::move(y_label);
    f.caption = std::move(caption);
    return f;
  }

  BoxItem box(const std::string& label, const std::vector<double>& scores) const {
    const CellStats st = cell_stats(scores);
    return {label, st.five, st.mean};
  }

  FigureData box_plots() const {
    FigureData f = figure(FigureData::Kind::BoxPlot, e_.name + "-boxplots.png", e_.title, to_string(e_.scoring),
                          "Box plots of the runs' " + std::string(to_string(e_.scoring)) +
                              " per evaluation map and variant (whiskers: min and max; line: median; marker: "
                              "mean); dashed: the optimum or best known.");
    // One panel per evaluation map; the maps of a group share one panel (their mean).
    const auto panel_of = [&](const std::string& m) {
      for (const MapGroup& g : e_.map_groups) {
        if (std::find(g.maps.begin(), g.maps.end(), m) != g.maps.end()) return g.name;
      }
      return m;
    };
    std::vector<std::string> maps;
    for (const Variant& v : e_.variants) {
      for (const std::string& m : v.eval_maps) {
        if (std::find(maps.begin(), maps.end(), panel_of(m)) == maps.end()) maps.push_back(panel_of(m));
      }
    }
    for (const std::string& m : maps) {
      BoxPanel p;
      p.title = e_.find_group(m) ? m + " (mean of " + std::to_string(e_.find_group(m)->maps.size()) + " maps)" : m;
      for (const Variant& v : e_.variants) {
        const bool evaluated = std::any_of(v.eval_maps.begin(), v.eval_maps.end(),
                                           [&](const std::string& x) { return panel_of(x) == m; });
        if (!evaluated) continue;
        p.boxes.push_back(box(v.label, scores_on(e_, runs(v.id), m, e_.scoring)));
      }
      const Optimum& o = optima_.at(m);
      p.reference = o.score;
      p.reference_label = (o.exact ? "optimum " : "best known ") + format_number(o.score);
      f.boxes.push_back(std::move(p));
    }
    return f;
  }

  FigureData edge_box_plot() const {
    FigureData f = figure(FigureData::Kind::BoxPlot, e_.name + "-scores.png", "Edge-case performance score and case E",
                          "points",
                          "Left: the edge-case performance score of each run per variant (dashed: the maximum). "
                          "Right: Gs on case E (dashed: the optimum).");
    BoxPanel total{"performance score", {}, kNoValue, ""};
    BoxPanel static_case{"case E (" + e_.static_case_map + ")", {}, kNoValue, ""};
    for (const Variant& v : e_.variants) {
      total.boxes.push_back(box(v.label, edge_scores(e_, runs(v.id))));
      static_case.boxes.push_back(box(v.label, scores_on(e_, runs(v.id), e_.static_case_map, Scoring::GameScore)));
    }
    const double opt = optima_.at(e_.static_case_map).score;
    total.reference = 100.0 * static_cast<double>(e_.edge_cases.size()) + opt;
    total.reference_label = "maximum " + format_number(total.reference);
    static_case.reference = opt;
    static_case.reference_label = "optimum " + format_number(opt);
    f.boxes = {std::move(total), std::move(static_case)};
    return f;
  }

  FigureData choice_bars() const {
    FigureData f = figure(FigureData::Kind::ChoiceBars, e_.name + "-choices.png", "First decisions on the edge cases",
                          "", "Share of each variant's policies taking each option as their first decision "
                              "(tables 5.14-5.17).");
    for (const EdgeCase& c : e_.edge_cases) {
      StackPanel p;
      p.title = c.label + " (bad: " + join(c.bad, ", ") + ")";
      p.segments = c.options;
      for (const Variant& v : e_.variants) {
        p.bars.push_back(v.label);
        std::vector<double> shares;
        for (const std::string& o : c.options) shares.push_back(choice_share(runs(v.id), c.map, o));
        p.shares.push_back(std::move(shares));
      }
      f.stacks.push_back(std::move(p));
    }
    return f;
  }

  FigureData curves() const {
    FigureData f = figure(FigureData::Kind::LearningCurves, e_.name + "-curves.png", "Learning curves",
                          "Pf per episode (training)",
                          "Mean Pf of the training episodes (exploration included) per curve point: the mean of the "
                          "runs, with their minimum and maximum as a band.");
    for (const Variant& v : e_.variants) {
      const std::vector<const JobResult*>& rs = runs(v.id);
      if (v.thesis_episodes == 0) continue;  // not trained: no learning curve
      CurveLine line;
      line.label = v.label;
      std::size_t n = 0;
      for (const JobResult* j : rs) n = std::max(n, j->policy.curve.size());
      const int episodes = rs.empty() ? 0 : rs.front()->job.episodes;
      const double bucket = n ? static_cast<double>(episodes) / static_cast<double>(n) : 1.0;
      for (std::size_t i = 0; i < n; ++i) {
        double sum = 0.0, lo = 0.0, hi = 0.0;
        int count = 0;
        for (const JobResult* j : rs) {
          if (i >= j->policy.curve.size()) continue;  // a diverged run stopped early
          const double y = j->policy.curve[i];
          lo = count ? std::min(lo, y) : y;
          hi = count ? std::max(hi, y) : y;
          sum += y;
          ++count;
        }
        line.x.push_back(std::min(static_cast<double>(episodes), bucket * static_cast<double>(i + 1)));
        line.mean.push_back(sum / count);
        line.lo.push_back(lo);
        line.hi.push_back(hi);
      }
      f.curves.push_back({v.label + (v.train_maps.size() == 1 ? " on " + v.train_maps.front()
                                                              : " on " + std::to_string(v.train_maps.size()) + " maps"),
                          {std::move(line)}});
    }
    return f;
  }

  FigureData weights(const Variant& v) const {
    FigureData f = figure(FigureData::Kind::WeightHeatMap, e_.name + "-weights-" + v.id + ".png",
                          "Weights of " + v.label + " (" + v.features + ", trained on " + map_list(v.train_maps, ", ") + ")",
                          "", "");
    if (f.title.size() > 110) f.title = "Weights of " + v.label + " (" + v.features + ", " +
                                        std::to_string(v.train_maps.size()) + " training maps)";
    f.caption = "Weights of the " + v.label + " policies, one column per run (thesis figure 5.1's layout).";
    std::vector<learn::Policy> policies;
    std::vector<int> columns;
    for (const JobResult* j : runs(v.id)) {
      policies.push_back(j->policy);
      columns.push_back(j->job.run);
    }
    f.weights = learn::weight_matrix(policies, columns);
    return f;
  }

  const ExperimentSpec& e_;
  const Settings& s_;
  const std::vector<JobResult>& jobs_;
  const Optima& optima_;
  const ByVariant by_variant_;
};

}  // namespace

CellStats cell_stats(std::vector<double> scores) {
  CellStats st;
  st.scores = std::move(scores);
  if (st.scores.empty()) return st;
  st.five = five_number_summary(st.scores);
  double sum = 0.0;
  for (const double v : st.scores) sum += v;
  st.mean = sum / static_cast<double>(st.scores.size());
  st.best = st.five.max;
  const double threshold = st.best - 0.05 * std::abs(st.best);
  for (const double v : st.scores) st.within_5_percent += v >= threshold ? 1 : 0;
  return st;
}

Optima solve_optima(const ExperimentSpec& e, const MapSet& maps, const grid::SearchOptions& search) {
  Optima out;
  std::set<std::string> names;
  for (const Variant& v : e.variants) names.insert(v.eval_maps.begin(), v.eval_maps.end());
  const grid::Objective objective = objective_of(e.scoring);
  for (const std::string& name : names) {
    const grid::GridEnv env(maps.at(name).grid);
    const grid::Solution best = grid::solve_best(env, objective, {}, search);
    out[name] = {best.score, best.upper_bound, best.status == grid::SolveStatus::Optimal,
                 grid::solve_greedy(env, objective).score};
  }
  for (const MapGroup& g : e.map_groups) {
    Optimum mean{0.0, 0.0, true, 0.0};
    for (const std::string& m : g.maps) {
      const Optimum& o = out.at(m);
      const double n = static_cast<double>(g.maps.size());
      mean.score += o.score / n;
      mean.upper_bound += o.upper_bound / n;
      mean.greedy += o.greedy / n;
      mean.exact = mean.exact && o.exact;
    }
    out[g.name] = mean;
  }
  return out;
}

grid::SearchOptions report_search(const Settings& s) {
  grid::SearchOptions o;
  if (s.fast) {
    o.beam_width = 4;
    o.iterations = 2000;
  }
  return o;
}

std::string check_training_maps(const std::vector<JobResult>& jobs, const MapSet& maps) {
  std::set<std::string> problems;
  for (const JobResult& j : jobs) {
    for (const learn::PolicyMapRef& ref : j.policy.maps) {
      const auto it = maps.find(ref.name);
      if (it == maps.end()) {
        problems.insert("map " + ref.name + ": trained on but not found in the maps folder");
      } else if (it->second.hash != ref.hash) {
        problems.insert("map " + ref.name + ": the file differs from the one the jobs were trained on (hash " +
                        it->second.hash + ", the jobs' " + ref.hash + ")");
      }
    }
  }
  return join({problems.begin(), problems.end()}, "\n");
}

Report build_report(const ExperimentSpec& e, const Settings& s, const std::vector<JobResult>& jobs,
                    const Optima& optima) {
  return ReportWriter(e, s, jobs, optima).build();
}

WriteResult write_report_files(const std::string& dir, const Report& r) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return {false, dir + ": cannot create the folder: " + ec.message()};
  const std::vector<std::pair<const char*, const std::string*>> files = {
      {"results.csv", &r.csv}, {"timing.csv", &r.timing_csv}, {"report.md", &r.markdown}};
  for (const auto& [name, text] : files) {
    WriteResult w = write_file_atomically((fs::path(dir) / name).string(), *text);
    if (!w.ok) return w;
  }
  return {};
}

}  // namespace eurosim::experiment
