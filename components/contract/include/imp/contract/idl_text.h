#pragma once
// The text of idl/impedance.idl, embedded at build time (the MCAP "omgidl" schema data and
// imp_live's channel schemas).

#include <string_view>

namespace imp::contract {

/// The version of what imp_record writes, in its "recording" metadata as "schema_version"
/// (docs/recording.md, "Schema versions"). 1 (no such key): the schema kept the IDL escapes
/// `_header`/`_component`, log time = receive time, publish time = header.stamp_ns. 2: the
/// escapes are dropped, log time = the sample's stamp on the run's clock, publish time = receive
/// time. The CDR payloads are the same in both. 3: mode, command and law are IDL enums (4 bytes;
/// ControllerState gained law_name), so ControllerState, ModeCommand and Diagnostics payloads
/// differ from 1 and 2 (transport::DeserializeRecordedCdr reads every version).
inline constexpr int kSchemaVersion = 3;

/// The text of idl/impedance.idl with its escaped identifiers written plainly (`header`,
/// `component`, as OMG IDL defines the escape; idl/generate.py viewer_idl).
std::string_view ImpedanceIdl();

}  // namespace imp::contract
