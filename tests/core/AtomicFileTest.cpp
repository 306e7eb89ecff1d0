#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "tests/core/TestUtil.h"
#include "core/world/MapFile.h"

using namespace eurosim;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("eurosim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool crash_before_rename(const std::string&) { return false; }

}  // namespace

TEST(AtomicFile, WritesAndReplaces) {
  const fs::path dir = fresh_dir("atomic_write");
  const std::string path = (dir / "a.txt").string();
  ASSERT_TRUE(write_file_atomically(path, "one").ok);
  ASSERT_TRUE(write_file_atomically(path, "two").ok);
  EXPECT_EQ(test::read_text(path), "two");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);  // no temporary left
  fs::remove_all(dir);
}

TEST(AtomicFile, FailureBetweenWriteAndRenameKeepsThePreviousFile) {
  const fs::path dir = fresh_dir("atomic_crash");
  const std::string path = (dir / "map.json").string();
  const Map map = test::load_valid(test::maps_dir() + "/eurobot2015.json");
  ASSERT_TRUE(save_map_file(path, map).ok);
  const std::string before = test::read_text(path);

  Map changed = map;
  changed.name = "changed";
  const WriteResult r = write_file_atomically(path, serialize_map(changed), crash_before_rename);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("interrupted before rename"), std::string::npos) << r.error;
  EXPECT_EQ(test::read_text(path), before);
  EXPECT_TRUE(load_map_file(path).ok());
  fs::remove_all(dir);
}

TEST(AtomicFile, UnwritableFolderIsAnErrorNamingThePath) {
  const WriteResult r = write_file_atomically("/nonexistent-folder/x.json", "{}");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("/nonexistent-folder/x.json"), std::string::npos) << r.error;
}
