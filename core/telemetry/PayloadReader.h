#pragma once
/// Internal to core/telemetry: the checks shared by the telemetry and the command decoders. One reader per
/// payload; the first problem sticks (later reads return defaults), so a decoder reads every field in a
/// straight line and looks at `ok()` once at the end.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/telemetry/Telemetry.h"

namespace eurosim::telemetry::detail {

using OJson = nlohmann::ordered_json;

/// Longest robot, actuator, state, target, kind or source name. [Units: bytes]
inline constexpr std::size_t kMaxNameBytes = 64;
/// Longest free text (event details). [Units: bytes]
inline constexpr std::size_t kMaxTextBytes = 1024;
/// Most items of one list (plan steps, path points, actuator angles).
inline constexpr std::size_t kMaxListItems = 1000;

/// Parses `text` as a JSON object (parse_json_document: no BOM, at most kMaxJsonDepth levels, no repeated
/// key). On failure sets `problem`/`error` (prefixed with `context`, printable) and returns a null value.
/// Never throws; numbers that overflow a double (1e400) are OutOfRange, everything else BadJson.
OJson parse_object(std::string_view text, const char* context, Problem& problem, std::string& error);

class PayloadReader {
 public:
  PayloadReader(const char* context, const OJson& object, const FieldSpec& field)
      : context_(context), object_(object), field_(field) {}

  bool ok() const { return problem_ == Problem::None; }
  Problem problem() const { return problem_; }
  const std::string& error() const { return error_; }
  const OJson& object() const { return object_; }

  /// Records the first problem as `CONTEXT: FIELD: WHAT`, printable and at most kMaxTextBytes long (it may
  /// be sent back as a reply's "error", a text field).
  void fail(Problem p, const std::string& field, const std::string& what);

  /// The member `key`, or nullptr (reporting it when `required`).
  const OJson* member(const char* key, bool required);

  /// A finite number in [lo, hi]; `fallback` when optional and absent.
  double number(const char* key, double lo, double hi, bool required = true, double fallback = 0.0);
  /// A finite number (angles).
  double finite(const char* key, bool required = true);
  /// x and y of a position, within the field plus kFieldMarginMm.
  Vec2 position(const char* x_key, const char* y_key);
  /// One `[x, y]` point of a list, checked like position().
  Vec2 point(const OJson& item, const std::string& path);
  /// An integer in [lo, hi].
  std::int64_t integer(const char* key, std::int64_t lo, std::int64_t hi, bool required = true,
                       std::int64_t fallback = 0);
  bool boolean(const char* key, bool required = true, bool fallback = false);
  /// A string of at most `max_bytes` bytes (non-empty unless `allow_empty`). Names (`max_bytes` at most
  /// kMaxNameBytes) must not hold control characters.
  std::string string(const char* key, bool required = true, bool allow_empty = false,
                     std::size_t max_bytes = kMaxNameBytes);
  /// Checks one string value found at `path` (list items, object keys).
  std::string string_value(const OJson& j, const std::string& path, bool allow_empty, std::size_t max_bytes);
  /// An object {name: finite number} in its key order (names 1..kMaxNameBytes bytes); empty when optional
  /// and absent.
  std::vector<std::pair<std::string, double>> angles(const char* key, bool required);
  /// An array of at most kMaxListItems items, or nullptr (reporting it).
  const OJson* list(const char* key, bool required = true);
  /// The payload's "v": BadVersion unless it is kProtocolVersion. Returns the version read (0 if none).
  int version();

 private:
  double checked_number(const OJson& j, const std::string& path, double lo, double hi);

  const char* context_;
  const OJson& object_;
  const FieldSpec& field_;
  Problem problem_ = Problem::None;
  std::string error_;
};

/// A JSON value as a short text for messages: `"abc"`, `12`, `an object`.
std::string describe(const OJson& j);

}  // namespace eurosim::telemetry::detail
