#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang into build-fuzz/ (or $1) and runs each
# on its committed seed corpus (tests/fuzz/corpus/<harness>) for a fixed budget: FUZZ_SECONDS
# seconds each (default 15; 12 harnesses ≈ 3 min). New inputs go to a scratch corpus, not the
# repository; a crash, a broken invariant, a leak or a timeout fails with the reproducer saved
# under <build>/fuzz-artifacts/ (see docs/safety.md, Fuzzing).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${1:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-15}"
bash "$root/tools/build.sh" "$build_dir" -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DIMP_BUILD_FUZZERS=ON -DIMP_BUILD_DDS=OFF -DIMP_BUILD_TESTS=OFF -DIMP_BUILD_BENCHMARKS=OFF
artifacts="$build_dir/fuzz-artifacts"
mkdir -p "$artifacts"
status=0
for seeds in "$root"/tests/fuzz/corpus/*/; do
  name="$(basename "$seeds")"
  scratch="$(mktemp -d)"
  echo "== $name: ${seconds} s from $(ls "$seeds" | wc -l) seeds"
  if ! UBSAN_OPTIONS=print_stacktrace=1 "$build_dir/bin/$name" "$scratch" "$seeds" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -artifact_prefix="$artifacts/$name-" -print_final_stats=1 >"$artifacts/$name.log" 2>&1; then
    echo "FAILED: $name (reproducer and log in $artifacts)"
    tail -40 "$artifacts/$name.log"
    status=1
  else
    grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "$artifacts/$name.log" | tail -2 || true
  fi
  rm -rf "$scratch"
done
exit $status
