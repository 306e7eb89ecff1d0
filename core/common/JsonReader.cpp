#include "core/common/JsonReader.h"

#include "core/common/AtomicFile.h"

#include <cmath>
#include <deque>
#include <sstream>
#include <unordered_set>

#include "core/common/Text.h"

namespace eurosim {
namespace {

/// nlohmann's messages start with "[json.exception.parse_error.101] "; users do not need that part.
std::string strip_id(const std::string& what) {
  const auto end = what.find("] ");
  return end == std::string::npos ? what : what.substr(end + 2);
}

/// Keys longer than this are cut in the paths of messages.
constexpr std::size_t kPathKeyBytes = 64;
/// Repeated keys listed one by one; the rest are summed up in one problem.
constexpr std::size_t kMaxListedDuplicates = Diagnostics::kMaxKept;

/// Builds the document from nlohmann's SAX events (its parser is iterative), with the checks its DOM parser
/// lacks: nesting depth, and repeated keys reported by path. Containers are filled in place, so parsing is
/// linear in the text: no path is built unless a key repeats.
template <class J>
class DomBuilder {
 public:
  using number_integer_t = typename J::number_integer_t;
  using number_unsigned_t = typename J::number_unsigned_t;
  using number_float_t = typename J::number_float_t;
  using string_t = typename J::string_t;
  using binary_t = typename J::binary_t;
  using object_t = typename J::object_t;
  using array_t = typename J::array_t;

  DomBuilder(J& root, std::vector<JsonProblem>& problems) : root_(root), problems_(problems) {}

  bool too_deep() const { return too_deep_; }
  /// Repeated keys beyond the first kMaxListedDuplicates (counted, not listed).
  std::size_t unlisted_duplicates() const { return duplicates_ > kMaxListedDuplicates ? duplicates_ - kMaxListedDuplicates : 0; }

  bool null() { return value(J(nullptr)); }
  bool boolean(bool v) { return value(J(v)); }
  bool number_integer(number_integer_t v) { return value(J(v)); }
  bool number_unsigned(number_unsigned_t v) { return value(J(v)); }
  bool number_float(number_float_t v, const string_t&) { return value(J(v)); }
  bool string(string_t& v) { return value(J(std::move(v))); }
  bool binary(binary_t&) { return value(J(nullptr)); }  // never produced by the JSON parser

  bool start_object(std::size_t) { return open(J(nlohmann::detail::value_t::object), false); }
  bool start_array(std::size_t) { return open(J(nlohmann::detail::value_t::array), true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(string_t& k) {
    Frame& f = frames_.back();
    object_t& obj = *f.container->template get_ptr<object_t*>();
    const bool fresh = f.keys.insert(k).second;
    if (!fresh) {
      if (++duplicates_ <= kMaxListedDuplicates) {
        JsonProblem p;
        p.kind = JsonProblem::Kind::DuplicateKey;
        p.path = path_to(k);
        p.what = "duplicate key (each key may appear once per object)";
        problems_.push_back(std::move(p));
      }
      // The repeated key's value is parsed into a scratch slot: the first value stays.
      discarded_.emplace_back();
      slot_ = &discarded_.back();
    } else {
      // Appended at the end: for ordered_json that is the document's order, without ordered_map's linear
      // search for an existing key (the key set above answers that).
      slot_ = insert(obj, k);
    }
    f.label = k;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) {
    JsonProblem p;
    p.kind = e.id == 406 ? JsonProblem::Kind::NumberOverflow : JsonProblem::Kind::Syntax;
    // nlohmann counts the bytes it read from 1: a syntax error is reported at the last byte read, an
    // overflowing number at its first byte.
    p.offset = p.kind == JsonProblem::Kind::NumberOverflow && position >= token.size() ? position - token.size()
                                                                                        : (position > 0 ? position - 1 : 0);
    const std::string what = strip_id(e.what());
    p.what = printable(p.kind == JsonProblem::Kind::Syntax ? "invalid JSON: " + what : what);
    problems_.push_back(std::move(p));
    return false;
  }

 private:
  struct Frame {
    J* container;
    bool is_array;
    std::size_t count = 0;     // arrays: items started so far
    std::string label;         // objects: the current key
    std::unordered_set<std::string> keys;
  };

  static J* insert(typename nlohmann::json::object_t& obj, const std::string& k) { return &obj[k]; }
  static J* insert(typename nlohmann::ordered_json::object_t& obj, const std::string& k) {
    using Base = typename nlohmann::ordered_json::object_t::Container;
    Base& items = obj;
    items.emplace_back(k, J());
    return &items.back().second;
  }

  /// Where the next value goes: the root, the end of the open array, or the slot of the last key.
  J* place(J&& v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = frames_.back();
    if (f.is_array) {
      ++f.count;
      array_t& a = *f.container->template get_ptr<array_t*>();
      a.push_back(std::move(v));
      return &a.back();
    }
    *slot_ = std::move(v);
    return slot_;
  }

  bool value(J&& v) {
    place(std::move(v));
    return true;
  }

  bool open(J&& container, bool is_array) {
    if (frames_.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
      too_deep_ = true;
      return false;
    }
    J* at = place(std::move(container));
    frames_.push_back({at, is_array, 0, {}, {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  /// The path of key `k` in the innermost object (only built when a key repeats).
  std::string path_to(const std::string& k) const {
    std::string path;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      path = f.is_array ? index_path(path, f.count - 1) : join_path(path, printable(f.label, kPathKeyBytes));
    }
    return join_path(path, printable(k, kPathKeyBytes));
  }

  J& root_;
  std::vector<JsonProblem>& problems_;
  std::vector<Frame> frames_;
  J* slot_ = nullptr;
  std::deque<J> discarded_;  // stable addresses: a discarded value may hold open containers
  std::size_t duplicates_ = 0;
  bool too_deep_ = false;
};

/// The offset of the byte that opens container number kMaxJsonDepth + 1 on the current path (the text up to
/// there is known to be valid JSON: the parser got that far).
std::size_t depth_offset(std::string_view text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return text.size();
}

}  // namespace

template <class BasicJson>
bool parse_json_document(std::string_view text, BasicJson& out, std::vector<JsonProblem>& problems) {
  const std::size_t before = problems.size();
  out = BasicJson();
  // nlohmann's lexer would skip a byte order mark; the formats say UTF-8 without one.
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    problems.push_back({JsonProblem::Kind::ByteOrderMark, 0, {},
                        "starts with a UTF-8 byte order mark (BOM); expected UTF-8 without one"});
    return false;
  }
  // nlohmann's lexer takes a NUL byte for the end of the input: "{...}\0anything" would pass as one object.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    problems.push_back({JsonProblem::Kind::NulByte, nul, {}, "a NUL byte (JSON text holds none)"});
    return false;
  }
  DomBuilder<BasicJson> builder(out, problems);
  bool ok = false;
  try {
    ok = BasicJson::sax_parse(text.begin(), text.end(), &builder);
  } catch (const std::exception& e) {
    // Only allocation failures can get here (the SAX interface reports everything else).
    problems.push_back({JsonProblem::Kind::Syntax, 0, {}, printable(std::string("cannot parse: ") + e.what())});
  }
  if (const std::size_t more = builder.unlisted_duplicates(); more > 0) {
    problems.push_back({JsonProblem::Kind::DuplicateKey, 0, {}, std::to_string(more) + " more duplicate keys"});
  }
  if (builder.too_deep()) {
    problems.push_back({JsonProblem::Kind::TooDeep, depth_offset(text), {},
                        "nested deeper than " + std::to_string(kMaxJsonDepth) +
                            " levels of arrays and objects (the limit of every EuroSim reader)"});
  }
  if (!ok && problems.size() == before) problems.push_back({JsonProblem::Kind::Syntax, 0, {}, "invalid JSON"});
  if (problems.size() != before) {
    out = BasicJson();
    return false;
  }
  return true;
}

template bool parse_json_document<nlohmann::json>(std::string_view, nlohmann::json&, std::vector<JsonProblem>&);
template bool parse_json_document<nlohmann::ordered_json>(std::string_view, nlohmann::ordered_json&,
                                                          std::vector<JsonProblem>&);

std::optional<Json> parse_json_strict(const std::string& text, Diagnostics& diag) {
  Json j;
  std::vector<JsonProblem> problems;
  if (parse_json_document(text, j, problems)) return j;
  for (const JsonProblem& p : problems) {
    if (p.kind == JsonProblem::Kind::DuplicateKey) diag.add(p.path, p.what);
    else diag.add("byte " + std::to_string(p.offset), p.kind == JsonProblem::Kind::Syntax ? p.what : "invalid JSON: " + p.what);
  }
  return std::nullopt;
}

std::optional<std::string> read_input_file(const std::string& path, Diagnostics& diag, std::size_t max_bytes) {
  std::string text;
  std::string error;
  if (!read_whole_file(path, text, error, max_bytes)) {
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
      return "\"" + printable(j.get_ref<const std::string&>(), 40) + "\"";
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
  std::string list;  // built once, for the first unknown key
  for (const auto& item : j.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || item.key() == a;
    if (known) continue;
    if (diag_.full()) {  // counted, but no message is built for it: an object may have a million keys
      diag_.add({}, {});
      continue;
    }
    if (list.empty()) {
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    }
    error(join_path(path, item.key()), "unknown key (expected one of: " + list + ")");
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
