// The Cyclone DDS implementation of Participant.

#include "../src/backend_participant.h"
#include "../src/backends.h"
#include "core.h"
#include "endpoints.h"

namespace imp::transport {

std::unique_ptr<Participant> detail::CreateCycloneParticipant(const ParticipantConfig& config) {
  using namespace cyclone_backend;
  return std::make_unique<
      BackendParticipant<Vendor::kCyclone, CycloneCore, CycloneWriter, CycloneReader>>(config);
}

}  // namespace imp::transport
