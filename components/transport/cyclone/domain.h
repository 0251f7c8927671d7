#pragma once

// Cyclone DDS allows one explicitly created domain per domain id and process. DomainLease
// reference-counts it so that several participants of this process can share it.

#include <dds/dds.h>

#include <string>

namespace imp::transport::cyclone_backend {

/// Holds a reference to the process-wide Cyclone domain `domain_id`; creates it with `xml` on
/// first use and deletes it when the last lease is released.
class DomainLease {
 public:
  DomainLease(int domain_id, const std::string& xml);
  ~DomainLease();
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;

 private:
  int domain_id_;
};

}  // namespace imp::transport::cyclone_backend
