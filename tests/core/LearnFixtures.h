#pragma once
// Shared by the learning tests: a one-box corridor map, training configurations and a bit-exact hash of a
// value function's parameters.
#include <cstdint>
#include <cstring>
#include <string>

#include "core/learn/SarsaTrainer.h"

namespace eurosim::learn {

/// 5×1 cells: start (0,0), one box at (3,0), one stand at (4,0).
inline TrainMap corridor() {
  TrainMap m;
  m.name = "corridor";
  m.grid.width_cells = 5;
  m.grid.height_cells = 1;
  m.grid.start = {0, 0};
  m.grid.boxes = {{3, 0}};
  m.grid.stands = {{4, 0}};
  return m;
}

/// FNV-1a over the bits of every parameter: equal hashes mean bit-identical parameters.
inline std::uint64_t hash_weights(const QFunction& q) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const auto& w : q.parameters()) {
    for (int i = 0; i < w.size(); ++i) {
      std::uint64_t bits;
      const double v = w[i];
      std::memcpy(&bits, &v, sizeof bits);
      for (int b = 0; b < 8; ++b) h = (h ^ ((bits >> (8 * b)) & 0xFF)) * 1099511628211ULL;
    }
  }
  return h;
}

inline TrainConfig config(const std::string& features, int episodes, std::uint64_t seed) {
  std::string error;
  TrainConfig c;
  c.features = *parse_feature_set(features, error);
  c.params = *find_params_preset("normal");
  c.episodes = episodes;
  c.seed = seed;
  return c;
}

}  // namespace eurosim::learn
