// Replays the fuzz targets' committed seed corpora (tests/fuzz/corpus/TARGET) and the inputs that once broke
// a target (tests/fuzz/regressions/TARGET) through the same checks libFuzzer runs, in every build — the
// sanitizer build included — so a fixed crash stays fixed.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/core/TestUtil.h"
#include "tests/fuzz/FuzzTargets.h"

namespace {
namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& folder, const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(EUROSIM_FUZZ_DIR) / folder / target;
  if (!fs::is_directory(dir)) return out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void replay(const std::string& folder, std::size_t min_inputs) {
  for (const eurosim::fuzz::Target& t : eurosim::fuzz::targets()) {
    const std::vector<fs::path> files = inputs(folder, t.name);
    EXPECT_GE(files.size(), min_inputs) << folder << "/" << t.name;
    for (const fs::path& f : files) {
      const std::string input = eurosim::test::read_text(f.string());
      EXPECT_EQ(t.check(input), "") << f;
    }
  }
}

}  // namespace

TEST(FuzzCorpus, EverySeedPassesItsTarget) { replay("corpus", 2); }

TEST(FuzzCorpus, EveryRegressionInputPassesItsTarget) { replay("regressions", 0); }

TEST(FuzzCorpus, GarbageIsRejectedWithAMessageNotReportedAsBroken) {
  // A check that cannot fail proves nothing: an empty input and plain garbage are rejected with a message,
  // never reported as a broken property; and the targets see the inputs they are meant for.
  for (const eurosim::fuzz::Target& t : eurosim::fuzz::targets()) {
    EXPECT_EQ(t.check(""), "") << t.name;
    EXPECT_EQ(t.check(std::string("\0\xff{[\"", 5)), "") << t.name;
  }
  const std::string map = eurosim::test::read_text(EUROSIM_MAPS_DIR "/thesis/small_1.json");
  EXPECT_EQ(eurosim::fuzz::map_file(map), "");
  EXPECT_EQ(eurosim::fuzz::telemetry_message(std::string("pose\0{\"v\":1,\"robot\":\"main\",\"x_mm\":1,\"y_mm\":2,"
                                                         "\"theta_rad\":0}\0" "1.5", 60)),
            "");
}
