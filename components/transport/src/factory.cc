// CreateParticipant: validates the configuration and dispatches to the chosen backend.

#include "backends.h"
#include "common.h"
#include "imp/transport/security.h"

namespace imp::transport {

std::unique_ptr<Participant> CreateParticipant(const ParticipantConfig& config) {
  detail::ValidateConfig(config);
  if (!config.security_folder.empty()) CheckSecurityFiles(SecurityFilesIn(config.security_folder));
  switch (config.vendor) {
    case Vendor::kFastDds:
      return detail::CreateFastDdsParticipant(config);
    case Vendor::kCyclone:
      return detail::CreateCycloneParticipant(config);
  }
  throw TransportError("invalid DDS vendor");
}

}  // namespace imp::transport
