#pragma once

// Entry points of the two DDS backends, called by CreateParticipant.

#include <memory>

#include "imp/transport/transport.h"

namespace imp::transport::detail {

std::unique_ptr<Participant> CreateFastDdsParticipant(const ParticipantConfig& config);
std::unique_ptr<Participant> CreateCycloneParticipant(const ParticipantConfig& config);

}  // namespace imp::transport::detail
