// A process that used a Fast DDS participant ends without the vendor's 100 ms sleep at exit:
// Fast DDS 2.9's DomainParticipantFactory destructor sleeps that long unconditionally, and the
// backend keeps the factory to the end of the process (fastdds/core.cc). Each case runs in a
// forked child that exits normally, static destructors and all; this binary's own nanosleep
// (it interposes libc's for every library) reports each sleep of 50 ms or more to the parent
// through a pipe. Domain 175.

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <functional>
#include <thread>

#include "test_support.h"

namespace {

int long_sleep_pipe = -1;  // write end in a child; -1: report nothing

}  // namespace

// Every nanosleep of this process (std::this_thread::sleep_for's, Fast DDS's included).
extern "C" int nanosleep(const timespec* duration, timespec* remaining) {
  using Real = int (*)(const timespec*, timespec*);
  static const Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "nanosleep"));
  if (long_sleep_pipe >= 0 && (duration->tv_sec > 0 || duration->tv_nsec >= 50'000'000)) {
    const char sleep_seen = 'S';
    if (write(long_sleep_pipe, &sleep_seen, 1) != 1) std::abort();
  }
  return real(duration, remaining);
}

namespace imp::transport::testing {
namespace {

// How many long sleeps a child that runs `body` and then exits normally reported.
int LongSleepsOfAChild(const std::function<void()>& body) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    long_sleep_pipe = fds[1];
    body();
    std::exit(0);  // static destructors run, as at the end of a process's main
  }
  close(fds[1]);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;
  int sleeps = 0;
  char c;
  while (read(fds[0], &c, 1) == 1) ++sleeps;
  close(fds[0]);
  return sleeps;
}

TEST(FastDdsExit, AProcessThatUsedAParticipantEndsWithoutTheFactorysSleep) {
  EXPECT_EQ(LongSleepsOfAChild([] {
              auto participant = CreateParticipant(Config(Vendor::kFastDds, 175, "exit_test"));
              participant.reset();
            }),
            0);
}

// The controls: the detection sees a plain long sleep, and Fast DDS's own sleep where the
// factory is left to its destructor.
TEST(FastDdsExit, TheDetectionSeesALongSleepAndTheFactorysOwn) {
  EXPECT_EQ(LongSleepsOfAChild([] { std::this_thread::sleep_for(std::chrono::milliseconds(60)); }),
            1);
  EXPECT_EQ(
      LongSleepsOfAChild([] { eprosima::fastdds::dds::DomainParticipantFactory::get_instance(); }),
      1);
}

}  // namespace
}  // namespace imp::transport::testing
