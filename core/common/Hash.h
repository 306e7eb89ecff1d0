#pragma once
/// Content hashes: FNV-1a 64 over bytes. Not cryptographic: it names contents (a map's hash in policy and plan
/// files) and pins golden values (match records), so its output must never change.
#include <string>
#include <string_view>

namespace eurosim {

/// FNV-1a 64 of `text`, as 16 lower-case hex digits ("cbf29ce484222325" for the empty text).
std::string content_hash(std::string_view text);

}  // namespace eurosim
