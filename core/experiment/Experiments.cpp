#include "core/experiment/Experiments.h"

#include <algorithm>
#include <set>

#include "core/learn/Recipes.h"

namespace eurosim::experiment {
namespace {

using learn::WeightsMode;
using Values = std::vector<double>;

const std::vector<std::string> kStaticMaps = {"medium_1", "medium_2", "medium_3", "medium_4", "large_1", "large_2"};
const std::vector<std::string> kStaticColumns = {"Medium 1", "Medium 2", "Medium 3", "Medium 4", "Large 1", "Large 2"};
const std::vector<std::string> kTimeMaps = {"medium_1_t70",  "medium_1_t120", "medium_1_t160",
                                            "medium_2_t70",  "medium_2_t120", "medium_2_t160"};
const std::vector<std::string> kOpponentMaps = {"opponent_1_1", "opponent_1_2", "opponent_2_1",
                                                "opponent_2_2", "opponent_3_1", "opponent_3_2"};

Variant variant(std::string id, std::string label, std::vector<std::string> train, std::string features,
                WeightsMode weights, std::vector<std::string> eval) {
  Variant v;
  v.id = std::move(id);
  v.label = std::move(label);
  v.train_maps = std::move(train);
  v.features = std::move(features);
  v.weights = weights;
  v.params = weights == WeightsMode::Single ? "normal" : "multi";  // table 5.2
  v.eval_maps = std::move(eval);
  return v;
}

/// A row whose cells are `variant` on each of `maps`.
TableRow row(std::string label, const std::string& variant_id, const std::vector<std::string>& maps, Values thesis,
             double total = kNoValue) {
  TableRow r;
  r.label = std::move(label);
  for (std::size_t i = 0; i < maps.size(); ++i) {
    r.cells.push_back({variant_id, maps[i], i < thesis.size() ? thesis[i] : kNoValue});
  }
  r.thesis_total = total;
  return r;
}

TableSpec table(std::string id, std::string caption, TableKind kind, std::string row_header,
                std::vector<std::string> columns) {
  TableSpec t;
  t.id = std::move(id);
  t.caption = std::move(caption);
  t.kind = kind;
  t.row_header = std::move(row_header);
  t.columns = std::move(columns);
  return t;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// The two tables (mean, best) of a static experiment whose rows are variants evaluated on every Medium and
/// Large map, ActionStates features (sections 5.3.2, 5.3.3).
struct StaticRow {
  std::string label, id;
  std::vector<std::string> train;
  int episodes;
  Values mean, best;
};

void add_static_rows(ExperimentSpec& e, const std::vector<StaticRow>& rows, WeightsMode weights, TableSpec mean,
                     TableSpec best) {
  for (const StaticRow& r : rows) {
    Variant v = variant(r.id, r.label, r.train, "ActionStates", weights, kStaticMaps);
    v.thesis_episodes = r.episodes;
    e.variants.push_back(std::move(v));
    mean.rows.push_back(row(r.label, r.id, kStaticMaps, r.mean));
    best.rows.push_back(row(r.label, r.id, kStaticMaps, r.best));
  }
  e.tables = {std::move(mean), std::move(best)};
}

// 5.3.1 ------------------------------------------------------------------------------------------------------
ExperimentSpec feature_extractors() {
  ExperimentSpec e;
  e.name = "feature-extractors";
  e.section = "5.3.1";
  e.title = "Feature extractors (tables 5.3, 5.4; figures 5.2-5.5)";
  e.description =
      "PosBoard, ActionStates and NoPosition, each trained on every Small, Medium and Large map on its own "
      "(single weight vector, the 'normal' parameters 0.1/0.6/0.05 of table 5.2) and evaluated on the map it "
      "was trained on, in Pf.";
  e.scoring = Scoring::Performance;
  const std::vector<std::string> maps = {"small_1", "small_2", "medium_1", "medium_2", "large_1", "large_2"};
  const std::vector<std::string> columns = {"Small 1", "Small 2", "Medium 1", "Medium 2", "Large 1", "Large 2"};
  const std::vector<std::string> fx = {"PosBoard", "ActionStates", "NoPosition"};
  const std::vector<Values> mean = {{111, 117, 172, 150, 458, 405}, {100, 117, 143, 161, 523, 444},
                                    {92, 117, 171, 155, 487, 366}};
  const std::vector<Values> best = {{111, 117, 176, 159, 510, 522}, {111, 117, 176, 175, 610, 482},
                                    {111, 117, 176, 175, 578, 400}};
  TableSpec t3 = table("5.3", "Mean Pf of the runs of each feature extractor, on the map it was trained on",
                       TableKind::Mean, "Feature extractor", columns);
  TableSpec t4 = table("5.4", "Best run of each feature extractor", TableKind::Best, "Feature extractor", columns);
  for (std::size_t f = 0; f < fx.size(); ++f) {
    TableRow r3{fx[f], {}, kNoValue};
    TableRow r4{fx[f], {}, kNoValue};
    for (std::size_t m = 0; m < maps.size(); ++m) {
      const std::string id = fx[f] + "." + maps[m];
      e.variants.push_back(variant(id, fx[f], {maps[m]}, fx[f], WeightsMode::Single, {maps[m]}));
      r3.cells.push_back({id, maps[m], mean[f][m]});
      r4.cells.push_back({id, maps[m], best[f][m]});
    }
    t3.rows.push_back(std::move(r3));
    t4.rows.push_back(std::move(r4));
  }
  e.tables = {std::move(t3), std::move(t4)};
  return e;
}

// 5.3.2 ------------------------------------------------------------------------------------------------------
ExperimentSpec multi_map() {
  ExperimentSpec e;
  e.name = "multi-map";
  e.section = "5.3.2";
  e.title = "Training on one map vs on several (tables 5.5, 5.6; figure 5.6)";
  e.description =
      "ActionStates with a single weight vector ('normal' parameters), trained on each Medium and Large map on "
      "its own (30,000 episodes) and on all six maps with a random map per episode (20,000 and 60,000 "
      "episodes); every policy is evaluated on all six maps, in Pf.";
  e.scoring = Scoring::Performance;
  const std::vector<StaticRow> rows = {
      {"Medium 1", "SMSF.medium_1", {"medium_1"}, 30000, {119.5, 165.0, 165.0, 124.5, 565.8, 517.5},
       {176, 175, 201, 169, 610, 554}},
      {"Medium 2", "SMSF.medium_2", {"medium_2"}, 30000, {176.0, 155.4, 201.0, 169.0, 610.0, 554.0},
       {176, 175, 201, 169, 610, 554}},
      {"Medium 3", "SMSF.medium_3", {"medium_3"}, 30000, {172.0, 119.0, 158.4, 98.0, 610.0, 523.0},
       {176, 119, 179, 107, 610, 554}},
      {"Medium 4", "SMSF.medium_4", {"medium_4"}, 30000, {176.0, 152.6, 197.7, 162.2, 610.0, 554.0},
       {176, 167, 201, 169, 610, 554}},
      {"Large 1", "SMSF.large_1", {"large_1"}, 30000, {9.0, 21.0, 17.0, 17.0, 516.1, 404.1},
       {9, 21, 17, 17, 610, 482.4}},
      {"Large 2", "SMSF.large_2", {"large_2"}, 30000, {9.0, 21.0, 17.0, 28.2, 574.0, 450},
       {63, 47, 17, 45, 610, 482}},
      {"Multiple 60k", "MMSF.60k", kStaticMaps, 60000, {135.5, 139.8, 170.4, 140.5, 365.4, 343.3},
       {176, 168, 196, 186, 610, 554}},
      {"Multiple 20k", "MMSF.20k", kStaticMaps, 20000, {112.0, 152.2, 192.2, 165.0, 610.0, 554.0},
       {145, 165, 201, 165, 610, 554}},
  };
  add_static_rows(e, rows, WeightsMode::Single,
                  table("5.5", "Mean Pf of policies trained on one map or on all six, evaluated on every map",
                        TableKind::Mean, "Trained on", kStaticColumns),
                  table("5.6", "Best run", TableKind::Best, "Trained on", kStaticColumns));
  return e;
}

// 5.3.3 ------------------------------------------------------------------------------------------------------
ExperimentSpec multi_weights() {
  ExperimentSpec e;
  e.name = "multi-weights";
  e.section = "5.3.3";
  e.title = "One weight vector per action (tables 5.7, 5.8; figures 5.7-5.10)";
  e.description =
      "ActionStates with one weight vector per action type (PickBox, Deliver) and the 'multi' parameters "
      "0.3/0.6/0.05 of table 5.2, trained on Medium 1, 2, 3 and on all six maps (30,000 episodes; the thesis "
      "does not say how many for the multiple-map run), evaluated on all six maps, in Pf.";
  e.scoring = Scoring::Performance;
  const std::vector<StaticRow> rows = {
      {"Medium 1", "SMMF.medium_1", {"medium_1"}, 30000, {147.0, 165.9, 151.8, 154.0, 504.5, 482.5},
       {166.0, 187.0, 201.0, 169.0, 610.0, 554.0}},
      {"Medium 2", "SMMF.medium_2", {"medium_2"}, 30000, {147.9, 163.9, 145.3, 141.2, 441.0, 415.6},
       {166.0, 187.0, 155.0, 161.0, 480.0, 451.0}},
      {"Medium 3", "SMMF.medium_3", {"medium_3"}, 30000, {151.5, 165.7, 144.7, 143.6, 486.4, 429.9},
       {166.0, 187.0, 155.0, 161.0, 514.0, 465.0}},
      {"Multiple", "MMMF", kStaticMaps, 30000, {147.5, 161.9, 153.5, 144.4, 414.2, 396.8},
       {167.0, 187.0, 196.0, 186.0, 530.0, 498.0}},
  };
  add_static_rows(e, rows, WeightsMode::PerAction,
                  table("5.7", "Mean Pf with one weight vector per action", TableKind::Mean, "Trained on",
                        kStaticColumns),
                  table("5.8", "Best run with one weight vector per action", TableKind::Best, "Trained on",
                        kStaticColumns));
  return e;
}

// 5.3.4 ------------------------------------------------------------------------------------------------------
ExperimentSpec variants_overview() {
  ExperimentSpec e;
  e.name = "variants";
  e.section = "5.3.4";
  e.title = "The four training variants side by side (table 5.9)";
  e.description =
      "SMSF (single map, single weight vector) trained on Medium 1 and on Medium 2, MMSF (all six maps, 20,000 "
      "episodes), SMMF (Medium 1, one weight vector per action) and MMMF (all six maps, per action); the same "
      "configurations as in multi-map and multi-weights, so with the same seeds they give the same runs. "
      "Evaluated on all six maps in Pf; Total is the sum over the maps.";
  e.scoring = Scoring::Performance;
  struct Row {
    std::string label, id;
    std::vector<std::string> train;
    WeightsMode weights;
    int episodes;
    Values mean;
    double total;
  };
  const std::vector<Row> rows = {
      {"SMSF M1", "SMSF.medium_1", {"medium_1"}, WeightsMode::Single, 30000,
       {119.5, 165.0, 165.0, 124.5, 565.8, 517.6}, 1657.4},
      {"SMSF M2", "SMSF.medium_2", {"medium_2"}, WeightsMode::Single, 30000,
       {176.0, 155.4, 201.0, 169.0, 610.0, 554.0}, 1865.4},
      {"MMSF", "MMSF.20k", kStaticMaps, WeightsMode::Single, 20000, {112.5, 152.2, 192.2, 165, 610.0, 554.0}, 1785.9},
      {"SMMF", "SMMF.medium_1", {"medium_1"}, WeightsMode::PerAction, 30000,
       {147, 165.9, 151.8, 154, 504, 504.5}, 1627.2},
      {"MMMF", "MMMF", kStaticMaps, WeightsMode::PerAction, 30000, {147.5, 161.9, 153.5, 144.4, 414.2, 396.9}, 1418.4},
  };
  TableSpec t9 = table("5.9", "Mean Pf of the four variants on every map and in total", TableKind::Mean, "Variation",
                       kStaticColumns);
  t9.total = true;
  for (const Row& r : rows) {
    Variant v = variant(r.id, r.label, r.train, "ActionStates", r.weights, kStaticMaps);
    v.thesis_episodes = r.episodes;
    e.variants.push_back(std::move(v));
    t9.rows.push_back(row(r.label, r.id, kStaticMaps, r.mean, r.total));
  }
  e.tables = {std::move(t9)};
  return e;
}

// 5.4.1 ------------------------------------------------------------------------------------------------------
ExperimentSpec delivery_on_time() {
  ExperimentSpec e;
  e.name = "delivery-on-time";
  e.section = "5.4.1";
  e.title = "Delivering before the time runs out (tables 5.10, 5.11; figures 5.11, 5.12)";
  e.description =
      "ActionStates+Time on Medium 1 and 2 with time limits of 70, 120 and 160 updates, scored in Gs (only "
      "delivered boxes count). SM variants train on Medium 1 with 70 updates (the thesis suspects its single "
      "training map had too low a limit), MM variants on all six time-limited maps. Bonus variants add 50 to the "
      "reward of every delivery of a full load (the thesis does not give its value). SF: 'normal' parameters, "
      "MF: one weight vector per action with 'multi'.";
  e.scoring = Scoring::GameScore;
  const std::vector<std::string> columns = {"M1 70s", "M1 120s", "M1 160s", "M2 70s", "M2 120s", "M2 160s"};
  struct Row {
    std::string label;
    bool multi_map;
    WeightsMode weights;
    double bonus;
    Values mean, best;
  };
  const std::vector<Row> rows = {
      {"SM-SF", false, WeightsMode::Single, 0, {112.4, 85.8, 71.4, 180, 97.8, 64.2}, {180, 210, 240, 180, 180, 180}},
      {"SM-MF", false, WeightsMode::PerAction, 0, {126, 190.2, 198, 142.8, 205.8, 214.2},
       {150, 270, 300, 180, 300, 300}},
      {"SM-SF-Bonus", false, WeightsMode::Single, 50, {129.6, 97.8, 111, 168, 118.8, 106.2},
       {210, 270, 300, 210, 180, 300}},
      {"SM-MF-Bonus", false, WeightsMode::PerAction, 50, {118.8, 183, 209.4, 143.4, 211.2, 207.6},
       {150, 300, 300, 180, 300, 300}},
      {"MM-SF", true, WeightsMode::Single, 0, {117.6, 169.8, 236.4, 178.8, 184.8, 203.4},
       {150, 300, 300, 180, 300, 300}},
      {"MM-MF", true, WeightsMode::PerAction, 0, {127.8, 155.4, 181.8, 127.2, 220.8, 241.8},
       {150, 270, 300, 210, 300, 300}},
  };
  TableSpec t10 = table("5.10", "Mean Gs on the time-limited maps", TableKind::Mean, "Setup", columns);
  TableSpec t11 = table("5.11", "Best run in Gs", TableKind::Best, "Setup", columns);
  for (const Row& r : rows) {
    Variant v = variant(r.label, r.label, r.multi_map ? kTimeMaps : std::vector<std::string>{"medium_1_t70"},
                        "ActionStates+Time", r.weights, kTimeMaps);
    v.full_stand_bonus = r.bonus;
    e.variants.push_back(std::move(v));
    t10.rows.push_back(row(r.label, r.label, kTimeMaps, r.mean));
    t11.rows.push_back(row(r.label, r.label, kTimeMaps, r.best));
  }
  e.tables = {std::move(t10), std::move(t11)};
  return e;
}

// 5.4.2 ------------------------------------------------------------------------------------------------------
ExperimentSpec avoid_opponent() {
  ExperimentSpec e;
  e.name = "avoid-opponent";
  e.section = "5.4.2";
  e.title = "Avoiding the opponent (tables 5.12, 5.13; figures 5.13-5.16)";
  e.description =
      "Three Medium maps with the opponent next to a box (picking a box within its threat distance is a crash "
      "that ends the episode, with a -100 reward), each with the robot at two start positions, scored in Gs. "
      "Each of the four variants is trained with no opponent information (NoDetect), the StaticThreat feature "
      "('-static') and the DynamicThreat feature (the thesis's unsuffixed rows). SM variants train on map 1 "
      "position 1, MM variants on all six. The thesis ran 8 of these 12 combinations; the other 4 have no "
      "thesis figure.";
  e.scoring = Scoring::GameScore;
  const std::vector<std::string> columns = {"map1_1", "map1_2", "map2_1", "map2_2", "map3_1", "map3_2"};
  struct Row {
    std::string label, base, threat;
    Values mean, best;
  };
  const std::vector<Row> rows = {
      {"SMSF-NoDetect", "SMSF", "NoDetect", {111, 48, 133.2, 78, 181.8, 1.2}, {210, 150, 240, 300, 300, 30}},
      {"SMSF", "SMSF", "DynamicThreat", {208.2, 242.4, 144.6, 127.8, 179.4, 210.6}, {270, 270, 270, 150, 210, 270}},
      {"SMSF-static", "SMSF", "StaticThreat", {214.2, 220.8, 214.8, 216.6, 231.6, 138},
       {300, 300, 300, 300, 300, 270}},
      {"SMMF-NoDetect", "SMMF", "NoDetect", {}, {}},
      {"SMMF", "SMMF", "DynamicThreat", {}, {}},
      {"SMMF-static", "SMMF", "StaticThreat", {198.6, 196.2, 195.6, 198, 198.6, 130.8}, {300, 300, 300, 300, 300, 270}},
      {"MMSF-NoDetect", "MMSF", "NoDetect", {}, {}},
      {"MMSF", "MMSF", "DynamicThreat", {197.4, 197.4, 186.6, 154.2, 238.8, 220.2}, {240, 300, 300, 300, 300, 300}},
      {"MMSF-static", "MMSF", "StaticThreat", {172.2, 188.4, 205.8, 223.2, 213.6, 135.6},
       {300, 300, 300, 300, 300, 270}},
      {"MMMF-NoDetect", "MMMF", "NoDetect", {}, {}},
      {"MMMF", "MMMF", "DynamicThreat", {204.6, 178.8, 205.2, 205.8, 208.2, 218.4}, {300, 300, 300, 300, 300, 300}},
      {"MMMF-static", "MMMF", "StaticThreat", {199.2, 186.6, 208.2, 206.4, 163.2, 115},
       {300, 300, 300, 300, 300, 300}},
  };
  TableSpec t12 = table("5.12", "Mean Gs against an opponent standing by a box", TableKind::Mean, "Variation", columns);
  TableSpec t13 = table("5.13", "Best run in Gs", TableKind::Best, "Variation", columns);
  for (const Row& r : rows) {
    const bool mm = r.base[0] == 'M';
    const WeightsMode w = r.base[2] == 'S' ? WeightsMode::Single : WeightsMode::PerAction;
    e.variants.push_back(variant(r.label, r.label, mm ? kOpponentMaps : std::vector<std::string>{"opponent_1_1"},
                                 "ActionStates+" + r.threat, w, kOpponentMaps));
    t12.rows.push_back(row(r.label, r.label, kOpponentMaps, r.mean));
    t13.rows.push_back(row(r.label, r.label, kOpponentMaps, r.best));
  }
  e.tables = {std::move(t12), std::move(t13)};
  return e;
}

// 5.4.3 ------------------------------------------------------------------------------------------------------
ExperimentSpec edge_cases() {
  ExperimentSpec e;
  e.name = "edge-cases";
  e.section = "5.4.3";
  e.title = "Eurobot edge cases A-E (tables 5.14-5.17; figures 5.21-5.23)";
  e.description =
      "The four variants with ActionStates+StaticThreat+Time, SM trained on a Medium map with both a 120-update "
      "limit and an opponent (opponent_1_1_t120), MM on the six opponent maps and the six time-limited maps. "
      "Each policy's first decision is recorded on cases A-D; the performance score gives 100 points per case "
      "where that decision is not the bad one, plus the Gs of the greedy episode on case E (our replica of "
      "the 2015 field holds 8 boxes, so its maximum is 240, not the thesis's 300).";
  e.scoring = Scoring::GameScore;
  e.default_runs = 100;
  const std::vector<std::string> mm_maps = concat(kOpponentMaps, kTimeMaps);
  const std::vector<std::string> eval = {"edge_a", "edge_b", "edge_c", "edge_d", "edge_e"};
  struct Row {
    std::string label;
    bool mm;
    WeightsMode w;
  };
  const std::vector<Row> rows = {{"SMSF", false, WeightsMode::Single},
                                 {"MMSF", true, WeightsMode::Single},
                                 {"SMMF", false, WeightsMode::PerAction},
                                 {"MMMF", true, WeightsMode::PerAction}};
  for (const Row& r : rows) {
    e.variants.push_back(variant(r.label, r.label, r.mm ? mm_maps : std::vector<std::string>{"opponent_1_1_t120"},
                                 "ActionStates+StaticThreat+Time", r.w, eval));
  }
  const std::vector<std::string> four = {"Box A", "Box B", "Box C", "Deliver"};
  const std::vector<std::string> three = {"Box A", "Box B", "Box C"};
  e.edge_cases = {{"Case A", "edge_a", four, {"Box A", "Box B", "Box C"}},
                  {"Case B", "edge_b", four, {"Box A", "Box B", "Box C"}},
                  {"Case C", "edge_c", three, {"Box B"}},
                  {"Case D", "edge_d", three, {"Box B"}}};
  e.static_case_map = "edge_e";
  e.thesis_edge_scores = {{"SMSF", 630}};  // "an average of 630 out of a maximum 700"
  e.thesis_edge_maximum = 700;
  struct ChoiceTable {
    std::string id, caption, map;
    std::vector<std::string> options;
    std::vector<Values> thesis;  // per row, percent
  };
  const std::vector<ChoiceTable> choice = {
      {"5.14", "Case A: first decision with 5 updates left, 3 boxes carried, next to a stand", "edge_a", four,
       {{0, 0, 0, 100}, {27, 0, 0, 73}, {69, 0, 0, 31}, {29, 0, 0, 71}}},
      {"5.15", "Case B: as A with box B next to box A", "edge_b", four,
       {{0, 0, 0, 100}, {0, 70, 0, 30}, {0, 70, 0, 30}, {0, 74, 0, 26}}},
      {"5.16", "Case C: box B is being taken by the opponent", "edge_c", three,
       {{13, 8, 79}, {53, 2, 45}, {33, 15, 52}, {48, 7, 45}}},
      {"5.17", "Case D: as C with box A next to box B", "edge_d", three,
       {{85, 7, 8}, {97, 3, 0}, {12, 18, 70}, {91, 7, 2}}},
  };
  for (const ChoiceTable& c : choice) {
    TableSpec t = table(c.id, c.caption, TableKind::Choice, "Variation", c.options);
    t.choice_map = c.map;
    for (std::size_t r = 0; r < rows.size(); ++r) t.rows.push_back(row(rows[r].label, rows[r].label, c.options, c.thesis[r]));
    e.tables.push_back(std::move(t));
  }
  return e;
}

// Beyond the thesis ---------------------------------------------------------------------------------------------

/// A variant trained with a recipe (learn/Recipes.h): what `eurosim train --params NAME` trains.
Variant recipe_variant(const std::string& recipe, std::string id, std::string label, std::vector<std::string> train,
                       std::vector<std::string> eval) {
  const learn::Recipe& r = *learn::find_recipe(recipe);
  Variant v = variant(std::move(id), std::move(label), std::move(train), r.features, r.weights, std::move(eval));
  v.params = r.name;
  v.approximator = r.approximator;
  v.hidden = r.hidden;
  v.select_every = r.select_every;
  return v;
}

/// EuroSim's learners, step by step from the thesis's linear SARSA(0), as used by `stability` and
/// `generalisation`.
enum class Learner { Thesis, Tuned, Selected, StableLinear, StableNeural };

Variant learner_variant(Learner l, const std::string& suffix, std::vector<std::string> train,
                        std::vector<std::string> eval, int rollout_episodes) {
  struct Info {
    const char* id;
    const char* label;
    const char* recipe;
  };
  static const Info kInfo[] = {
      {"thesis", "Thesis SARSA(0)", "normal"},      {"tuned", "Per-action, tuned", "tuned"},
      {"selected", "+ snapshot selection", "tuned"}, {"linear", "Stable linear", "stable"},
      {"neural", "Stable neural", "stable-neural"},
  };
  const Info& i = kInfo[static_cast<int>(l)];
  Variant v = recipe_variant(i.recipe, std::string(i.id) + suffix, i.label, std::move(train), std::move(eval));
  if (l == Learner::Selected) v.select_every = 250;
  // The Rollout feature plays a greedy completion per candidate action: costly on Large maps, where the
  // stable learners get `rollout_episodes` instead of the default 30,000.
  if (v.features.find("Rollout") != std::string::npos) v.thesis_episodes = rollout_episodes;
  return v;
}

ExperimentSpec stability() {
  ExperimentSpec e;
  e.name = "stability";
  e.section = "beyond 6.3.1";
  e.title = "Stability: the same configuration over 20 seeds, thesis SARSA(0) to EuroSim's stable learners";
  e.description =
      "Each learner is trained on each Medium and Large thesis map on its own and evaluated on that map, in Pf, "
      "20 seeds each. From the thesis's linear SARSA(0) (single weights, 0.1/0.6/0.05) one change at a time: "
      "per-action weights with the tuned parameters (0.02/0.99/0.1); + snapshot selection (every 250 episodes "
      "the greedy policy is played on the training map and the best snapshot is kept); + the Rollout feature "
      "with the 'stable' parameters (undiscounted, step 0.3 normalised by the feature vector's norm) = stable "
      "linear; the same with a 32x32 tanh network ('stable-neural': step 0.03, TD error clipped to ±100 Pf) = "
      "stable neural. Run r of every learner on a map has the same seed. On the Large maps the two stable "
      "learners train 3,000 episodes (the Rollout feature "
      "costs a greedy completion per candidate action there), the others 30,000.";
  e.scoring = Scoring::Performance;
  e.shared_seeds = true;
  const std::vector<std::string> maps = {"medium_1", "medium_2", "large_1", "large_2"};
  const std::vector<std::string> columns = {"Medium 1", "Medium 2", "Large 1", "Large 2"};
  TableSpec mean = table("S.1", "Mean Pf of the 20 seeds of each learner, on the map it was trained on",
                         TableKind::Mean, "Learner", columns);
  TableSpec best = table("S.2", "Best seed of each learner", TableKind::Best, "Learner", columns);
  for (const Learner l : {Learner::Thesis, Learner::Tuned, Learner::Selected, Learner::StableLinear,
                          Learner::StableNeural}) {
    TableRow rm, rb;
    for (const std::string& m : maps) {
      Variant v = learner_variant(l, "." + m, {m}, {m}, m.rfind("large", 0) == 0 ? 3000 : 30000);
      rm.label = rb.label = v.label;
      rm.cells.push_back({v.id, m, kNoValue});
      rb.cells.push_back({v.id, m, kNoValue});
      e.variants.push_back(std::move(v));
    }
    mean.rows.push_back(std::move(rm));
    best.rows.push_back(std::move(rb));
  }
  e.tables = {std::move(mean), std::move(best)};
  return e;
}

std::vector<std::string> generated(const std::string& preset, int first, int count) {
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) out.push_back("gen-" + preset + "-" + std::to_string(first + i));
  return out;
}

ExperimentSpec generalisation() {
  ExperimentSpec e;
  e.name = "generalisation";
  e.section = "beyond 6.3.1";
  e.title = "Generalisation: trained on 100 generated Medium maps, evaluated on unseen ones and the thesis maps";
  e.description =
      "Every learner trains 30,000 episodes on 100 generated Medium maps (gen-medium-1001 to 1100, a random one "
      "per episode); snapshot selection plays the greedy policy on 10 other generated maps (gen-medium-2001 to "
      "2010). Each policy is evaluated once on 20 held-out generated maps (gen-medium-3001 to 3020, seeds never "
      "trained or selected on) and on the thesis's Medium and Large maps, in Pf. Learners as in the stability "
      "experiment; run r of every learner has the same seed.";
  e.scoring = Scoring::Performance;
  e.shared_seeds = true;
  const std::vector<std::string> train = generated("medium", 1001, 100);
  const std::vector<std::string> select = generated("medium", 2001, 10);
  const std::vector<std::string> held_out = generated("medium", 3001, 20);
  const std::vector<std::string> thesis = {"medium_1", "medium_2", "medium_3", "medium_4", "large_1", "large_2"};
  e.map_groups = {{"held-out", held_out}};
  const std::vector<std::string> cells = concat({"held-out"}, thesis);
  const std::vector<std::string> columns = {"Held-out (20 maps)", "Medium 1", "Medium 2", "Medium 3", "Medium 4",
                                            "Large 1", "Large 2"};
  TableSpec mean = table("G.1", "Mean Pf of the 20 seeds of each learner on maps it never trained on",
                         TableKind::Mean, "Learner", columns);
  TableSpec best = table("G.2", "Best seed of each learner", TableKind::Best, "Learner", columns);
  for (const Learner l : {Learner::Thesis, Learner::Selected, Learner::StableLinear, Learner::StableNeural}) {
    Variant v = learner_variant(l, ".generated", train, concat(held_out, thesis), 30000);
    if (v.select_every > 0) v.select_maps = select;
    mean.rows.push_back(row(v.label, v.id, cells, {}));
    best.rows.push_back(row(v.label, v.id, cells, {}));
    e.variants.push_back(std::move(v));
  }
  e.tables = {std::move(mean), std::move(best)};
  return e;
}

ExperimentSpec ablation() {
  ExperimentSpec e;
  e.name = "ablation";
  e.section = "beyond 6.3.1";
  e.title = "Ablation: what learning adds over the Rollout heuristic";
  e.description =
      "Every learner trains 30,000 episodes on 100 generated Medium maps (gen-medium-1001 to 1100, a random one "
      "per episode), keeping the best greedy snapshot on 30 other generated maps (gen-medium-2001 to 2030), and "
      "is evaluated on 20 held-out generated Medium maps (gen-medium-3001 to 3020), on 20 fresh ones "
      "(gen-medium-4001 to 4020, which no learner or feature was chosen on) and on both thesis Large maps, in "
      "Pf. *Rollout heuristic* is not trained: weight 1 on GreedyRollout, 0 on every other feature, i.e. greedy "
      "over the Rollout feature alone (the rollout policy of the nearest-first baseline; its 20 runs are the "
      "same policy). *Stable linear* and *Stable neural* are the recipes stable and stable-neural, each also "
      "without the Rollout feature (ActionStates only); *Geometry* is the recipe geometry, learnt without the "
      "Rollout feature on position-free features (NoPosition+Stand+Gap+Density). Run r of every learner has the "
      "same seed.";
  e.scoring = Scoring::Performance;
  e.shared_seeds = true;
  const std::vector<std::string> train = generated("medium", 1001, 100);
  const std::vector<std::string> select = generated("medium", 2001, 30);
  const std::vector<std::string> held_out = generated("medium", 3001, 20);
  const std::vector<std::string> fresh = generated("medium", 4001, 20);
  e.map_groups = {{"held-out", held_out}, {"fresh", fresh}};
  const std::vector<std::string> eval = concat(concat(held_out, fresh), {"large_1", "large_2"});
  const std::vector<std::string> cells = {"held-out", "fresh", "large_1", "large_2"};
  const std::vector<std::string> columns = {"Held-out (20 maps)", "Fresh (20 maps)", "Large 1", "Large 2"};
  TableSpec mean = table("A.1", "Mean Pf of the 20 seeds of each learner on maps it never trained on", TableKind::Mean,
                         "Learner", columns);
  TableSpec best = table("A.2", "Best seed of each learner", TableKind::Best, "Learner", columns);
  const auto add = [&](Variant v) {
    if (v.select_every > 0) v.select_maps = select;
    mean.rows.push_back(row(v.label, v.id, cells, {}));
    best.rows.push_back(row(v.label, v.id, cells, {}));
    e.variants.push_back(std::move(v));
  };
  Variant rollout = recipe_variant("stable", "rollout-only", "Rollout heuristic (untrained)", train, eval);
  rollout.features = "NoPosition+Rollout";
  rollout.weights = WeightsMode::Single;
  rollout.select_every = 0;
  rollout.thesis_episodes = 0;
  rollout.initial_weights = {0, 0, 0, 0, 0, 0, 0, 0, 1};  // bias, the 7 NoPosition features, GreedyRollout
  add(rollout);
  add(recipe_variant("stable", "linear", "Stable linear", train, eval));
  Variant linear = recipe_variant("stable", "linear-no-rollout", "Stable linear, no Rollout", train, eval);
  linear.features = "ActionStates";
  add(linear);
  add(recipe_variant("stable-neural", "neural", "Stable neural", train, eval));
  Variant neural = recipe_variant("stable-neural", "neural-no-rollout", "Stable neural, no Rollout", train, eval);
  neural.features = "ActionStates";
  add(neural);
  add(recipe_variant("geometry", "geometry", "Geometry (no Rollout)", train, eval));
  e.tables = {std::move(mean), std::move(best)};
  return e;
}

}  // namespace

const char* to_string(Scoring s) { return s == Scoring::Performance ? "Pf" : "Gs"; }

const Variant* ExperimentSpec::find_variant(const std::string& id) const {
  for (const Variant& v : variants) {
    if (v.id == id) return &v;
  }
  return nullptr;
}

const std::vector<ExperimentSpec>& experiments() {
  static const std::vector<ExperimentSpec> all = {feature_extractors(), multi_map(),      multi_weights(),
                                                  variants_overview(),  delivery_on_time(), avoid_opponent(),
                                                  edge_cases(),         stability(),        generalisation(),
                                                  ablation()};
  return all;
}

const ExperimentSpec* find_experiment(const std::string& name) {
  for (const ExperimentSpec& e : experiments()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

bool is_generated_map(const std::string& name) { return name.rfind("gen-", 0) == 0; }

const MapGroup* ExperimentSpec::find_group(const std::string& group) const {
  for (const MapGroup& g : map_groups) {
    if (g.name == group) return &g;
  }
  return nullptr;
}

std::vector<std::string> maps_of(const ExperimentSpec& e) {
  std::set<std::string> names;
  for (const Variant& v : e.variants) {
    names.insert(v.train_maps.begin(), v.train_maps.end());
    names.insert(v.eval_maps.begin(), v.eval_maps.end());
    names.insert(v.select_maps.begin(), v.select_maps.end());
  }
  return {names.begin(), names.end()};
}

std::string choice_label(const std::vector<grid::GridAction>& actions) {
  if (actions.empty()) return "none";
  const grid::GridAction a = actions.front();
  if (a.kind == grid::GridAction::Kind::Deliver) return "Deliver";
  return std::string("Box ") + static_cast<char>('A' + std::min(a.target, 25));
}

}  // namespace eurosim::experiment
