// Every file in tests/data/bad_maps must be rejected with a message that names the offending field.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/core/TestUtil.h"
#include "core/world/MapFile.h"

using namespace eurosim;

namespace {

struct BadMap {
  std::string file;
  std::string where;
  std::string what;
};

std::vector<BadMap> bad_maps() {
  const auto expected = nlohmann::json::parse(test::read_text(test::data_dir() + "/bad_maps_expected.json"));
  std::vector<BadMap> out;
  for (const auto& item : expected.items()) {
    out.push_back({item.key(), item.value()["where"].get<std::string>(), item.value()["what"].get<std::string>()});
  }
  return out;
}

}  // namespace

TEST(BadMaps, AtLeastTwentyMalformedFilesAreCovered) {
  const auto cases = bad_maps();
  EXPECT_GE(cases.size(), 20u);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::data_dir() + "/bad_maps")) {
    ++files;
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(std::any_of(cases.begin(), cases.end(), [&](const BadMap& b) { return b.file == name; }))
        << name << " has no expectation in bad_maps_expected.json";
  }
  EXPECT_EQ(files, cases.size());
}

TEST(BadMaps, EachIsRejectedWithItsPathAndReason) {
  for (const BadMap& b : bad_maps()) {
    SCOPED_TRACE(b.file);
    MapLoadResult r = load_map_file(test::data_dir() + "/bad_maps/" + b.file);
    ASSERT_FALSE(r.ok());
    ASSERT_FALSE(r.problems.empty());
    const bool found = std::any_of(r.problems.items().begin(), r.problems.items().end(), [&](const Diagnostic& d) {
      return d.where == b.where && d.what.find(b.what) != std::string::npos;
    });
    EXPECT_TRUE(found) << "expected \"" << b.where << ": ..." << b.what << "...\", got:\n" << test::all_problems(r);
  }
}

TEST(BadMaps, TheValidBasesOfTheBadMapsLoad) {
  test::load_valid(test::data_dir() + "/tiny_field.json");
  test::load_valid(test::data_dir() + "/tiny_grid.json");
}
