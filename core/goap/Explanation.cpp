#include "core/goap/Explanation.h"

namespace eurosim::goap {

PlanExplanation explain(const Domain& domain, const ActionRater& rater, const WorldState& start, const PlanResult& plan) {
  PlanExplanation e;
  e.status = plan.status;
  e.stats = plan.stats;
  WorldState s = start;
  std::vector<PlanAction> candidates;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    DecisionExplanation d;
    d.step = static_cast<int>(i) + 1;
    d.time = s.time;
    d.carried = s.carried;
    domain.candidates(s, candidates);
    for (PlanAction a : candidates) {
      CandidateExplanation c;
      c.action = a;
      c.target = domain.target_name(a);
      c.duration = domain.duration(s, a);
      rater.terms(s, a, c.bias, c.terms);
      c.q = rater.q(s, a);
      c.chosen = a == plan.steps[i].action;
      if (c.chosen) d.chosen = static_cast<int>(d.candidates.size());
      d.candidates.push_back(std::move(c));
    }
    e.decisions.push_back(std::move(d));
    domain.apply(s, plan.steps[i].action);
  }
  return e;
}

nlohmann::ordered_json to_json(const PlanExplanation& e) {
  nlohmann::ordered_json j;
  j["status"] = to_string(e.status);
  j["search"] = {{"expanded", e.stats.expanded}, {"generated", e.stats.generated}, {"reused", e.stats.reused},
                 {"seconds", e.search_seconds}};
  j["decisions"] = nlohmann::ordered_json::array();
  for (const DecisionExplanation& d : e.decisions) {
    nlohmann::ordered_json dj{{"step", d.step}, {"time", d.time}, {"carried", d.carried}, {"chosen", d.chosen}};
    dj["candidates"] = nlohmann::ordered_json::array();
    for (const CandidateExplanation& c : d.candidates) {
      nlohmann::ordered_json cj{{"action", to_string(c.action.kind)}, {"target", c.target}, {"duration", c.duration},
                                {"q", c.q}, {"bias", c.bias}, {"chosen", c.chosen}};
      cj["features"] = nlohmann::ordered_json::array();
      for (const ActionRater::Term& t : c.terms) {
        cj["features"].push_back({{"name", t.feature}, {"value", t.value}, {"weight", t.weight}, {"contribution", t.contribution}});
      }
      dj["candidates"].push_back(cj);
    }
    j["decisions"].push_back(dj);
  }
  return j;
}

}  // namespace eurosim::goap
