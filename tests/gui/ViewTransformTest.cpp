// The pure view math of the board: fitting, the field <-> screen round trip, zoom and pan, and the layout that
// the screenshot tests rely on.
#include <gtest/gtest.h>

#include "render/Layout.h"
#include "render/Theme.h"
#include "render/ViewTransform.h"

namespace eurosim::render {
namespace {

constexpr double kEps = 1e-9;

void expect_near(Vec2 a, Vec2 b) {
  EXPECT_NEAR(a.x, b.x, kEps);
  EXPECT_NEAR(a.y, b.y, kEps);
}

const Rect kField{{0, 0}, {3000, 2000}};

TEST(ViewTransform, FitCentresTheExtentAndKeepsTheMargin) {
  const Viewport vp{100, 50, 800, 600};
  const ViewTransform v = ViewTransform::fit(kField, vp, 20);
  // Width limits: (800 - 40) / 3000 px/mm; the height is centred.
  EXPECT_NEAR(v.scale_px_per_unit(), 760.0 / 3000.0, kEps);
  expect_near(v.to_screen({0, 0}), {120, 50 + (600 - 2000 * 760.0 / 3000.0) / 2});
  expect_near(v.to_screen({1500, 1000}), vp.centre());
  expect_near(v.to_screen({3000, 0}), {880, v.to_screen({0, 0}).y});
}

TEST(ViewTransform, FieldYGrowsDownTheScreen) {
  const ViewTransform v = ViewTransform::fit(kField, {0, 0, 1000, 1000}, 0);
  EXPECT_LT(v.to_screen({0, 0}).y, v.to_screen({0, 2000}).y) << "the back border (y = 0) is at the top";
  EXPECT_LT(v.to_screen({0, 0}).x, v.to_screen({3000, 0}).x);
}

TEST(ViewTransform, ToFieldInvertsToScreen) {
  ViewTransform v = ViewTransform::fit(kField, {10, 30, 1234, 777}, 16);
  v.zoom_about({400, 300}, 3.7);
  v.pan({-55.5, 12.25});
  for (const Vec2 p : {Vec2{0, 0}, Vec2{850, 200}, Vec2{2999.5, 1999.5}, Vec2{-100, 4000}}) {
    expect_near(v.to_field(v.to_screen(p)), p);
  }
  for (const Vec2 s : {Vec2{0, 0}, Vec2{640, 480}, Vec2{-10, 5000}}) expect_near(v.to_screen(v.to_field(s)), s);
}

TEST(ViewTransform, ZoomKeepsThePointUnderTheCursorFixed) {
  ViewTransform v = ViewTransform::fit(kField, {0, 20, 1000, 700}, 16);
  const Vec2 cursor{321.5, 456.25};
  const Vec2 under = v.to_field(cursor);
  const double before = v.scale_px_per_unit();
  v.zoom_about(cursor, 2.5);
  EXPECT_NEAR(v.scale_px_per_unit(), before * 2.5, kEps);
  expect_near(v.to_field(cursor), under);
  expect_near(v.to_screen(under), cursor);
  v.zoom_about(cursor, 0.1);
  expect_near(v.to_field(cursor), under);
}

TEST(ViewTransform, PanMovesEveryPointByTheDelta) {
  ViewTransform v = ViewTransform::fit(kField, {0, 0, 900, 600}, 0);
  const Vec2 before = v.to_screen({850, 200});
  v.pan({30, -12});
  expect_near(v.to_screen({850, 200}), {before.x + 30, before.y - 12});
}

TEST(Layout, BoardSitsBelowTheMenuBarAndLeftOfThePanel) {
  const GuiLayout l = layout_for(1200, 800);
  EXPECT_EQ(l.board.y_px, kMenuBarHeightPx);
  EXPECT_EQ(l.board.x_px + l.board.width_px, l.side_panel.x_px);
  EXPECT_EQ(l.side_panel.x_px + l.side_panel.width_px, 1200);
  EXPECT_EQ(l.board.y_px + l.board.height_px, 800);
}

TEST(Layout, TheScreenshotViewShowsTheWholeFieldInsideTheBoard) {
  Map map;
  const ViewTransform v = board_view_for(map, 1200, 800);
  const Viewport board = layout_for(1200, 800).board;
  for (const Vec2 corner : {Vec2{0, 0}, Vec2{3000, 0}, Vec2{0, 2000}, Vec2{2999.9, 1999.9}}) {
    EXPECT_TRUE(board.contains(v.to_screen(corner))) << corner.x << ", " << corner.y;
  }
}

TEST(Theme, ZonesAreLighterButKeepTheTeamHue) {
  const Loaded<Theme> loaded = load_theme_file(EUROSIM_THEME);
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const Theme& theme = *loaded.value;
  EXPECT_FALSE(theme.colour_for(DrawRole::Stand, Team::Yellow) == theme.colour_for(DrawRole::Stand, Team::Green));
  for (Team t : {Team::Yellow, Team::Green}) {
    const Rgba solid = theme.colour_for(DrawRole::Stand, t);
    const Rgba zone = theme.colour_for(DrawRole::Zone, t);
    EXPECT_EQ(zone.a, 255) << "zones are opaque";
    EXPECT_GT(zone.r + zone.g + zone.b, solid.r + solid.g + solid.b);
    // Same ordering of channels: the hue does not change.
    EXPECT_EQ(zone.r >= zone.g, solid.r >= solid.g);
    EXPECT_EQ(zone.g >= zone.b, solid.g >= solid.b);
  }
  EXPECT_EQ(packed_abgr(Rgba{1, 2, 3, 4}), 0x04030201u);
}

}  // namespace
}  // namespace eurosim::render
