// The workbench settings file: the side panel's width is saved and read back, a bad one is an error naming
// the field, and files written before the width was remembered keep loading.
#include <gtest/gtest.h>

#include "core/common/AtomicFile.h"
#include "workbench/Settings.h"

using namespace eurosim;
using namespace eurosim::workbench;

namespace {

std::string settings_file(const std::string& name) { return ::testing::TempDir() + "/eurosim_settings_" + name + ".json"; }

std::string header() { return R"({"format": "eurosim-workbench-settings", "version": 1)"; }

}  // namespace

TEST(WorkbenchSettings, ThePanelWidthRoundTrips) {
  const std::string path = settings_file("width");
  WorkbenchSettings s;
  EXPECT_EQ(s.panel_width_px, kDefaultPanelWidthPx);
  s.panel_width_px = 537.5;
  ASSERT_TRUE(save_settings(path, s).ok);
  WorkbenchSettings back;
  std::string error;
  ASSERT_TRUE(load_settings(path, back, error)) << error;
  EXPECT_EQ(back.panel_width_px, 537.5);
}

TEST(WorkbenchSettings, AnOldFileWithoutThePanelWidthKeepsLoading) {
  const std::string path = settings_file("old");
  ASSERT_TRUE(write_file_atomically(path, header() + R"(, "panel": "plan", "speed": 2})").ok);
  WorkbenchSettings s;
  std::string error;
  ASSERT_TRUE(load_settings(path, s, error)) << error;
  EXPECT_EQ(s.panel, "plan");
  EXPECT_EQ(s.panel_width_px, kDefaultPanelWidthPx);
}

TEST(WorkbenchSettings, ABadPanelWidthIsAnErrorNamingTheField) {
  const std::string path = settings_file("bad");
  for (const std::string value : {"100", "1e9", "\"wide\"", "-420"}) {
    ASSERT_TRUE(write_file_atomically(path, header() + R"(, "panel_width_px": )" + value + "}").ok);
    WorkbenchSettings s;
    std::string error;
    EXPECT_FALSE(load_settings(path, s, error)) << value;
    EXPECT_NE(error.find(path + ": panel_width_px"), std::string::npos) << error;
    EXPECT_EQ(s.panel_width_px, kDefaultPanelWidthPx) << "the defaults after an error";
  }
}
