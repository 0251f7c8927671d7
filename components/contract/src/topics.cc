#include "imp/contract/topics.h"

namespace imp::contract {

const char* ModeName(Mode mode) {
  switch (mode) {
    case Mode::kStarting:
      return "starting";
    case Mode::kReady:
      return "ready";
    case Mode::kRunning:
      return "running";
    case Mode::kSafeStop:
      return "safe-stop";
    case Mode::kFault:
      return "fault";
  }
  return "?";
}

}  // namespace imp::contract
