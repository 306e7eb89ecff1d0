#pragma once
// Helpers shared by the planner tests of both domains.
#include <vector>

#include "core/common/Random.h"
#include "core/goap/Domain.h"

namespace eurosim::test {

/// A mid-game state: `k` random legal actions from the start (fewer when the state turns terminal).
inline goap::WorldState random_state(const goap::Domain& d, Rng& rng, int k) {
  goap::WorldState s = d.initial_state();
  std::vector<goap::PlanAction> c;
  for (int i = 0; i < k && !d.terminal(s); ++i) {
    d.candidates(s, c);
    d.apply(s, c[rng.below(c.size())]);
  }
  return s;
}

}  // namespace eurosim::test
