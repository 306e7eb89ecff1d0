#pragma once
/// The size cap of every kind of input file, in one place (docs/formats.md, "Input policy", lists them).
/// A file over its cap is refused before it is parsed, with a message naming the cap; only regular files
/// are read at all. Each cap is far above what EuroSim itself writes for that kind.
#include <cstddef>

namespace eurosim {

inline constexpr std::size_t kMiB = 1024 * 1024;

inline constexpr std::size_t kMaxMapFileBytes = 4 * kMiB;         ///< maps (the 2015 field: 12 KB)
inline constexpr std::size_t kMaxPolicyFileBytes = 32 * kMiB;     ///< policies (a 3 x 256 network: ~3 MB)
inline constexpr std::size_t kMaxJobFileBytes = 32 * kMiB;        ///< experiment job files (hold a policy)
inline constexpr std::size_t kMaxStateFileBytes = 1 * kMiB;       ///< mid-game state files
inline constexpr std::size_t kMaxPlanFileBytes = 1 * kMiB;        ///< field plan files (a 90 s plan: ~3 KB)
inline constexpr std::size_t kMaxSettingsFileBytes = 1 * kMiB;    ///< workbench.json, imgui.ini
inline constexpr std::size_t kMaxScriptFileBytes = 1 * kMiB;      ///< workbench scripts (gui --script)
inline constexpr std::size_t kMaxKeyFileBytes = 4096;             ///< CURVE key files (41 bytes)
inline constexpr std::size_t kMaxRecordingFileBytes = 256 * kMiB;  ///< recordings (an hour of `eurosim robot`: ~200 MB)

}  // namespace eurosim
