// The headless screenshot path end to end: the real map rendered under a (virtual) display, read back from the
// PNG, and checked pixel by pixel at field points computed with the same view the GUI uses.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <stdlib.h>  // mkdtemp

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "Gui.h"
#include "Theme.h"
#include "world/MapFile.h"

namespace eurosim::render {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 1200;
constexpr int kHeight = 800;
constexpr int kTolerance = 12;  // per channel: anti-aliasing and driver rounding stay well below this

bool display_required() {
  const char* v = std::getenv("EUROSIM_REQUIRE_DISPLAY");
  return v != nullptr && std::string(v) == "1";
}

/// Skips the test without a display, or fails it when the environment promises one (CI under xvfb-run).
#define REQUIRE_DISPLAY_OR_SKIP()                                                                     \
  do {                                                                                                \
    if (!display_available()) {                                                                       \
      if (display_required()) FAIL() << "EUROSIM_REQUIRE_DISPLAY=1 but neither DISPLAY nor "          \
                                        "WAYLAND_DISPLAY is set (run under xvfb-run -a)";             \
      GTEST_SKIP() << "no display; run under xvfb-run -a (set EUROSIM_REQUIRE_DISPLAY=1 to fail)";    \
    }                                                                                                 \
  } while (false)

Map load_reference_map() {
  const std::string path = EUROSIM_MAPS_DIR "/eurobot2015.json";
  MapLoadResult r = load_map_file(path);
  if (!r.ok()) {
    std::string all;
    for (const std::string& line : r.problems.format(path)) all += line + "\n";
    ADD_FAILURE() << all;
    return {};
  }
  return std::move(*r.map);
}

/// A fresh scratch folder (mkdtemp), removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "eurosim_gui_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) ADD_FAILURE() << "cannot create a temporary folder from " << pattern;
    path_ = pattern;
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

/// A decoded PNG as RGBA rows from the top.
struct Image {
  int width = 0;
  int height = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels{nullptr, stbi_image_free};

  static Image load(const std::string& path) {
    Image img;
    int channels = 0;
    img.pixels.reset(stbi_load(path.c_str(), &img.width, &img.height, &channels, 4));
    return img;
  }
  Rgba at(int x, int y) const {
    const stbi_uc* p = pixels.get() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                       static_cast<std::size_t>(x)) * 4;
    return {p[0], p[1], p[2], p[3]};
  }
};

std::string describe(Rgba c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

/// The screenshot pixel under field point `p` has colour `expected` within the tolerance.
testing::AssertionResult pixel_is(const Image& img, const ViewTransform& view, Vec2 p, Rgba expected) {
  const Vec2 s = view.to_screen(p);
  const int x = static_cast<int>(s.x);
  const int y = static_cast<int>(s.y);
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) {
    return testing::AssertionFailure() << "field (" << p.x << ", " << p.y << ") is off the image at " << x << ", " << y;
  }
  const Rgba got = img.at(x, y);
  const auto near = [](int a, int b) { return std::abs(a - b) <= kTolerance; };
  if (near(got.r, expected.r) && near(got.g, expected.g) && near(got.b, expected.b)) {
    return testing::AssertionSuccess();
  }
  return testing::AssertionFailure() << "field (" << p.x << ", " << p.y << ") at pixel (" << x << ", " << y
                                     << ") is " << describe(got) << ", expected " << describe(expected);
}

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
  EXPECT_TRUE(pixel_at({850, 200}, kTeamYellow));
  EXPECT_TRUE(pixel_at({2150, 200}, kTeamGreen));
}

TEST_F(ScreenshotTest, StartingAreasAreDrawnInZoneColours) {
  EXPECT_TRUE(pixel_at({300, 800}, kZoneYellow));
  EXPECT_TRUE(pixel_at({2700, 800}, kZoneGreen));
  EXPECT_TRUE(pixel_at({600, 1000}, kZoneYellow)) << "the half-disc of the yellow start";
  EXPECT_TRUE(pixel_at({2400, 1000}, kZoneGreen)) << "the half-disc of the green start";
}

TEST_F(ScreenshotTest, TableObstaclesAndCommonZoneHaveTheirThemeColours) {
  EXPECT_TRUE(pixel_at({1500, 1000}, kTable));
  EXPECT_TRUE(pixel_at({1100, 300}, kObstacle)) << "the stairs";
  EXPECT_TRUE(pixel_at({1500, 1850}, kZoneCommon)) << "the common building area";
  EXPECT_TRUE(pixel_at({-40, 1000}, kBackground)) << "outside the table";
}

TEST_F(ScreenshotTest, RobotsAreDrawnAtTheirStart) {
  EXPECT_TRUE(pixel_at({250, 1050}, colour_for(DrawRole::Robot, Team::Yellow)));
  EXPECT_TRUE(pixel_at({2750, 1050}, colour_for(DrawRole::Opponent, Team::Green)));
}

TEST(ScreenshotErrors, UnwritablePathIsAClearError) {
  REQUIRE_DISPLAY_OR_SKIP();
  TempDir dir;
  GuiOptions options;
  options.map = load_reference_map();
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
