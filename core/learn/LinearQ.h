#pragma once
/// Linear action values Q_w(s, a) = w0 + Σ wi · Fi(s, a) (thesis eq. 4.1), with one weight vector for all
/// actions ("single feature weights") or one per action type ("multiple feature weights").
#include <Eigen/Core>

#include "grid/GridEnv.h"

namespace eurosim::learn {

enum class WeightsMode : std::uint8_t { Single, PerAction };

class LinearQ {
 public:
  /// `features` is the extractor's size; each weight vector holds the bias w0 first.
  LinearQ(int features, WeightsMode mode);

  static int type_index(grid::GridAction a) { return a.kind == grid::GridAction::Kind::PickBox ? 0 : 1; }

  /// Q for a feature vector `f` (without the bias entry) of action `a`.
  double value(grid::GridAction a, const double* f) const;

  /// The SARSA step w ← w + α·δ·[1, F(s, a)] on the weights of `a`'s type.
  void update(grid::GridAction a, const double* f, double alpha_delta);

  WeightsMode mode() const { return mode_; }
  int features() const { return features_; }
  /// Weight vectors: one (Single) or two (PerAction: PickBox, Deliver), each of size features + 1.
  const std::vector<Eigen::VectorXd>& weights() const { return w_; }
  std::vector<Eigen::VectorXd>& weights() { return w_; }
  bool finite() const;

 private:
  WeightsMode mode_;
  int features_;
  std::vector<Eigen::VectorXd> w_;
};

const char* to_string(WeightsMode m);

}  // namespace eurosim::learn
