#pragma once
/// Plan files (`"format": "eurosim-plan", "version": 1`): a field plan of one robot as `eurosim solve`
/// writes it and `eurosim sim --plan` plays it — the map it was made for (name and content hash), the
/// robot and its team, the match length, the points and bound the solver reported, and the steps with their
/// action type, target and the planner's times. Loading validates like map files do; the steps are then
/// resolved against the field domain of the map they are played on.
#include <optional>
#include <string>
#include <vector>

#include "core/common/AtomicFile.h"
#include "core/common/Diagnostics.h"
#include "core/goap/FieldDomain.h"
#include "core/goap/Planner.h"

namespace eurosim::field {

inline constexpr const char* kPlanFormat = "eurosim-plan";
inline constexpr int kPlanVersion = 1;

struct PlanFileStep {
  std::string action;      ///< action type as in policy files: "pick_stand", "build_spotlight", ...
  std::string target;      ///< the element's or zone's id
  double start_s = 0.0;    ///< [Units: s]
  double duration_s = 0.0; ///< [Units: s]
  double points = 0.0;
};

struct PlanFile {
  std::string map;           ///< the map's name
  std::string map_hash;      ///< content hash of the canonical map text (core/common/Hash.h)
  std::string robot;         ///< the robot's id in the map
  Team team = Team::Yellow;
  double duration_s = 90.0;  ///< match length the plan was made for [Units: s]
  double points = 0.0;       ///< the plan's points in the planning model
  double bound = 0.0;        ///< no plan of the model scores more
  bool optimal = false;
  std::string method;        ///< how it was found ("beam + branch and bound")
  std::vector<PlanFileStep> steps;
};

struct PlanLoadResult {
  std::optional<PlanFile> plan;
  Diagnostics problems;
  bool ok() const { return plan.has_value(); }
};

PlanLoadResult parse_plan(const std::string& text);
PlanLoadResult load_plan_file(const std::string& path);
std::string serialize_plan(const PlanFile& p);
WriteResult save_plan_file(const std::string& path, const PlanFile& p);

/// The plan file of `steps` for `domain`'s robot.
PlanFile make_plan_file(const goap::FieldDomain& domain, const std::string& map_hash, const std::vector<goap::PlanStep>& steps);

/// The steps' actions on `domain`, or nullopt with every step whose action type or target the domain does
/// not have in `problems` (`steps[3].target: ...`).
std::optional<std::vector<goap::PlanAction>> resolve_plan(const PlanFile& p, const goap::FieldDomain& domain,
                                                          Diagnostics& problems);

}  // namespace eurosim::field
