#include "core/common/Text.h"

#include <array>
#include <cstdint>
#include <cstdio>

namespace eurosim {
namespace {

/// The length of the valid UTF-8 sequence starting at `s[i]` (1..4), or 0 when the byte there does not start
/// one; `cp` receives its code point.
std::size_t utf8_sequence(std::string_view s, std::size_t i, std::uint32_t& cp) {
  const auto c = static_cast<unsigned char>(s[i]);
  const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  cp = n == 1 ? c : c & (0x7fu >> n);
  for (std::size_t k = 1; k < n; ++k) {
    const auto cc = static_cast<unsigned char>(s[i + k]);
    if ((cc & 0xc0) != 0x80) return 0;
    cp = (cp << 6) | (cc & 0x3fu);
  }
  static constexpr std::array<std::uint32_t, 5> kMin = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < kMin[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return 0;
  return n;
}

bool is_control(std::uint32_t cp) { return cp < 0x20 || (cp >= 0x7f && cp <= 0x9f); }

void append_escaped(std::string& out, std::string_view bytes) {
  for (const char b : bytes) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(b));
    out += hex;
  }
}

}  // namespace

bool is_valid_utf8(std::string_view bytes) {
  std::uint32_t cp = 0;
  for (std::size_t i = 0; i < bytes.size();) {
    const std::size_t n = utf8_sequence(bytes, i, cp);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

bool has_control_character(std::string_view text) {
  for (const char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7f) return true;
  }
  return false;
}

std::string printable(std::string_view text, std::size_t max_bytes) {
  constexpr std::string_view kCut = "...";
  if (max_bytes < 8) max_bytes = 8;
  std::string out;
  out.reserve(text.size() < max_bytes ? text.size() : max_bytes);
  std::size_t cut_len = 0;  // the longest prefix, at a character boundary, that leaves room for the "..."
  std::uint32_t cp = 0;
  for (std::size_t i = 0; i < text.size();) {
    // One character (or one bad byte) at a time, so that the text is only ever cut between characters.
    std::size_t n = utf8_sequence(text, i, cp);
    const bool escape = n == 0 || is_control(cp);
    if (n == 0) n = 1;
    if (escape) append_escaped(out, text.substr(i, n));
    else out.append(text.substr(i, n));
    i += n;
    if (out.size() > max_bytes) {
      out.resize(cut_len);
      out += kCut;
      return out;
    }
    if (out.size() + kCut.size() <= max_bytes) cut_len = out.size();
  }
  return out;
}

}  // namespace eurosim
