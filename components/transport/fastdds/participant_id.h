#pragma once

// Fast DDS 2.9 numbers automatically chosen participant ids with an ever-growing per-process
// counter, so after a few participants their discovery ports leave the range that unicast peers
// (ours and Cyclone's) probe. ParticipantIdLease instead picks the lowest id that is unused in
// this process and whose RTPS unicast ports are free on this host.

namespace imp::transport::fastdds_backend {

/// Reserves a Fast DDS participant id for `domain_id` in [0, max_ids) until destroyed.
class ParticipantIdLease {
 public:
  ParticipantIdLease(int domain_id, int max_ids);
  ~ParticipantIdLease();
  ParticipantIdLease(const ParticipantIdLease&) = delete;
  ParticipantIdLease& operator=(const ParticipantIdLease&) = delete;

  int id() const { return id_; }

 private:
  int id_;
};

}  // namespace imp::transport::fastdds_backend
