#include "core/learn/LinearQ.h"

namespace eurosim::learn {

LinearQ::LinearQ(int features, WeightsMode mode, int types) : mode_(mode), features_(features), types_(types) {
  w_.assign(mode == WeightsMode::Single ? 1 : static_cast<std::size_t>(types), Eigen::VectorXd::Zero(features + 1));
}

void LinearQ::update(int type, const double* f, double alpha_delta) {
  Eigen::VectorXd& w = w_[mode_ == WeightsMode::Single ? 0 : static_cast<std::size_t>(type)];
  w[0] += alpha_delta;
  w.tail(features_) += alpha_delta * Eigen::Map<const Eigen::VectorXd>(f, features_);
}

bool LinearQ::finite() const {
  for (const Eigen::VectorXd& w : w_) {
    if (!w.allFinite()) return false;
  }
  return true;
}

const char* to_string(WeightsMode m) { return m == WeightsMode::Single ? "single" : "per-action"; }

}  // namespace eurosim::learn
