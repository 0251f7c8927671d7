#include "udp_image_emulator/image_faults.h"

#include "netft_emulator/fault_options.h"

namespace imp::tools {

ImageFaults ParseImageFaults(const ImageFaultTexts& t, std::uint32_t seed) {
  ImageFaults f;
  f.seed = seed;
  if (!t.drop.empty()) f.drop_percent = ParseFaultNumber("--drop", t.drop, 0, 100);
  if (!t.stall.empty()) f.stall = ParseStallFault("--stall", t.stall);
  if (!t.estop.empty()) f.estop = ParseTimedFault("--estop", t.estop);
  if (!t.amp_fault.empty()) f.amp_fault = ParseTimedFault("--amp-fault", t.amp_fault);
  if (!t.encoder_error.empty())
    f.encoder_error = ParseTimedFault("--encoder-error", t.encoder_error);
  return f;
}

}  // namespace imp::tools
