#pragma once
/// Process exit codes of every `eurosim` command (documented in the README and `eurosim --help`).
namespace eurosim::app {
inline constexpr int kExitOk = 0;          ///< success
inline constexpr int kExitFailure = 1;     ///< runtime failure (cannot write a file, no display, ...)
inline constexpr int kExitBadInput = 2;    ///< bad input: invalid file, impossible command-line value, usage
inline constexpr int kExitNeverConnected = 3;  ///< `live`: no valid telemetry arrived at all; `sim --robot`,
                                               ///< `teleop`: the robot never answered
inline constexpr int kExitConnectionLost = 4;  ///< `live`: telemetry arrived, then stopped (Disconnected at the end);
                                               ///< `sim --robot`: the robot answered, then not at the end;
                                               ///< `teleop`: it answered, then not for --lost-after seconds
}  // namespace eurosim::app
