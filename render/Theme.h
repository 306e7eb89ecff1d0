#pragma once
/// The board's colours and line widths per (DrawRole, Team), read from a theme file (assets/theme/board.json:
/// format "eurosim-theme", version 1, described in assets/README.md). A pure header with no SDL, ImGui or GL
/// includes, so that tests can compare screenshot pixels against the same theme the renderer uses.
///
/// Every fill of the shipped theme is opaque (alpha 255): pixels inside a shape are exactly its colour.
#include <array>
#include <cstdint>
#include <string>

#include "core/common/Loaded.h"
#include "core/world/DrawSink.h"
#include "core/world/Map.h"

namespace eurosim::render {

/// An 8-bit sRGB colour with alpha (255 = opaque).
struct Rgba {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
};

constexpr bool operator==(Rgba x, Rgba y) { return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a; }

/// `c` moved towards `target` by `amount` [Limit: 0..1] (0: c, 1: target); alpha stays.
constexpr Rgba mix(Rgba c, Rgba target, double amount) {
  const auto channel = [amount](std::uint8_t from, std::uint8_t to) {
    return static_cast<std::uint8_t>(from + (to - from) * amount + 0.5);
  };
  return {channel(c.r, target.r), channel(c.g, target.g), channel(c.b, target.b), c.a};
}

/// Packed as ImGui's ImU32 (IM_COL32 layout: red in the low byte, alpha in the high byte).
constexpr std::uint32_t packed_abgr(Rgba c) {
  return std::uint32_t{c.r} | std::uint32_t{c.g} << 8 | std::uint32_t{c.b} << 16 | std::uint32_t{c.a} << 24;
}

inline constexpr Rgba kWhite{255, 255, 255};
inline constexpr Rgba kBlack{0, 0, 0};

/// Colours per role and team, line widths per role, and the few colours of the board widget itself.
struct Theme {
  struct Role {
    std::array<Rgba, 3> colour{};  ///< indexed by Team (Yellow, Green, Common)
    float line_width_px = 1.5f;    ///< outlines and segments [Units: px] [Limit: 0.25..32]
  };
  std::string name;
  std::array<Role, kDrawRoleCount> roles{};
  Rgba background;                 ///< window area outside the table
  Rgba hover;                      ///< outline of the element under the cursor
  float hover_line_px = 2.0f;      ///< [Units: px]
  double hatch_spacing_px = 10.0;  ///< spacing of the diagonal lines that mark forbidden zones [Units: px]

  /// The colour a primitive of `role` owned by `team` is drawn in (fill for filled shapes, else line).
  Rgba colour_for(DrawRole role, Team team) const {
    return roles[static_cast<std::size_t>(role)].colour[static_cast<std::size_t>(team)];
  }
  /// Line width (screen pixels) of outlines and segments of `role`. [Units: px]
  float line_width_px(DrawRole role) const { return roles[static_cast<std::size_t>(role)].line_width_px; }
  /// What every frame starts as: the table's colour (BoardView leaves a field's table unfilled).
  Rgba frame_clear() const { return colour_for(DrawRole::Table, Team::Common); }
};

/// The name of `role` in theme files (snake case: "forbidden_zone", "sensor_ray").
const char* theme_role_name(DrawRole role);

/// Parses a theme file's text; every problem as `SOURCE: WHERE: WHAT` (an unknown or missing role, a colour
/// that is not "#rrggbb" or "#rrggbbaa", a line width out of range, ...).
Loaded<Theme> parse_theme(const std::string& text, const std::string& source);
/// Reads and parses a theme file (regular files of at most 1 MiB).
Loaded<Theme> load_theme_file(const std::string& path);

}  // namespace eurosim::render
