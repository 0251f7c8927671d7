// imp_dds_pingpong's Cyclone DDS side: the vendor's C API and its idlc-generated types only.

#include <dds/dds.h>
#include <impedance.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "pingpong/ping_link.h"

namespace imp::pingpong {
namespace {

// Loopback only, unicast discovery on it, no multicast, no shared memory (as the system's
// participants are configured, components/transport/cyclone/config.cc).
constexpr const char* kDomainXml =
    "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface "
    "address=\"127.0.0.1\"/></Interfaces><AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>9"
    "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
    "<SharedMemory><Enable>false</Enable></SharedMemory></Domain></CycloneDDS>";

void Check(dds_entity_t entity, const char* what) {
  if (entity < 0) {
    throw std::runtime_error(std::string("Cyclone DDS: cannot create ") + what + ": " +
                             dds_strretcode(entity));
  }
}

dds_qos_t* PeriodicQosOf(const PeriodicQos& p) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_deadline(qos, p.deadline().count());
  dds_qset_liveliness(qos, DDS_LIVELINESS_MANUAL_BY_TOPIC, p.lease().count());
  return qos;
}

class CycloneLink : public PingLink {
 public:
  CycloneLink(int domain, Side side, const PeriodicQos& qos, OnArrival on_arrival)
      : side_(side), on_arrival_(std::move(on_arrival)) {
    domain_ = dds_create_domain(static_cast<dds_domainid_t>(domain), kDomainXml);
    Check(domain_, "the domain");
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    Check(participant_, "a participant");
    const dds_entity_t state = dds_create_topic(participant_, &imp_msgs_JointState_desc,
                                                "imp_bench/joint_state", nullptr, nullptr);
    Check(state, "topic imp_bench/joint_state");
    const dds_entity_t command = dds_create_topic(participant_, &imp_msgs_JointCommand_desc,
                                                  "imp_bench/joint_command", nullptr, nullptr);
    Check(command, "topic imp_bench/joint_command");
    dds_qos_t* endpoint_qos = PeriodicQosOf(qos);
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, &CycloneLink::OnDataAvailable);
    const bool ping = side == Side::kPing;
    writer_ = dds_create_writer(participant_, ping ? state : command, endpoint_qos, nullptr);
    reader_ = dds_create_reader(participant_, ping ? command : state, endpoint_qos, listener);
    dds_delete_listener(listener);
    dds_delete_qos(endpoint_qos);
    Check(writer_, "the writer");
    Check(reader_, "the reader");
    std::strcpy(state_.header.source, "joint_io");  // the system's names: the system's sizes
    std::strcpy(command_.header.source, "impedance_controller");
  }
  ~CycloneLink() override { dds_delete(domain_); }

  bool Matched() override {
    dds_publication_matched_status_t published{};
    dds_subscription_matched_status_t subscribed{};
    dds_get_publication_matched_status(writer_, &published);
    dds_get_subscription_matched_status(reader_, &subscribed);
    return published.current_count > 0 && subscribed.current_count > 0;
  }

  void Send(std::uint64_t seq, std::uint64_t stamp_ns) override {
    if (side_ == Side::kPing) {
      state_.header.seq = seq;
      state_.header.stamp_ns = stamp_ns;
      dds_write(writer_, &state_);
    } else {
      command_.header.seq = seq;
      command_.answered_seq = seq;
      command_.answered_stamp_ns = stamp_ns;
      dds_write(writer_, &command_);
    }
  }

 private:
  static void OnDataAvailable(dds_entity_t reader, void* self) {
    static_cast<CycloneLink*>(self)->Take(reader);
  }
  void Take(dds_entity_t reader) {
    // The messages hold no pointers (bounded string): one preallocated sample serves.
    imp_msgs_JointState state{};
    imp_msgs_JointCommand command{};
    void* sample = side_ == Side::kPing ? static_cast<void*>(&command) : static_cast<void*>(&state);
    dds_sample_info_t info;
    while (dds_take(reader, &sample, &info, 1, 1) > 0) {
      if (!info.valid_data) continue;
      if (side_ == Side::kPing) {
        on_arrival_(command.answered_seq, command.answered_stamp_ns);
      } else {
        on_arrival_(state.header.seq, state.header.stamp_ns);
      }
    }
  }

  Side side_;
  OnArrival on_arrival_;
  dds_entity_t domain_ = 0, participant_ = 0, writer_ = 0, reader_ = 0;
  imp_msgs_JointState state_{};
  imp_msgs_JointCommand command_{};
};

}  // namespace

std::unique_ptr<PingLink> MakeCycloneLink(int domain, Side side, const PeriodicQos& qos,
                                          OnArrival on_arrival) {
  return std::make_unique<CycloneLink>(domain, side, qos, std::move(on_arrival));
}

}  // namespace imp::pingpong
