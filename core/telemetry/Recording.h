#pragma once
/// Recordings of the telemetry link as JSON Lines, and reading them back (and match records) for replay.
///
///   line 1   {"format": "eurosim-recording", "version": 1, "source": str, "started": str}
///   then     {"rx": receive_time_s, "topic": str, "payload": str, "ts": str}   one per received message
/// "payload" and "ts" hold the raw bytes of those parts as JSON strings, so invalid messages are recorded
/// exactly. A part that is not valid UTF-8 (JSON strings cannot hold such bytes) is written instead as
/// "topic_b64" / "payload_b64" / "ts_b64": the bytes in standard base64 (RFC 4648, with padding).
///
/// The reader also takes match records (`eurosim sim --record`, core/match/MatchRecord.h): each
/// `{"t", "topic", "payload": {...}}` line becomes a frame with payload = the object as compact JSON,
/// timestamp = format_timestamp(t) and receive time t, so one replay path serves both.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/Text.h"
#include "core/telemetry/Telemetry.h"

namespace eurosim::telemetry {

inline constexpr int kRecordingVersion = 1;
inline constexpr const char* kRecordingFormat = "eurosim-recording";
/// Match records (core/match/MatchRecord.h): the header's "format" and "version", written and read here.
inline constexpr const char* kMatchRecordFormat = "eurosim-record";
inline constexpr int kMatchRecordVersion = 1;
/// Longer lines are malformed (a frame is at most kMaxPayloadBytes, base64 and escaping included). [Units: bytes]
inline constexpr std::size_t kMaxRecordingLineBytes = 8 * kMaxPayloadBytes;

struct RecordedFrame {
  double rx_s = 0.0;  ///< receive time on the recorder's clock [Units: s]
  Frame frame;
};

/// The header line and one frame line, each ending in "\n". `rx_s` must be finite.
std::string recording_header_line(const std::string& source, const std::string& started);
std::string recording_frame_line(double rx_s, const Frame& f);
/// One line of a match record after its header, ending in "\n": `{"t": t_s, "topic": ..., "payload": {...}}`
/// with the payload object encode() sends (one writer of the schema for both). `t_s` must be finite.
std::string match_record_line(double t_s, const Message& m);

/// Appends frames to a recording file, one complete line per write, flushed at once: a process killed
/// mid-stream leaves a file readable up to its last complete line.
class RecordingWriter {
 public:
  /// Creates (or truncates) `path` and writes the header. On failure `ok()` is false and `error()` says why,
  /// naming the file.
  RecordingWriter(const std::string& path, const std::string& source, const std::string& started);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  /// Writes one frame line; false (and error()) when the write failed or `rx_s` is not finite.
  bool append(double rx_s, const Frame& f);
  std::uint64_t frames_written() const { return frames_; }

 private:
  bool write_line(const std::string& line);

  std::string path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  std::string error_;
  std::uint64_t frames_ = 0;
};

struct RecordingContents {
  bool ok = false;
  std::string error;        ///< `FILE:LINE: what` when !ok
  std::string format;       ///< "eurosim-recording" or "eurosim-record"
  std::string source;       ///< recording: its "source"; match record: its "map"
  std::string started;      ///< recording only
  std::vector<RecordedFrame> frames;
  /// Set when the last line had no newline and did not parse (a writer killed mid-line): `FILE:LINE: ...`.
  /// The frames before it are returned; this is not a failure.
  std::string truncated;
};

/// Parses a recording or a match record held in `text`; `file_name` prefixes messages.
RecordingContents parse_recording(const std::string& text, const std::string& file_name);
/// Reads and parses the file at `path`.
RecordingContents read_recording(const std::string& path);

/// Standard base64 with padding, and its inverse (nullopt on any character or padding error).
std::string base64_encode(std::string_view bytes);
std::optional<std::string> base64_decode(std::string_view text);
/// True when `bytes` is well-formed UTF-8 (common/Text.h).
using ::eurosim::is_valid_utf8;

}  // namespace eurosim::telemetry
