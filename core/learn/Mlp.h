#pragma once
/// A small multilayer perceptron for action values: tanh hidden layers and one linear output,
///   h0 = x,  hl = tanh(Wl·h(l−1) + bl)  (l = 1..L),  y = wo·hL + bo.
/// The class is the layout only; parameters live in one flat vector owned by the caller (a QFunction
/// head), layer by layer: Wl column-major (rows = units of layer l), then bl; last wo, then bo. Every
/// function works on stack buffers, so one layout may serve several threads at once.
#include <cstdint>
#include <string>
#include <vector>

namespace eurosim::learn {

inline constexpr int kMaxHiddenLayers = 3;
inline constexpr int kMaxHiddenUnits = 256;

class Mlp {
 public:
  Mlp() = default;
  /// [Limit: inputs in [1, 64]; 1 to kMaxHiddenLayers hidden layers of 1 to kMaxHiddenUnits units]
  Mlp(int inputs, std::vector<int> hidden);

  int inputs() const { return inputs_; }
  const std::vector<int>& hidden() const { return hidden_; }
  int parameter_count() const { return parameters_; }

  /// Glorot-uniform weights (±sqrt(6 / (fan_in + fan_out))), zero biases, from a seeded generator.
  void initialise(double* theta, std::uint64_t seed) const;

  /// y(x) for parameters `theta`.
  double value(const double* theta, const double* x) const;

  /// y(x), and by back-propagation ∂y/∂θ into `grad_theta` (parameter_count() values) and ∂y/∂x into
  /// `grad_x` (inputs() values); either may be null.
  double gradient(const double* theta, const double* x, double* grad_theta, double* grad_x) const;

  /// "32x32" for hidden layers of 32 and 32 units.
  std::string describe() const;

 private:
  int inputs_ = 0;
  std::vector<int> hidden_;
  int parameters_ = 0;
};

/// Hidden sizes from "32x32" (or "32,32"), or an error naming the part and the limits.
bool parse_hidden_layers(const std::string& text, std::vector<int>& out, std::string& error);

}  // namespace eurosim::learn
