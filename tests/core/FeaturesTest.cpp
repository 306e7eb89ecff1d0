// Feature extractors: names, ranges over many random states, and hand-computed values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/common/Random.h"
#include "core/grid/MapGenerator.h"
#include "core/learn/Features.h"

using namespace eurosim;
using namespace eurosim::learn;
using grid::GridAction;

TEST(Features, NamedSetsHaveTheThesisFeatures) {
  std::string error;
  const auto pos_board = parse_feature_set("PosBoard", error);
  ASSERT_TRUE(pos_board);
  EXPECT_EQ(pos_board->size(), 8);
  const auto action_states = parse_feature_set("ActionStates", error);
  EXPECT_EQ(action_states->size(), 11);
  const auto no_position = parse_feature_set("NoPosition", error);
  EXPECT_EQ(no_position->size(), 7);
  EXPECT_EQ(no_position->features.front(), Feature::BoxesCarrying);
  const auto threat = parse_feature_set("ActionStates+StaticThreat+Time", error);
  ASSERT_TRUE(threat);
  EXPECT_EQ(threat->size(), 14);
  EXPECT_EQ(threat->features[11], Feature::StaticThreat);  // add-ons follow in the order given
  EXPECT_EQ(threat->features.back(), Feature::TimeFromBeginning);
  EXPECT_EQ(parse_feature_set("ActionStates+NoDetect", error)->size(), 11);
}

TEST(Features, UnknownNamesAreRejectedWithTheAcceptedOnes) {
  std::string error;
  EXPECT_FALSE(parse_feature_set("Everything", error));
  EXPECT_NE(error.find("PosBoard, ActionStates or NoPosition"), std::string::npos) << error;
  EXPECT_FALSE(parse_feature_set("ActionStates+Radar", error));
  EXPECT_NE(error.find("\"Radar\""), std::string::npos) << error;
}

TEST(Features, EveryFeatureStaysInZeroOneOverThousandsOfRandomStates) {
  std::string error;
  const FeatureSet all =
      *parse_feature_set("ActionStates+Time+StaticThreat+DynamicThreat+Opponent+Stand+Rollout+Gap+Density", error);
  ASSERT_EQ(all.size(), static_cast<int>(Feature::BoxesNearTarget) + 1);  // every grid feature (field ones: FieldPlanner)
  Rng rng(3);
  long checked = 0;
  for (int m = 0; m < 80; ++m) {
    grid::GenerateOptions o{*grid::find_preset(m % 2 ? "medium" : "small"), rng.next(), std::nullopt, m % 3 == 0, m % 4};
    if (m % 5 == 0) o.time_limit_updates = 30 + static_cast<int>(rng.below(100));
    const Map map = grid::generate_grid_map(o);
    const grid::GridEnv env(map.grid);
    const FeatureExtractor fx(env, all);
    grid::GridState s = env.initial_state();
    std::vector<GridAction> legal;
    double f[kMaxFeatures];
    while (!env.is_terminal(s)) {
      env.legal_actions(s, legal);
      for (GridAction a : legal) {
        fx.extract(s, a, f);
        for (int i = 0; i < all.size(); ++i) {
          ASSERT_GE(f[i], 0.0) << to_string(all.features[static_cast<std::size_t>(i)]);
          ASSERT_LE(f[i], 1.0) << to_string(all.features[static_cast<std::size_t>(i)]);
          ++checked;
        }
      }
      env.step(s, legal[rng.below(legal.size())]);
    }
  }
  EXPECT_GT(checked, 50000);
}

// extract_all fills the rows column by column; every row must be what extract gives for its action, bit for
// bit, and a feature's value must not depend on where (or how often) it stands in the set.
TEST(Features, ExtractAllGivesEveryActionsRowBitForBitInAnyFeatureOrder) {
  std::string error;
  const FeatureSet all =
      *parse_feature_set("ActionStates+Time+StaticThreat+DynamicThreat+Opponent+Stand+Rollout+Gap+Density", error);
  const FeatureSet shuffled{"shuffled",
                            {Feature::DistanceToBox3, Feature::PosEast, Feature::DistanceToBox1, Feature::GreedyRollout,
                             Feature::TimeLeft, Feature::DistanceToBox1, Feature::BoxesCarrying}};
  Rng rng(5);
  long rows = 0;
  for (int m = 0; m < 12; ++m) {
    grid::GenerateOptions o{*grid::find_preset(m % 2 ? "medium" : "small"), rng.next(), std::nullopt, m % 3 == 0, m % 4};
    if (m % 4 == 1) o.time_limit_updates = 30 + static_cast<int>(rng.below(100));
    const Map map = grid::generate_grid_map(o);
    const grid::GridEnv env(map.grid);
    const FeatureExtractor fx(env, all), fx_shuffled(env, shuffled);
    grid::GridState s = env.initial_state();
    std::vector<GridAction> legal;
    std::vector<double> table, table_shuffled;
    double f[kMaxFeatures];
    while (!env.is_terminal(s)) {
      env.legal_actions(s, legal);
      table.resize(legal.size() * static_cast<std::size_t>(all.size()));
      table_shuffled.resize(legal.size() * static_cast<std::size_t>(shuffled.size()));
      fx.extract_all(s, legal, table.data());
      fx_shuffled.extract_all(s, legal, table_shuffled.data());
      for (std::size_t k = 0; k < legal.size(); ++k) {
        const double* row = table.data() + k * static_cast<std::size_t>(all.size());
        fx.extract(s, legal[k], f);
        ASSERT_EQ(std::memcmp(row, f, sizeof(double) * static_cast<std::size_t>(all.size())), 0) << "row " << k;
        // DistanceToBox1..3 (columns 8..10) against the distances to the other available boxes, sorted here.
        const bool pick = legal[k].kind == GridAction::Kind::PickBox;
        const Cell target = pick ? map.grid.boxes[static_cast<std::size_t>(legal[k].target)]
                                 : map.grid.stands[static_cast<std::size_t>(legal[k].target)];
        std::vector<int> d;
        for (std::size_t b = 0; b < map.grid.boxes.size(); ++b) {
          if (s.box_available[b] && !(pick && static_cast<int>(b) == legal[k].target)) {
            d.push_back(env.box_distance(static_cast<int>(b), target));
          }
        }
        std::sort(d.begin(), d.end());
        const double scale = 1.0 / (map.grid.width_cells + map.grid.height_cells);
        for (std::size_t r = 0; r < 3; ++r) {
          ASSERT_EQ(row[8 + r], r < d.size() ? std::min(1.0, d[r] * scale) : 1.0) << "DistanceToBox" << r + 1;
        }
        for (int i = 0; i < shuffled.size(); ++i) {
          const Feature feature = shuffled.features[static_cast<std::size_t>(i)];
          const double v = row[std::find(all.features.begin(), all.features.end(), feature) - all.features.begin()];
          ASSERT_EQ(table_shuffled[k * static_cast<std::size_t>(shuffled.size()) + static_cast<std::size_t>(i)], v)
              << to_string(feature) << " at " << i;
        }
        ++rows;
      }
      env.step(s, legal[rng.below(legal.size())]);
    }
  }
  EXPECT_GT(rows, 500);
}

TEST(Features, HandComputedValuesOnAFixedState) {
  // 10 x 6 grid, D = 16. Start (0,0); boxes (4,2), (6,2), (4,5), (9,0); stand (0,5); opponent (7,2), threat 1.
  GridSpec g;
  g.width_cells = 10;
  g.height_cells = 6;
  g.start = {0, 0};
  g.boxes = {{4, 2}, {6, 2}, {4, 5}, {9, 0}};
  g.stands = {{0, 5}};
  g.opponent = GridOpponent{{7, 2}, 1};
  g.time_limit_updates = 100;
  const grid::GridEnv env(g);
  std::string error;
  const FeatureSet all = *parse_feature_set("ActionStates+Time+StaticThreat+DynamicThreat+Opponent+Gap+Density", error);
  const FeatureExtractor fx(env, all);
  grid::GridState s = env.initial_state();
  env.step(s, {GridAction::Kind::PickBox, 3});  // to (9,0): 9 moves + 1 = 10 updates, carrying 1
  double f[kMaxFeatures];
  fx.extract(s, {GridAction::Kind::PickBox, 0}, f);  // the box at (4,2), from (9,0): 7 moves
  const auto at = [&](Feature x) {
    for (int i = 0; i < all.size(); ++i) {
      if (all.features[static_cast<std::size_t>(i)] == x) return f[i];
    }
    return -1.0;
  };
  EXPECT_DOUBLE_EQ(at(Feature::PosNorth), 2.0 / 5);
  EXPECT_DOUBLE_EQ(at(Feature::PosWest), 4.0 / 9);
  EXPECT_DOUBLE_EQ(at(Feature::PosEast), 5.0 / 9);
  EXPECT_DOUBLE_EQ(at(Feature::PosSouth), 3.0 / 5);
  EXPECT_DOUBLE_EQ(at(Feature::BoxesCarrying), 2.0 / 5);   // afterstate: carrying 2
  EXPECT_DOUBLE_EQ(at(Feature::AvailableBoxes), 2.0 / 4);  // afterstate: 2 boxes left
  EXPECT_DOUBLE_EQ(at(Feature::TowersBuilt), 0.0);
  EXPECT_DOUBLE_EQ(at(Feature::TimeActionComplete), 8.0 / 16);
  EXPECT_DOUBLE_EQ(at(Feature::DistanceToBox1), 2.0 / 16);  // (6,2)
  EXPECT_DOUBLE_EQ(at(Feature::DistanceToBox2), 3.0 / 16);  // (4,5)
  EXPECT_DOUBLE_EQ(at(Feature::DistanceToBox3), 1.0);       // no third other box left
  EXPECT_DOUBLE_EQ(at(Feature::TimeLeft), 0.82);  // 10 updates so far + 8 for the action, limit 100
  EXPECT_DOUBLE_EQ(at(Feature::TimeFromBeginning), 0.18);
  EXPECT_DOUBLE_EQ(at(Feature::DistanceToOpponent), 4.0 / 16);  // robot (9,0) to (7,2)
  EXPECT_DOUBLE_EQ(at(Feature::OpponentToTarget), 3.0 / 16);
  EXPECT_DOUBLE_EQ(at(Feature::StaticThreat), 0.0);
  EXPECT_DOUBLE_EQ(at(Feature::DynamicThreat), 3.0 / 5);
  EXPECT_DOUBLE_EQ(at(Feature::NearestGap), 0.0);          // the quickest safe pick (8 updates)
  EXPECT_DOUBLE_EQ(at(Feature::BoxesNearTarget), 1.0 / 5);  // (6,2) within 2 cells, (4,5) is 3 away
  fx.extract(s, {GridAction::Kind::PickBox, 2}, f);          // (4,5): 10 moves + 1
  EXPECT_DOUBLE_EQ(at(Feature::NearestGap), 3.0 / 16);
  EXPECT_DOUBLE_EQ(at(Feature::BoxesNearTarget), 0.0);
  fx.extract(s, {GridAction::Kind::Deliver, 0}, f);  // to the stand (0,5): 14 moves
  EXPECT_DOUBLE_EQ(at(Feature::BoxesCarrying), 0.0);
  EXPECT_DOUBLE_EQ(at(Feature::AvailableBoxes), 3.0 / 4);
  EXPECT_DOUBLE_EQ(at(Feature::TowersBuilt), 1.0);
  EXPECT_DOUBLE_EQ(at(Feature::DistanceToBox1), 4.0 / 16);  // stand (0,5) to box (4,5)
  EXPECT_DOUBLE_EQ(at(Feature::NearestGap), 0.0);            // the only open stand
  fx.extract(s, {GridAction::Kind::PickBox, 1}, f);  // (6,2) is next to the opponent
  EXPECT_DOUBLE_EQ(at(Feature::NearestGap), 0.0);    // quicker (6) than the quickest safe pick: clipped
  EXPECT_DOUBLE_EQ(at(Feature::StaticThreat), 1.0);
  EXPECT_DOUBLE_EQ(at(Feature::DynamicThreat), 1.0 / 5);
}

TEST(Features, EveryFeatureIsDocumented) {
  const auto info = describe_features();
  ASSERT_EQ(static_cast<int>(info.size()), kFeatureCount);
  for (int i = 0; i < kFeatureCount; ++i) {
    EXPECT_EQ(static_cast<int>(info[static_cast<std::size_t>(i)].feature), i);
    EXPECT_GT(std::string(info[static_cast<std::size_t>(i)].formula).size(), 5u);
  }
}
