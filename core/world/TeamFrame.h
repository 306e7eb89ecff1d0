#pragma once
/// Playing either colour. A 2015 team is drawn yellow or green before a match; one map file serves both.
///
/// - play_as(map, team): the map in table coordinates with our robot (robots[0]) on `team`. For the other
///   colour every robot and the opponent change colour and side (starts and patrol routes mirrored), and what a
///   robot holds at the start (carpets) passes to the mirror image of each held element.
/// - own_frame(map): the engine always plays our robot as yellow. For a green robot it runs on the mirror image
///   of the table (x → W − x, headings θ → π − θ, yellow ↔ green), every element and zone in the list place of
///   its mirror image but keeping its own name, so that what the engine reports (element and zone names) is in
///   the table's names and only positions need mirroring back (Mirror). On a symmetric map the green match is
///   then exactly the mirror image of the yellow one, the opponent's random draws included.
#include <optional>
#include <string>
#include <vector>

#include "core/world/DrawSink.h"
#include "core/world/Map.h"

namespace eurosim {

/// The left-right mirror of a field `width_mm` wide: x → W − x, θ → π − θ (in (−π, π]). Its own inverse.
struct Mirror {
  double width_mm = 3000.0;
  Vec2 point(Vec2 p) const { return {width_mm - p.x, p.y}; }
  Pose pose(const Pose& p) const;
  Shape shape(const Shape& s) const;  ///< polygons keep their orientation (vertices reversed)
};

/// θ → π − θ, wrapped into (−π, π].
double mirror_heading(double theta_rad);

/// For each element, the index of its mirror image: the same type, the other team (common stays common), the
/// position mirrored within 0.5 mm and the same popcorn; −1 where there is none. Pairs are symmetric
/// (m[m[i]] == i); an element on the axis may be its own image.
std::vector<int> element_mirrors(const Map& map);
/// The same for zones: same roles, other team and forbidden team, every shape mirrored within 0.5 mm.
std::vector<int> zone_mirrors(const Map& map);

/// Names of the elements and zones of a field map that have no mirror image ("element stand.yellow.9",
/// "zone cinema.extra"): a warning, since such a map does not play the same for both colours.
std::vector<std::string> unmirrored_parts(const Map& map);

/// The map with our robot (robots[0]) on `team` (see above). Fails, naming the element, when a held element has
/// no mirror image. Grid maps and maps without a robot come back unchanged.
std::optional<Map> play_as(const Map& map, Team team, std::string& error);

/// The map the engine plays and whether it is the mirror image of the table (our robot green).
struct OwnFrame {
  Map map;
  bool mirrored = false;
  Mirror mirror;
  /// A table colour from an engine colour, or back (the same swap).
  Team team(Team t) const { return mirrored ? opposite(t) : t; }
  Vec2 point(Vec2 p) const { return mirrored ? mirror.point(p) : p; }
  Pose pose(const Pose& p) const { return mirrored ? mirror.pose(p) : p; }
};
OwnFrame own_frame(const Map& table);

/// Draws the engine's mirror image in table coordinates: every point mirrored, every colour swapped.
class MirroredSink final : public DrawSink {
 public:
  MirroredSink(DrawSink& table, Mirror mirror) : table_(table), mirror_(mirror) {}
  void polygon(const Polygon& poly, DrawRole role, Team team, bool filled) override;
  void circle(Vec2 centre, double radius, DrawRole role, Team team, bool filled) override;
  void segment(Vec2 a, Vec2 b, DrawRole role, Team team) override;
  void text(Vec2 at, const std::string& s, DrawRole role) override;

 private:
  DrawSink& table_;
  Mirror mirror_;
};

/// The geometry of `map` mirrored in place (no reordering, no renaming): what the engine's frame map looks like
/// in table coordinates, e.g. to pick what is under the cursor.
Map mirrored_geometry(const Map& map, const Mirror& mirror);

/// "yellow"/"green" to a playing team.
std::optional<Team> parse_playing_team(const std::string& name);

}  // namespace eurosim
