#pragma once
// Shared by the screenshot tests: a display check, scratch folders, decoded PNGs and pixel comparisons at
// field points computed with the view the GUI uses.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <stdlib.h>  // mkdtemp

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "render/Gui.h"
#include "render/Theme.h"
#include "core/world/MapFile.h"

namespace eurosim::render {

namespace fs = std::filesystem;

inline constexpr int kTolerance = 12;  // per channel: anti-aliasing and driver rounding stay well below this

inline bool display_required() {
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

/// The shipped board theme (assets/theme/board.json), loaded once; a broken file fails the test.
inline const Theme& shipped_theme() {
  static const Loaded<Theme> theme = load_theme_file(EUROSIM_THEME);
  static const Theme none;
  if (!theme.ok()) ADD_FAILURE() << theme.error;
  return theme.ok() ? *theme.value : none;
}

/// `role`'s colour in the shipped theme.
inline Rgba themed(DrawRole role, Team team = Team::Common) { return shipped_theme().colour_for(role, team); }

inline Map load_reference_map() {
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

inline std::string describe(Rgba c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

/// The screenshot pixel under field point `p` has colour `expected` within the tolerance.
inline testing::AssertionResult pixel_is(const Image& img, const ViewTransform& view, Vec2 p, Rgba expected) {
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


}  // namespace eurosim::render
