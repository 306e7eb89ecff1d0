#pragma once
/// The eligibility traces of semi-gradient SARSA(λ) (Sutton and Barto, 12.7) over a value function's
/// parameters: one vector per head, shared by the grid trainer and the field trainer.
#include <Eigen/Core>
#include <vector>

#include "core/learn/QFunction.h"
#include "core/learn/SarsaTrainer.h"

namespace eurosim::learn {

/// The eligibility traces of a run: one vector per head, cleared at every episode's start.
class EligibilityTraces {
 public:
  EligibilityTraces(const QFunction& q, const SarsaParams& p) : decay_(p.gamma * p.lambda), kind_(p.traces) {
    for (const Eigen::VectorXd& w : q.parameters()) e_.push_back(Eigen::VectorXd::Zero(w.size()));
  }
  void clear() {
    for (Eigen::VectorXd& e : e_) e.setZero();
  }
  /// One SARSA(λ) step for the head `k` of the acting action, whose gradient is `g`: decays every trace,
  /// adds g (accumulating) or sets e_i = g_i wherever g_i ≠ 0 (replacing), and moves the parameters by
  /// step·e. With λ = 0 the traces are exactly g and 0, so this is SARSA(0)'s update.
  void step(QFunction& q, std::size_t k, const Eigen::VectorXd& g, double step) {
    if (decay_ == 0.0) {
      // λ = 0 (or γ = 0): every trace is 0 but the acting head's, which is g, so θ_k += step·g is the whole
      // update, bit for bit (the other heads would add step·0).
      q.parameters()[k] += step * g;
      return;
    }
    for (Eigen::VectorXd& e : e_) e *= decay_;
    Eigen::VectorXd& e = e_[k];
    if (kind_ == Traces::Accumulating) {
      e += g;
    } else {
      for (Eigen::Index i = 0; i < g.size(); ++i) {
        if (g[i] != 0.0) e[i] = g[i];
      }
    }
    for (std::size_t v = 0; v < e_.size(); ++v) q.parameters()[v] += step * e_[v];
  }

 private:
  double decay_;
  Traces kind_;
  std::vector<Eigen::VectorXd> e_;
};

}  // namespace eurosim::learn
