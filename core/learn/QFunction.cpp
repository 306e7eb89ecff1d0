#include "core/learn/QFunction.h"

#include "core/common/Random.h"

namespace eurosim::learn {

const char* to_string(Approximator a) { return a == Approximator::Linear ? "linear" : "neural"; }

QFunction::QFunction(int features, WeightsMode mode, int types) : linear_(features, mode, types) {}

QFunction QFunction::neural(int features, WeightsMode mode, const std::vector<int>& hidden, double output_scale,
                            std::uint64_t init_seed, int types) {
  QFunction q(features, mode, types);
  q.neural_ = true;
  q.mlp_ = Mlp(features, hidden);
  q.scale_ = output_scale;
  q.linear_.weights().clear();
  for (int h = 0; h < q.heads(); ++h) {
    q.theta_.push_back(Eigen::VectorXd::Zero(q.mlp_.parameter_count()));
    q.mlp_.initialise(q.theta_.back().data(), Rng::derive(init_seed, static_cast<std::uint64_t>(h)));
  }
  return q;
}

double QFunction::neural_value(int a, const double* f) const {
  return scale_ * mlp_.value(theta_[static_cast<std::size_t>(head(a))].data(), f);
}

double QFunction::gradient(int a, const double* f, double* grad) const {
  if (!neural_) {
    grad[0] = 1.0;
    for (int i = 0; i < features(); ++i) grad[i + 1] = f[i];
    return linear_.value(a, f);
  }
  return mlp_.gradient(theta_[static_cast<std::size_t>(head(a))].data(), f, grad, nullptr);
}

double QFunction::attribution(int a, const double* f, double* weight) const {
  if (!neural_) {
    const Eigen::VectorXd& w = linear_.weights()[static_cast<std::size_t>(head(a))];
    for (int i = 0; i < features(); ++i) weight[i] = w[i + 1];
    return w[0];
  }
  const double y = mlp_.gradient(theta_[static_cast<std::size_t>(head(a))].data(), f, nullptr, weight);
  double bias = scale_ * y;
  for (int i = 0; i < features(); ++i) {
    weight[i] *= scale_;
    bias -= weight[i] * f[i];
  }
  return bias;
}

bool QFunction::finite() const {
  for (const Eigen::VectorXd& p : parameters()) {
    if (!p.allFinite()) return false;
  }
  return true;
}

}  // namespace eurosim::learn
