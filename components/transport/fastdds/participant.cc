// The Fast DDS implementation of Participant.

#include "../src/backend_participant.h"
#include "../src/backends.h"
#include "core.h"
#include "endpoints.h"

namespace imp::transport {

std::unique_ptr<Participant> detail::CreateFastDdsParticipant(const ParticipantConfig& config) {
  using namespace fastdds_backend;
  return std::make_unique<BackendParticipant<Vendor::kFastDds, FastCore, FastWriter, FastReader>>(
      config);
}

}  // namespace imp::transport
