#include "core/learn/PolicyFile.h"


#include "core/common/JsonReader.h"

namespace eurosim::learn {
namespace {

/// The weight keys of a policy: "all" for single weights, else one per action type of its domain.
std::vector<std::string> head_keys(WeightsMode mode, bool field) {
  if (mode == WeightsMode::Single) return {"all"};
  if (!field) return {"pick_box", "deliver"};
  return std::vector<std::string>(std::begin(kFieldHeadNames), std::end(kFieldHeadNames));
}

Json weights_json(const Eigen::VectorXd& w) {
  Json a = Json::array();
  for (int i = 0; i < w.size(); ++i) a.push_back(w[i]);
  return a;
}

class PolicyParser {
 public:
  explicit PolicyParser(JsonReader& r) : r_(r) {}

  std::optional<Policy> parse(const Json& root) {
    if (!r_.object(root, "", {"format", "version", "program_version", "features", "feature_names", "weights_mode",
                              "weights", "params", "rewards", "seed", "episodes", "maps", "learning_curve",
                              "status", "message", "approximator", "network", "selection", "training", "frame"})) {
      return std::nullopt;
    }
    if (!r_.header(root, kPolicyFormat, kPolicyVersion, "policy")) return std::nullopt;
    Policy p;
    if (!features(root, p)) return std::nullopt;
    weights(root, p);
    params(root, p);
    metadata(root, p);
    return p;
  }

 private:
  bool features(const Json& root, Policy& p) {
    auto spec = r_.required_string(root, "", "features");
    if (!spec) return false;
    std::string error;
    auto set = parse_feature_set(*spec, error);
    if (!set) {
      r_.error("features", error);
      return false;
    }
    p.features = *set;
    const Json* names = r_.required(root, "", "feature_names");
    if (names && r_.array(*names, "feature_names")) {
      if (static_cast<int>(names->size()) != set->size()) {
        r_.error("feature_names", "expected " + std::to_string(set->size()) + " names for \"" + *spec + "\", got " +
                                      std::to_string(names->size()));
        return false;
      }
      for (std::size_t i = 0; i < names->size(); ++i) {
        const std::string want = to_string(set->features[i]);
        if (!(*names)[i].is_string() || (*names)[i].get<std::string>() != want) {
          r_.error(index_path("feature_names", i), "expected \"" + want + "\", got " + describe_json((*names)[i]));
        }
      }
    }
    return true;
  }

  void weights(const Json& root, Policy& p) {
    const Json* mode = r_.required(root, "", "weights_mode");
    WeightsMode wm = WeightsMode::Single;
    if (mode) {
      if (auto m = r_.choice(*mode, "weights_mode", {"single", "per-action"})) wm = static_cast<WeightsMode>(*m);
    }
    // Linear unless the file says otherwise (files from before the network have no "approximator").
    Approximator approx = Approximator::Linear;
    if (const Json* a = JsonReader::optional(root, "approximator")) {
      if (auto k = r_.choice(*a, "approximator", {"linear", "neural"})) approx = static_cast<Approximator>(*k);
    }
    // A field policy (field features) has one head per field action type: a file that leaves one out is
    // rejected with the type's name (weights.climb: required), so that every candidate has a value.
    const bool field = is_field_set(p.features);
    const int types = field ? kFieldActionTypes : kGridActionTypes;
    if (approx == Approximator::Linear) {
      if (JsonReader::optional(root, "network")) r_.error("network", "only used with \"approximator\": \"neural\"");
      p.q = QFunction(p.features.size(), wm, types);
    } else {
      std::vector<int> hidden;
      double scale = 1.0;
      if (!network(root, hidden, scale)) return;
      p.q = QFunction::neural(p.features.size(), wm, hidden, scale, 0, types);
    }
    const Json* w = r_.required(root, "", "weights");
    const std::vector<std::string> keys = head_keys(wm, field);
    if (!w || !w->is_object()) {
      if (w) r_.error("weights", "expected an object, got " + describe_json(*w));
      return;
    }
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const std::string path = join_path("weights", keys[k]);
      const Json* v = r_.required(*w, "weights", keys[k].c_str());
      if (!v || !r_.array(*v, path)) continue;
      const std::size_t want = static_cast<std::size_t>(p.q.parameter_count());
      if (v->size() != want) {
        r_.error(path, approx == Approximator::Linear
                           ? "expected " + std::to_string(want) + " weights (bias + " + std::to_string(want - 1) +
                                 " features), got " + std::to_string(v->size())
                           : "expected " + std::to_string(want) + " network parameters (" +
                                 std::to_string(p.features.size()) + " inputs, hidden " + p.q.network().describe() +
                                 "), got " + std::to_string(v->size()));
        continue;
      }
      for (std::size_t i = 0; i < v->size(); ++i) {
        if (auto x = r_.number((*v)[i], index_path(path, i), -1e12, 1e12)) p.q.parameters()[k][static_cast<int>(i)] = *x;
      }
    }
    for (const auto& item : w->items()) {
      if (std::find(keys.begin(), keys.end(), item.key()) == keys.end()) {
        r_.error(join_path("weights", item.key()), std::string("not used with weights_mode \"") + to_string(wm) + "\"" +
                                                       (field ? " on the field" : " on the grid"));
      }
    }
  }

  bool network(const Json& root, std::vector<int>& hidden, double& scale) {
    const Json* n = r_.required(root, "", "network");
    if (!n || !r_.object(*n, "network", {"hidden", "activation", "output_scale"})) return false;
    if (auto act = r_.required_string(*n, "network", "activation"); act && *act != "tanh") {
      r_.error("network.activation", "expected \"tanh\", got \"" + *act + "\"");
    }
    scale = r_.required_number(*n, "network", "output_scale", 1e-6, 1e9).value_or(0.0);
    const Json* h = r_.required(*n, "network", "hidden");
    if (!h || !r_.array(*h, "network.hidden")) return false;
    if (h->empty() || h->size() > static_cast<std::size_t>(kMaxHiddenLayers)) {
      r_.error("network.hidden", "expected 1 to " + std::to_string(kMaxHiddenLayers) + " hidden layer sizes, got " +
                                     std::to_string(h->size()));
      return false;
    }
    bool ok = scale > 0.0;
    for (std::size_t i = 0; i < h->size(); ++i) {
      auto units = r_.integer((*h)[i], index_path("network.hidden", i), 1, kMaxHiddenUnits);
      if (units) {
        hidden.push_back(*units);
      } else {
        ok = false;
      }
    }
    return ok;
  }

  void params(const Json& root, Policy& p) {
    const Json* pj = r_.required(root, "", "params");
    if (pj && r_.object(*pj, "params", {"preset", "alpha", "gamma", "rho", "alpha_decay", "lambda", "traces",
                                               "rho_decay", "normalised_step", "delta_clip"})) {
      p.params_name = r_.required_string(*pj, "params", "preset").value_or("");
      p.params.alpha = r_.required_number(*pj, "params", "alpha", 0.0, 1e6).value_or(0.0);
      p.params.gamma = r_.required_number(*pj, "params", "gamma", 0.0, 1.0).value_or(0.0);
      p.params.rho = r_.required_number(*pj, "params", "rho", 0.0, 1.0).value_or(0.0);
      p.params.alpha_decay = r_.required_number(*pj, "params", "alpha_decay", 0.0, 1e6).value_or(0.0);
      // SARSA(λ): absent in SARSA(0) policies (and in files older than the traces).
      if (const Json* l = JsonReader::optional(*pj, "lambda")) p.params.lambda = r_.number(*l, "params.lambda", 0.0, 1.0).value_or(0.0);
      if (const Json* t = JsonReader::optional(*pj, "traces")) {
        if (auto k = r_.choice(*t, "params.traces", {"replacing", "accumulating"})) p.params.traces = static_cast<Traces>(*k);
      }
      // Stabilisers: absent when off.
      if (const Json* v = JsonReader::optional(*pj, "rho_decay")) p.params.rho_decay = r_.number(*v, "params.rho_decay", 0.0, 1e6).value_or(0.0);
      if (const Json* v = JsonReader::optional(*pj, "delta_clip")) p.params.delta_clip = r_.number(*v, "params.delta_clip", 0.0, 1e9).value_or(0.0);
      if (const Json* v = JsonReader::optional(*pj, "normalised_step")) {
        if (v->is_boolean()) p.params.normalised_step = v->get<bool>();
        else r_.error("params.normalised_step", "expected true or false, got " + describe_json(*v));
      }
    }
    if (const Json* rw = JsonReader::optional(root, "rewards")) {
      if (r_.object(*rw, "rewards", {"crash_penalty", "full_stand_bonus"})) {
        p.rewards.crash_penalty = r_.required_number(*rw, "rewards", "crash_penalty", -1e9, 0.0).value_or(0.0);
        p.rewards.full_stand_bonus = r_.required_number(*rw, "rewards", "full_stand_bonus", 0.0, 1e9).value_or(0.0);
      }
    }
  }

  void metadata(const Json& root, Policy& p) {
    p.frame = "yellow";  // files from before team frames
    if (const Json* f = JsonReader::optional(root, "frame")) {
      if (!is_field_set(p.features)) {
        r_.error("frame", "only field policies have a frame");
      } else if (auto i = r_.choice(*f, "frame", {"team", "yellow"})) {
        p.frame = *i == 0 ? "team" : "yellow";
      }
    }
    if (const Json* s = r_.required(root, "", "seed")) {
      if (s->is_number_unsigned() || (s->is_number_integer() && s->get<long long>() >= 0)) {
        p.seed = s->get<std::uint64_t>();
      } else {
        r_.error("seed", "expected a non-negative integer, got " + describe_json(*s));
      }
    }
    p.episodes = r_.required_integer(root, "", "episodes", 0, 1000000000).value_or(0);
    p.program_version = r_.required_string(root, "", "program_version").value_or("");
    if (const Json* maps = r_.required(root, "", "maps"); maps && r_.array(*maps, "maps")) {
      for (std::size_t i = 0; i < maps->size(); ++i) {
        const std::string path = index_path("maps", i);
        if (!r_.object((*maps)[i], path, {"name", "hash"})) continue;
        p.maps.push_back({r_.required_string((*maps)[i], path, "name").value_or(""),
                          r_.required_string((*maps)[i], path, "hash").value_or("")});
      }
    }
    if (const Json* c = JsonReader::optional(root, "learning_curve"); c && r_.array(*c, "learning_curve")) {
      for (std::size_t i = 0; i < c->size(); ++i) {
        if (auto v = r_.number((*c)[i], index_path("learning_curve", i), -1e12, 1e12)) p.curve.push_back(*v);
      }
    }
    if (const Json* s = JsonReader::optional(root, "status")) {
      if (auto st = r_.choice(*s, "status", {"ok", "diverged"})) p.status = *st == 0 ? "ok" : "diverged";
    }
    if (const Json* m = JsonReader::optional(root, "message")) p.message = r_.string(*m, "message", true).value_or("");
    const bool field = is_field_set(p.features);
    const char* selected = field ? "score" : "pf";  // a field policy is selected by its match score
    if (const Json* sel = JsonReader::optional(root, "selection");
        sel && r_.object(*sel, "selection", {"every", "episode", field ? "score" : "pf"})) {
      p.select_every = r_.required_integer(*sel, "selection", "every", 1, 1000000000).value_or(0);
      p.selected_episode = r_.required_integer(*sel, "selection", "episode", 0, 1000000000).value_or(0);
      p.selected_pf = r_.required_number(*sel, "selection", selected, -1e12, 1e12).value_or(0.0);
    }
    if (const Json* t = JsonReader::optional(root, "training")) {
      if (!field) r_.error("training", "only field policies (field features) say what they were trained against");
      if (r_.object(*t, "training", {"opponents", "match_s"})) {
        p.match_s = r_.required_number(*t, "training", "match_s", 0.1, 90.0).value_or(0.0);
        const Json* o = r_.required(*t, "training", "opponents");
        if (o && r_.array(*o, "training.opponents", 1)) {
          for (std::size_t i = 0; i < o->size(); ++i) {
            const auto k = r_.choice((*o)[i], index_path("training.opponents", i), {"static", "patrol", "random", "rival"});
            if (k) p.opponents.push_back(std::vector<std::string>{"static", "patrol", "random", "rival"}[*k]);
          }
        }
      }
    }
  }

  JsonReader& r_;
};

}  // namespace

PolicyLoadResult parse_policy(const std::string& text) {
  PolicyLoadResult result;
  std::optional<Json> root = parse_json_strict(text, result.problems);
  if (!root) return result;
  JsonReader reader(result.problems);
  std::optional<Policy> p = PolicyParser(reader).parse(*root);
  if (p && result.problems.empty()) result.policy = std::move(p);
  return result;
}

PolicyLoadResult load_policy_file(const std::string& path) {
  PolicyLoadResult failed;
  const std::optional<std::string> text = read_input_file(path, failed.problems, kMaxPolicyFileBytes);
  return text ? parse_policy(*text) : failed;
}

std::string serialize_policy(const Policy& p) {
  nlohmann::ordered_json j;
  j["format"] = kPolicyFormat;
  j["version"] = kPolicyVersion;
  j["program_version"] = p.program_version;
  j["features"] = p.features.name;
  j["feature_names"] = nlohmann::ordered_json::array();
  for (Feature f : p.features.features) j["feature_names"].push_back(to_string(f));
  if (p.q.approximator() == Approximator::Neural) {  // linear policies keep the format they always had
    j["approximator"] = to_string(p.q.approximator());
    j["network"] = {{"hidden", p.q.network().hidden()}, {"activation", "tanh"}, {"output_scale", p.q.output_scale()}};
  }
  j["weights_mode"] = to_string(p.q.mode());
  const std::vector<std::string> keys = head_keys(p.q.mode(), is_field_set(p.features));
  for (std::size_t k = 0; k < keys.size(); ++k) j["weights"][keys[k]] = weights_json(p.q.parameters()[k]);
  j["params"] = {{"preset", p.params_name}, {"alpha", p.params.alpha}, {"gamma", p.params.gamma},
                 {"rho", p.params.rho}, {"alpha_decay", p.params.alpha_decay}};
  if (p.params.lambda != 0.0) {  // SARSA(0) policies keep the format they always had
    j["params"]["lambda"] = p.params.lambda;
    j["params"]["traces"] = to_string(p.params.traces);
  }
  if (p.params.rho_decay != 0.0) j["params"]["rho_decay"] = p.params.rho_decay;
  if (p.params.normalised_step) j["params"]["normalised_step"] = true;
  if (p.params.delta_clip != 0.0) j["params"]["delta_clip"] = p.params.delta_clip;
  j["rewards"] = {{"crash_penalty", p.rewards.crash_penalty}, {"full_stand_bonus", p.rewards.full_stand_bonus}};
  j["seed"] = p.seed;
  j["episodes"] = p.episodes;
  j["maps"] = nlohmann::ordered_json::array();
  for (const PolicyMapRef& m : p.maps) j["maps"].push_back({{"name", m.name}, {"hash", m.hash}});
  j["learning_curve"] = p.curve;
  j["status"] = p.status;
  if (!p.message.empty()) j["message"] = p.message;
  const bool field = is_field_set(p.features);
  if (p.select_every > 0) {
    j["selection"] = {{"every", p.select_every}, {"episode", p.selected_episode}, {field ? "score" : "pf", p.selected_pf}};
  }
  if (field && !p.opponents.empty()) j["training"] = {{"opponents", p.opponents}, {"match_s", p.match_s}};
  if (field) j["frame"] = p.frame;
  return j.dump(2) + "\n";
}

WriteResult save_policy_file(const std::string& path, const Policy& p) {
  return write_file_atomically(path, serialize_policy(p));
}

}  // namespace eurosim::learn
