#!/usr/bin/env bash
# The README's test command: installs dependencies, builds, runs every test, then runs the unit
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer, the libFuzzer harnesses for a
# fixed budget (tools/run_fuzzers.sh), and a formatting check.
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
stage "unit tests"
# Unit tests in parallel; the system tests after them (see below).
ctest --test-dir "$root/build" -j "$(nproc)" -L unit --output-on-failure
# Wall-clock fault tests judge real-time behaviour on a 2-vCPU VM whose scheduling stalls of
# 10+ ms cause occasional spurious safe holds (docs/safety.md, "Flakiness seen"): each of these
# tests gets up to three attempts, and every failed attempt stays in the log.
# Every attempt is logged; the tests that needed more than one are listed at the end of the run.
system_log="$root/build/system_tests.log"
stage "system tests (DDS, real processes; timing tests one at a time)"
# One run's system tests at a time on this machine: they judge real-time timing, and two runs'
# SCHED_FIFO processes and host-stall tests starve each other (a second CI run once made every
# wall test hold). Another run holding the lock is waited for, and said so.
exec 9>"${IMP_TIMING_LOCK:-/tmp/imp-system-tests.lock}"
if ! flock -n 9; then
  echo "== waiting for another run's system tests to end (${IMP_TIMING_LOCK:-/tmp/imp-system-tests.lock})"
  flock 9
fi
# Tests without RUN_SERIAL judge no wall-clock timing (lockstep runs, refusals, security
# handshakes; each test in a TempDir of its own) and run three at a time, mostly waiting on DDS;
# every other one has RUN_SERIAL and runs with nothing beside it (tests/CMakeLists.txt).
ctest --test-dir "$root/build" -LE unit -j 3 --output-on-failure --repeat until-pass:3 9>&- 2>&1 \
  | tee "$system_log" 9>&-
flock -u 9

# Assertions on, at -O1: at -O0 the Eigen-heavy design checks ran 300 times slower than in the
# release build (18 min for one test) and the stage alone neared CI's limit.

stage "build for ASan + UBSan (-O1, assertions on)"
bash "$root/tools/build.sh" "$root/build-asan" -DIMP_SANITIZE=ON -DIMP_BUILD_BENCHMARKS=OFF -DIMP_BUILD_DDS=OFF \
  -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1"
stage "unit tests under ASan + UBSan"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir "$root/build-asan" -j "$(nproc)" -L unit --output-on-failure

stage "libFuzzer harnesses (clang, ASan + UBSan), ${FUZZ_SECONDS:-15} s each on the committed corpus"
bash "$root/tools/run_fuzzers.sh" "$root/build-fuzz"

stage "clang-format check"
bash "$root/tools/check_format.sh"

# A test that passed only on a later attempt is a finding, not a pass: name each one.
retried=$(grep -E 'Test +#[0-9]+: .*\*\*\*(Failed|Timeout|Exception)' "$system_log" \
  | sed -E 's/.*Test +#[0-9]+: ([^ ]+) .*/\1/' | sort -u || true)
if [ -n "$retried" ]; then
  echo "== RETRIED (failed at least one attempt, passed a later one; see $system_log):"
  echo "$retried" | sed 's/^/  /'
else
  echo "== no test needed a retry"
fi
