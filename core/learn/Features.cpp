#include "core/learn/Features.h"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <sstream>

#include "core/grid/GreedyCompletion.h"
#include "core/grid/GridSolver.h"
#include "core/world/Scoring.h"

namespace eurosim::learn {
namespace {

constexpr double kDynamicThreatRangeCells = 5.0;

const std::vector<FeatureInfo>& table() {
  static const std::vector<FeatureInfo> kTable = {
      {Feature::PosNorth, "PosNorth", "y / (H - 1) of the action's target cell"},
      {Feature::PosWest, "PosWest", "x / (W - 1) of the target"},
      {Feature::PosEast, "PosEast", "(W - 1 - x) / (W - 1) of the target"},
      {Feature::PosSouth, "PosSouth", "(H - 1 - y) / (H - 1) of the target"},
      {Feature::BoxesCarrying, "BoxesCarrying", "boxes carried after the action / capacity"},
      {Feature::AvailableBoxes, "AvailableBoxes", "boxes on the board after the action / boxes of the map"},
      {Feature::TowersBuilt, "TowersBuilt", "stands delivered to after the action / stands of the map"},
      {Feature::TimeActionComplete, "TimeActionComplete", "min(1, (path length + 1) / (W + H))"},
      {Feature::DistanceToBox1, "DistanceToBox1", "min(1, distance target -> nearest other available box / (W + H))"},
      {Feature::DistanceToBox2, "DistanceToBox2", "same for the second nearest box"},
      {Feature::DistanceToBox3, "DistanceToBox3", "same for the third nearest box"},
      {Feature::TimeLeft, "TimeLeft", "(limit - updates after the action) / limit, 1 without a limit"},
      {Feature::TimeFromBeginning, "TimeFromBeginning", "updates after the action / limit, 0 without a limit"},
      {Feature::DistanceToOpponent, "DistanceToOpponent", "min(1, Manhattan distance robot -> opponent / (W + H))"},
      {Feature::OpponentToTarget, "OpponentToTarget", "min(1, Manhattan distance opponent -> target / (W + H))"},
      {Feature::StaticThreat, "StaticThreat", "1 when the target box is within the threat distance of the opponent"},
      {Feature::DynamicThreat, "DynamicThreat", "min(distance target -> opponent, 5) / 5"},
      {Feature::DistanceToStand, "DistanceToStand",
       "min(1, distance target -> nearest open stand (another one when delivering) / (W + H)), 1 when none"},
      {Feature::GreedyRollout, "GreedyRollout",
       "clamp((Pf after the action and a nearest-first greedy completion - Pf now) / the map's Pf bound, 0, 1)"},
      {Feature::NearestGap, "NearestGap",
       "min(1, (duration - shortest duration of a legal action of the same kind) / (W + H)); safe boxes for picks"},
      {Feature::BoxesNearTarget, "BoxesNearTarget",
       "min(1, other available boxes within max(2, (W + H) / 10) cells of the target / capacity)"},
      {Feature::FieldPoints, "FieldPoints", "min(1, Eurobot points the action scores / 30)"},
      {Feature::FieldDuration, "FieldDuration", "min(1, the action's duration / 20 s)"},
      {Feature::FieldPointRate, "FieldPointRate", "min(1, points / duration / 5 per s)"},
      {Feature::FieldTimeLeft, "FieldTimeLeft", "match time left after the action / 90 s (a shorter match starts lower)"},
      {Feature::FieldHeldStands, "FieldHeldStands", "stands held after the action / stand capacity"},
      {Feature::FieldHeldBulb, "FieldHeldBulb", "1 when the bulb is held after the action, else 0"},
      {Feature::FieldHeldPopcorn, "FieldHeldPopcorn", "popcorn in the held cup after the action / cup capacity"},
      {Feature::FieldHeldValue, "FieldHeldValue", "min(1, points of the held load when set down / 30)"},
      {Feature::FieldOnOffer, "FieldOnOffer", "points still on offer after the action / on offer at the start"},
      {Feature::FieldNearestStand, "FieldNearestStand",
       "min(1, finish point -> nearest stand on the table / (W + H)), 1 when none"},
      {Feature::FieldNearestBuild, "FieldNearestBuild", "min(1, finish point -> nearest building slot / (W + H))"},
      {Feature::FieldNearestOutlet, "FieldNearestOutlet",
       "min(1, finish point -> nearest open cinema or basket / (W + H)), 1 when none"},
      {Feature::FieldTargetX, "FieldTargetX", "target x in the team's frame (0 at its own side border) / W"},
      {Feature::FieldTargetY, "FieldTargetY", "target y / H"},
      {Feature::FieldCupPotential, "FieldCupPotential",
       "with a cup held after the action: min(cup capacity, its popcorn + the team's machines' popcorn) / 30, else 0"},
      {Feature::FieldStackPotential, "FieldStackPotential",
       "min(1, (2 + 3 when the bulb is held or still on its platform) x stands held after the action / 30)"},
      {Feature::FieldOpponentToTarget, "FieldOpponentToTarget",
       "min(1, opponent -> target / (W + H)), 1 without an opponent"},
      {Feature::FieldOpponentNear, "FieldOpponentNear", "min(opponent -> target, 500 mm) / 500 mm, 1 without one"},
  };
  return kTable;
}

std::vector<Feature> base_features(const std::string& base) {
  const std::vector<Feature> pos = {Feature::PosNorth, Feature::PosWest, Feature::PosEast, Feature::PosSouth};
  const std::vector<Feature> board = {Feature::BoxesCarrying, Feature::AvailableBoxes, Feature::TowersBuilt,
                                      Feature::TimeActionComplete};
  const std::vector<Feature> action = {Feature::DistanceToBox1, Feature::DistanceToBox2, Feature::DistanceToBox3};
  std::vector<Feature> out;
  if (base == "PosBoard" || base == "ActionStates") out.insert(out.end(), pos.begin(), pos.end());
  out.insert(out.end(), board.begin(), board.end());
  if (base != "PosBoard") out.insert(out.end(), action.begin(), action.end());
  return out;
}

int manhattan(Cell a, Cell b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y); }

/// num / den clamped to [0, 1]; 0 when den <= 0.
double ratio(double num, double den) { return den > 0 ? std::clamp(num / den, 0.0, 1.0) : 0.0; }

}  // namespace

const char* to_string(Feature f) { return table()[static_cast<std::size_t>(f)].name; }

std::vector<FeatureInfo> describe_features() { return table(); }

bool is_field_feature(Feature f) { return f >= Feature::FieldPoints; }

bool is_field_set(const FeatureSet& set) {
  return !set.features.empty() && is_field_feature(set.features.front());
}

namespace {

std::optional<FeatureSet> parse_field_set(const std::string& spec, const std::vector<std::string>& parts,
                                          std::string& error) {
  FeatureSet set{spec, {}};
  for (int f = static_cast<int>(Feature::FieldPoints); f <= static_cast<int>(Feature::FieldStackPotential); ++f) {
    if (f == static_cast<int>(Feature::FieldOpponentToTarget) || f == static_cast<int>(Feature::FieldOpponentNear)) continue;
    set.features.push_back(static_cast<Feature>(f));
  }
  for (std::size_t i = 1; i < parts.size(); ++i) {
    if (parts[i] != "Opponent") {
      error = "unknown field feature add-on \"" + parts[i] + "\" (expected Opponent)";
      return std::nullopt;
    }
    if (std::find(set.features.begin(), set.features.end(), Feature::FieldOpponentNear) == set.features.end()) {
      set.features.push_back(Feature::FieldOpponentToTarget);
      set.features.push_back(Feature::FieldOpponentNear);
    }
  }
  return set;
}

}  // namespace

std::optional<FeatureSet> parse_feature_set(const std::string& spec, std::string& error) {
  std::vector<std::string> parts;
  std::stringstream in(spec);
  for (std::string part; std::getline(in, part, '+');) parts.push_back(part);
  if (!parts.empty() && parts[0] == "Field") return parse_field_set(spec, parts, error);
  if (parts.empty() || (parts[0] != "PosBoard" && parts[0] != "ActionStates" && parts[0] != "NoPosition")) {
    error = "expected a base extractor PosBoard, ActionStates or NoPosition (grid maps) or Field first, got \"" +
            (parts.empty() ? std::string() : parts[0]) + "\"";
    return std::nullopt;
  }
  FeatureSet set{spec, base_features(parts[0])};
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (p == "Time") {
      set.features.push_back(Feature::TimeLeft);
      set.features.push_back(Feature::TimeFromBeginning);
    } else if (p == "StaticThreat") {
      set.features.push_back(Feature::StaticThreat);
    } else if (p == "DynamicThreat") {
      set.features.push_back(Feature::DynamicThreat);
    } else if (p == "Rollout") {
      set.features.push_back(Feature::GreedyRollout);
    } else if (p == "Stand") {
      set.features.push_back(Feature::DistanceToStand);
    } else if (p == "Gap") {
      set.features.push_back(Feature::NearestGap);
    } else if (p == "Density") {
      set.features.push_back(Feature::BoxesNearTarget);
    } else if (p == "Opponent") {
      set.features.push_back(Feature::DistanceToOpponent);
      set.features.push_back(Feature::OpponentToTarget);
    } else if (p != "NoDetect") {
      error = "unknown feature add-on \"" + p +
              "\" (expected Time, NoDetect, StaticThreat, DynamicThreat, Opponent, Stand, Rollout, Gap or Density)";
      return std::nullopt;
    }
  }
  std::vector<Feature> unique;
  for (Feature f : set.features) {
    if (std::find(unique.begin(), unique.end(), f) == unique.end()) unique.push_back(f);
  }
  set.features = unique;
  return set;
}

FeatureExtractor::FeatureExtractor(const grid::GridEnv& env, FeatureSet set) : env_(env), set_(std::move(set)) {
  const GridSpec& g = env.spec();
  scale_ = 1.0 / std::max(1, g.width_cells + g.height_cells);
  pf_bound_ = std::max(1.0, max_score_grid(g).performance);
  n_ = static_cast<int>(g.boxes.size());
  near_cells_ = std::max(2, (g.width_cells + g.height_cells) / 10);
  const auto add_sorted_from = [&](Cell from) {
    std::vector<std::pair<int, int>> list;
    for (int b = 0; b < n_; ++b) list.emplace_back(env.box_distance(b, from), b);
    std::sort(list.begin(), list.end());
    for (const auto& [d, b] : list) nearest_.push_back({b, d, std::min(1.0, d * scale_)});
  };
  for (const Cell& b : g.boxes) add_sorted_from(b);
  for (const Cell& s : g.stands) add_sorted_from(s);
  const auto position = [&](Cell t) {
    return std::array<double, 4>{ratio(t.y, g.height_cells - 1), ratio(t.x, g.width_cells - 1),
                                 ratio(g.width_cells - 1 - t.x, g.width_cells - 1),
                                 ratio(g.height_cells - 1 - t.y, g.height_cells - 1)};
  };
  for (const Cell& b : g.boxes) position_.push_back(position(b));
  for (const Cell& s : g.stands) position_.push_back(position(s));
  for (int i = 0; i < set_.size(); ++i) {
    const Feature f = set_.features[static_cast<std::size_t>(i)];
    const int rank = f == Feature::DistanceToBox1 ? 1 : f == Feature::DistanceToBox2 ? 2 : f == Feature::DistanceToBox3 ? 3 : 0;
    if (rank > 0) nearest_columns_.push_back({i, rank - 1});
    nearest_ranks_ = std::max(nearest_ranks_, rank);
    if (f == Feature::GreedyRollout && !completion_) completion_ = std::make_unique<grid::GreedyCompletion>(env);
    if (f == Feature::NearestGap) needs_quickest_ = true;
  }
}

FeatureExtractor::~FeatureExtractor() = default;

FeatureExtractor::Summary FeatureExtractor::summarise(const grid::GridState& s) const {
  const auto count = [](const std::vector<std::uint8_t>& v) {
    return static_cast<double>(std::count(v.begin(), v.end(), std::uint8_t{1}));
  };
  Summary sum{count(s.box_available), count(s.stand_open), {}, 0, 0};
  if (completion_) completion_->prepare(s, sum.start);
  if (needs_quickest_) {
    int safe = INT_MAX, any = INT_MAX, stand = INT_MAX;
    for (std::size_t b = 0; b < s.box_available.size(); ++b) {
      if (!s.box_available[b]) continue;
      const int d = env_.box_distance(static_cast<int>(b), s.robot) + 1;
      any = std::min(any, d);
      if (!env_.is_threatened(static_cast<int>(b))) safe = std::min(safe, d);
    }
    for (std::size_t t = 0; t < s.stand_open.size(); ++t) {
      if (s.stand_open[t]) stand = std::min(stand, env_.stand_distance(static_cast<int>(t), s.robot) + 1);
    }
    sum.quickest_pick = safe != INT_MAX ? safe : any != INT_MAX ? any : 0;
    sum.quickest_delivery = stand != INT_MAX ? stand : 0;
  }
  return sum;
}

void FeatureExtractor::extract(const grid::GridState& s, grid::GridAction a, double* out) const {
  extract_all(s, &a, 1, out);
}

void FeatureExtractor::extract_all(const grid::GridState& s, const std::vector<grid::GridAction>& legal, double* out) const {
  extract_all(s, legal.data(), legal.size(), out);
}

void FeatureExtractor::extract_all(const grid::GridState& s, const grid::GridAction* actions, std::size_t count,
                                   double* out) const {
  // Column by column: each feature's case is chosen once per decision, not once per candidate, and what it
  // shares between candidates (the state, the action's kind) is computed once. Every value is the same
  // expression as before, so the rows are the same bit for bit.
  const Summary sum = summarise(s);
  const std::size_t nf = static_cast<std::size_t>(size());
  if (!nearest_columns_.empty()) {
    for (std::size_t c = 0; c < count; ++c) {
      double nearest[3] = {1.0, 1.0, 1.0};
      nearest_boxes(s, actions[c], nearest);
      for (const auto& [column, rank] : nearest_columns_) out[c * nf + static_cast<std::size_t>(column)] = nearest[rank];
    }
  }
  for (int i = 0; i < size(); ++i) column(i, set_.features[static_cast<std::size_t>(i)], sum, s, actions, count, out);
}

const FeatureExtractor::NearBox* FeatureExtractor::nearest_from(grid::GridAction a) const {
  return nearest_.data() + target_index(a) * static_cast<std::size_t>(n_);
}

void FeatureExtractor::nearest_boxes(const grid::GridState& s, grid::GridAction a, double* out) const {
  const NearBox* list = nearest_from(a);
  const int self = a.kind == grid::GridAction::Kind::PickBox ? a.target : -1;
  int seen = 0;
  for (int k = 0; k < n_; ++k) {
    if (list[k].box == self || !s.box_available[static_cast<std::size_t>(list[k].box)]) continue;
    out[seen] = list[k].feature;
    if (++seen == nearest_ranks_) return;
  }
  for (; seen < nearest_ranks_; ++seen) out[seen] = 1.0;
}

double FeatureExtractor::rollout(const Summary& sum, grid::GridAction a) const {
  const grid::OutcomeGain g = completion_->complete_after(sum.start, a);
  // Pf is a multiple of 0.5 well inside double precision, so this gain is exactly Pf(end) − Pf(now).
  const double gain = 30.0 * g.delivered + 10.0 * g.picked - 0.5 * g.updates;
  return std::clamp(gain / pf_bound_, 0.0, 1.0);
}

void FeatureExtractor::column(int i, Feature f, const Summary& sum, const grid::GridState& s,
                              const grid::GridAction* actions, std::size_t count, double* out) const {
  const GridSpec& g = env_.spec();
  const std::size_t nf = static_cast<std::size_t>(size());
  out += i;
  // Writes value(a) into this column of every row.
  const auto fill = [&](auto value) {
    for (std::size_t c = 0; c < count; ++c) out[c * nf] = value(actions[c]);
  };
  const auto is_pick = [](grid::GridAction a) { return a.kind == grid::GridAction::Kind::PickBox; };
  const auto target_of = [&](grid::GridAction a) {
    return is_pick(a) ? g.boxes[static_cast<std::size_t>(a.target)] : g.stands[static_cast<std::size_t>(a.target)];
  };
  // Board and time features describe the situation right after the action (its afterstate), which is
  // what makes them differ between the candidates of one decision.
  const auto by_kind = [&](double if_pick, double if_deliver) {
    fill([&](grid::GridAction a) { return is_pick(a) ? if_pick : if_deliver; });
  };
  const auto updates_after = [&](grid::GridAction a) { return s.updates + env_.duration(s, a); };
  switch (f) {
    case Feature::PosNorth: fill([&](grid::GridAction a) { return position_[target_index(a)][0]; }); break;
    case Feature::PosWest: fill([&](grid::GridAction a) { return position_[target_index(a)][1]; }); break;
    case Feature::PosEast: fill([&](grid::GridAction a) { return position_[target_index(a)][2]; }); break;
    case Feature::PosSouth: fill([&](grid::GridAction a) { return position_[target_index(a)][3]; }); break;
    case Feature::BoxesCarrying: by_kind(ratio(s.carried + 1, g.capacity), ratio(0, g.capacity)); break;
    case Feature::AvailableBoxes: {
      const double boxes = static_cast<double>(g.boxes.size());
      by_kind(ratio(sum.available - 1.0, boxes), ratio(sum.available - 0.0, boxes));
      break;
    }
    case Feature::TowersBuilt: {
      const double stands = static_cast<double>(g.stands.size());
      by_kind(ratio(stands - sum.open + 0.0, stands), ratio(stands - sum.open + 1.0, stands));
      break;
    }
    case Feature::TimeActionComplete:
      fill([&](grid::GridAction a) { return std::min(1.0, env_.duration(s, a) * scale_); });
      break;
    case Feature::DistanceToBox1:
    case Feature::DistanceToBox2:
    case Feature::DistanceToBox3: break;  // extract_all wrote them, one scan for the three
    case Feature::TimeLeft:
      if (!g.time_limit_updates) {
        fill([](grid::GridAction) { return 1.0; });
        break;
      }
      fill([&](grid::GridAction a) { return ratio(*g.time_limit_updates - updates_after(a), *g.time_limit_updates); });
      break;
    case Feature::TimeFromBeginning:
      if (!g.time_limit_updates) {
        fill([](grid::GridAction) { return 0.0; });
        break;
      }
      fill([&](grid::GridAction a) { return ratio(updates_after(a), *g.time_limit_updates); });
      break;
    case Feature::DistanceToOpponent: {
      const double v = g.opponent ? std::min(1.0, manhattan(s.robot, g.opponent->cell) * scale_) : 1.0;
      fill([v](grid::GridAction) { return v; });
      break;
    }
    case Feature::OpponentToTarget:
      fill([&](grid::GridAction a) {
        return g.opponent ? std::min(1.0, manhattan(target_of(a), g.opponent->cell) * scale_) : 1.0;
      });
      break;
    case Feature::StaticThreat:
      fill([&](grid::GridAction a) { return is_pick(a) && env_.is_threatened(a.target) ? 1.0 : 0.0; });
      break;
    case Feature::DynamicThreat:
      fill([&](grid::GridAction a) {
        return g.opponent ? std::min(manhattan(target_of(a), g.opponent->cell), static_cast<int>(kDynamicThreatRangeCells)) /
                                kDynamicThreatRangeCells
                          : 1.0;
      });
      break;
    case Feature::DistanceToStand:
      fill([&](grid::GridAction a) {
        const Cell target = target_of(a);
        double v = 1.0;
        for (std::size_t k = 0; k < g.stands.size(); ++k) {
          if (!s.stand_open[k] || (!is_pick(a) && static_cast<int>(k) == a.target)) continue;
          v = std::min(v, env_.stand_distance(static_cast<int>(k), target) * scale_);
        }
        return v;
      });
      break;
    case Feature::GreedyRollout: fill([&](grid::GridAction a) { return rollout(sum, a); }); break;
    case Feature::NearestGap:
      fill([&](grid::GridAction a) {
        return std::clamp((env_.duration(s, a) - (is_pick(a) ? sum.quickest_pick : sum.quickest_delivery)) * scale_, 0.0, 1.0);
      });
      break;
    case Feature::BoxesNearTarget:
      fill([&](grid::GridAction a) {
        int near = 0;
        const NearBox* list = nearest_from(a);
        for (int k = 0; k < n_ && list[k].distance <= near_cells_; ++k) {
          const int b = list[k].box;
          if ((is_pick(a) && b == a.target) || !s.box_available[static_cast<std::size_t>(b)]) continue;
          ++near;
        }
        return std::min(1.0, static_cast<double>(near) / g.capacity);
      });
      break;
    default: fill([](grid::GridAction) { return 0.0; }); break;  // the field's features: goap/FieldFeatures.h
  }
}

}  // namespace eurosim::learn
