// The Net F/T driver (NetFtDevice) against the emulated box (NetFtBox) over real UDP on
// loopback: the test plays the box's process — it reads the driver's requests from its socket,
// hands them to the box, and sends the box's datagrams for each simulated sample. Each of the
// emulator's faults must show in the driver's counts exactly as the box made it.

#include "force_sensor/netft_device.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <thread>

#include "imp/error.h"
#include "netft_emulator/netft_box.h"

namespace imp {
namespace {

using namespace std::chrono_literals;
using tools::BoxConfig;
using tools::NetFtBox;

constexpr double kH = 0.0025;

Vec6 Wrench(double k) {
  return (Vec6() << 1.5, -2.0, 10.0 + k * 1e-3, 0.25, -0.5, 0.125).finished();
}

// The box's end of the link: a UDP socket on 127.0.0.1 and the emulated box behind it.
class BoxEnd {
 public:
  explicit BoxEnd(const BoxConfig& config) : box_(config) {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a));
    socklen_t len = sizeof(a);
    getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~BoxEnd() { close(fd_); }
  int port() const { return port_; }
  NetFtBox& box() { return box_; }

  // The next request from the driver within `timeout` (handed to the box), as its bytes.
  std::optional<std::vector<std::uint8_t>> Request(std::chrono::milliseconds timeout = 2000ms) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
    std::uint8_t buffer[64];
    socklen_t len = sizeof(client_);
    const ssize_t n =
        recvfrom(fd_, buffer, sizeof(buffer), 0, reinterpret_cast<sockaddr*>(&client_), &len);
    if (n < 0) return std::nullopt;
    box_.OnRequest(buffer, static_cast<std::size_t>(n), t_s_);
    return std::vector<std::uint8_t>(buffer, buffer + n);
  }
  // `n` sensor samples, each sent as the box decides.
  void Samples(int n) {
    std::vector<NetFtBox::Datagram> out;
    for (int i = 0; i < n; ++i) {
      box_.OnSample(t_s_, Wrench(k_), &out);
      for (const auto& d : out) {
        sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&client_), sizeof(client_));
      }
      ++k_;
      t_s_ = k_ * kH;
    }
  }
  // Requests until one with `command` (the driver may repeat its start meanwhile).
  std::optional<std::vector<std::uint8_t>> RequestWith(std::uint8_t command) {
    for (int i = 0; i < 100; ++i) {
      const auto r = Request();
      if (!r) return std::nullopt;
      if (r->size() == 8 && (*r)[3] == command) return r;
    }
    return std::nullopt;
  }

 private:
  NetFtBox box_;
  int fd_ = -1;
  int port_ = 0;
  sockaddr_in client_{};
  int k_ = 0;
  double t_s_ = 0;
};

NetFtConfig DriverConfig(int port) {
  NetFtConfig c;
  c.port = port;
  c.calibration = {1e6, 1e6};
  c.status_error_mask = 0x80000000u;
  return c;
}

// Waits until the driver has delivered `samples` (the box ends each feed with a record it sends).
bool AwaitSamples(NetFtDevice& d, std::uint64_t samples) {
  return d.WaitNext(samples - 1, 5s).has_value() && d.Status().samples == samples;
}

// A feed whose records the box sends one by one ends with a clean one, so that every earlier
// datagram has been taken (loopback keeps the order) once it has been delivered.
std::uint64_t Usable(const NetFtBox& b) { return b.counters().records - b.counters().dropped; }

TEST(NetFtDevice, AsksForEndlessRealTimeStreamingAndDeliversNewtons) {
  BoxEnd end({});
  NetFtDevice device(DriverConfig(end.port()));
  device.Start();
  const auto request = end.Request();
  ASSERT_TRUE(request);
  EXPECT_EQ(*request, (std::vector<std::uint8_t>{0x12, 0x34, 0x00, 0x02, 0, 0, 0, 0}));
  end.Samples(50);
  ASSERT_TRUE(AwaitSamples(device, 50));
  const FtSample s = *device.Latest();
  EXPECT_EQ(s.seq, 49u);  // ft_sequence: the box's 50th sample since power-up
  EXPECT_NEAR((s.raw - Wrench(49)).cwiseAbs().maxCoeff(), 0.0, 1e-6);
  EXPECT_GT(s.arrival_ns, 0u);
  const FtDeviceStatus st = device.Status();
  EXPECT_EQ(st.lost + st.refused + st.restarts, 0u);
  device.Stop();
  const auto stop = end.RequestWith(0x00);
  ASSERT_TRUE(stop);
  EXPECT_EQ(*stop, (std::vector<std::uint8_t>{0x12, 0x34, 0x00, 0x00, 0, 0, 0, 0}));
}

TEST(NetFtDevice, LostRecordsAreCountedFromTheSequenceGaps) {
  BoxConfig c;
  c.faults.drop_percent = 20;
  BoxEnd end(c);
  NetFtDevice device(DriverConfig(end.port()));
  device.Start();
  ASSERT_TRUE(end.Request());
  end.Samples(150);
  const std::uint64_t dropped = end.box().counters().dropped;
  ASSERT_GT(dropped, 10u);
  ASSERT_TRUE(AwaitSamples(device, Usable(end.box())));
  // The last record may have been the dropped one: a gap shows only once a later one arrives.
  EXPECT_LE(dropped - device.Status().lost, 3u);
  EXPECT_EQ(device.Status().refused, 0u);
}

TEST(NetFtDevice, DuplicatesAreRefusedAndCounted) {
  BoxConfig c;
  c.faults.duplicate_percent = 25;
  BoxEnd end(c);
  NetFtDevice device(DriverConfig(end.port()));
  device.Start();
  ASSERT_TRUE(end.Request());
  end.Samples(120);
  ASSERT_TRUE(AwaitSamples(device, 120));
  // The last record's copy may still be on its way when the record itself has been delivered.
  const auto until = std::chrono::steady_clock::now() + 5s;
  while (device.Status().duplicated < end.box().counters().duplicated &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::yield();
  }
  const FtDeviceStatus s = device.Status();
  EXPECT_GT(s.duplicated, 10u);
  EXPECT_EQ(s.duplicated, end.box().counters().duplicated);
  EXPECT_EQ(s.refused, s.duplicated);
  EXPECT_EQ(s.lost, 0u);
}

TEST(NetFtDevice, ReorderedRecordsAreRefusedAsLateAndNotCountedLost) {
  BoxConfig c;
  c.faults.reorder_percent = 20;
  BoxEnd end(c);
  NetFtDevice device(DriverConfig(end.port()));
  device.Start();
  ASSERT_TRUE(end.Request());
  end.Samples(150);
  const std::uint64_t reordered = end.box().counters().reordered;
  ASSERT_GT(reordered, 10u);
  // A record held back is overtaken by its successor: that one is used, the late one refused.
  const std::uint64_t used = end.box().counters().records - reordered;
  ASSERT_TRUE(device.WaitNext(used - 1, 5s));
  EXPECT_EQ(device.Status().samples, used);
  EXPECT_LE(reordered - device.Status().reordered, 1u);  // the very last may still be held
  EXPECT_LE(device.Status().lost, 1u);
}

TEST(NetFtDevice, AStatusErrorBitMakesRecordsUnusable) {
  BoxConfig c;
  c.faults.error = {0.10125, 0.05};  // samples 41 .. 60
  c.faults.error_bits = 0x80000000u;
  BoxEnd end(c);
  NetFtDevice device(DriverConfig(end.port()));
  device.Start();
  ASSERT_TRUE(end.Request());
  end.Samples(100);
  ASSERT_TRUE(AwaitSamples(device, 80));
  const FtDeviceStatus s = device.Status();
  EXPECT_EQ(s.status_errors, 20u);
  EXPECT_EQ(s.refused, 20u);
  EXPECT_EQ(s.last_status, 0u);  // healthy again at the end
}

TEST(NetFtDevice, ASilentBoxIsAskedAgainAndItsResumedStreamIsNoRestart) {
  BoxEnd end({});
  NetFtConfig config = DriverConfig(end.port());
  config.restart_after_ms = 30;
  NetFtDevice device(config);
  device.Start();
  ASSERT_TRUE(end.Request());
  end.Samples(40);
  ASSERT_TRUE(AwaitSamples(device, 40));
  // The box goes quiet: after 30 ms of silence the driver sends its start request again.
  const auto again = end.Request(2000ms);
  ASSERT_TRUE(again);
  EXPECT_EQ((*again)[3], 0x02);
  end.Samples(40);
  ASSERT_TRUE(AwaitSamples(device, 80));
  EXPECT_EQ(device.Status().restarts, 0u);
  EXPECT_EQ(device.Status().lost, 0u);
}

TEST(NetFtDevice, ABoxThatRebootsIsRestartedAndCounted) {
  BoxConfig c;
  c.faults.restart_at_s = 0.09875;  // at sample 40
  c.faults.restart_down_s = 0.02;   // samples 40 .. 47
  BoxEnd end(c);
  NetFtConfig config = DriverConfig(end.port());
  config.restart_after_ms = 30;
  NetFtDevice device(config);
  device.Start();
  ASSERT_TRUE(end.Request());
  end.Samples(60);  // 40 records, then the reboot: the box forgets its client
  ASSERT_TRUE(AwaitSamples(device, 40));
  EXPECT_FALSE(end.box().streaming());
  ASSERT_TRUE(end.Request(2000ms));  // the driver asks again
  EXPECT_TRUE(end.box().streaming());
  end.Samples(30);
  ASSERT_TRUE(AwaitSamples(device, 70));
  EXPECT_EQ(device.Status().restarts, 1u);
  // Counting from zero at power-up (sample 48): sample 89 is the box's 42nd.
  EXPECT_EQ(device.Latest()->seq, 41u);
}

TEST(NetFtDevice, SoftwareBiasIsSentAndZeroesTheBoxsReading) {
  BoxEnd end({});
  NetFtDevice device(DriverConfig(end.port()));
  device.Start();
  ASSERT_TRUE(end.Request());
  end.Samples(10);
  ASSERT_TRUE(AwaitSamples(device, 10));
  EXPECT_TRUE(device.Bias());
  const auto bias = end.RequestWith(0x42);
  ASSERT_TRUE(bias);
  EXPECT_EQ(*bias, (std::vector<std::uint8_t>{0x12, 0x34, 0x00, 0x42, 0, 0, 0, 0}));
  end.Samples(1);
  ASSERT_TRUE(AwaitSamples(device, 11));
  // Only the slow drift of Fz since the bias sample remains.
  EXPECT_LT(device.Latest()->raw.cwiseAbs().maxCoeff(), 2e-3);
}

TEST(NetFtDevice, ABadAddressIsRefusedWithItsValue) {
  NetFtConfig c;
  c.address = "10.0.0.300";
  try {
    NetFtDevice device(c);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("10.0.0.300"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace imp
