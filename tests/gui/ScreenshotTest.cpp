// The headless screenshot path end to end: the real map rendered under a (virtual) display, read back from the
// PNG, and checked pixel by pixel at field points computed with the same view the GUI uses.
#include "tests/gui/ScreenshotUtil.h"

namespace eurosim::render {
namespace {

constexpr int kWidth = 1200;
constexpr int kHeight = 800;

/// One run of the screenshot mode on the reference map, and the PNG it wrote.
struct Rendered {
  Map map = load_reference_map();
  TempDir dir;
  std::string error;
  int exit_code = -1;
  Image image;

  Rendered() {
    GuiOptions options;
    options.map = map;
    options.map_path = "eurobot2015.json";
    options.theme_path = EUROSIM_THEME;
    options.screenshot_path = dir.file("board.png");
    options.width_px = kWidth;
    options.height_px = kHeight;
    exit_code = run_gui(options, error);
    if (exit_code != 0) return;
    image = Image::load(options.screenshot_path);
    keep_copy(options.screenshot_path);
  }

  /// With EUROSIM_SCREENSHOT_DIR set (e.g. by CI, to publish it), the PNG is also copied there.
  static void keep_copy(const std::string& png) {
    const char* dir = std::getenv("EUROSIM_SCREENSHOT_DIR");
    if (dir == nullptr || dir[0] == '\0') return;
    std::error_code ec;
    const fs::path target = fs::path(dir) / "eurobot2015-1200x800.png";
    fs::copy_file(png, target, fs::copy_options::overwrite_existing, ec);
    if (ec) ADD_FAILURE() << "cannot copy the screenshot to " << target << ": " << ec.message();
  }
};

/// Renders once for all pixel tests of the suite (when the tests run in one process).
class ScreenshotTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (display_available()) rendered_ = std::make_unique<Rendered>();
  }
  static void TearDownTestSuite() { rendered_.reset(); }

  void SetUp() override {
    REQUIRE_DISPLAY_OR_SKIP();
    ASSERT_EQ(rendered_->exit_code, 0) << rendered_->error;
    ASSERT_NE(rendered_->image.pixels, nullptr) << "the PNG cannot be decoded: " << stbi_failure_reason();
  }

  static const Image& image() { return rendered_->image; }
  static ViewTransform view() { return board_view_for(rendered_->map, kWidth, kHeight); }
  static testing::AssertionResult pixel_at(Vec2 field, Rgba expected) {
    return pixel_is(image(), view(), field, expected);
  }

 private:
  static inline std::unique_ptr<Rendered> rendered_;
};

TEST_F(ScreenshotTest, HasTheRequestedSize) {
  EXPECT_EQ(image().width, kWidth);
  EXPECT_EQ(image().height, kHeight);
}

TEST_F(ScreenshotTest, StandsAreDrawnInSolidTeamColours) {
  EXPECT_TRUE(pixel_at({850, 200}, themed(DrawRole::Stand, Team::Yellow)));
  EXPECT_TRUE(pixel_at({2150, 200}, themed(DrawRole::Stand, Team::Green)));
}

TEST_F(ScreenshotTest, StartingAreasAreDrawnInZoneColours) {
  EXPECT_TRUE(pixel_at({300, 800}, themed(DrawRole::Zone, Team::Yellow)));
  EXPECT_TRUE(pixel_at({2700, 800}, themed(DrawRole::Zone, Team::Green)));
  // Beside the axis y = 1000, where the robots' sensor rays run.
  EXPECT_TRUE(pixel_at({600, 960}, themed(DrawRole::Zone, Team::Yellow))) << "the half-disc of the yellow start";
  EXPECT_TRUE(pixel_at({2400, 960}, themed(DrawRole::Zone, Team::Green))) << "the half-disc of the green start";
}

TEST_F(ScreenshotTest, TableObstaclesAndCommonZoneHaveTheirThemeColours) {
  EXPECT_TRUE(pixel_at({1500, 1000}, themed(DrawRole::Table)));
  EXPECT_TRUE(pixel_at({1100, 300}, themed(DrawRole::Obstacle))) << "the stairs";
  EXPECT_TRUE(pixel_at({1500, 1850}, themed(DrawRole::Zone))) << "the common building area";
  EXPECT_TRUE(pixel_at({-40, 1000}, shipped_theme().background)) << "outside the table";
}

TEST_F(ScreenshotTest, RobotsAreDrawnAtTheirStart) {
  EXPECT_TRUE(pixel_at({250, 1050}, themed(DrawRole::Robot, Team::Yellow)));
  EXPECT_TRUE(pixel_at({2750, 1050}, themed(DrawRole::Opponent, Team::Green)));
}

TEST(ScreenshotErrors, UnwritablePathIsAClearError) {
  REQUIRE_DISPLAY_OR_SKIP();
  TempDir dir;
  GuiOptions options;
  options.map = load_reference_map();
  options.theme_path = EUROSIM_THEME;
  options.screenshot_path = dir.file("missing-folder/board.png");
  options.frames = 1;
  options.width_px = 640;
  options.height_px = 480;
  std::string error;
  EXPECT_EQ(run_gui(options, error), 1);
  EXPECT_NE(error.find("cannot write PNG to " + options.screenshot_path), std::string::npos) << error;
}

TEST(ScreenshotErrors, SizeOutOfRangeIsRejectedBeforeOpeningAWindow) {
  GuiOptions options;
  options.screenshot_path = "unused.png";
  options.width_px = 100;
  std::string error;
  EXPECT_EQ(run_gui(options, error), 1);
  EXPECT_NE(error.find("window size 100x800"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists("unused.png"));
}

}  // namespace
}  // namespace eurosim::render
