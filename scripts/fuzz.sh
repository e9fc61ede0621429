#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan+UBSan) into build-fuzz/ and runs each for
# FUZZ_SECONDS (default 30), starting from the project's own fixtures.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --fuzz
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPUPPET_SANITIZE=ON -DPUPPET_FUZZ=ON -DPUPPET_BUILD_TESTS=OFF >/dev/null
targets=(fuzz_bvh fuzz_gltf fuzz_recording fuzz_recording_csv fuzz_datasets fuzz_project fuzz_model)
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]}"
seconds=${FUZZ_SECONDS:-30}
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  mkdir -p "$corpus"
  seeds=tests/fixtures/${t#fuzz_}
  [ -d "$seeds" ] || seeds=tests/fixtures
  echo "== $t for ${seconds}s"
  log=build-fuzz/$t.log
  if ! build-fuzz/fuzz/$t -max_total_time="$seconds" -max_len=65536 -print_final_stats=1 \
       "$corpus" "$seeds" >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "fuzz: $t found a failure (log: $log)"
    exit 1
  fi
  grep -E "^stat::(number_of_executed_units|peak_rss_mb)" "$log" || true
done
