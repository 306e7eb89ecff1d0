#include "render/Theme.h"

#include <filesystem>
#include <system_error>

#include "core/common/AtomicFile.h"
#include "core/common/JsonReader.h"

namespace eurosim::render {
namespace {

constexpr const char* kFormat = "eurosim-theme";
constexpr int kVersion = 1;
constexpr std::uintmax_t kMaxThemeBytes = 1u << 20;

constexpr const char* kRoleNames[kDrawRoleCount] = {
    "table", "border", "zone", "forbidden_zone", "obstacle",
    "stand", "cup", "bulb", "popcorn", "popcorn_machine", "clapperboard", "carpet",
    "robot", "opponent", "heading", "waypoint",
    "grid_cell", "grid_blocked", "grid_box", "grid_stand", "grid_start", "grid_opponent", "threat_area",
    "label",
    "path", "route", "trail", "sensor_ray", "sensor_hit", "nav_rect", "nav_portal", "target", "arm", "preview",
};
static_assert(sizeof kRoleNames / sizeof kRoleNames[0] == kDrawRoleCount, "one name per DrawRole");

constexpr Team kTeams[] = {Team::Yellow, Team::Green, Team::Common};

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// "#rrggbb" or "#rrggbbaa".
std::optional<Rgba> colour(JsonReader& r, const Json& j, const std::string& path) {
  const std::optional<std::string> s = r.string(j, path);
  if (!s) return std::nullopt;
  bool ok = (s->size() == 7 || s->size() == 9) && (*s)[0] == '#';
  std::uint8_t channel[4] = {0, 0, 0, 255};
  for (std::size_t i = 1; ok && i < s->size(); i += 2) {
    const int hi = hex_digit((*s)[i]);
    const int lo = hex_digit((*s)[i + 1]);
    ok = hi >= 0 && lo >= 0;
    if (ok) channel[i / 2] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  if (!ok) {
    r.error(path, "expected a colour \"#rrggbb\" or \"#rrggbbaa\", got " + describe_json(j));
    return std::nullopt;
  }
  return Rgba{channel[0], channel[1], channel[2], channel[3]};
}

/// A role's colour: one for every team, or {"yellow", "green", "common"}.
void role_colours(JsonReader& r, const Json& j, const std::string& path, Theme::Role& out) {
  if (j.is_string()) {
    if (const auto c = colour(r, j, path)) out.colour = {*c, *c, *c};
    return;
  }
  if (!j.is_object()) {
    r.error(path, "expected a colour \"#rrggbb\" or an object {\"yellow\", \"green\", \"common\"}, got " + describe_json(j));
    return;
  }
  if (!r.object(j, path, {"yellow", "green", "common"})) return;
  for (const Team t : kTeams) {
    if (const Json* c = r.required(j, path, to_string(t))) {
      if (const auto v = colour(r, *c, join_path(path, to_string(t)))) out.colour[static_cast<std::size_t>(t)] = *v;
    }
  }
}

void read_roles(JsonReader& r, const Json& roles, Theme& theme) {
  if (!roles.is_object()) {
    r.error("roles", "expected an object with one entry per role, got " + describe_json(roles));
    return;
  }
  for (const auto& item : roles.items()) {
    bool known = false;
    for (const char* name : kRoleNames) known = known || item.key() == name;
    if (!known) {
      std::string names;
      for (const char* name : kRoleNames) names += (names.empty() ? "" : ", ") + std::string(name);
      r.error("roles", "unknown role " + describe_json(Json(item.key())) + "; expected one of " + names);
    }
  }
  for (int i = 0; i < kDrawRoleCount; ++i) {
    const std::string path = join_path("roles", kRoleNames[i]);
    const Json* role = r.required(roles, "roles", kRoleNames[i]);
    if (role == nullptr || !r.object(*role, path, {"colour", "line_width_px"})) continue;
    Theme::Role& out = theme.roles[static_cast<std::size_t>(i)];
    if (const Json* c = r.required(*role, path, "colour")) role_colours(r, *c, join_path(path, "colour"), out);
    if (const auto w = r.required_number(*role, path, "line_width_px", 0.25, 32.0)) out.line_width_px = static_cast<float>(*w);
  }
}

void read_window(JsonReader& r, const Json& window, Theme& theme) {
  if (!r.object(window, "window", {"background", "hover", "hover_line_px", "hatch_spacing_px"})) return;
  if (const Json* c = r.required(window, "window", "background")) {
    if (const auto v = colour(r, *c, "window.background")) theme.background = *v;
  }
  if (const Json* c = r.required(window, "window", "hover")) {
    if (const auto v = colour(r, *c, "window.hover")) theme.hover = *v;
  }
  if (const auto w = r.required_number(window, "window", "hover_line_px", 0.25, 32.0)) theme.hover_line_px = static_cast<float>(*w);
  if (const auto s = r.required_number(window, "window", "hatch_spacing_px", 2.0, 200.0)) theme.hatch_spacing_px = *s;
}

Loaded<Theme> failed(const Diagnostics& diag, const std::string& source) {
  Loaded<Theme> out;
  for (const std::string& line : diag.format(source)) out.error += (out.error.empty() ? "" : "\n") + line;
  return out;
}

}  // namespace

const char* theme_role_name(DrawRole role) { return kRoleNames[static_cast<std::size_t>(role)]; }

Loaded<Theme> parse_theme(const std::string& text, const std::string& source) {
  Diagnostics diag;
  const std::optional<Json> root = parse_json_strict(text, diag);
  if (!root) return failed(diag, source);
  JsonReader r(diag);
  if (!r.object(*root, "", {"format", "version", "name", "window", "roles"})) return failed(diag, source);
  if (!r.header(*root, kFormat, kVersion, "theme")) return failed(diag, source);
  Theme theme;
  if (const auto name = r.required_string(*root, "", "name")) theme.name = *name;
  if (const Json* window = r.required(*root, "", "window")) read_window(r, *window, theme);
  if (const Json* roles = r.required(*root, "", "roles")) read_roles(r, *roles, theme);
  if (!diag.empty()) return failed(diag, source);
  Loaded<Theme> out;
  out.value = std::move(theme);
  return out;
}

Loaded<Theme> load_theme_file(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  Diagnostics diag;
  if (path.empty()) {
    Loaded<Theme> out;
    out.error = "no board theme file given (the data folder's assets/theme/board.json; see `eurosim doctor`)";
    return out;
  }
  if (ec || !std::filesystem::exists(status)) {
    diag.add("", "cannot open: no such file (the board theme; see `eurosim doctor`)");
  } else if (!std::filesystem::is_regular_file(status)) {
    diag.add("", "expected a regular file");
  } else if (std::filesystem::file_size(path, ec) > kMaxThemeBytes) {
    diag.add("", "larger than the limit of " + std::to_string(kMaxThemeBytes) + " bytes for a theme");
  }
  std::string text;
  std::string error;
  if (diag.empty() && !read_whole_file(path, text, error)) diag.add("", error);
  if (!diag.empty()) return failed(diag, path);
  return parse_theme(text, path);
}

}  // namespace eurosim::render
