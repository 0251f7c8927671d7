#pragma once

// Vendor-neutral DDS transport: participants, typed writers and readers over the messages of
// messages.h. Backends: Fast DDS 2.9 and Cyclone DDS 0.10, chosen at run time; both speak
// RTPS/UDP and interoperate. By default every packet stays on the loopback interface.

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "imp/contract/messages.h"
#include "imp/contract/topic_qos.h"
#include "imp/error.h"
#include "imp/transport/detail/endpoint.h"
#include "imp/transport/status.h"

namespace imp::transport {

/// The transport's failures (DDS entities, configuration, over-long strings, malformed CDR): an
/// imp::Error, the project's one exception root, so one handler catches every failure.
class TransportError : public Error {
 public:
  using Error::Error;
};

/// DDS implementation behind a participant.
enum class Vendor { kFastDds, kCyclone };

/// Parses "fastdds" or "cyclone" (case-sensitive); throws TransportError otherwise.
Vendor ParseVendor(std::string_view name);
/// Returns "fastdds" or "cyclone".
std::string_view ToString(Vendor vendor);

/// How a participant joins a DDS domain.
struct ParticipantConfig {
  Vendor vendor = Vendor::kFastDds;
  int domain_id = 0;  ///< 0..230 (standard RTPS port mapping must fit below 65536)
  /// Only 127.0.0.1, no multicast, unicast discovery of the local participants. When false and
  /// interface_address is empty, the vendor's default interfaces and multicast discovery are
  /// used in addition to unicast_peers.
  bool loopback_only = true;
  /// When not loopback_only: the one IPv4 address (of this host's interface) every DDS socket
  /// binds to and announces; discovery is unicast to this address and unicast_peers, multicast
  /// only if allow_multicast. Empty: vendor defaults.
  std::string interface_address;
  bool allow_multicast = false;  ///< with interface_address: also multicast SPDP (239.255.0.1)
  std::vector<std::string> unicast_peers;  ///< extra IPv4 addresses to send discovery to
  /// When not empty: discovery only through these discovery servers ("IPv4:PORT"; the i-th has
  /// the standard server id i), as their client: no SPDP to unicast_peers or multicast, data
  /// still flows directly between participants. Needs interface_address (or loopback_only).
  /// Only the Fast DDS backend has a discovery-server client; the other throws TransportError.
  std::vector<std::string> discovery_servers;
  std::string name = "imp";  ///< participant name (informational)
  /// Participant indices probed per peer address for unicast discovery (participants per host).
  int max_participants_per_host = 10;
  /// UDP receive buffer [bytes] to ask the kernel for (capped by net.core.rmem_max); 0: the
  /// vendor's default. A participant that receives every topic (the recorder) needs more.
  int socket_receive_buffer_bytes = 0;
  /// When not empty: DDS Security with the identity in this folder (security.h: the files,
  /// made by `imp_deploy keys`); CreateParticipant checks them first. Empty: no security.
  std::string security_folder;
};

/// Typed data writer. It keeps its participant's DDS entity alive, so it may outlive the
/// Participant object.
template <class T>
class Writer {
 public:
  explicit Writer(std::unique_ptr<detail::WriterImpl> impl) : impl_(std::move(impl)) {}

  /// Publishes one sample; throws TransportError on failure or on an over-long string.
  void Write(const T& value) { impl_->Write(&value); }

  WriterStatus Status() const { return impl_->Board().Snapshot(); }
  std::uint64_t OfferedDeadlineMissed() const { return Status().offered_deadline_missed; }
  std::uint64_t LivelinessLost() const { return Status().liveliness_lost; }
  int MatchedReaders() const { return Status().matched_readers; }

  /// Waits until at least `readers` readers are matched; false on timeout.
  bool WaitForMatch(int readers, std::chrono::nanoseconds timeout) const {
    return WaitFor([readers](const WriterStatus& s) { return s.matched_readers >= readers; },
                   timeout);
  }
  /// Waits until `done(status)` holds; false on timeout.
  bool WaitFor(const std::function<bool(const WriterStatus&)>& done,
               std::chrono::nanoseconds timeout) const {
    return impl_->Board().WaitFor(done, timeout);
  }

 private:
  std::unique_ptr<detail::WriterImpl> impl_;
};

/// Typed data reader: either polled with TakeLatest, or (if created with a callback) pushing
/// every sample to the callback on a middleware thread. Callbacks must be short and must not
/// destroy the reader.
template <class T>
class Reader {
 public:
  explicit Reader(std::unique_ptr<detail::ReaderImpl> impl) : impl_(std::move(impl)) {}

  /// Takes all available samples and returns the newest, if any.
  std::optional<T> TakeLatest() {
    T value;
    if (!impl_->TakeLatest(&value)) return std::nullopt;
    return value;
  }

  ReaderStatus Status() const { return impl_->Board().Snapshot(); }
  std::uint64_t RequestedDeadlineMissed() const { return Status().requested_deadline_missed; }
  std::uint64_t LivelinessLost() const { return Status().liveliness_lost; }
  int MatchedWriters() const { return Status().matched_writers; }

  /// Waits until at least `writers` writers are matched; false on timeout.
  bool WaitForMatch(int writers, std::chrono::nanoseconds timeout) const {
    return WaitFor([writers](const ReaderStatus& s) { return s.matched_writers >= writers; },
                   timeout);
  }
  /// Waits until `done(status)` holds; false on timeout.
  bool WaitFor(const std::function<bool(const ReaderStatus&)>& done,
               std::chrono::nanoseconds timeout) const {
    return impl_->Board().WaitFor(done, timeout);
  }

 private:
  std::unique_ptr<detail::ReaderImpl> impl_;
};

/// A DDS domain participant of one vendor. Writers and readers it creates keep the underlying
/// DDS participant alive, so destruction order does not matter; the last owner deletes every
/// DDS entity.
class Participant {
 public:
  virtual ~Participant() = default;
  Participant() = default;
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  virtual Vendor vendor() const = 0;
  virtual int domain_id() const = 0;
  /// Names of the remote participants discovered but not (yet) authenticated by DDS Security:
  /// a handshake under way, or one that stalled (docs/deploy.md, "What the trace showed").
  /// Empty without security, and on Cyclone, which does not report authentication.
  virtual std::vector<std::string> Unauthenticated() const = 0;

  /// Creates a writer on `topic` (type name imp_msgs::<T>); throws TransportError.
  template <class T>
  Writer<T> CreateWriter(const std::string& topic, const contract::TopicQos& qos) {
    return Writer<T>(CreateWriterImpl(msg::MessageTraits<T>::kType, topic, qos));
  }

  /// Creates a reader on `topic`; with `on_data` set every sample is delivered to it.
  template <class T>
  Reader<T> CreateReader(const std::string& topic, const contract::TopicQos& qos,
                         std::function<void(const T&)> on_data = {}) {
    detail::UntypedCallback untyped;
    if (on_data) {
      untyped = [f = std::move(on_data)](const void* v, const SampleOrigin&) {
        f(*static_cast<const T*>(v));
      };
    }
    return Reader<T>(
        CreateReaderImpl(msg::MessageTraits<T>::kType, topic, qos, std::move(untyped)));
  }
  /// Creates a reader on `topic` that delivers every sample to `on_data` with its writer's GUID
  /// (joint_io tells the controller's answers from another writer's by it).
  template <class T>
  Reader<T> CreateReaderWithOrigin(const std::string& topic, const contract::TopicQos& qos,
                                   std::function<void(const T&, const SampleOrigin&)> on_data) {
    detail::UntypedCallback untyped = [f = std::move(on_data)](const void* v,
                                                               const SampleOrigin& origin) {
      f(*static_cast<const T*>(v), origin);
    };
    return Reader<T>(
        CreateReaderImpl(msg::MessageTraits<T>::kType, topic, qos, std::move(untyped)));
  }

 protected:
  virtual std::unique_ptr<detail::WriterImpl> CreateWriterImpl(msg::MessageType type,
                                                               const std::string& topic,
                                                               const contract::TopicQos& qos) = 0;
  virtual std::unique_ptr<detail::ReaderImpl> CreateReaderImpl(msg::MessageType type,
                                                               const std::string& topic,
                                                               const contract::TopicQos& qos,
                                                               detail::UntypedCallback on_data) = 0;
};

/// Creates a participant of `config.vendor`; throws TransportError if the domain cannot be joined.
std::unique_ptr<Participant> CreateParticipant(const ParticipantConfig& config);

}  // namespace imp::transport
