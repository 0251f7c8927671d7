// Helper process of liveliness_test: one JointState writer that writes every 10 ms until it is
// killed. Usage: lively_writer fastdds|cyclone DOMAIN TOPIC automatic|manual_by_topic LEASE_MS

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "imp/transport/transport.h"

int main(int argc, char** argv) {
  using namespace imp::transport;
  namespace msg = imp::msg;
  namespace contract = imp::contract;
  if (argc != 6) {
    std::fprintf(stderr, "usage: lively_writer VENDOR DOMAIN TOPIC KIND LEASE_MS\n");
    return 2;
  }
  ParticipantConfig config;
  config.vendor = ParseVendor(argv[1]);
  config.domain_id = std::atoi(argv[2]);
  config.name = "lively_writer";
  contract::TopicQos qos;
  qos.liveliness_lease = std::chrono::milliseconds(std::atoi(argv[5]));
  qos.liveliness_kind = std::string(argv[4]) == "manual_by_topic"
                            ? contract::LivelinessKind::kManualByTopic
                            : contract::LivelinessKind::kAutomatic;
  auto participant = CreateParticipant(config);
  auto writer = participant->CreateWriter<msg::JointState>(argv[3], qos);
  for (std::uint64_t k = 0;; ++k) {
    msg::JointState s;
    s.header.seq = k;
    s.header.source = "lively_writer";
    writer.Write(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // pacing, not synchronisation
  }
}
