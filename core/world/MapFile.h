#pragma once
/// Map files: versioned JSON (`"format": "eurosim-map", "version": 1`), loaded with full validation and
/// saved atomically in a canonical form, so that load → save reproduces a canonical file byte for byte.
#include <optional>
#include <string>

#include "core/common/AtomicFile.h"
#include "core/common/Diagnostics.h"
#include "core/world/Map.h"

namespace eurosim {

inline constexpr const char* kMapFormat = "eurosim-map";
inline constexpr int kMapVersion = 1;

/// A loaded map, or every problem found (then `map` is empty). Problems carry JSON paths or byte offsets.
struct MapLoadResult {
  std::optional<Map> map;
  Diagnostics problems;
  bool ok() const { return map.has_value(); }
};

/// Parses and validates map text (structure, types, ranges, then the semantic checks of MapValidation.h).
MapLoadResult parse_map(const std::string& text);

/// Reads and parses a map file; an unreadable file is one problem naming the operating system's reason.
MapLoadResult load_map_file(const std::string& path);

/// Canonical JSON text of a map (2-space indent, fixed key order, trailing newline).
std::string serialize_map(const Map& map);

/// Writes the canonical text atomically (temporary file + rename); the previous file survives any failure.
WriteResult save_map_file(const std::string& path, const Map& map);

}  // namespace eurosim
