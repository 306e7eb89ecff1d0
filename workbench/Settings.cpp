#include "workbench/Settings.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/common/JsonReader.h"

namespace eurosim::workbench {
namespace {

constexpr const char* kFormat = "eurosim-workbench-settings";
constexpr int kVersion = 1;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::string(v) : std::string();
}

void read_list(JsonReader& r, const Json& root, const char* key, std::vector<std::string>& out) {
  const Json* j = JsonReader::optional(root, key);
  if (j == nullptr || !r.array(*j, key)) return;
  for (std::size_t i = 0; i < j->size() && out.size() < kRecentFiles; ++i) {
    if (auto s = r.string((*j)[i], index_path(key, i))) out.push_back(*s);
  }
}

void read_flag(JsonReader& r, const Json& layers, const char* key, bool& out) {
  if (const Json* j = JsonReader::optional(layers, key)) {
    if (auto b = r.boolean(*j, join_path("layers", key))) out = *b;
  }
}

}  // namespace

std::string config_dir() {
  if (std::string d = env("EUROSIM_CONFIG_DIR"); !d.empty()) return d;
  if (std::string d = env("XDG_CONFIG_HOME"); !d.empty()) return d + "/eurosim";
  if (std::string d = env("HOME"); !d.empty()) return d + "/.config/eurosim";
  return {};
}

bool load_settings(const std::string& path, WorkbenchSettings& out, std::string& error) {
  out = {};
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return true;
  Diagnostics diag;
  const std::optional<std::string> text = read_input_file(path, diag, kMaxSettingsFileBytes);
  std::optional<Json> root = text ? parse_json_strict(*text, diag) : std::nullopt;
  WorkbenchSettings s;
  if (root) {
    JsonReader r(diag);
    if (r.object(*root, "", {"format", "version", "recent_maps", "recent_policies", "layers", "panel", "speed", "snap_mm",
                              "panel_width_px"}) &&
        r.header(*root, kFormat, kVersion, "workbench settings")) {
      read_list(r, *root, "recent_maps", s.recent_maps);
      read_list(r, *root, "recent_policies", s.recent_policies);
      if (const Json* l = JsonReader::optional(*root, "layers");
          l != nullptr && r.object(*l, "layers", {"sensors", "path", "route", "trails", "navmesh", "trail_s"})) {
        read_flag(r, *l, "sensors", s.layers.sensors);
        read_flag(r, *l, "path", s.layers.path);
        read_flag(r, *l, "route", s.layers.route);
        read_flag(r, *l, "trails", s.layers.trails);
        read_flag(r, *l, "navmesh", s.layers.navmesh);
        if (const Json* t = JsonReader::optional(*l, "trail_s")) {
          if (auto v = r.number(*t, "layers.trail_s", 0.0, 90.0)) s.layers.trail_s = *v;
        }
      }
      if (const Json* p = JsonReader::optional(*root, "panel")) {
        if (auto v = r.choice(*p, "panel", {"map", "match", "plan", "editor", "training", "live"})) {
          s.panel = p->get<std::string>();
        }
      }
      if (const Json* v = JsonReader::optional(*root, "speed")) {
        if (auto x = r.number(*v, "speed", 0.0, 100.0)) s.speed = *x;
      }
      if (const Json* v = JsonReader::optional(*root, "snap_mm")) {
        if (auto x = r.number(*v, "snap_mm", 0.0, 1000.0)) s.snap_mm = *x;
      }
      if (const Json* v = JsonReader::optional(*root, "panel_width_px")) {
        if (auto x = r.number(*v, "panel_width_px", kMinPanelWidthPx, kMaxPanelWidthPx)) s.panel_width_px = *x;
      }
    }
  }
  if (!diag.items().empty()) {
    error.clear();
    for (const std::string& line : diag.format(path)) error += (error.empty() ? "" : "\n") + line;
    return false;
  }
  out = std::move(s);
  return true;
}

WriteResult save_settings(const std::string& path, const WorkbenchSettings& s) {
  Json j{{"format", kFormat}, {"version", kVersion}, {"recent_maps", s.recent_maps},
         {"recent_policies", s.recent_policies},
         {"layers", {{"sensors", s.layers.sensors}, {"path", s.layers.path}, {"route", s.layers.route},
                     {"trails", s.layers.trails}, {"navmesh", s.layers.navmesh}, {"trail_s", s.layers.trail_s}}},
         {"panel", s.panel}, {"speed", s.speed}, {"snap_mm", s.snap_mm},
         {"panel_width_px", s.panel_width_px}};
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (ec) return {false, "cannot create " + dir.string() + ": " + ec.message()};
  return write_file_atomically(path, j.dump(2) + "\n");
}

void remember(std::vector<std::string>& list, const std::string& path) {
  if (path.empty()) return;
  list.erase(std::remove(list.begin(), list.end(), path), list.end());
  list.insert(list.begin(), path);
  if (list.size() > kRecentFiles) list.resize(kRecentFiles);
}

}  // namespace eurosim::workbench
