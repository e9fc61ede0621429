#!/usr/bin/env bash
# The embedded proof (run it after scripts/test.sh): the runtime cross-built for every
# target, its tests run there under emulation, and the same model over the same clip giving
# the host's fingerprint, bit for bit, on each.
#
#   1. the host trains the sample model and cuts a clip from the held-out performer;
#      puppet-clip-hash prints the host's fingerprint of the model over it; likewise a small
#      tracker (models/tracker/tiny.toml) over real recorded depth (MSR Action3D, from
#      ../shared/data), puppet-tracker-hash;
#   2. aarch64 and armhf Linux: the runtime, its tests, puppet-clip-hash and
#      puppet-tracker-hash, run under qemu-user by ctest, which compares both fingerprints with
#      the host's;
#   3. Cortex-M4F and Cortex-M0: the example firmware (model and clip in flash), run on QEMU's
#      mps2-an386 and mps2-an385 boards by ctest, compared the same way;
#   4. the installed package: a separate project built against the host's and the aarch64
#      install (CMake and pkg-config), and run on the model.
# Each comparison has a negative control that flips one output bit and must be caught.
# Outputs in out/cross/; builds in build-cross/<target>/; the host is build/ (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
# Each part's wall time, for the table at the end (CI's budget is the sum of all parts).
times=()
part="" part_start=$SECONDS
end_part() {
  if [ -n "$part" ]; then times+=("$(printf '%6d s  %s' $((SECONDS - part_start)) "$part")"); fi
  part=""
}
step() {
  end_part
  part=$* part_start=$SECONDS
  printf '\n== cross (%d s): %s\n' "$SECONDS" "$*"
}
# The comparison's own line in a build's ctest log ("hash 0x...: the same as the host's"), or
# nothing: a missing line fails the run at the end, named.
same_as_host() {
  grep -ho "hash 0x$2: the same as the host" "$1"/Testing/Temporary/LastTest.log | head -n 1 || true
}

step "setup: the cross toolchains and emulators (scripts/setup.sh --cross)"
scripts/setup.sh --cross
jobs=$(nproc)
host=build
step "host build (scripts/build.sh: nothing to do after scripts/test.sh)"
scripts/build.sh
out=out/cross
rm -rf "$out" && mkdir -p "$out"

step "host: the sample model and a clip of the held-out performer"
"$host/bin/puppet-make-sample" "$out/sample" >/dev/null
"$host/bin/puppet-train" fit "$out/sample/lop.toml" -o "$out/lop.puppet" | tail -n 4
"$host/bin/puppet-run" frames "$out/sample/performers/p4.rec" "$out/clip.bin" --first 300 --count 800
model=$(realpath "$out/lop.puppet")
clip=$(realpath "$out/clip.bin")
line=$("$host/bin/puppet-clip-hash" "$model" "$clip")
echo "host: $line"
hash=${line##*hash 0x}

step "host: a small tracker over recorded depth"
tracker_flags=()
depth=../shared/data/depth/msr-action3d-full/a16_s09_e01_sdepth.mat
if [ -f "$depth" ]; then
  "$host/bin/puppet-train" tracker fit models/tracker/tiny.toml -o "$out/tiny.ptk" | tail -n 2
  "$host/bin/puppet-run" depth-frames "$depth" "$out/depth.clip"
  tracker_file=$(realpath "$out/tiny.ptk")
  depth_clip=$(realpath "$out/depth.clip")
  tline=$("$host/bin/puppet-tracker-hash" "$tracker_file" "$depth_clip")
  echo "host: $tline"
  thash=${tline##*hash 0x}
  tracker_flags=(-DPUPPET_TRACKER_FILE="$tracker_file" -DPUPPET_TRACKER_CLIP="$depth_clip"
                 -DPUPPET_TRACKER_REFERENCE_HASH="$thash")
else
  echo "host: no $depth (../shared/data): the tracker's fingerprint is not compared"
fi

declare -A result tresult
for target in aarch64-linux-gnu arm-linux-gnueabihf cortex-m4f cortex-m0; do
  step "$target: build, tests and fingerprints"
  dir=build-cross/$target
  cmake -S . -B "$dir" -DCMAKE_TOOLCHAIN_FILE="toolchains/$target.cmake" -DCMAKE_BUILD_TYPE=Release \
    -DPUPPET_RUNTIME_ONLY=ON -DPUPPET_FIRMWARE_MODEL="$model" -DPUPPET_FIRMWARE_CLIP="$clip" \
    -DPUPPET_REFERENCE_HASH="$hash" -DCMAKE_INSTALL_PREFIX="$PWD/$dir/install" \
    "${tracker_flags[@]}" >/dev/null
  cmake --build "$dir" -j"$jobs" >/dev/null
  (cd "$dir" && ctest --output-on-failure -j"$jobs" | tail -n 3)
  result[$target]=$(same_as_host "$dir" "$hash")
  if [ ${#tracker_flags[@]} -gt 0 ] && [[ $target == *linux* ]]; then
    tresult[$target]=$(same_as_host "$dir" "$thash")
  fi
done

step "the installed package, used by a separate project"
cmake --install "$host" --prefix "$PWD/$out/install-host" >/dev/null
cmake --install build-cross/aarch64-linux-gnu >/dev/null
cmake -S tests/package/consumer -B "$out/consumer-host" -DCMAKE_PREFIX_PATH="$PWD/$out/install-host" >/dev/null
cmake --build "$out/consumer-host" >/dev/null
"$out/consumer-host/consumer" "$model"
"$out/consumer-host/kiosk_loop" "$model" "$clip" | tail -n 4
cmake -S tests/package/consumer -B "$out/consumer-aarch64" \
  -DCMAKE_TOOLCHAIN_FILE="$PWD/toolchains/aarch64-linux-gnu.cmake" \
  -Dpuppet_runtime_DIR="$PWD/build-cross/aarch64-linux-gnu/install/lib/cmake/puppet_runtime" >/dev/null
cmake --build "$out/consumer-aarch64" >/dev/null
qemu-aarch64 -L /usr/aarch64-linux-gnu "$out/consumer-aarch64/consumer" "$model"
qemu-aarch64 -L /usr/aarch64-linux-gnu "$out/consumer-aarch64/kiosk_loop" "$model" "$clip" | tail -n 1
PKG_CONFIG_PATH="$PWD/$out/install-host/lib/pkgconfig" \
  sh -c 'c++ -std=c++17 tests/package/consumer/consumer.cpp $(pkg-config --cflags --libs puppet_runtime) -o "$0"' \
  "$out/consumer-pkgconfig"
"$out/consumer-pkgconfig" "$model" >/dev/null && echo "pkg-config build: runs"

end_part
printf '\n== cross (%d s): the time of each part\n' "$SECONDS"
printf '%s\n' "${times[@]}"
printf '%6d s  in all\n' "$SECONDS"

missing=0
printf "\n== every target gave the host's fingerprint 0x%s\n" "$hash"
for target in aarch64-linux-gnu arm-linux-gnueabihf cortex-m4f cortex-m0; do
  printf '  %-22s %s\n' "$target" "${result[$target]:-MISSING}"
  [ -n "${result[$target]:-}" ] || { echo "cross: $target's fingerprint is missing"; missing=1; }
done
if [ ${#tracker_flags[@]} -gt 0 ]; then
  printf "\n== the ARM Linux targets gave the host's tracker fingerprint 0x%s\n" "$thash"
  for target in aarch64-linux-gnu arm-linux-gnueabihf; do
    printf '  %-22s %s\n' "$target" "${tresult[$target]:-MISSING}"
    [ -n "${tresult[$target]:-}" ] || { echo "cross: $target's tracker fingerprint is missing"; missing=1; }
  done
fi
exit "$missing"
