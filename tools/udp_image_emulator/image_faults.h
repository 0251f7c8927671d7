#pragma once
// imp_udp_image_emulator's fault options as text → ImageFaults; throws imp::Error naming the
// option (the number and T[:MS] forms of imp_netft_emulator's, fault_options.h).

#include <string>

#include "udp_image_emulator/image_box.h"

namespace imp::tools {

struct ImageFaultTexts {
  std::string drop;                             ///< "P" [%]
  std::string stall;                            ///< "MS@T"
  std::string estop, amp_fault, encoder_error;  ///< "T[:MS]"
};

ImageFaults ParseImageFaults(const ImageFaultTexts& t, std::uint32_t seed);

}  // namespace imp::tools
