#pragma once

// Recorded payloads of every schema version (docs/recording.md, "Schema versions"), read into
// today's message types: what imp_report, imp_replay and imp_run's recording check use, so that
// a recording made before the IDL enums (versions 1 and 2) stays readable.

#include <cstddef>
#include <cstdint>

namespace imp::transport {

/// Parses an encapsulated CDR payload that imp_record wrote under `schema_version` (the
/// recording's "schema_version", mcap::RecordingSchemaVersion) into a T of today's IDL. Versions
/// 1 and 2 carried mode and command as uint8 and the law as a string: those are mapped to the
/// enums (law: its name, LAW_OTHER for a name outside the enum; law_name keeps the name).
/// Throws TransportError on malformed input, a value outside an enum, or a version newer than
/// contract::kSchemaVersion.
template <class T>
T DeserializeRecordedCdr(const std::uint8_t* data, std::size_t size, int schema_version);

}  // namespace imp::transport
