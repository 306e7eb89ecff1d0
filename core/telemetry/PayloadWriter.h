#pragma once
/// Internal to core/telemetry: the one writer of the telemetry schema (Telemetry.h). encode() sends what it
/// writes and match records store it (match_record_line, Recording.h), so the wire and the records cannot
/// drift apart.
#include <nlohmann/json.hpp>

#include "core/telemetry/Telemetry.h"

namespace eurosim::telemetry::detail {

/// `m` as its payload object: fields in the schema's order, "v": kProtocolVersion last. Optional fields at
/// the value a reader assumes when they are absent are left out where Telemetry.h says so. Deterministic.
nlohmann::ordered_json payload_json(const Message& m);

}  // namespace eurosim::telemetry::detail
