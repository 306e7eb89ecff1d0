#pragma once
/// The action-value function Q(s, a) of a policy: linear (thesis eq. 4.1) or a small neural network
/// (learn/Mlp.h), with one head for all actions (WeightsMode::Single) or one per action type (PerAction).
/// Trainer, evaluation, planner raters and policy files all go through this class, so a neural policy is
/// used exactly like a linear one.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/grid/GridEnv.h"
#include "core/learn/LinearQ.h"
#include "core/learn/Mlp.h"

namespace eurosim::learn {

enum class Approximator : std::uint8_t { Linear, Neural };
const char* to_string(Approximator a);

class QFunction {
 public:
  /// A linear function with zero weights (thesis eq. 4.1); `types` action types (kGridActionTypes on the
  /// grid, kFieldActionTypes on the field).
  QFunction(int features = 0, WeightsMode mode = WeightsMode::Single, int types = kGridActionTypes);
  /// A network per head with hidden layers `hidden`, initialised from `init_seed`. The value is
  /// Q = output_scale · y(F(s, a)): the network learns Q in units of output_scale (reward scaling).
  static QFunction neural(int features, WeightsMode mode, const std::vector<int>& hidden, double output_scale,
                          std::uint64_t init_seed, int types = kGridActionTypes);

  Approximator approximator() const { return neural_ ? Approximator::Neural : Approximator::Linear; }
  WeightsMode mode() const { return linear_.mode(); }
  int features() const { return linear_.features(); }
  int types() const { return linear_.types(); }
  int heads() const { return mode() == WeightsMode::Single ? 1 : types(); }
  int head(grid::GridAction a) const { return head(LinearQ::type_index(a)); }
  int head(int type) const { return mode() == WeightsMode::Single ? 0 : type; }
  /// Parameters per head: linear [w0, w1..wn]; neural the network's flat vector (learn/Mlp.h).
  int parameter_count() const { return neural_ ? mlp_.parameter_count() : features() + 1; }
  double output_scale() const { return scale_; }
  const Mlp& network() const { return mlp_; }

  double value(grid::GridAction a, const double* f) const { return value(LinearQ::type_index(a), f); }
  /// Q of an action of type `type` (0..types()-1) with features `f`.
  double value(int type, const double* f) const { return neural_ ? neural_value(type, f) : linear_.value(type, f); }

  /// The head's output y (Q / output_scale) and its gradient ∂y/∂θ of the acting head (parameter_count()
  /// values): [1, F] for the linear function.
  double gradient(grid::GridAction a, const double* f, double* grad) const {
    return gradient(LinearQ::type_index(a), f, grad);
  }
  double gradient(int type, const double* f, double* grad) const;

  /// Explanation of Q(s, a) by feature: `weight[i]` = ∂Q/∂Fi (the weight wi for the linear function) and
  /// the returned bias = Q − Σ weight[i]·Fi, so that bias + Σ weight[i]·Fi = Q (gradient × input
  /// attribution for the network).
  double attribution(grid::GridAction a, const double* f, double* weight) const {
    return attribution(LinearQ::type_index(a), f, weight);
  }
  double attribution(int type, const double* f, double* weight) const;

  std::vector<Eigen::VectorXd>& parameters() { return neural_ ? theta_ : linear_.weights(); }
  const std::vector<Eigen::VectorXd>& parameters() const { return neural_ ? theta_ : linear_.weights(); }
  /// The linear function, or null for a neural one (weight tables and heat maps).
  const LinearQ* linear() const { return neural_ ? nullptr : &linear_; }
  bool finite() const;

 private:
  double neural_value(int type, const double* f) const;

  LinearQ linear_;  // mode and features always; the weights only when linear
  bool neural_ = false;
  Mlp mlp_;
  double scale_ = 1.0;
  std::vector<Eigen::VectorXd> theta_;
};

}  // namespace eurosim::learn
