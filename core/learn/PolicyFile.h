#pragma once
/// Policy files: versioned JSON (`"format": "eurosim-policy", "version": 1`) holding the feature extractor,
/// the weight vectors (or, with `"approximator": "neural"`, the network's hidden sizes, output scale and flat
/// parameters per head), the training parameters, seed, episodes, the maps trained on (name and content
/// hash), the learning curve and the program version. Loading validates like map files do.
#include <optional>
#include <string>
#include <vector>

#include "core/common/AtomicFile.h"
#include "core/common/Diagnostics.h"
#include "core/learn/SarsaTrainer.h"

namespace eurosim::learn {

inline constexpr const char* kPolicyFormat = "eurosim-policy";
inline constexpr int kPolicyVersion = 1;

struct PolicyMapRef {
  std::string name;
  std::string hash;
};

struct Policy {
  FeatureSet features;
  QFunction q;
  std::string params_name;
  SarsaParams params;
  grid::GridRewardConfig rewards;
  std::uint64_t seed = 0;
  int episodes = 0;              ///< episodes trained (may be fewer than asked when training diverged)
  std::vector<PolicyMapRef> maps;
  std::vector<double> curve;
  std::string program_version;
  std::string status = "ok";     ///< "ok" or "diverged"
  std::string message;           ///< why training stopped early
  int select_every = 0;          ///< snapshot selection (TrainConfig::select_every); 0: the last weights
  int selected_episode = 0;      ///< episodes trained by the kept snapshot
  double selected_pf = 0.0;      ///< its mean greedy Pf on the selection maps (field: its mean match score)
  // Field policies ("training" in the file):
  std::vector<std::string> opponents;  ///< the opponents it was trained against ("static", "rival", ...)
  double match_s = 0.0;                ///< the match length it was trained for [Units: s]
  /// Field policies: the frame its features are in. "team": the robot's own (x → W − x and headings mirrored
  /// for green), so one policy plays both colours — what every trainer writes. "yellow": files without the key
  /// (older ones), trained as yellow, where the two frames agree.
  std::string frame = "team";
};

struct PolicyLoadResult {
  std::optional<Policy> policy;
  Diagnostics problems;
  bool ok() const { return policy.has_value(); }
};

PolicyLoadResult parse_policy(const std::string& text);
PolicyLoadResult load_policy_file(const std::string& path);
std::string serialize_policy(const Policy& p);
WriteResult save_policy_file(const std::string& path, const Policy& p);

}  // namespace eurosim::learn
