#pragma once
/// Named feature extractors F(s, a): position, board and time features describe the afterstate (the
/// situation right after action a), the others the action's target and the opponent.
/// Named feature extractors F(s, a) of the thesis (sections 4.3.2, 5.3.1, 5.4.2), on the grid experiment's
/// decision state. Every feature is scaled to [0, 1]; `describe_features` documents name, formula and range.
#include <array>
#include <memory>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/grid/GreedyCompletion.h"
#include "core/grid/GridEnv.h"

namespace eurosim::learn {

/// Every feature EuroSim knows. Distances are shortest-path lengths in cells, divided by D = W + H (the
/// longest Manhattan distance on the grid) and clipped to 1.
enum class Feature : std::uint8_t {
  PosNorth,            ///< target cell's distance to the north border: y / (H − 1)
  PosWest,             ///< x / (W − 1)
  PosEast,             ///< (W − 1 − x) / (W − 1)
  PosSouth,            ///< (H − 1 − y) / (H − 1)
  BoxesCarrying,       ///< carried after the action / capacity
  AvailableBoxes,      ///< boxes on the board after the action / boxes of the map
  TowersBuilt,         ///< stands delivered to after the action / stands of the map
  TimeActionComplete,  ///< the action's duration (path + 1) / D
  DistanceToBox1,      ///< target to the nearest other available box / D (1 when there is none)
  DistanceToBox2,      ///< ... second nearest
  DistanceToBox3,      ///< ... third nearest
  TimeLeft,            ///< (limit − updates after the action) / limit; 1 without a time limit
  TimeFromBeginning,   ///< updates after the action / limit; 0 without a time limit
  DistanceToOpponent,  ///< robot to the opponent's cell / D (1 without an opponent)
  OpponentToTarget,    ///< opponent's cell to the action's target / D (1 without an opponent)
  StaticThreat,        ///< 1 when the target is a box within the opponent's threat distance, else 0
  DynamicThreat,       ///< min(distance target–opponent, L) / L with L = 5 cells (1 without an opponent)
  DistanceToStand,     ///< target to the nearest open stand (another one when delivering) / D (1 when none)
  GreedyRollout,       ///< Pf gained by the action and a greedy-baseline completion after it / the map's Pf bound
  NearestGap,          ///< (duration − the shortest duration of a legal action of the same kind) / D, clipped to 1
  BoxesNearTarget,     ///< other available boxes within D/10 cells (at least 2) of the target / capacity, clipped to 1
  // The 2015 field (goap/FieldFeatures.h computes them; distances in mm over W + H, positions in the team's
  // own frame, so that one policy plays both colours):
  FieldPoints,         ///< Eurobot points the action scores / 30
  FieldDuration,       ///< the action's duration / 20 s, clipped to 1
  FieldPointRate,      ///< points per second of the action / 5, clipped to 1
  FieldTimeLeft,       ///< match time left after the action / 90 s (the rules' match length)
  FieldHeldStands,     ///< stands held after the action / stand capacity
  FieldHeldBulb,       ///< 1 when the bulb is held after the action
  FieldHeldPopcorn,    ///< popcorn in the cup held after the action / cup capacity
  FieldHeldValue,      ///< what the load held after the action would score when set down / 30
  FieldOnOffer,        ///< points still on offer after the action / points on offer at the start
  FieldNearestStand,   ///< finish point to the nearest stand still on the table / (W + H); 1 when none
  FieldNearestBuild,   ///< finish point to the nearest building area slot / (W + H)
  FieldNearestOutlet,  ///< finish point to the nearest open cinema or basket / (W + H); 1 when none
  FieldTargetX,        ///< the target's x in the team's frame (0 at its own border) / W
  FieldTargetY,        ///< the target's y / H
  FieldCupPotential,   ///< with a cup held after the action: what it could hold with the team's machines / 30
  FieldStackPotential, ///< stands held after the action, scored with the bulb when it can still top them / 30
  FieldOpponentToTarget,  ///< opponent to the action's target / (W + H); 1 without an opponent
  FieldOpponentNear,   ///< min(opponent to the target, 500 mm) / 500 mm; 1 without an opponent
};
inline constexpr int kFeatureCount = 39;
inline constexpr int kMaxFeatures = kFeatureCount;

const char* to_string(Feature f);

struct FeatureInfo {
  Feature feature;
  const char* name;
  const char* formula;
};
/// Name and formula of every feature (all ranges are [0, 1]).
std::vector<FeatureInfo> describe_features();

/// An ordered selection of features, parsed from a name such as "ActionStates+StaticThreat+Time".
/// Bases: PosBoard (position + board), ActionStates (PosBoard + distances to nearby boxes), NoPosition
/// (ActionStates without position). Add-ons: Time (time left, time from the beginning), NoDetect (nothing
/// about the opponent; the default), StaticThreat, DynamicThreat, Opponent (distance to the opponent and
/// its distance to the target), Stand (EuroSim's: the distance from the target to the nearest open stand,
/// i.e. the way to the next delivery), Rollout (EuroSim's: what the action followed by the nearest-first
/// greedy baseline would still score, a cost-to-go estimate; greedy over it alone is the rollout policy),
/// Gap (EuroSim's: how much longer the action takes than the quickest of its kind) and Density (EuroSim's:
/// how many boxes lie near the target). Stand, Gap and Density describe the geometry relative to the robot
/// and the target only, never positions on the map, which is what lets a policy carry over to new maps.
struct FeatureSet {
  std::string name;
  std::vector<Feature> features;
  int size() const { return static_cast<int>(features.size()); }
};

/// The set for `spec`, or nullopt with `error` naming the unknown part and the accepted names. On the 2015
/// field the base is "Field" (every field feature but the opponent's), with the add-on "Opponent".
std::optional<FeatureSet> parse_feature_set(const std::string& spec, std::string& error);

/// True for the 2015 field's features (FieldPoints..FieldOpponentNear).
bool is_field_feature(Feature f);
/// True when the set is a field set ("Field..."): its policies rate field actions, one head per action type.
bool is_field_set(const FeatureSet& set);

/// Computes feature vectors for one map. Holds pairwise distances between the map's boxes and stands so
/// that extraction is a few table look-ups per feature, and for the Rollout feature a greedy completion
/// that remembers the completions it played: an extractor is used by one thread at a time.
class FeatureExtractor {
 public:
  FeatureExtractor(const grid::GridEnv& env, FeatureSet set);
  ~FeatureExtractor();
  FeatureExtractor(FeatureExtractor&&) = default;

  /// Writes F(s, a) into `out` (size() values, each in [0, 1]).
  void extract(const grid::GridState& s, grid::GridAction a, double* out) const;

  /// F(s, a) of every action of `legal`, one row of size() values after the other: what depends on the
  /// state alone is computed once for all of them. The same values as `extract`, bit for bit.
  void extract_all(const grid::GridState& s, const std::vector<grid::GridAction>& legal, double* out) const;
  /// The same for `count` actions from `actions`.
  void extract_all(const grid::GridState& s, const grid::GridAction* actions, std::size_t count, double* out) const;

  const FeatureSet& set() const { return set_; }
  int size() const { return set_.size(); }

 private:
  /// Counts of the state shared by its candidates.
  struct Summary {
    double available = 0.0;  // boxes on the board
    double open = 0.0;       // stands not yet delivered to
    grid::GreedyCompletion::Start start;  // the state for the Rollout feature's completions
    int quickest_pick = 0;     // shortest PickBox duration (safe boxes; any box when none is safe), 0: none
    int quickest_delivery = 0; // shortest Deliver duration, 0: no open stand
  };
  Summary summarise(const grid::GridState& s) const;
  /// Column `i` (feature `f`) of the rows of `count` actions.
  void column(int i, Feature f, const Summary& sum, const grid::GridState& s, const grid::GridAction* actions,
              std::size_t count, double* out) const;
  /// DistanceToBox1..nearest_ranks_ of the action's target.
  void nearest_boxes(const grid::GridState& s, grid::GridAction a, double* out) const;
  double rollout(const Summary& sum, grid::GridAction a) const;
  /// Index of the action's target into nearest_ and position_: boxes 0..n-1, stands n..n+m-1.
  std::size_t target_index(grid::GridAction a) const {
    return static_cast<std::size_t>(a.kind == grid::GridAction::Kind::PickBox ? a.target : n_ + a.target);
  }
  struct NearBox;
  /// The n boxes sorted by distance from the action's target.
  const NearBox* nearest_from(grid::GridAction a) const;

  const grid::GridEnv& env_;
  FeatureSet set_;
  double scale_ = 1.0;  // 1 / D
  double pf_bound_ = 1.0;
  int n_ = 0;
  int nearest_ranks_ = 0;  // highest DistanceToBoxK in the set
  int near_cells_ = 2;     // BoxesNearTarget's radius: (W + H) / 10, at least 2
  bool needs_quickest_ = false;  // the set has NearestGap
  std::vector<std::pair<int, int>> nearest_columns_;  // (column, rank 0..2) of every DistanceToBoxK in the set
  /// A box seen from a target: its index, its distance and min(1, distance / D), the DistanceToBoxK value.
  struct NearBox {
    int box = 0;
    int distance = 0;
    double feature = 1.0;
  };
  /// Per target (boxes 0..n-1, stands n..n+m-1), n entries each: the boxes sorted by distance from it.
  std::vector<NearBox> nearest_;
  /// Per target: PosNorth, PosWest, PosEast, PosSouth (they depend on the target only).
  std::vector<std::array<double, 4>> position_;
  std::unique_ptr<grid::GreedyCompletion> completion_;  // with GreedyRollout only
};

}  // namespace eurosim::learn
