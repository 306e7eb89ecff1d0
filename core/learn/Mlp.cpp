#include "core/learn/Mlp.h"

#include <Eigen/Core>
#include <cassert>
#include <cmath>
#include <sstream>

#include "core/common/Random.h"

namespace eurosim::learn {
namespace {

using Vec = Eigen::Map<Eigen::VectorXd>;
using CVec = Eigen::Map<const Eigen::VectorXd>;
using CMat = Eigen::Map<const Eigen::MatrixXd>;
using Mat = Eigen::Map<Eigen::MatrixXd>;

/// Activations of every layer of one forward pass (h0 is the input itself, not copied).
struct Activations {
  double h[kMaxHiddenLayers][kMaxHiddenUnits];
};

}  // namespace

Mlp::Mlp(int inputs, std::vector<int> hidden) : inputs_(inputs), hidden_(std::move(hidden)) {
  assert(inputs_ >= 1 && !hidden_.empty() && static_cast<int>(hidden_.size()) <= kMaxHiddenLayers);
  int fan_in = inputs_;
  parameters_ = 0;
  for (int units : hidden_) {
    assert(units >= 1 && units <= kMaxHiddenUnits);
    parameters_ += units * fan_in + units;
    fan_in = units;
  }
  parameters_ += fan_in + 1;
}

void Mlp::initialise(double* theta, std::uint64_t seed) const {
  Rng rng(seed);
  int fan_in = inputs_;
  int at = 0;
  const auto fill = [&](int rows, int cols) {
    const double limit = std::sqrt(6.0 / (rows + cols));
    for (int i = 0; i < rows * cols; ++i) theta[at++] = (2.0 * rng.uniform() - 1.0) * limit;
    for (int i = 0; i < rows; ++i) theta[at++] = 0.0;
  };
  for (int units : hidden_) {
    fill(units, fan_in);
    fan_in = units;
  }
  fill(1, fan_in);
  assert(at == parameters_);
}

double Mlp::value(const double* theta, const double* x) const { return gradient(theta, x, nullptr, nullptr); }

double Mlp::gradient(const double* theta, const double* x, double* grad_theta, double* grad_x) const {
  Activations act;
  int offsets[kMaxHiddenLayers + 1];
  const int layers = static_cast<int>(hidden_.size());
  // Forward.
  const double* in = x;
  int fan_in = inputs_;
  int at = 0;
  for (int l = 0; l < layers; ++l) {
    const int units = hidden_[static_cast<std::size_t>(l)];
    offsets[l] = at;
    const CMat w(theta + at, units, fan_in);
    const CVec b(theta + at + units * fan_in, units);
    Vec h(act.h[l], units);
    h.noalias() = w * CVec(in, fan_in) + b;
    h = h.array().tanh();
    at += units * fan_in + units;
    in = act.h[l];
    fan_in = units;
  }
  offsets[layers] = at;
  const CVec wo(theta + at, fan_in);
  const double y = wo.dot(CVec(in, fan_in)) + theta[at + fan_in];
  if (!grad_theta && !grad_x) return y;
  // Backward: d holds ∂y/∂(pre-activation) of the current layer.
  double d_buf[2][kMaxHiddenUnits];
  if (grad_theta) {
    Vec(grad_theta + at, fan_in) = CVec(in, fan_in);
    grad_theta[at + fan_in] = 1.0;
  }
  int cur = 0;
  {
    const int units = hidden_.back();
    Vec d(d_buf[cur], units);
    d = wo.array() * (1.0 - CVec(act.h[layers - 1], units).array().square());
  }
  for (int l = layers - 1; l >= 0; --l) {
    const int units = hidden_[static_cast<std::size_t>(l)];
    const int below = l == 0 ? inputs_ : hidden_[static_cast<std::size_t>(l - 1)];
    const double* h_below = l == 0 ? x : act.h[l - 1];
    const CVec d(d_buf[cur], units);
    const CMat w(theta + offsets[l], units, below);
    if (grad_theta) {
      Mat(grad_theta + offsets[l], units, below).noalias() = d * CVec(h_below, below).transpose();
      Vec(grad_theta + offsets[l] + units * below, units) = d;
    }
    if (l > 0) {
      Vec next(d_buf[1 - cur], below);
      next.noalias() = w.transpose() * d;
      next = next.array() * (1.0 - CVec(h_below, below).array().square());
      cur = 1 - cur;
    } else if (grad_x) {
      Vec(grad_x, inputs_).noalias() = w.transpose() * d;
    }
  }
  return y;
}

std::string Mlp::describe() const {
  std::string out;
  for (std::size_t i = 0; i < hidden_.size(); ++i) out += (i ? "x" : "") + std::to_string(hidden_[i]);
  return out;
}

bool parse_hidden_layers(const std::string& text, std::vector<int>& out, std::string& error) {
  out.clear();
  const char sep = text.find(',') != std::string::npos ? ',' : 'x';
  if (!text.empty() && text.back() == sep) {
    error = "\"" + text + "\": a hidden layer size is missing after the last '" + std::string(1, sep) + "'";
    return false;
  }
  std::string part;
  std::stringstream in(text);
  while (std::getline(in, part, sep)) {
    std::size_t used = 0;
    int units = 0;
    try {
      units = std::stoi(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || units < 1 || units > kMaxHiddenUnits) {
      error = "hidden layer \"" + part + "\" of \"" + text + "\": expected a number of units from 1 to " +
              std::to_string(kMaxHiddenUnits);
      return false;
    }
    out.push_back(units);
  }
  if (out.empty() || static_cast<int>(out.size()) > kMaxHiddenLayers) {
    error = "\"" + text + "\": expected 1 to " + std::to_string(kMaxHiddenLayers) +
            " hidden layers such as 32x32";
    return false;
  }
  return true;
}

}  // namespace eurosim::learn
