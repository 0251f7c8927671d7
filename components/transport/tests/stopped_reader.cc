// Helper process of linger_test: one reliable JointState reader that matches and then waits to
// be stopped (SIGSTOP: it then acknowledges nothing) or killed. Prints "matched" once a writer
// has matched. Usage: stopped_reader fastdds|cyclone DOMAIN TOPIC

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "imp/transport/transport.h"

int main(int argc, char** argv) {
  using namespace imp::transport;
  if (argc != 4) {
    std::fprintf(stderr, "usage: stopped_reader VENDOR DOMAIN TOPIC\n");
    return 2;
  }
  ParticipantConfig config;
  config.vendor = ParseVendor(argv[1]);
  config.domain_id = std::atoi(argv[2]);
  config.name = "stopped_reader";
  imp::contract::TopicQos qos;
  qos.reliable = true;
  auto participant = CreateParticipant(config);
  auto reader = participant->CreateReader<imp::msg::JointState>(argv[3], qos);
  if (!reader.WaitForMatch(1, std::chrono::seconds(30))) return 1;
  std::printf("matched\n");
  std::fflush(stdout);
  for (;;) pause();  // until killed
}
