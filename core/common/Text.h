#pragma once
/// Text from outside (files, sockets, command lines) on its way into a message, a log or a JSON output: it
/// is checked for UTF-8 and made printable, so that no byte of it can break a terminal, a log line or a JSON
/// serialiser (nlohmann's dump() throws on invalid UTF-8).
#include <cstddef>
#include <string>
#include <string_view>

namespace eurosim {

/// True when `bytes` is well-formed UTF-8 (shortest forms only, no surrogates, at most U+10FFFF).
bool is_valid_utf8(std::string_view bytes);

/// True when `text` holds a C0 control character (U+0000..U+001F) or DEL (U+007F): not allowed in ids and
/// names, which end up in file names, tables and terminal lines.
bool has_control_character(std::string_view text);

/// `text` made safe to print and to put in JSON: valid UTF-8 characters other than control characters are
/// kept; control characters (C0, DEL, C1) and bytes that are not part of valid UTF-8 are written as `\xNN`
/// (each byte). The result is at most `max_bytes` long [Limit: >= 8]; a text cut short ends in "...", and no
/// character is split. Idempotent: printable(printable(t, n), n) == printable(t, n).
std::string printable(std::string_view text, std::size_t max_bytes = 1024);

}  // namespace eurosim
