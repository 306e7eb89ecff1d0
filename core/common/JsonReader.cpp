#include "common/JsonReader.h"

#include "common/AtomicFile.h"

#include <cmath>
#include <set>
#include <sstream>

namespace eurosim {
namespace {

/// Tracks the path of the parser's position so that duplicate keys can be reported by path.
class DuplicateKeyTracker {
 public:
  explicit DuplicateKeyTracker(Diagnostics& diag) : diag_(diag) {}

  void on_event(nlohmann::json::parse_event_t event, const Json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (event) {
      case E::object_start:
        enter_value();
        frames_.push_back({false, 0, {}, path_here()});
        break;
      case E::array_start:
        enter_value();
        frames_.push_back({true, 0, {}, path_here()});
        break;
      case E::object_end:
      case E::array_end:
        leave_container();
        break;
      case E::key: on_key(parsed.get<std::string>()); break;
      case E::value: enter_value(); break;
    }
  }

 private:
  struct Frame {
    bool is_array;
    std::size_t next_index;
    std::set<std::string> keys;
    std::string path;
  };

  std::string path_here() const { return current_; }

  void enter_value() {
    if (frames_.empty()) {
      current_.clear();
      return;
    }
    Frame& f = frames_.back();
    if (f.is_array) current_ = index_path(f.path, f.next_index++);
  }

  void leave_container() {
    frames_.pop_back();
    current_ = frames_.empty() ? std::string() : frames_.back().path;
  }

  void on_key(const std::string& key) {
    Frame& f = frames_.back();
    current_ = join_path(f.path, key);
    if (!f.keys.insert(key).second) diag_.add(current_, "duplicate key (each key may appear once per object)");
  }

  Diagnostics& diag_;
  std::vector<Frame> frames_;
  std::string current_;
};

/// nlohmann's messages start with "[json.exception.parse_error.101] "; users do not need that part.
std::string strip_id(const std::string& what) {
  const auto end = what.find("] ");
  return end == std::string::npos ? what : what.substr(end + 2);
}

}  // namespace

std::optional<Json> parse_json_strict(const std::string& text, Diagnostics& diag) {
  DuplicateKeyTracker tracker(diag);
  const std::size_t before = diag.size();
  try {
    Json j = Json::parse(text, [&](int, nlohmann::json::parse_event_t event, Json& parsed) {
      tracker.on_event(event, parsed);
      return true;
    });
    if (diag.size() != before) return std::nullopt;
    return j;
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann counts the last byte it read from 1; report the 0-based offset of that byte.
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    diag.add("byte " + std::to_string(offset), "invalid JSON: " + strip_id(e.what()));
  } catch (const nlohmann::json::exception& e) {
    // Number overflow (1e400) is reported without a position; the message quotes the token, so find it.
    const std::string what = strip_id(e.what());
    const auto open = what.find('\'');
    const auto close = what.rfind('\'');
    const std::size_t at = open != std::string::npos && close > open
                               ? text.find(what.substr(open + 1, close - open - 1))
                               : std::string::npos;
    diag.add(at == std::string::npos ? std::string() : "byte " + std::to_string(at), "invalid JSON: " + what);
  }
  return std::nullopt;
}

std::optional<std::string> read_input_file(const std::string& path, Diagnostics& diag) {
  std::string text;
  std::string error;
  if (!read_whole_file(path, text, error)) {
    diag.add("", error);
    return std::nullopt;
  }
  return text;
}

std::string join_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string index_path(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

std::string describe_json(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array of " + std::to_string(j.size()) + (j.size() == 1 ? " item" : " items");
    case Json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case Json::value_t::string: {
      std::string s = j.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return "\"" + s + "\"";
    }
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return format_number(j.get<double>());
    default: return "a value of unsupported type";
  }
}

bool JsonReader::object(const Json& j, const std::string& path, std::initializer_list<const char*> allowed) {
  if (!j.is_object()) {
    error(path, "expected an object, got " + describe_json(j));
    return false;
  }
  for (const auto& item : j.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || item.key() == a;
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      error(join_path(path, item.key()), "unknown key (expected one of: " + list + ")");
    }
  }
  return true;
}

bool JsonReader::array(const Json& j, const std::string& path, std::size_t min_size) {
  if (!j.is_array()) {
    error(path, "expected an array, got " + describe_json(j));
    return false;
  }
  if (j.size() < min_size) {
    error(path, "expected at least " + std::to_string(min_size) + " items, got " + std::to_string(j.size()));
    return false;
  }
  return true;
}

const Json* JsonReader::required(const Json& obj, const std::string& path, const char* key) {
  const Json* v = optional(obj, key);
  if (v == nullptr) error(join_path(path, key), "missing required key");
  return v;
}

const Json* JsonReader::optional(const Json& obj, const char* key) {
  if (!obj.is_object()) return nullptr;
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

std::optional<double> JsonReader::number(const Json& j, const std::string& path, double lo, double hi) {
  const std::string range = "[" + format_number(lo) + ", " + format_number(hi) + "]";
  if (!j.is_number()) {
    error(path, "expected a number in " + range + ", got " + describe_json(j));
    return std::nullopt;
  }
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    error(path, "expected a number in " + range + ", got " + format_number(v));
    return std::nullopt;
  }
  return v;
}

std::optional<int> JsonReader::integer(const Json& j, const std::string& path, int lo, int hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const bool integral = j.is_number_integer() || (j.is_number_float() && std::isfinite(j.get<double>()) &&
                                                  std::floor(j.get<double>()) == j.get<double>());
  if (!integral) {
    error(path, "expected an integer in " + range + ", got " + describe_json(j));
    return std::nullopt;
  }
  const double v = j.get<double>();
  if (v < lo || v > hi) {
    error(path, "expected an integer in " + range + ", got " + format_number(v));
    return std::nullopt;
  }
  return static_cast<int>(v);
}

std::optional<std::string> JsonReader::string(const Json& j, const std::string& path, bool allow_empty) {
  if (!j.is_string()) {
    error(path, "expected a string, got " + describe_json(j));
    return std::nullopt;
  }
  std::string s = j.get<std::string>();
  if (!allow_empty && s.empty()) {
    error(path, "expected a non-empty string");
    return std::nullopt;
  }
  return s;
}

std::optional<bool> JsonReader::boolean(const Json& j, const std::string& path) {
  if (!j.is_boolean()) {
    error(path, "expected true or false, got " + describe_json(j));
    return std::nullopt;
  }
  return j.get<bool>();
}

std::optional<std::size_t> JsonReader::choice(const Json& j, const std::string& path,
                                              const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == s) return i;
    }
  }
  error(path, "expected one of " + list + ", got " + describe_json(j));
  return std::nullopt;
}

bool JsonReader::header(const Json& root, const char* format, int version, const char* kind) {
  const Json* f = required(root, "", "format");
  const Json* v = required(root, "", "version");
  if (f == nullptr || v == nullptr) return false;
  if (!f->is_string() || f->get<std::string>() != format) {
    error("format", std::string("expected \"") + format + "\", got " + describe_json(*f));
    return false;
  }
  if (!v->is_number_integer() || v->get<long long>() != version) {
    error("version", std::string("unsupported ") + kind + " version " + describe_json(*v) +
                         " (this EuroSim reads version " + std::to_string(version) + ")");
    return false;
  }
  return true;
}

std::optional<double> JsonReader::required_number(const Json& obj, const std::string& path, const char* key,
                                                  double lo, double hi) {
  const Json* v = required(obj, path, key);
  return v ? number(*v, join_path(path, key), lo, hi) : std::nullopt;
}

std::optional<int> JsonReader::required_integer(const Json& obj, const std::string& path, const char* key, int lo,
                                                int hi) {
  const Json* v = required(obj, path, key);
  return v ? integer(*v, join_path(path, key), lo, hi) : std::nullopt;
}

std::optional<std::string> JsonReader::required_string(const Json& obj, const std::string& path, const char* key) {
  const Json* v = required(obj, path, key);
  return v ? string(*v, join_path(path, key)) : std::nullopt;
}

}  // namespace eurosim
