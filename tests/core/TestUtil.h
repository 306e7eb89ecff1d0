#pragma once
// Helpers shared by the engine tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/common/AtomicFile.h"
#include "core/world/MapFile.h"

namespace eurosim::test {

inline std::string maps_dir() { return EUROSIM_MAPS_DIR; }
inline std::string data_dir() { return EUROSIM_TEST_DATA_DIR; }

inline std::string read_text(const std::string& path) {
  std::string text;
  std::string error;
  EXPECT_TRUE(read_whole_file(path, text, error)) << path << ": " << error;
  return text;
}

/// Loads a map that must be valid; fails the test with every problem otherwise.
inline Map load_valid(const std::string& path) {
  MapLoadResult r = load_map_file(path);
  std::string problems;
  for (const auto& line : r.problems.format(path)) problems += line + "\n";
  EXPECT_TRUE(r.ok()) << problems;
  return r.ok() ? *r.map : Map{};
}

/// The real 2015 field (maps/eurobot2015.json), loaded once.
inline const Map& eurobot2015() {
  static const Map m = load_valid(maps_dir() + "/eurobot2015.json");
  return m;
}

inline std::string all_problems(const MapLoadResult& r) {
  std::string out;
  for (const auto& line : r.problems.format("map")) out += line + "\n";
  return out;
}

/// A match record without the lines of `topics` (to check a record against a hash pinned before those
/// topics existed).
inline std::string without_topics(const std::string& record, const std::vector<std::string>& topics) {
  std::string out;
  std::size_t from = 0;
  while (from < record.size()) {
    const std::size_t end = std::min(record.find('\n', from), record.size() - 1) + 1;
    const std::string line = record.substr(from, end - from);
    bool drop = false;
    for (const std::string& t : topics) drop = drop || line.find("\"topic\":\"" + t + "\"") != std::string::npos;
    if (!drop) out += line;
    from = end;
  }
  return out;
}

}  // namespace eurosim::test
