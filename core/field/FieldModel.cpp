#include "core/field/FieldModel.h"

#include "core/match/Match.h"
#include "core/match/NavMeshNavigator.h"

namespace eurosim::field {

FieldModel::FieldModel(const Map& map, std::size_t robot, double match_s) : FieldModel(map, map.robots.at(robot), match_s) {}

FieldModel::FieldModel(const Map& map, const RobotSpec& spec, double match_s) {
  const motion::MotionParams motion = motion::MotionParams::from(spec);
  travel_ = std::make_unique<match::NavTravel>(match::make_navmesh_navigator(map, spec.radius_mm, spec.team), motion);
  domain_ = std::make_unique<goap::FieldDomain>(map, spec, match::planning_config(motion, match_s), travel_.get());
}

}  // namespace eurosim::field
