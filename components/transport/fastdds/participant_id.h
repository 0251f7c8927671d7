#pragma once

// Fast DDS 2.9 numbers automatically chosen participant ids with an ever-growing per-process
// counter, so after a few participants their discovery ports leave the range that unicast peers
// (ours and Cyclone's) probe. ParticipantIdLease instead picks the lowest id that is unused in
// this process and whose RTPS unicast ports are free on this host.
//
// Processes started together (imp_run starts five at once) used to lease the same id: the probe
// finds a port free while another process that leased it has not bound it yet, and Fast DDS then
// silently moves the later one's sockets to other ids' ports (seen: plant, joint_io and
// trajectory_generator all with id 1, on ports 59912/59916/59918). The lease therefore holds an
// exclusive lock per network namespace and domain from the probe until the participant has
// bound its ports (Bound()). This did not cure DiscoveryModeTest/multicast's occasional
// unmatched pairs (docs/deploy.md).

namespace imp::transport::fastdds_backend {

/// Reserves a Fast DDS participant id for `domain_id` in [0, max_ids) until destroyed.
class ParticipantIdLease {
 public:
  ParticipantIdLease(int domain_id, int max_ids);
  ~ParticipantIdLease();
  ParticipantIdLease(const ParticipantIdLease&) = delete;
  ParticipantIdLease& operator=(const ParticipantIdLease&) = delete;

  int id() const { return id_; }
  /// The participant exists and its sockets are bound: lets the next process on this host
  /// probe (releases the host-wide lock taken by the constructor; idempotent).
  void Bound();

 private:
  int id_;
  int lock_fd_ = -1;  ///< flock on the lock file of this network namespace and domain
};

}  // namespace imp::transport::fastdds_backend
