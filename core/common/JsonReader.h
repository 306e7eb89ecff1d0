#pragma once
/// Validating access to parsed JSON: every read names its path, and every problem becomes a Diagnostic
/// instead of an exception, so one pass over a file reports all of its problems.
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/Diagnostics.h"
#include "core/common/InputLimits.h"

namespace eurosim {

using Json = nlohmann::json;

/// Arrays and objects inside each other: every JSON reader (files and wire messages) rejects deeper
/// documents, so no input can make parsing, copying or reporting cost more than linear time and memory.
inline constexpr int kMaxJsonDepth = 64;

/// Why a text is not a usable JSON document.
struct JsonProblem {
  enum class Kind { Syntax, NumberOverflow, TooDeep, DuplicateKey, ByteOrderMark, NulByte };
  Kind kind = Kind::Syntax;
  std::size_t offset = 0;  ///< byte offset (0-based) of the problem; for DuplicateKey, of the document
  std::string path;        ///< DuplicateKey: the JSON path of the repeated key (`elements[2].x_mm`)
  std::string what;        ///< printable (Text.h), without the offset or path
};

/// Parses `text` as one JSON document in linear time and memory: rejects a leading UTF-8 byte order mark, a
/// NUL byte anywhere (nlohmann would end the document there), nesting deeper than kMaxJsonDepth, numbers that overflow a double, and a key repeated within one object
/// (the first Diagnostics::kMaxKept such keys are reported by path, the rest counted in one more problem;
/// every other problem stops the parse). Objects of nlohmann::ordered_json keep
/// the document's key order. False with `problems` filled when the text is not usable. Instantiated for
/// nlohmann::json and nlohmann::ordered_json.
template <class BasicJson>
bool parse_json_document(std::string_view text, BasicJson& out, std::vector<JsonProblem>& problems);

/// parse_json_document for files: every problem as a Diagnostic (`byte N` or the key's path); nullopt when
/// the text is not usable JSON.
std::optional<Json> parse_json_strict(const std::string& text, Diagnostics& diag);

/// The contents of an input file of at most `max_bytes` (InputLimits.h), or nullopt with the reason added to
/// `diag`: only regular files are read (a directory, FIFO or device is refused before reading).
std::optional<std::string> read_input_file(const std::string& path, Diagnostics& diag, std::size_t max_bytes);

/// `j` as JSON text for output (nlohmann's dump with `indent`), never throwing: bytes that are not valid
/// UTF-8 become U+FFFD. Every JSON that EuroSim prints or sends goes through this.
template <class BasicJson>
std::string dump_json(const BasicJson& j, int indent = -1) {
  return j.dump(indent, ' ', false, nlohmann::detail::error_handler_t::replace);
}

/// `path.key` or `key` at the root.
std::string join_path(const std::string& path, const std::string& key);
/// `path[index]`.
std::string index_path(const std::string& path, std::size_t index);

/// A short rendering of a JSON value for messages: `"abc"`, `12`, `an object`, ...
std::string describe_json(const Json& j);

/// Compact number formatting for messages and tables: 3000, -12, 0.5.
std::string format_number(double v);

class JsonReader {
 public:
  explicit JsonReader(Diagnostics& diag) : diag_(diag) {}

  Diagnostics& diagnostics() { return diag_; }
  void error(const std::string& path, const std::string& what) { diag_.add(path, what); }

  /// True when `j` is an object; reports keys of `j` that are not in `allowed`.
  bool object(const Json& j, const std::string& path, std::initializer_list<const char*> allowed);
  /// True when `j` is an array (with at least `min_size` items).
  bool array(const Json& j, const std::string& path, std::size_t min_size = 0);

  /// The member `key` of object `obj`; reports it missing when absent.
  const Json* required(const Json& obj, const std::string& path, const char* key);
  /// The member `key` of object `obj`, or nullptr when absent.
  static const Json* optional(const Json& obj, const char* key);

  /// A finite number in [lo, hi]; reports wrong types, non-finite values and range violations.
  std::optional<double> number(const Json& j, const std::string& path, double lo, double hi);
  /// An integer in [lo, hi].
  std::optional<int> integer(const Json& j, const std::string& path, int lo, int hi);
  std::optional<std::string> string(const Json& j, const std::string& path, bool allow_empty = false);
  std::optional<bool> boolean(const Json& j, const std::string& path);

  /// One of `names` (returns its index); reports the accepted names otherwise.
  std::optional<std::size_t> choice(const Json& j, const std::string& path, const std::vector<std::string>& names);

  /// Checks the `"format"` and `"version"` keys every EuroSim file carries; `kind` names the file type in
  /// the message ("map", "policy"). False when the file is not of this format or version.
  bool header(const Json& root, const char* format, int version, const char* kind);

  /// Convenience: required member read as number/integer/string.
  std::optional<double> required_number(const Json& obj, const std::string& path, const char* key, double lo,
                                        double hi);
  std::optional<int> required_integer(const Json& obj, const std::string& path, const char* key, int lo, int hi);
  std::optional<std::string> required_string(const Json& obj, const std::string& path, const char* key);

 private:
  Diagnostics& diag_;
};

}  // namespace eurosim
