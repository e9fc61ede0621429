#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan+UBSan) into build-fuzz/ and runs each, one
# process at a time, starting from the project's own fixtures and seeds (docs/fuzzing.md).
#   scripts/fuzz.sh [TARGET...]     every target, or only those named (fuzz_tracker or tracker)
#   FUZZ_SECONDS=N                  run each for N seconds (default 30 without FUZZ_RUNS)
#   FUZZ_RUNS=N                     run each for N inputs (libFuzzer -runs=N); with FUZZ_SECONDS
#                                   too, whichever ends first
# Each prints libFuzzer's final stats (executed units, peak memory); a failure stops the script
# with the log's tail, the log in build-fuzz/TARGET.log and the input in build-fuzz/crash-*.
set -euo pipefail
cd "$(dirname "$0")/.."
all=(fuzz_bvh fuzz_gltf fuzz_recording fuzz_recording_csv fuzz_datasets fuzz_project fuzz_model
     fuzz_kinect_stream fuzz_kinect_control fuzz_depth_recording fuzz_msr_depth fuzz_tracker)
targets=()
for arg in "$@"; do
  case "$arg" in
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
  esac
  t=fuzz_${arg#fuzz_}
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz.sh: no target '$arg' (${all[*]})" >&2; exit 2; }
  targets+=("$t")
done
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")

scripts/setup.sh --fuzz
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DPUPPET_SANITIZE=ON -DPUPPET_FUZZ=ON -DPUPPET_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]}" fuzz_seeds
build-fuzz/fuzz/fuzz_seeds build-fuzz/seeds >/dev/null

limits=()
if [ -n "${FUZZ_RUNS:-}" ]; then
  limits+=(-runs="$FUZZ_RUNS")
  [ -z "${FUZZ_SECONDS:-}" ] || limits+=(-max_total_time="$FUZZ_SECONDS")
else
  limits+=(-max_total_time="${FUZZ_SECONDS:-30}")
fi
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  mkdir -p "$corpus"
  seeds=(build-fuzz/seeds/$t)
  [ -d "${seeds[0]}" ] || seeds=(tests/fixtures/${t#fuzz_})
  [ -d "${seeds[0]}" ] || seeds=(tests/fixtures)
  max_len=65536
  case "$t" in
    # The real MSR files are read where they are (never copied); cut to their first 4 KiB, as
    # a whole one inflates to megabytes, which would take each run milliseconds.
    fuzz_msr_depth)
      max_len=4096
      [ -d ../shared/data/depth/msr-action3d-full ] && seeds+=(../shared/data/depth/msr-action3d-full) ;;
  esac
  echo "== $t (${limits[*]})"
  log=build-fuzz/$t.log
  if ! build-fuzz/fuzz/$t "${limits[@]}" -max_len="$max_len" -print_final_stats=1 \
       -artifact_prefix=build-fuzz/ "$corpus" "${seeds[@]}" >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "fuzz: $t found a failure (log: $log)"
    exit 1
  fi
  grep -E "^stat::(number_of_executed_units|peak_rss_mb)" "$log" || true
done
