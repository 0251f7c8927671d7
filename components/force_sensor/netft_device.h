#pragma once
// ForceTorqueDevice for an ATI Net F/T (and the Axia, Delta and Gamma NET boxes): RDT over UDP
// (rdt.h). A receive thread decodes each datagram, judges it by its sequence numbers
// (rdt_stream.h) and keeps the newest usable record; while nothing usable arrives for
// `restart_after_ms` it sends the start request again (a box that rebooted streams only when
// asked). No DDS.

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "force_sensor/ft_device.h"
#include "force_sensor/rdt_stream.h"

namespace imp {

struct NetFtConfig {
  std::string address = "127.0.0.1";  ///< the box (IPv4)
  int port = rdt::kDefaultPort;
  rdt::Calibration calibration;                   ///< counts per N and per N·m
  std::uint32_t status_error_mask = 0xFFFFFFFFu;  ///< status bits that make a record unusable
  bool bias_on_start = false;      ///< send the software-bias command after the start
  double restart_after_ms = 50.0;  ///< silence before the start request is sent again
};

class NetFtDevice : public ForceTorqueDevice {
 public:
  /// Opens the UDP socket towards the box; throws imp::Error (a bad address, no socket).
  explicit NetFtDevice(const NetFtConfig& config);
  ~NetFtDevice() override;
  NetFtDevice(const NetFtDevice&) = delete;
  NetFtDevice& operator=(const NetFtDevice&) = delete;

  std::string Describe() const override;
  bool Ready() override { return true; }
  void Start() override;
  void Stop() override;
  bool Bias() override;
  std::optional<FtSample> Latest() override;
  std::optional<FtSample> WaitNext(std::uint64_t seen, std::chrono::nanoseconds timeout) override;
  FtDeviceStatus Status() override;
  /// The local UDP port the records come to (tests).
  int local_port() const { return local_port_; }

 private:
  void Send(rdt::Command command);
  void Receive();
  void Take(const std::uint8_t* data, std::size_t size, std::uint64_t now_ns);

  NetFtConfig config_;
  int fd_ = -1;
  int local_port_ = 0;
  std::atomic<bool> running_{false};
  std::thread receiver_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  rdt::RdtStream stream_;             // guarded by mutex_
  std::optional<FtSample> latest_;    // guarded by mutex_
  std::uint64_t delivered_ = 0;       // guarded by mutex_
  std::uint64_t malformed_ = 0;       // guarded by mutex_
  std::uint32_t last_status_ = 0;     // guarded by mutex_
  std::uint64_t last_usable_ns_ = 0;  // receiver thread only
  std::uint64_t last_start_ns_ = 0;   // receiver thread only
};

}  // namespace imp
