#pragma once

// Remote participants that this process's secure participants refused (DDS Security: the remote
// failed authentication, or its permissions did not validate), as the vendor reports them:
// docs/security.md, "Refused participants".

#include <cstdint>
#include <string>

namespace imp::transport {

/// The refusals counted so far in this process, by all its participants.
struct Refusals {
  std::uint64_t count = 0;  ///< remote participants refused (each report of the vendor)
  std::string last;         ///< GUID of the last one (status.h's ToString), "" if none
};

/// The refusals so far. Fast DDS 2.9 reports each one (DomainParticipantListener::
/// onParticipantAuthentication with UNAUTHORIZED_PARTICIPANT); Cyclone DDS 0.10 has no such
/// callback or status in its API (it only logs the failure), so its participants count none.
Refusals RefusedParticipants();

namespace detail {
/// Counts one refusal of remote participant `remote` by local participant `participant` and logs
/// it on stderr (a backend's listener calls this).
void CountRefusal(const std::string& participant, const std::string& remote);
}  // namespace detail

}  // namespace imp::transport
