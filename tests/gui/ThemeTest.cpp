// The board theme as data: the shipped file, and every kind of problem in a theme file named by its path.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/gui/ScreenshotUtil.h"
#include "render/Theme.h"
#include "core/common/AtomicFile.h"

namespace eurosim::render {
namespace {

std::string shipped_text() {
  std::string text, error;
  EXPECT_TRUE(read_whole_file(EUROSIM_THEME, text, error)) << error;
  return text;
}

/// The shipped theme with `from` replaced by `to` (once), parsed.
Loaded<Theme> edited(const std::string& from, const std::string& to) {
  std::string text = shipped_text();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return parse_theme(text, "t.json");
}

TEST(ThemeFile, TheShippedThemeHasEveryRole) {
  const Loaded<Theme> t = load_theme_file(EUROSIM_THEME);
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.value->name, "Eurobot 2015");
  for (int i = 0; i < kDrawRoleCount; ++i) {
    const DrawRole role = static_cast<DrawRole>(i);
    EXPECT_GE(t.value->line_width_px(role), 0.25f) << theme_role_name(role);
    for (const Team team : {Team::Yellow, Team::Green, Team::Common}) {
      EXPECT_EQ(t.value->colour_for(role, team).a, 255) << theme_role_name(role) << ": every colour is opaque";
    }
  }
  // Values as written in the file: one colour for all teams, or one per team.
  EXPECT_TRUE((t.value->colour_for(DrawRole::Cup, Team::Yellow) == Rgba{0xec, 0xee, 0xf4, 255}));
  EXPECT_TRUE((t.value->colour_for(DrawRole::Stand, Team::Green) == Rgba{0x00, 0x96, 0x46, 255}));
  EXPECT_FLOAT_EQ(t.value->line_width_px(DrawRole::Path), 3.0f);
  EXPECT_TRUE(t.value->frame_clear() == t.value->colour_for(DrawRole::Table, Team::Common));
}

TEST(ThemeFile, ColoursMayCarryAlpha) {
  const Loaded<Theme> t = edited("\"cup\": {\"colour\": \"#eceef4\"", "\"cup\": {\"colour\": \"#eceef480\"");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_TRUE((t.value->colour_for(DrawRole::Cup, Team::Common) == Rgba{0xec, 0xee, 0xf4, 0x80}));
}

TEST(ThemeFile, EveryProblemIsNamedByItsPath) {
  struct Case {
    std::string from, to, expected;
  };
  const Case cases[] = {
      {"\"cup\": {\"colour\": \"#eceef4\"", "\"cup\": {\"colour\": \"eceef4\"",
       "t.json: roles.cup.colour: expected a colour \"#rrggbb\" or \"#rrggbbaa\", got \"eceef4\""},
      {"\"cup\": {\"colour\": \"#eceef4\"", "\"cup\": {\"colour\": \"#eceeg4\"", "t.json: roles.cup.colour: expected a colour"},
      {"\"cup\": {", "\"cupp\": {", "t.json: roles: unknown role \"cupp\"; expected one of table, border"},
      {"\"cup\": {", "\"cupp\": {", "t.json: roles.cup: missing required key"},
      {"\"green\": \"#009646\", ", "", "t.json: roles.stand.colour.green: missing required key"},
      {"\"line_width_px\": 3}", "\"line_width_px\": 300}", "t.json: roles.path.line_width_px:"},
      {"\"version\": 1", "\"version\": 2", "t.json: version: unsupported theme version 2"},
      {"\"hover\": \"#ffffff\"", "\"hover\": 7", "t.json: window.hover: expected a string"},
      {"\"table\": {\"colour\"", "\"table\": {\"color\"", "t.json: roles.table.color: unknown key"},
  };
  for (const Case& c : cases) {
    const Loaded<Theme> t = edited(c.from, c.to);
    EXPECT_FALSE(t.ok()) << c.to;
    EXPECT_NE(t.error.find(c.expected), std::string::npos) << "expected: " << c.expected << "\ngot: " << t.error;
  }
}

TEST(ThemeFile, FilesThatCannotBeAThemeAreRefused) {
  EXPECT_NE(load_theme_file("/nonexistent/board.json").error.find("/nonexistent/board.json: cannot open"),
            std::string::npos);
  EXPECT_NE(load_theme_file("/dev/null").error.find("/dev/null: expected a regular file"), std::string::npos);
  EXPECT_NE(load_theme_file("").error.find("no board theme file given"), std::string::npos);
  EXPECT_NE(parse_theme("{\"format\": \"eurosim-map\", \"version\": 1}", "m.json").error.find(
                "m.json: format: expected \"eurosim-theme\""),
            std::string::npos);
}

TEST(ThemeFile, TheWindowRefusesABadThemeWithExitCode2) {
  REQUIRE_DISPLAY_OR_SKIP();
  TempDir dir;
  const std::string bad = dir.file("bad.json");
  std::ofstream(bad) << "{\"format\": \"eurosim-theme\", \"version\": 1, \"name\": \"x\"}";
  GuiOptions options;
  options.map = load_reference_map();
  options.theme_path = bad;
  options.screenshot_path = dir.file("never.png");
  std::string error;
  EXPECT_EQ(run_gui(options, error), 2);
  EXPECT_NE(error.find(bad + ": window: missing required key"), std::string::npos) << error;
  EXPECT_NE(error.find(bad + ": roles: missing required key"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir.file("never.png")));
}

}  // namespace
}  // namespace eurosim::render
