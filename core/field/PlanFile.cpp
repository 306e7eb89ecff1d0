#include "core/field/PlanFile.h"

#include "core/common/JsonReader.h"
#include "core/learn/LinearQ.h"

namespace eurosim::field {
namespace {

constexpr double kMaxSeconds = 1e6;
constexpr double kMaxPoints = 1e6;

std::optional<goap::ActionKind> kind_named(const std::string& name) {
  for (int k = 0; k < goap::kFieldKindCount; ++k) {
    if (name == learn::kFieldHeadNames[k]) return goap::field_kind(k);
  }
  return std::nullopt;
}

}  // namespace

PlanLoadResult parse_plan(const std::string& text) {
  PlanLoadResult result;
  std::optional<Json> root = parse_json_strict(text, result.problems);
  if (!root) return result;
  JsonReader r(result.problems);
  if (!r.object(*root, "", {"format", "version", "map", "map_hash", "robot", "team", "duration_s", "points", "bound",
                            "optimal", "method", "steps"}) ||
      !r.header(*root, kPlanFormat, kPlanVersion, "plan")) {
    return result;
  }
  PlanFile p;
  p.map = r.required_string(*root, "", "map").value_or("");
  if (const Json* h = JsonReader::optional(*root, "map_hash")) p.map_hash = r.string(*h, "map_hash", true).value_or("");
  p.robot = r.required_string(*root, "", "robot").value_or("");
  if (const Json* t = r.required(*root, "", "team")) {
    if (auto i = r.choice(*t, "team", {"yellow", "green"})) p.team = static_cast<Team>(*i);
  }
  p.duration_s = r.required_number(*root, "", "duration_s", 0.1, 90.0).value_or(90.0);
  if (const Json* v = JsonReader::optional(*root, "points")) p.points = r.number(*v, "points", 0.0, kMaxPoints).value_or(0.0);
  if (const Json* v = JsonReader::optional(*root, "bound")) p.bound = r.number(*v, "bound", 0.0, kMaxPoints).value_or(0.0);
  if (const Json* v = JsonReader::optional(*root, "optimal")) p.optimal = r.boolean(*v, "optimal").value_or(false);
  if (const Json* v = JsonReader::optional(*root, "method")) p.method = r.string(*v, "method", true).value_or("");
  const Json* steps = r.required(*root, "", "steps");
  if (steps && r.array(*steps, "steps")) {
    for (std::size_t i = 0; i < steps->size(); ++i) {
      const std::string path = index_path("steps", i);
      const Json& s = (*steps)[i];
      if (!r.object(s, path, {"action", "target", "start_s", "duration_s", "points"})) continue;
      PlanFileStep step;
      step.action = r.required_string(s, path, "action").value_or("");
      if (!step.action.empty() && !kind_named(step.action)) {
        std::string names;
        for (const char* n : learn::kFieldHeadNames) names += std::string(names.empty() ? "" : ", ") + n;
        r.error(join_path(path, "action"), "expected one of " + names + ", got " + describe_json(s["action"]));
      }
      step.target = r.required_string(s, path, "target").value_or("");
      if (const Json* v = JsonReader::optional(s, "start_s")) step.start_s = r.number(*v, join_path(path, "start_s"), 0.0, kMaxSeconds).value_or(0.0);
      if (const Json* v = JsonReader::optional(s, "duration_s")) step.duration_s = r.number(*v, join_path(path, "duration_s"), 0.0, kMaxSeconds).value_or(0.0);
      if (const Json* v = JsonReader::optional(s, "points")) step.points = r.number(*v, join_path(path, "points"), 0.0, kMaxPoints).value_or(0.0);
      p.steps.push_back(step);
    }
  }
  if (result.problems.empty()) result.plan = std::move(p);
  return result;
}

PlanLoadResult load_plan_file(const std::string& path) {
  PlanLoadResult failed;
  const std::optional<std::string> text = read_input_file(path, failed.problems, kMaxPlanFileBytes);
  return text ? parse_plan(*text) : failed;
}

std::string serialize_plan(const PlanFile& p) {
  nlohmann::ordered_json j;
  j["format"] = kPlanFormat;
  j["version"] = kPlanVersion;
  j["map"] = p.map;
  j["map_hash"] = p.map_hash;
  j["robot"] = p.robot;
  j["team"] = to_string(p.team);
  j["duration_s"] = p.duration_s;
  j["points"] = p.points;
  j["bound"] = p.bound;
  j["optimal"] = p.optimal;
  if (!p.method.empty()) j["method"] = p.method;
  j["steps"] = nlohmann::ordered_json::array();
  for (const PlanFileStep& s : p.steps) {
    j["steps"].push_back({{"action", s.action}, {"target", s.target}, {"start_s", s.start_s},
                          {"duration_s", s.duration_s}, {"points", s.points}});
  }
  return j.dump(2) + "\n";
}

WriteResult save_plan_file(const std::string& path, const PlanFile& p) { return write_file_atomically(path, serialize_plan(p)); }

PlanFile make_plan_file(const goap::FieldDomain& domain, const std::string& map_hash, const std::vector<goap::PlanStep>& steps) {
  PlanFile p;
  p.map = domain.map().name;
  p.map_hash = map_hash;
  p.robot = domain.robot().name;
  p.team = domain.robot().team;
  p.duration_s = domain.config().match_s;
  for (const goap::PlanStep& s : steps) {
    p.steps.push_back({goap::file_name(s.action.kind), s.target, s.start_time, s.duration, s.reward});
    p.points += s.reward;
  }
  return p;
}

std::optional<std::vector<goap::PlanAction>> resolve_plan(const PlanFile& p, const goap::FieldDomain& domain,
                                                          Diagnostics& problems) {
  std::vector<goap::PlanAction> out;
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const std::string path = index_path("steps", i);
    const std::optional<goap::ActionKind> kind = kind_named(p.steps[i].action);
    if (!kind) {
      problems.add(join_path(path, "action"), "unknown action type " + describe_json(Json(p.steps[i].action)));
      continue;
    }
    int found = -1;
    for (int t = 0; t < domain.target_count(*kind) && found < 0; ++t) {
      if (domain.target({*kind, t}).name == p.steps[i].target) found = t;
    }
    if (found < 0) {
      problems.add(join_path(path, "target"), "robot " + describe_json(Json(domain.robot().name)) + " has no " +
                                                  p.steps[i].action + " target called " + describe_json(Json(p.steps[i].target)) +
                                                  " on this map");
      continue;
    }
    out.push_back({*kind, found});
  }
  if (!problems.empty()) return std::nullopt;
  return out;
}

}  // namespace eurosim::field
