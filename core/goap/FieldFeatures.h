#pragma once
/// The field's features F(s, a) (learn::Feature FieldPoints..FieldOpponentNear): what an action scores and
/// costs, what the robot holds and what is left after it, how far the next things are, and the opponent.
/// Every value is in [0, 1]; distances and positions are in the team's own frame (x → W − x for green,
/// headings mirrored), so that one policy plays both colours.
#include <optional>

#include "core/goap/FieldDomain.h"
#include "core/learn/Features.h"

namespace eurosim::goap {

class FieldFeatureExtractor {
 public:
  /// `set` must be a field set (learn::is_field_set).
  FieldFeatureExtractor(const FieldDomain& domain, learn::FeatureSet set);

  /// Writes F(s, a) into `out` (size() values). `opponent`: where the opponent is now (none: unknown).
  void extract(const WorldState& s, PlanAction a, std::optional<Vec2> opponent, double* out) const;

  const learn::FeatureSet& set() const { return set_; }
  int size() const { return set_.size(); }
  const FieldDomain& domain() const { return domain_; }

 private:
  double nearest(Vec2 from, ActionKind k, const std::vector<std::uint8_t>* open) const;

  const FieldDomain& domain_;
  learn::FeatureSet set_;
  double span_ = 1.0;      // W + H [Units: mm]
  double on_offer_ = 1.0;  // points on offer at the start
};

}  // namespace eurosim::goap
