#pragma once
/// The board's colours and line widths per (DrawRole, Team). A pure header with no SDL, ImGui or GL includes,
/// so that tests can compare screenshot pixels against the same constants the renderer uses.
///
/// Every fill is opaque (alpha 255): pixels inside a shape are exactly its colour, whatever lies beneath.
#include <cstdint>

#include "world/DrawSink.h"
#include "world/Map.h"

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

// Team colours of Eurobot 2015 (RAL 1023 traffic yellow and RAL 6024 traffic green, approximately).
inline constexpr Rgba kTeamYellow{247, 181, 0};
inline constexpr Rgba kTeamGreen{0, 150, 70};
inline constexpr Rgba kNeutral{150, 150, 160};  ///< team-coloured roles drawn for Team::Common

// Zones: the team colour halfway to white, opaque, so a zone reads as "the team's" and stays distinct
// from the solid stands and robots drawn on it.
inline constexpr Rgba kZoneYellow = mix(kTeamYellow, kWhite, 0.5);
inline constexpr Rgba kZoneGreen = mix(kTeamGreen, kWhite, 0.5);
inline constexpr Rgba kZoneCommon{214, 84, 72};  ///< the red common building area

inline constexpr Rgba kBackground{54, 58, 66};    ///< window area outside the table
inline constexpr Rgba kTable{196, 208, 220};      ///< the table surface, light blue-grey
inline constexpr Rgba kFrameClear = kTable;       ///< what every frame starts as (BoardView leaves the table unfilled)
inline constexpr Rgba kBorderLine{36, 38, 44};
inline constexpr Rgba kObstacle{148, 150, 156};
inline constexpr Rgba kCup{236, 238, 244};
inline constexpr Rgba kBulb{214, 232, 64};        ///< tennis-ball yellow-green
inline constexpr Rgba kPopcorn{252, 250, 240};
inline constexpr Rgba kPopcornMachine{176, 52, 52};
inline constexpr Rgba kCarpet{160, 28, 40};
inline constexpr Rgba kHeading{20, 20, 24};
inline constexpr Rgba kLabel{20, 20, 24};
inline constexpr Rgba kGridLine{168, 178, 190};
inline constexpr Rgba kGridBlocked{88, 90, 100};
inline constexpr Rgba kGridBox{198, 128, 52};
inline constexpr Rgba kThreatArea{244, 186, 186};
inline constexpr Rgba kHover{255, 255, 255};      ///< outline of the element under the cursor
// Match layers.
inline constexpr Rgba kPath{30, 110, 230};        ///< the path being driven
inline constexpr Rgba kRoute{235, 120, 20};       ///< the rest of the plan, target to target
inline constexpr Rgba kTrail{90, 96, 110};        ///< where a robot has been
inline constexpr Rgba kSensorRay{214, 60, 60};
inline constexpr Rgba kNavRect{40, 170, 190};     ///< NavMesh rectangles (outlines)
inline constexpr Rgba kNavPortal{200, 40, 200};   ///< NavMesh portals
inline constexpr Rgba kTarget{255, 255, 255};
inline constexpr Rgba kPreview{150, 60, 220};     ///< a candidate's path in the plan stepper

/// The solid colour of a team (Common: neutral grey).
constexpr Rgba team_colour(Team team) {
  switch (team) {
    case Team::Yellow: return kTeamYellow;
    case Team::Green: return kTeamGreen;
    case Team::Common: return kNeutral;
  }
  return kNeutral;
}

/// The lighter zone colour of a team (Common: the red building area).
constexpr Rgba zone_colour(Team team) {
  switch (team) {
    case Team::Yellow: return kZoneYellow;
    case Team::Green: return kZoneGreen;
    case Team::Common: return kZoneCommon;
  }
  return kZoneCommon;
}

/// A darker tone of the team colour, for robots, outlines of team zones, hatching and waypoints.
constexpr Rgba dark_team_colour(Team team) { return mix(team_colour(team), kBlack, 0.35); }

/// The colour a primitive of `role` owned by `team` is drawn in (fill for filled shapes, else line).
constexpr Rgba colour_for(DrawRole role, Team team) {
  switch (role) {
    case DrawRole::Table: return kTable;
    case DrawRole::Border: return team == Team::Common ? kBorderLine : dark_team_colour(team);
    case DrawRole::Zone: return zone_colour(team);
    case DrawRole::ForbiddenZone: return team == Team::Common ? kBorderLine : dark_team_colour(team);
    case DrawRole::Obstacle: return kObstacle;
    case DrawRole::Stand: return team_colour(team);
    case DrawRole::Cup: return kCup;
    case DrawRole::Bulb: return kBulb;
    case DrawRole::Popcorn: return kPopcorn;
    case DrawRole::PopcornMachine: return kPopcornMachine;
    case DrawRole::Clapperboard: return team_colour(team);
    case DrawRole::Carpet: return kCarpet;
    case DrawRole::Robot: return dark_team_colour(team);
    case DrawRole::Opponent: return dark_team_colour(team);
    case DrawRole::Heading: return kHeading;
    case DrawRole::Waypoint: return dark_team_colour(team);
    case DrawRole::GridCell: return kGridLine;
    case DrawRole::GridBlocked: return kGridBlocked;
    case DrawRole::GridBox: return kGridBox;
    case DrawRole::GridStand: return team_colour(team);
    case DrawRole::GridStart: return dark_team_colour(team);
    case DrawRole::GridOpponent: return dark_team_colour(team);
    case DrawRole::ThreatArea: return kThreatArea;
    case DrawRole::Label: return kLabel;
    case DrawRole::Path: return kPath;
    case DrawRole::Route: return kRoute;
    case DrawRole::Trail: return team == Team::Common ? kTrail : dark_team_colour(team);
    case DrawRole::SensorRay: return kSensorRay;
    case DrawRole::SensorHit: return kSensorRay;
    case DrawRole::NavRect: return kNavRect;
    case DrawRole::NavPortal: return kNavPortal;
    case DrawRole::Target: return kTarget;
    case DrawRole::Arm: return kHeading;
    case DrawRole::Preview: return kPreview;
  }
  return kNeutral;
}

/// Line width (screen pixels) of outlines and segments of `role`. [Units: px]
constexpr float line_width_px(DrawRole role) {
  switch (role) {
    case DrawRole::Border: return 2.0f;
    case DrawRole::Heading: return 2.5f;
    case DrawRole::ForbiddenZone: return 1.5f;
    case DrawRole::GridCell: return 1.0f;
    case DrawRole::Waypoint: return 1.5f;
    case DrawRole::Path: return 3.0f;
    case DrawRole::Preview: return 3.0f;
    case DrawRole::Route: return 2.0f;
    case DrawRole::Trail: return 1.5f;
    case DrawRole::SensorRay: return 1.0f;
    case DrawRole::NavRect: return 1.0f;
    case DrawRole::NavPortal: return 1.0f;
    case DrawRole::Target: return 2.5f;
    case DrawRole::Arm: return 4.0f;
    default: return 1.5f;
  }
}

/// Spacing of the diagonal hatch lines that mark forbidden zones. [Units: px]
inline constexpr double kHatchSpacingPx = 10.0;

}  // namespace eurosim::render
