// Process-wide registry of Cyclone domains created by this library.

#include "domain.h"

#include <map>
#include <mutex>

#include "imp/transport/transport.h"

namespace imp::transport::cyclone_backend {
namespace {

struct DomainEntry {
  dds_entity_t handle = 0;
  std::string xml;
  int leases = 0;
};

std::mutex& RegistryMutex() {
  static std::mutex mutex;
  return mutex;
}

std::map<int, DomainEntry>& Registry() {
  static std::map<int, DomainEntry> registry;
  return registry;
}

}  // namespace

DomainLease::DomainLease(int domain_id, const std::string& xml) : domain_id_(domain_id) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  DomainEntry& entry = Registry()[domain_id];
  if (entry.leases == 0) {
    const dds_entity_t handle =
        dds_create_domain(static_cast<dds_domainid_t>(domain_id), xml.c_str());
    if (handle < 0) {
      Registry().erase(domain_id);
      throw TransportError("cannot create Cyclone domain " + std::to_string(domain_id) + ": " +
                           dds_strretcode(handle));
    }
    entry.handle = handle;
    entry.xml = xml;
  } else if (entry.xml != xml) {
    throw TransportError("Cyclone domain " + std::to_string(domain_id) +
                         " already exists in this process with a different configuration");
  }
  ++entry.leases;
}

DomainLease::~DomainLease() {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  auto it = Registry().find(domain_id_);
  if (it == Registry().end() || --it->second.leases > 0) return;
  dds_delete(it->second.handle);
  Registry().erase(it);
}

}  // namespace imp::transport::cyclone_backend
