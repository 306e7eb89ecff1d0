// Policy files: exact round trip and validation of bad files.
#include <gtest/gtest.h>

#include "core/learn/PolicyFile.h"

using namespace eurosim;
using namespace eurosim::learn;

namespace {

Policy sample(WeightsMode mode) {
  std::string error;
  Policy p;
  p.features = *parse_feature_set("ActionStates+StaticThreat", error);
  p.q = QFunction(p.features.size(), mode);
  for (auto& w : p.q.parameters()) {
    for (int i = 0; i < w.size(); ++i) w[i] = 0.1 * i - 1.0 / 3.0;
  }
  p.params_name = "normal";
  p.params = *find_params_preset("normal");
  p.seed = 12345678901234567ULL;
  p.episodes = 30000;
  p.maps = {{"medium_1", "0123456789abcdef"}};
  p.curve = {1.5, 2.25};
  p.program_version = "0.1.0";
  return p;
}

std::string all(const PolicyLoadResult& r) {
  std::string s;
  for (const auto& l : r.problems.format("p.json")) s += l + "\n";
  return s;
}

}  // namespace

TEST(PolicyFile, RoundTripIsExact) {
  for (WeightsMode mode : {WeightsMode::Single, WeightsMode::PerAction}) {
    const Policy p = sample(mode);
    const std::string text = serialize_policy(p);
    PolicyLoadResult r = parse_policy(text);
    ASSERT_TRUE(r.ok()) << all(r);
    EXPECT_EQ(serialize_policy(*r.policy), text);
    EXPECT_EQ(r.policy->q.parameters(), p.q.parameters());
    EXPECT_EQ(r.policy->seed, p.seed);
  }
}

TEST(PolicyFile, BadFilesNameTheProblem) {
  const std::string good = serialize_policy(sample(WeightsMode::Single));
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  struct Case {
    std::string text;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"{", "byte 1: invalid JSON"},
      {with("\"eurosim-policy\"", "\"eurosim-map\""), "format: expected \"eurosim-policy\""},
      {with("\"version\": 1", "\"version\": 7"), "version: unsupported policy version 7"},
      {with("\"ActionStates+StaticThreat\"", "\"Magic\""), "features: expected a base extractor"},
      {with("\"PosNorth\"", "\"PosUp\""), "feature_names[0]: expected \"PosNorth\", got \"PosUp\""},
      {with("\"single\"", "\"both\""), "weights_mode: expected one of single, per-action"},
      {with("\"single\"", "\"per-action\""), "weights.pick_box: missing required key"},
      {with("\"all\": [\n", "\"all\": [\n      \"x\",\n"), "weights.all: expected 13 weights"},
      {with("\"gamma\": 0.6", "\"gamma\": 1.5"), "params.gamma: expected a number in [0, 1], got 1.5"},
      {with("\"seed\": 12345678901234567", "\"seed\": -4"), "seed: expected a non-negative integer"},
      {with("\"episodes\": 30000", "\"episodes\": \"many\""), "episodes: expected an integer"},
      {with("\"status\": \"ok\"", "\"status\": \"great\""), "status: expected one of ok, diverged"},
      {with("\"format\"", "\"colour\": 1, \"format\""), "colour: unknown key"},
  };
  for (const Case& c : cases) {
    PolicyLoadResult r = parse_policy(c.text);
    EXPECT_FALSE(r.ok()) << c.expect;
    EXPECT_NE(all(r).find(c.expect), std::string::npos) << "expected \"" << c.expect << "\" in\n" << all(r);
  }
}

TEST(PolicyFile, SarsaLambdaParametersRoundTripAndSarsaZeroFilesStayAsTheyWere) {
  Policy p = sample(WeightsMode::PerAction);
  EXPECT_EQ(serialize_policy(p).find("lambda"), std::string::npos);  // SARSA(0): the format it always had
  p.params.lambda = 0.7;
  p.params.traces = Traces::Accumulating;
  const std::string text = serialize_policy(p);
  const PolicyLoadResult r = parse_policy(text);
  ASSERT_TRUE(r.ok()) << all(r);
  EXPECT_EQ(r.policy->params.lambda, 0.7);
  EXPECT_EQ(r.policy->params.traces, Traces::Accumulating);
  EXPECT_EQ(serialize_policy(*r.policy), text);

  std::string bad = text;
  bad.replace(bad.find("\"accumulating\""), 14, "\"dutch\"");
  const std::size_t lambda = bad.find("0.7", bad.find("\"lambda\""));
  bad.replace(lambda, 3, "1.5");
  const PolicyLoadResult rb = parse_policy(bad);
  EXPECT_FALSE(rb.ok());
  EXPECT_NE(all(rb).find("params.traces"), std::string::npos) << all(rb);
  EXPECT_NE(all(rb).find("params.lambda"), std::string::npos) << all(rb);
}

TEST(PolicyFile, FieldPoliciesSayTheirFrameAndOlderFilesLoadAsYellowFrame) {
  const PolicyLoadResult shipped =
      load_policy_file(std::string(EUROSIM_TEST_DATA_DIR) + "/../../assets/policies/default.json");
  ASSERT_TRUE(shipped.ok()) << all(shipped);
  EXPECT_EQ(shipped.policy->frame, "team");
  const std::string text = serialize_policy(*shipped.policy);
  ASSERT_NE(text.find("\"frame\": \"team\""), std::string::npos);
  // Without the key (a file written before frames): the yellow frame, and written back as such.
  std::string older = text;
  older.replace(older.find(",\n  \"frame\": \"team\""), std::string(",\n  \"frame\": \"team\"").size(), "");
  const PolicyLoadResult old = parse_policy(older);
  ASSERT_TRUE(old.ok()) << all(old);
  EXPECT_EQ(old.policy->frame, "yellow");
  EXPECT_NE(serialize_policy(*old.policy).find("\"frame\": \"yellow\""), std::string::npos);
  std::string bad = text;
  bad.replace(bad.find("\"frame\": \"team\""), std::string("\"frame\": \"team\"").size(), "\"frame\": \"blue\"");
  const PolicyLoadResult wrong = parse_policy(bad);
  EXPECT_FALSE(wrong.ok());
  EXPECT_NE(all(wrong).find("frame"), std::string::npos) << all(wrong);
  // Grid policies have no frame.
  std::string grid = serialize_policy(sample(WeightsMode::Single));
  grid.insert(grid.rfind('}'), ",\n  \"frame\": \"team\"\n");
  const PolicyLoadResult g = parse_policy(grid);
  EXPECT_FALSE(g.ok());
  EXPECT_NE(all(g).find("frame: only field policies have a frame"), std::string::npos) << all(g);
}
