// A participant an intruder could write from idl/impedance.idl alone, on Cyclone DDS's own C API
// (no code of this project's transport): it joins the domain over loopback without
// certificates, subscribes imp/joint_state, offers imp/joint_command and, for DURATION_S seconds,
// counts what matches and what it receives. Prints {"matched_writers": N, "matched_readers": M,
// "samples": K}.
//
// Usage: plain_cyclone_probe DOMAIN DURATION_S

#include <dds/dds.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "impedance.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: plain_cyclone_probe DOMAIN DURATION_S\n");
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const double duration_s = std::atof(argv[2]);
  // Loopback only, unicast discovery of the first 10 participant indices, no shared memory.
  const std::string xml =
      "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface "
      "address=\"127.0.0.1\"/></Interfaces><AllowMulticast>false</AllowMulticast></General>"
      "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>9"
      "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
      "</Domain></CycloneDDS>";
  const dds_entity_t domain_handle =
      dds_create_domain(static_cast<dds_domainid_t>(domain), xml.c_str());
  const dds_entity_t participant =
      dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  if (domain_handle < 0 || participant < 0) return 1;
  const dds_entity_t state_topic =
      dds_create_topic(participant, &imp_msgs_JointState_desc, "imp/joint_state", nullptr, nullptr);
  const dds_entity_t command_topic = dds_create_topic(participant, &imp_msgs_JointCommand_desc,
                                                      "imp/joint_command", nullptr, nullptr);
  // QoS that matches any writer (best effort, volatile) and lockstep's joint_io reader.
  dds_qos_t* rqos = dds_create_qos();
  dds_qset_reliability(rqos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(rqos, DDS_DURABILITY_VOLATILE);
  dds_qos_t* wqos = dds_create_qos();
  dds_qset_reliability(wqos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(wqos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_liveliness(wqos, DDS_LIVELINESS_MANUAL_BY_TOPIC, DDS_SECS(5));
  dds_qset_deadline(wqos, DDS_SECS(1));
  const dds_entity_t reader = dds_create_reader(participant, state_topic, rqos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant, command_topic, wqos, nullptr);
  dds_delete_qos(rqos);
  dds_delete_qos(wqos);
  if (reader < 0 || writer < 0) return 1;

  int samples = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
  while (std::chrono::steady_clock::now() < until) {  // the observation window
    void* buffer[16] = {};
    dds_sample_info_t info[16];
    const int n = dds_take(reader, buffer, info, 16, 16);
    for (int i = 0; i < n; ++i) samples += info[i].valid_data ? 1 : 0;
    if (n > 0) dds_return_loan(reader, buffer, n);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  dds_subscription_matched_status_t sub{};
  dds_publication_matched_status_t pub{};
  dds_get_subscription_matched_status(reader, &sub);
  dds_get_publication_matched_status(writer, &pub);
  std::printf("{\"matched_writers\":%u,\"matched_readers\":%u,\"samples\":%d}\n", sub.total_count,
              pub.total_count, samples);
  dds_delete(participant);
  dds_delete(domain_handle);
  return 0;
}
