#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang into build-fuzz/ (or $1) and runs each
# on its committed seed corpus (tests/fuzz/corpus/<harness>) for a fixed budget: FUZZ_SECONDS
# seconds each (default 15), FUZZ_JOBS harnesses at once (default: one per CPU; 12 harnesses on
# 2 CPUs ≈ 1.5 min). New inputs go to a scratch corpus, not the
# repository; a crash, a broken invariant, a leak or a timeout fails with the reproducer saved
# under <build>/fuzz-artifacts/ (see docs/safety.md, Fuzzing).
# FUZZ_TIMEOUT: seconds one input may take (default 10). FUZZ_STEPS=build builds only,
# FUZZ_STEPS=run runs what was built (run_tests.sh builds before the system tests and fuzzes
# beside them); default: both.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${1:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-15}"
steps="${FUZZ_STEPS:-build run}"
case " $steps " in *" build "*)
  bash "$root/tools/build.sh" "$build_dir" -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DIMP_BUILD_FUZZERS=ON -DIMP_BUILD_DDS=OFF -DIMP_BUILD_TESTS=OFF -DIMP_BUILD_BENCHMARKS=OFF ;;
esac
case " $steps " in *" run "*) ;; *) exit 0 ;; esac
artifacts="$build_dir/fuzz-artifacts"
mkdir -p "$artifacts"
jobs_max="${FUZZ_JOBS:-$(nproc)}"  # harnesses at once: each is one CPU-bound process
# One harness: its report lines into $artifacts/NAME.result, exit status into NAME.status.
fuzz_one() {
  local seeds="$1" name scratch
  name="$(basename "$seeds")"
  scratch="$(mktemp -d)"
  {
    echo "== $name: ${seconds} s from $(ls "$seeds" | wc -l) seeds"
    if ! UBSAN_OPTIONS=print_stacktrace=1 "$build_dir/bin/$name" "$scratch" "$seeds" \
        -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -max_len=16384 \
        -artifact_prefix="$artifacts/$name-" -print_final_stats=1 >"$artifacts/$name.log" 2>&1; then
      echo "FAILED: $name (reproducer and log in $artifacts)"
      tail -40 "$artifacts/$name.log"
      echo 1 >"$artifacts/$name.status"
    else
      grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "$artifacts/$name.log" | tail -2 || true
      echo 0 >"$artifacts/$name.status"
    fi
  } >"$artifacts/$name.result"
  rm -rf "$scratch"
}
names=()
for seeds in "$root"/tests/fuzz/corpus/*/; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n || true; done
  names+=("$(basename "$seeds")")
  rm -f "$artifacts/${names[-1]}.status"
  fuzz_one "$seeds" &
done
wait
status=0
for name in "${names[@]}"; do  # in corpus order, whatever order they ended in
  cat "$artifacts/$name.result"
  [ "$(cat "$artifacts/$name.status" 2>/dev/null || echo 1)" = 0 ] || status=1
done
exit $status
