// libFuzzer harness: the UDP process image's frame parsers on arbitrary datagrams — the input
// frame as the udp_image driver parses each datagram it receives (and orders it by sequence),
// the output frame as the emulated box parses each one (joint_io/udp_image/process_image.h,
// sequence_window.h, udp_image_emulator/image_box.h).
//
// Input: datagrams, each a length byte (0..255) and that many bytes (a short tail is the last).
// Invariants: an input frame parses only if it is exactly 44 bytes, an output frame only if 28,
// and then each encodes back to the same bytes; the unwrapped sequence of accepted frames
// strictly increases; every frame gets one verdict (accepted + late = parsed); the box's torque
// for any output frame is finite and within 2^31 µN·m.

#include <cmath>
#include <cstdint>
#include <cstring>

#include "fuzz_support.h"
#include "joint_io/udp_image/process_image.h"
#include "joint_io/udp_image/sequence_window.h"
#include "udp_image_emulator/image_box.h"

using namespace imp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pi::SequenceWindow window;
  tools::ImageBox box({});
  std::uint64_t newest = 0, parsed = 0, accepted = 0;
  std::size_t at = 0;
  double t_s = 0;
  while (at < size) {
    const std::size_t length = std::min<std::size_t>(data[at], size - at - 1);
    const std::uint8_t* datagram = data + at + 1;
    at += 1 + length;
    t_s += 0.0025;
    const auto in = pi::DecodeInput(datagram, length);
    fuzz::Check(!in || length == pi::kInputSize, "input frame of the wrong size parsed");
    if (in) {
      const auto bytes = pi::Encode(*in);
      fuzz::Check(std::memcmp(bytes.data(), datagram, pi::kInputSize) == 0, "input round trip");
      ++parsed;
      if (const auto seq = window.Accept(in->seq)) {
        fuzz::Check(*seq > newest, "sequence did not increase");
        newest = *seq;
        ++accepted;
      }
    }
    const auto out = pi::DecodeOutput(datagram, length);
    fuzz::Check(!out || length == pi::kOutputSize, "output frame of the wrong size parsed");
    if (out) {
      const auto bytes = pi::Encode(*out);
      fuzz::Check(std::memcmp(bytes.data(), datagram, pi::kOutputSize) == 0, "output round trip");
    }
    // The box between datagrams latches a sample, so that an output frame can answer it.
    if (length % 3 == 0) box.OnSample(t_s, at, JointReading{});
    const auto torque = box.OnOutput(datagram, length, t_s);
    if (torque) {
      fuzz::Check(torque->tau_Nm.allFinite(), "torque not finite");
      fuzz::Check(torque->tau_Nm.cwiseAbs().maxCoeff() <= 2147.483648, "torque beyond range");
    }
    box.Tick(t_s);
  }
  fuzz::Check(accepted + window.late() == parsed, "a frame without a verdict");
  return 0;
}
