#include "core/telemetry/PayloadReader.h"

#include <cmath>
#include <limits>

#include "core/common/JsonReader.h"
#include "core/common/Text.h"

namespace eurosim::telemetry::detail {
namespace {

std::string range_text(double lo, double hi) { return format_number(lo) + ".." + format_number(hi); }

}  // namespace

std::string describe(const OJson& j) {
  // Converting a container to nlohmann::json would copy it recursively: a 30,000-deep array overflows the
  // stack. Containers are described by their size, only scalars are converted.
  if (j.is_object()) return "an object";
  if (j.is_array()) return "an array of " + std::to_string(j.size()) + (j.size() == 1 ? " item" : " items");
  return describe_json(Json(j));
}

OJson parse_object(std::string_view text, const char* context, Problem& problem, std::string& error) {
  const std::string prefix = std::string(context) + ": ";
  OJson j;
  std::vector<JsonProblem> problems;
  if (!parse_json_document(text, j, problems)) {
    // The first problem names the message; a number that overflows a double (1e400) is a range problem.
    const JsonProblem& p = problems.front();
    problem = p.kind == JsonProblem::Kind::NumberOverflow ? Problem::OutOfRange : Problem::BadJson;
    switch (p.kind) {
      case JsonProblem::Kind::Syntax:
      case JsonProblem::Kind::NumberOverflow: error = prefix + p.what; break;
      case JsonProblem::Kind::DuplicateKey: error = prefix + p.path + ": " + p.what; break;
      default: error = prefix + "invalid JSON: byte " + std::to_string(p.offset) + ": " + p.what; break;
    }
    // A text field's size: the message may travel back in a reply's "error".
    error = printable(error, kMaxTextBytes);
    return OJson();
  }
  if (!j.is_object()) {
    problem = Problem::BadJson;
    error = prefix + "expected a JSON object, got " + describe(j);
    return OJson();
  }
  return j;
}

void PayloadReader::fail(Problem p, const std::string& field, const std::string& what) {
  if (!ok()) return;
  problem_ = p;
  // Printable whatever the field or the message quotes: the error goes into replies, logs and JSON output.
  error_ = printable(std::string(context_) + ": " + (field.empty() ? what : field + ": " + what), kMaxTextBytes);
}

const OJson* PayloadReader::member(const char* key, bool required) {
  const auto it = object_.find(key);
  if (it != object_.end()) return &*it;
  if (required) fail(Problem::BadField, key, "missing (required)");
  return nullptr;
}

double PayloadReader::checked_number(const OJson& j, const std::string& path, double lo, double hi) {
  if (!j.is_number()) {
    fail(Problem::BadField, path, "expected a number, got " + describe(j));
    return 0.0;
  }
  const double v = j.get<double>();
  if (!std::isfinite(v)) {
    fail(Problem::OutOfRange, path, "expected a finite number, got " + format_number(v));
    return 0.0;
  }
  if (v < lo || v > hi) {
    fail(Problem::OutOfRange, path, format_number(v) + " is outside " + range_text(lo, hi));
    return 0.0;
  }
  return v;
}

double PayloadReader::number(const char* key, double lo, double hi, bool required, double fallback) {
  const OJson* j = member(key, required);
  return j ? checked_number(*j, key, lo, hi) : fallback;
}

double PayloadReader::finite(const char* key, bool required) {
  constexpr double kMax = std::numeric_limits<double>::max();
  return number(key, -kMax, kMax, required);
}

Vec2 PayloadReader::position(const char* x_key, const char* y_key) {
  const double x = number(x_key, -kFieldMarginMm, field_.width_mm + kFieldMarginMm);
  const double y = number(y_key, -kFieldMarginMm, field_.height_mm + kFieldMarginMm);
  return {x, y};
}

Vec2 PayloadReader::point(const OJson& item, const std::string& path) {
  if (!item.is_array() || item.size() != 2) {
    fail(Problem::BadField, path, "expected [x_mm, y_mm], got " + describe(item));
    return {};
  }
  const double x = checked_number(item[0], path + "[0]", -kFieldMarginMm, field_.width_mm + kFieldMarginMm);
  const double y = checked_number(item[1], path + "[1]", -kFieldMarginMm, field_.height_mm + kFieldMarginMm);
  return {x, y};
}

std::int64_t PayloadReader::integer(const char* key, std::int64_t lo, std::int64_t hi, bool required,
                                    std::int64_t fallback) {
  const OJson* j = member(key, required);
  if (!j) return fallback;
  if (!j->is_number_integer()) {
    fail(Problem::BadField, key, "expected an integer, got " + describe(*j));
    return fallback;
  }
  // Unsigned values above INT64_MAX are out of every range this protocol uses.
  const bool too_big = j->is_number_unsigned() && j->get<std::uint64_t>() > static_cast<std::uint64_t>(hi);
  const std::int64_t v = too_big ? hi : j->get<std::int64_t>();
  if (too_big || v < lo || v > hi) {
    fail(Problem::OutOfRange, key, j->dump() + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
    return fallback;
  }
  return v;
}

bool PayloadReader::boolean(const char* key, bool required, bool fallback) {
  const OJson* j = member(key, required);
  if (!j) return fallback;
  if (!j->is_boolean()) {
    fail(Problem::BadField, key, "expected true or false, got " + describe(*j));
    return fallback;
  }
  return j->get<bool>();
}

std::string PayloadReader::string_value(const OJson& j, const std::string& path, bool allow_empty,
                                        std::size_t max_bytes) {
  if (!j.is_string()) {
    fail(Problem::BadField, path, "expected a string, got " + describe(j));
    return {};
  }
  const std::string& s = j.get_ref<const std::string&>();
  if (s.empty() && !allow_empty) fail(Problem::BadField, path, "must not be empty");
  if (max_bytes <= kMaxNameBytes && has_control_character(s)) {
    fail(Problem::BadField, path, "a name must not hold control characters, got " + quote_for_message(s));
  }
  if (s.size() > max_bytes) {
    fail(Problem::OutOfRange, path,
         "too long (" + std::to_string(s.size()) + " bytes, at most " + std::to_string(max_bytes) + ")");
  }
  return ok() ? s : std::string();
}

std::string PayloadReader::string(const char* key, bool required, bool allow_empty, std::size_t max_bytes) {
  const OJson* j = member(key, required);
  return j ? string_value(*j, key, allow_empty, max_bytes) : std::string();
}

const OJson* PayloadReader::list(const char* key, bool required) {
  const OJson* j = member(key, required);
  if (!j) return nullptr;
  if (!j->is_array()) {
    fail(Problem::BadField, key, "expected an array, got " + describe(*j));
    return nullptr;
  }
  if (j->size() > kMaxListItems) {
    fail(Problem::OutOfRange, key,
         "too many items (" + std::to_string(j->size()) + ", at most " + std::to_string(kMaxListItems) + ")");
    return nullptr;
  }
  return j;
}

std::vector<std::pair<std::string, double>> PayloadReader::angles(const char* key, bool required) {
  std::vector<std::pair<std::string, double>> out;
  const OJson* a = member(key, required);
  if (!a) return out;
  if (!a->is_object() || a->size() > kMaxListItems) {
    fail(Problem::BadField, key, "expected an object {name: angle_rad}, got " + describe(*a));
    return out;
  }
  for (const auto& [name, value] : a->items()) {
    const std::string path = join_path(key, name);
    string_value(OJson(name), path, false, kMaxNameBytes);
    const double angle = checked_number(value, path, -std::numeric_limits<double>::max(),
                                        std::numeric_limits<double>::max());
    if (!ok()) return {};
    out.emplace_back(name, angle);
  }
  return out;
}

int PayloadReader::version() {
  const OJson* v = member("v", false);
  if (!v) {
    fail(Problem::BadVersion, "v", "missing (every payload carries \"v\": " + std::to_string(kProtocolVersion) + ")");
    return 0;
  }
  if (!v->is_number_integer() || v->get<std::int64_t>() < 1 || v->get<std::int64_t>() > 1'000'000) {
    fail(Problem::BadVersion, "v", "expected a protocol version number, got " + describe(*v));
    return 0;
  }
  const int got = static_cast<int>(v->get<std::int64_t>());
  if (got != kProtocolVersion) {
    fail(Problem::BadVersion, "v",
         "protocol version " + std::to_string(got) + " is not supported (this build reads version " +
             std::to_string(kProtocolVersion) + ")");
  }
  return got;
}

}  // namespace eurosim::telemetry::detail
