#!/usr/bin/env bash
# The README's test command: installs dependencies, builds (release, ASan + UBSan, fuzzers), runs
# every test, then the libFuzzer harnesses for a fixed budget (tools/run_fuzzers.sh), the unit
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer, and a formatting check.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# Each stage's wall time, printed at the end (a developer runs this often: see where it goes).
stage_names=() stage_seconds=() stage_started=$SECONDS stage_current=""
stage() {
  if [ -n "$stage_current" ]; then
    stage_names+=("$stage_current") stage_seconds+=($((SECONDS - stage_started)))
  fi
  stage_current="$1" stage_started=$SECONDS
  [ -z "$1" ] || echo "== $1"
}
# Printed on every exit, a failed stage's time included.
print_stages() {
  stage ""
  echo "== time per stage"
  for i in "${!stage_names[@]}"; do
    printf '  %5d s  %s\n' "${stage_seconds[$i]}" "${stage_names[$i]}"
  done
  printf '  %5d s  in all\n' "$SECONDS"
}
trap print_stages EXIT
stage "install dependencies"
bash "$root/tools/install_deps.sh"

stage "build (RelWithDebInfo, -O2 -g1)"
bash "$root/tools/build.sh" "$root/build"
# Every build before any test: a compiler beside the timing tests pauses the whole machine
# (docs/running.md, "Tests and benchmarks").
# Assertions on, at -O1: at -O0 the Eigen-heavy design checks ran 300 times slower than in the
# release build (18 min for one test) and the stage alone neared CI's limit.
stage "build for ASan + UBSan (-O1, assertions on)"
bash "$root/tools/build.sh" "$root/build-asan" -DIMP_SANITIZE=ON -DIMP_BUILD_BENCHMARKS=OFF -DIMP_BUILD_DDS=OFF \
  -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1"
stage "build the libFuzzer harnesses (clang, ASan + UBSan)"
FUZZ_STEPS=build bash "$root/tools/run_fuzzers.sh" "$root/build-fuzz"
stage "unit tests"
# Unit tests in parallel; the system tests after them (see below).
ctest --test-dir "$root/build" -j "$(nproc)" -L unit --output-on-failure
# Wall-clock fault tests judge real-time behaviour on a 2-vCPU VM whose scheduling stalls of
# 10+ ms cause occasional spurious safe holds (docs/safety.md, "Flakiness seen"): each system
# test gets up to three attempts, every failed attempt stays in the log, and the tests that
# needed more than one are listed at the end of the run.
stage "system tests (DDS, real processes): timing tests one at a time, the others beside them"
# One run's system tests at a time on this machine: they judge real-time timing, and two runs'
# SCHED_FIFO processes and host-stall tests starve each other (a second CI run once made every
# wall test hold). Another run holding the lock is waited for, and said so.
exec 9>"${IMP_TIMING_LOCK:-/tmp/imp-system-tests.lock}"
if ! flock -n 9; then
  echo "== waiting for another run's system tests to end (${IMP_TIMING_LOCK:-/tmp/imp-system-tests.lock})"
  flock 9
fi
# Two lanes (tools/system_test_lanes.py). The timing lane: every test with RUN_SERIAL, one at a
# time. The other lane: tests that judge no wall-clock timing (lockstep runs, refusals, security
# handshakes; each in a TempDir of its own), three at a time at nice 19, beside the timing lane.
# Measured: wall runs beside a nice-19 lockstep load had 0 misses in 6 of 6 runs, where alone
# they had 0-142 (docs/running.md, "Tests and benchmarks"). With root, the timing lane runs in a
# network namespace of its own, so that no DDS packet crosses between the lanes whatever their
# domains; without, the lanes run one after the other.
lanes="$root/build/system_test_lanes"
mkdir -p "$lanes"
python3 "$root/tools/system_test_lanes.py" "$root/build" "$lanes/timing" "$lanes/other"
system_log="$root/build/system_tests.log" other_log="$root/build/system_tests_other.log"
: >"$system_log"
: >"$other_log"
lane() {  # FILE J [PREFIX...]: ctest on one lane's tests, under PREFIX (none if FILE is empty)
  local file="$1" jobs="$2"
  shift 2
  [ ! -s "$file" ] || "$@" ctest --test-dir "$root/build" -I "$file" -j "$jobs" \
    --output-on-failure --repeat until-pass:3
}
lane_ns="imp-timing-lane-$$"
if [ "$(id -u)" -eq 0 ] && ip netns add "$lane_ns" 2>/dev/null; then
  trap 'ip netns delete "$lane_ns" 2>/dev/null || true; print_stages' EXIT
  ip netns exec "$lane_ns" ip link set lo up
  lane "$lanes/other" 3 nice -n 19 >"$other_log" 2>&1 9>&- &
  other_pid=$!
  timing_status=0 other_status=0
  lane "$lanes/timing" 1 ip netns exec "$lane_ns" 2>&1 9>&- | tee "$system_log" 9>&- ||
    timing_status=$?
  wait "$other_pid" || other_status=$?
  echo "== the other system tests, run beside the timing lane at nice 19 ($other_log)"
  cat "$other_log"
  ip netns delete "$lane_ns"
  if [ "$timing_status" -ne 0 ] || [ "$other_status" -ne 0 ]; then
    echo "== system tests failed (timing lane: exit $timing_status, other lane: exit $other_status)"
    exit 1
  fi
else
  lane "$lanes/other" 3 2>&1 9>&- | tee "$other_log" 9>&-
  lane "$lanes/timing" 1 2>&1 9>&- | tee "$system_log" 9>&-
fi
flock -u 9

# The libFuzzer harnesses after the system tests, not beside them: beside them (2026-12-22) the
# stall probe saw four pauses of the whole machine of 100 ms in three runs, which held the arm
# in wall tests; no run without them saw one (docs/running.md).
stage "libFuzzer harnesses (clang, ASan + UBSan), ${FUZZ_SECONDS:-15} s each on the committed corpus"
FUZZ_STEPS=run bash "$root/tools/run_fuzzers.sh" "$root/build-fuzz"

stage "unit tests under ASan + UBSan"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir "$root/build-asan" -j "$(nproc)" -L unit --output-on-failure

stage "clang-format check"
bash "$root/tools/check_format.sh"

# A test that passed only on a later attempt is a finding, not a pass: name each one.
retried=$(cat "$system_log" "$other_log" | grep -E 'Test +#[0-9]+: .*\*\*\*(Failed|Timeout|Exception)' \
  | sed -E 's/.*Test +#[0-9]+: ([^ ]+) .*/\1/' | sort -u || true)
if [ -n "$retried" ]; then
  echo "== RETRIED (failed at least one attempt, passed a later one; see $system_log, $other_log):"
  echo "$retried" | sed 's/^/  /'
else
  echo "== no test needed a retry"
fi
