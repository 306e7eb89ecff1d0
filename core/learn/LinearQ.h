#pragma once
/// Linear action values Q_w(s, a) = w0 + Σ wi · Fi(s, a) (thesis eq. 4.1), with one weight vector for all
/// actions ("single feature weights") or one per action type ("multiple feature weights"): two on the grid
/// (PickBox, Deliver), one per field action type on the 2015 field (kFieldHeadNames).
#include <Eigen/Core>

#include "core/grid/GridEnv.h"

namespace eurosim::learn {

enum class WeightsMode : std::uint8_t { Single, PerAction };

/// Action types of the grid experiment and their names in policy files.
inline constexpr int kGridActionTypes = 2;
/// The field's action types in goap::ActionKind order (PickStand..Climb) and their names in policy files.
inline constexpr int kFieldActionTypes = 10;
inline constexpr const char* kFieldHeadNames[kFieldActionTypes] = {
    "pick_stand", "pick_bulb", "build_spotlight", "pick_cup", "collect_popcorn",
    "deliver_cup", "empty_popcorn", "flip_clapper", "lay_carpet", "climb"};

class LinearQ {
 public:
  /// `features` is the extractor's size; each weight vector holds the bias w0 first. `types` is the number
  /// of action types (heads of a per-action function).
  LinearQ(int features, WeightsMode mode, int types = kGridActionTypes);

  static int type_index(grid::GridAction a) { return a.kind == grid::GridAction::Kind::PickBox ? 0 : 1; }

  /// Q for a feature vector `f` (without the bias entry) of action `a`.
  double value(grid::GridAction a, const double* f) const { return value(type_index(a), f); }
  /// Q for a feature vector of an action of type `type` (0..types-1).
  double value(int type, const double* f) const {
    const Eigen::VectorXd& w = w_[mode_ == WeightsMode::Single ? 0 : static_cast<std::size_t>(type)];
    return w[0] + w.tail(features_).dot(Eigen::Map<const Eigen::VectorXd>(f, features_));
  }

  /// The SARSA step w ← w + α·δ·[1, F(s, a)] on the weights of `a`'s type.
  void update(grid::GridAction a, const double* f, double alpha_delta) { update(type_index(a), f, alpha_delta); }
  void update(int type, const double* f, double alpha_delta);

  WeightsMode mode() const { return mode_; }
  int features() const { return features_; }
  int types() const { return types_; }
  /// Weight vectors: one (Single) or one per action type (PerAction), each of size features + 1.
  const std::vector<Eigen::VectorXd>& weights() const { return w_; }
  std::vector<Eigen::VectorXd>& weights() { return w_; }
  bool finite() const;

 private:
  WeightsMode mode_;
  int features_;
  int types_;
  std::vector<Eigen::VectorXd> w_;
};

const char* to_string(WeightsMode m);

}  // namespace eurosim::learn
