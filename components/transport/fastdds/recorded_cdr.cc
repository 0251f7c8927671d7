// DeserializeRecordedCdr: today's payloads through DeserializeCdr; the three types whose layout
// changed in schema version 3 read member by member in their version 1-2 layout (fastcdr).

#include "imp/transport/recorded_cdr.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <array>
#include <string>

#include "../src/common.h"
#include "imp/contract/idl_text.h"
#include "imp/contract/law.h"
#include "imp/transport/cdr.h"

namespace imp::transport {
namespace {

/// Reads the members of a version 1-2 payload in order; aligns as XCDR1 does (fastcdr).
class LegacyReader {
 public:
  LegacyReader(const std::uint8_t* data, std::size_t size, std::string type)
      : buffer_(const_cast<char*>(reinterpret_cast<const char*>(data)), size),
        cdr_(buffer_, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR),
        size_(size),
        type_(std::move(type)) {
    if (data == nullptr || size < 4 || data[0] != 0x00 || (data[1] != 0x00 && data[1] != 0x01)) {
      throw Malformed("no CDR encapsulation header");
    }
    try {
      cdr_.read_encapsulation();
    } catch (const eprosima::fastcdr::exception::Exception& e) {
      throw Malformed(e.what());
    }
  }

  template <class V>
  V Get() {
    V v{};
    cdr_.deserialize(v);
    return v;
  }
  template <std::size_t N>
  std::array<double, N> Doubles() {
    std::array<double, N> a{};
    for (double& d : a) cdr_.deserialize(d);
    return a;
  }
  std::string String(std::size_t bound, const char* member) {
    std::string s;
    cdr_.deserialize(s);
    if (s.size() > bound) throw Malformed(std::string(member) + " exceeds its bound");
    return s;
  }
  msg::Header Header() {
    msg::Header h;
    h.stamp_ns = Get<std::uint64_t>();
    h.seq = Get<std::uint64_t>();
    h.source = String(msg::Header::kSourceMaxLength, "header.source");
    return h;
  }
  /// A uint8 mode or command of versions 1-2, checked against today's enum.
  template <class E>
  E Enum(const char* member) {
    const auto v = static_cast<E>(Get<std::uint8_t>());
    if (!msg::IsValid(v)) {
      throw Malformed(std::string(member) + " = " + std::to_string(static_cast<unsigned>(v)) +
                      " is not a " + msg::EnumTraits<E>::kTypeName);
    }
    return v;
  }
  void End() {
    const std::size_t consumed = cdr_.getSerializedDataLength();
    if (size_ - consumed > 3) {
      throw Malformed(std::to_string(size_ - consumed) + " trailing bytes");
    }
  }
  TransportError Malformed(const std::string& what) const {
    return TransportError("malformed CDR payload of " + type_ + " (schema version 1-2, " +
                          std::to_string(size_) + " bytes): " + what);
  }

 private:
  eprosima::fastcdr::FastBuffer buffer_;
  eprosima::fastcdr::Cdr cdr_;
  std::size_t size_;
  std::string type_;
};

// The layouts of idl/impedance.idl before schema version 3 (commit e809d8a).
msg::ControllerState ReadLegacy(LegacyReader& r, msg::ControllerState m) {
  m.header = r.Header();
  m.t_s = r.Get<double>();
  m.V_dot = r.Get<double>();
  m.near_singular = r.Get<bool>();
  m.answered_seq = r.Get<std::uint64_t>();
  m.xi_m = r.Doubles<2>();
  m.xi_dot_m_s = r.Doubles<2>();
  m.x_m = r.Doubles<2>();
  m.x_d_m = r.Doubles<2>();
  m.x_fe_m = r.Doubles<2>();
  m.f_e_N = r.Doubles<2>();
  m.V = r.Get<double>();
  m.tau_Nm = r.Doubles<2>();
  m.law_name = r.String(msg::ControllerState::kLawNameMaxLength, "law");
  m.law = contract::LawOf(m.law_name);
  m.mode = r.Enum<msg::Mode>("mode");
  return m;
}

msg::ModeCommand ReadLegacy(LegacyReader& r, msg::ModeCommand m) {
  m.header = r.Header();
  m.target = r.String(msg::ModeCommand::kTargetMaxLength, "target");
  m.command = r.Enum<msg::Command>("command");
  return m;
}

msg::Diagnostics ReadLegacy(LegacyReader& r, msg::Diagnostics m) {
  m.header = r.Header();
  m.component = r.String(msg::Diagnostics::kComponentMaxLength, "component");
  m.mode = r.Enum<msg::Mode>("mode");
  m.reason = r.String(msg::Diagnostics::kReasonMaxLength, "reason");
  m.deadline_missed = r.Get<std::uint64_t>();
  m.liveliness_lost = r.Get<std::uint64_t>();
  m.samples_rejected = r.Get<std::uint64_t>();
  m.overruns = r.Get<std::uint64_t>();
  m.latency_p50_us = r.Get<double>();
  m.latency_p99_us = r.Get<double>();
  m.latency_max_us = r.Get<double>();
  m.torque_rate_limited = r.Get<std::uint64_t>();
  m.conflicting_answers = r.Get<std::uint64_t>();
  m.command_writers = r.String(msg::Diagnostics::kCommandWritersMaxLength, "command_writers");
  return m;
}

template <class T>
constexpr bool kChangedInVersion3 =
    std::is_same_v<T, msg::ControllerState> || std::is_same_v<T, msg::ModeCommand> ||
    std::is_same_v<T, msg::Diagnostics>;

}  // namespace

template <class T>
T DeserializeRecordedCdr(const std::uint8_t* data, std::size_t size, int schema_version) {
  if (schema_version > contract::kSchemaVersion) {
    throw TransportError("recording of schema version " + std::to_string(schema_version) +
                         ": this build reads versions 1 to " +
                         std::to_string(contract::kSchemaVersion));
  }
  if constexpr (kChangedInVersion3<T>) {
    if (schema_version < 3) {
      LegacyReader reader(data, size, msg::MessageTraits<T>::kTypeName);
      try {
        T value = ReadLegacy(reader, T{});
        reader.End();
        return value;
      } catch (const eprosima::fastcdr::exception::Exception& e) {
        throw reader.Malformed(e.what());
      }
    }
  }
  // Every other type has the same bytes in every version (JointState.mode: uint32, now the
  // 4-byte enum Mode with the same values).
  return DeserializeCdr<T>(data, size);
}

#define IMP_RECORDED_CDR_INSTANTIATE(Type)                                                         \
  template msg::Type DeserializeRecordedCdr<msg::Type>(const std::uint8_t* data, std::size_t size, \
                                                       int schema_version);

IMP_MSG_FOR_EACH_MESSAGE(IMP_RECORDED_CDR_INSTANTIATE)

#undef IMP_RECORDED_CDR_INSTANTIATE

}  // namespace imp::transport
