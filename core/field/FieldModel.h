#pragma once
/// The field's decision model for one robot, as the match plans with it: the FieldDomain of the map's robot
/// on a NavMesh travel model of the board at the start (every game element in place), with the match's
/// handling times. The field solver and the field learner work on it; `eurosim sim --plan` replays its plans
/// in the match engine.
#include <memory>

#include "core/goap/FieldDomain.h"
#include "core/match/NavTravel.h"
#include "core/world/Map.h"

namespace eurosim::field {

class FieldModel {
 public:
  /// The model of `map.robots[robot]` for a match of `match_s` seconds. The map must outlive the model.
  FieldModel(const Map& map, std::size_t robot = 0, double match_s = 90.0);
  /// The model of any robot spec (the rival plays the other colour with its own spec).
  FieldModel(const Map& map, const RobotSpec& spec, double match_s);

  const goap::FieldDomain& domain() const { return *domain_; }
  const match::NavTravel& travel() const { return *travel_; }

 private:
  std::unique_ptr<match::NavTravel> travel_;
  std::unique_ptr<goap::FieldDomain> domain_;
};

}  // namespace eurosim::field
