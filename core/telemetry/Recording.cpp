#include "core/telemetry/Recording.h"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/common/AtomicFile.h"
#include "core/common/JsonReader.h"
#include "core/telemetry/PayloadReader.h"
#include "core/telemetry/PayloadWriter.h"

namespace eurosim::telemetry {
namespace {

using detail::OJson;
using detail::PayloadReader;

constexpr const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Writes `bytes` under `key`, or base64 under `key_b64` when they are not UTF-8.
void put_bytes(OJson& j, const std::string& key, const std::string& bytes) {
  if (is_valid_utf8(bytes)) {
    j[key] = bytes;
  } else {
    j[key + "_b64"] = base64_encode(bytes);
  }
}

/// Reads what put_bytes wrote.
std::string get_bytes(PayloadReader& r, const std::string& key) {
  const std::string b64 = key + "_b64";
  if (const OJson* j = r.member(b64.c_str(), false)) {
    std::string text = r.string_value(*j, b64, true, kMaxRecordingLineBytes);
    std::optional<std::string> bytes = base64_decode(text);
    if (!bytes) r.fail(Problem::BadField, b64, "not valid base64");
    return bytes.value_or(std::string());
  }
  return r.string(key.c_str(), true, true, kMaxRecordingLineBytes);
}


/// One line after the header: a frame, or an error message (without the `FILE:LINE: ` prefix).
bool parse_frame_line(const std::string& line, bool match_record, RecordedFrame& out, std::string& error) {
  Problem problem = Problem::None;
  const char* context = match_record ? "record line" : "frame";
  const OJson j = detail::parse_object(line, context, problem, error);
  if (problem != Problem::None) return false;
  PayloadReader r(context, j, FieldSpec{});
  if (match_record) {
    out.rx_s = r.number("t", 0.0, kMaxMatchTimeS);
    out.frame.topic = r.string("topic");
    const OJson* payload = r.member("payload", true);
    if (payload && !payload->is_object()) {
      r.fail(Problem::BadField, "payload", "expected an object, got " + detail::describe(*payload));
    }
    if (r.ok()) {
      out.frame.payload = dump_json(*payload);
      out.frame.timestamp = format_timestamp(out.rx_s);
    }
  } else {
    out.rx_s = r.number("rx", 0.0, kMaxClockS);
    out.frame.topic = get_bytes(r, "topic");
    out.frame.payload = get_bytes(r, "payload");
    out.frame.timestamp = get_bytes(r, "ts");
  }
  error = r.error();
  return r.ok();
}

/// The header line: sets format/source/started, or returns the error.
bool parse_header(const std::string& line, RecordingContents& c, std::string& error) {
  Problem problem = Problem::None;
  const OJson j = detail::parse_object(line, "header", problem, error);
  if (problem != Problem::None) return false;
  PayloadReader r("header", j, FieldSpec{});
  c.format = r.string("format");
  const bool recording = c.format == kRecordingFormat;
  if (r.ok() && !recording && c.format != kMatchRecordFormat) {
    r.fail(Problem::BadField, "format",
           quote_for_message(c.format) + " is not a recording (expected \"" + kRecordingFormat + "\" or \"" +
               kMatchRecordFormat + "\")");
  }
  // Each format has its own version: a match record is checked against the match record's.
  const int supported = recording ? kRecordingVersion : kMatchRecordVersion;
  const std::int64_t version = r.integer("version", 0, std::numeric_limits<int>::max());
  if (r.ok() && version != supported) {
    r.fail(Problem::BadVersion, "version",
           "version " + std::to_string(version) + " is not supported (this build reads " + quote_for_message(c.format) +
               " version " + std::to_string(supported) + ")");
  }
  c.source = r.string(recording ? "source" : "map", false, true, kMaxRecordingLineBytes);
  if (recording) c.started = r.string("started", false, true, kMaxRecordingLineBytes);
  error = r.error();
  return r.ok();
}

}  // namespace

std::string recording_header_line(const std::string& source, const std::string& started) {
  OJson j = {{"format", kRecordingFormat}, {"version", kRecordingVersion}};
  put_bytes(j, "source", source);
  put_bytes(j, "started", started);
  return dump_json(j) + "\n";
}

std::string recording_frame_line(double rx_s, const Frame& f) {
  OJson j = {{"rx", rx_s}};
  put_bytes(j, "topic", f.topic);
  put_bytes(j, "payload", f.payload);
  put_bytes(j, "ts", f.timestamp);
  return dump_json(j) + "\n";
}

std::string match_record_line(double t_s, const Message& m) {
  const OJson line = {{"t", t_s}, {"topic", to_string(topic_of(m))}, {"payload", detail::payload_json(m)}};
  return dump_json(line) + "\n";
}

RecordingWriter::RecordingWriter(const std::string& path, const std::string& source, const std::string& started)
    : path_(path), file_(std::fopen(path.c_str(), "wb"), &std::fclose) {
  if (!file_) {
    file_.reset();
    error_ = path + ": cannot create the recording: " + std::strerror(errno);
    return;
  }
  write_line(recording_header_line(source, started));
}

bool RecordingWriter::write_line(const std::string& line) {
  if (!file_) return false;
  // One fwrite per line, then a flush: the file never holds more than one incomplete line.
  if (std::fwrite(line.data(), 1, line.size(), file_.get()) != line.size() || std::fflush(file_.get()) != 0) {
    error_ = path_ + ": write failed: " + std::strerror(errno);
    return false;
  }
  return true;
}

bool RecordingWriter::append(double rx_s, const Frame& f) {
  if (!std::isfinite(rx_s)) {
    error_ = path_ + ": receive time " + format_timestamp(rx_s) + " is not a finite number of seconds";
    return false;
  }
  if (!ok() || !write_line(recording_frame_line(rx_s, f))) return false;
  ++frames_;
  return true;
}

RecordingContents parse_recording(const std::string& text, const std::string& file_name) {
  RecordingContents c;
  std::size_t pos = 0;
  std::size_t line_no = 0;
  const auto where = [&](std::size_t n) { return file_name + ":" + std::to_string(n) + ": "; };
  if (text.empty()) {
    c.error = file_name + ": empty file (expected a header line)";
    return c;
  }
  while (pos < text.size()) {
    // 1. Cut the next line; a last line without its newline may be one a killed writer left half-written.
    const std::size_t end = text.find('\n', pos);
    const bool complete = end != std::string::npos;
    const std::string line = text.substr(pos, complete ? end - pos : std::string::npos);
    pos = complete ? end + 1 : text.size();
    ++line_no;
    std::string error;
    if (line.size() > kMaxRecordingLineBytes) {
      error = "line of " + std::to_string(line.size()) + " bytes is over the limit of " +
              std::to_string(kMaxRecordingLineBytes);
    } else if (line.empty()) {
      error = "empty line";
    }
    // 2. The header, then frames.
    RecordedFrame f;
    const bool parsed = error.empty() && (line_no == 1 ? parse_header(line, c, error)
                                                       : parse_frame_line(line, c.format == kMatchRecordFormat, f, error));
    if (parsed && line_no > 1) c.frames.push_back(std::move(f));
    if (parsed) continue;
    if (!complete && line_no > 1) {
      c.truncated = where(line_no) + "incomplete last line (" + std::to_string(line.size()) +
                    " bytes without a newline), ignored: " + error;
      break;
    }
    c.error = where(line_no) + error;
    return c;
  }
  c.ok = true;
  return c;
}

RecordingContents read_recording(const std::string& path) {
  std::string text;
  std::string error;
  if (!read_whole_file(path, text, error, kMaxRecordingFileBytes)) {
    RecordingContents c;
    c.error = path + ": " + error;
    return c;
  }
  return parse_recording(text, path);
}

std::string base64_encode(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63u] : '=';
  }
  return out;
}

std::optional<std::string> base64_decode(std::string_view text) {
  if (text.size() % 4 != 0) return std::nullopt;
  std::string out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t v = 0;
    int pad = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const char ch = text[i + k];
      const char* at = ch == '\0' ? nullptr : std::strchr(kAlphabet, ch);
      const bool padding = ch == '=' && i + 4 == text.size() && k >= 2;
      if (!at && !padding) return std::nullopt;
      if (pad > 0 && !padding) return std::nullopt;  // data after padding
      pad += padding ? 1 : 0;
      v = (v << 6) | (at ? static_cast<std::uint32_t>(at - kAlphabet) : 0u);
    }
    for (int k = 0; k < 3 - pad; ++k) out += static_cast<char>((v >> (16 - 8 * k)) & 0xffu);
  }
  return out;
}

}  // namespace eurosim::telemetry
