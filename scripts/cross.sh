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
#      install (CMake and pkg-config), and run on the model;
#   5. the live loop on a board: puppet-run built for aarch64 (the aarch64 build above, with
#      PUPPET_LIVE_LOOP: formats and drivers, no trainer) runs under qemu-user the host's live
#      commands on recorded depth, through --depth and through the simulated Kinect (--kinect
#      --simulate, the depth file as the sensor's USB traffic), and its output files (the
#      tracked skeleton, the character's frames and classes) must be the host's byte for byte
#      (the simulated sensor's frames carry the host clock's times: those columns are left out);
#   6. the kiosk's systemd unit (drivers/systemd), checked by systemd-analyze verify.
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
# An aarch64 program under emulation, as ctest runs one (toolchains/linux-cross.cmake says why
# the cross toolchain's own C and C++ libraries are put first).
qemu_aarch64=(qemu-aarch64 -L /usr/aarch64-linux-gnu -E LD_LIBRARY_PATH=/usr/aarch64-linux-gnu/lib)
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
"$host/bin/puppet-train" tracker fit models/tracker/tiny.toml -o "$out/tiny.ptk" | tail -n 2
tracker_file=$(realpath "$out/tiny.ptk")
depth=../shared/data/depth/msr-action3d-full/a16_s09_e01_sdepth.mat
if [ -f "$depth" ]; then
  live_depth=$(realpath "$depth")  # 34 frames at 15 fps: 2.3 s
  "$host/bin/puppet-run" depth-frames "$depth" "$out/depth.clip"
  depth_clip=$(realpath "$out/depth.clip")
  tline=$("$host/bin/puppet-tracker-hash" "$tracker_file" "$depth_clip")
  echo "host: $tline"
  thash=${tline##*hash 0x}
  tracker_flags=(-DPUPPET_TRACKER_FILE="$tracker_file" -DPUPPET_TRACKER_CLIP="$depth_clip"
                 -DPUPPET_TRACKER_REFERENCE_HASH="$thash")
else
  echo "host: no $depth (../shared/data): the tracker's fingerprint is not compared"
  # The live loop then runs on a depth recording the project makes: 1 s of the simulated
  # Kinect's generated frames.
  "$host/bin/puppet-run" kinect --simulate record-depth "$out/live.pdepth" --frames 30 | tail -n 1
  live_depth=$(realpath "$out/live.pdepth")
fi

declare -A result tresult
for target in aarch64-linux-gnu arm-linux-gnueabihf cortex-m4f cortex-m0; do
  step "$target: build, tests and fingerprints"
  dir=build-cross/$target
  # aarch64 also builds puppet-run, the live loop a kiosk runs (part 5).
  live_flag=-DPUPPET_LIVE_LOOP=OFF
  [ "$target" != aarch64-linux-gnu ] || live_flag=-DPUPPET_LIVE_LOOP=ON
  cmake -S . -B "$dir" -DCMAKE_TOOLCHAIN_FILE="toolchains/$target.cmake" -DCMAKE_BUILD_TYPE=Release \
    -DPUPPET_RUNTIME_ONLY=ON -DPUPPET_FIRMWARE_MODEL="$model" -DPUPPET_FIRMWARE_CLIP="$clip" \
    -DPUPPET_REFERENCE_HASH="$hash" -DCMAKE_INSTALL_PREFIX="$PWD/$dir/install" \
    "$live_flag" "${tracker_flags[@]}" >/dev/null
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
"${qemu_aarch64[@]}" "$out/consumer-aarch64/consumer" "$model"
"${qemu_aarch64[@]}" "$out/consumer-aarch64/kiosk_loop" "$model" "$clip" | tail -n 1
PKG_CONFIG_PATH="$PWD/$out/install-host/lib/pkgconfig" \
  sh -c 'c++ -std=c++17 tests/package/consumer/consumer.cpp $(pkg-config --cflags --libs puppet_runtime) -o "$0"' \
  "$out/consumer-pkgconfig"
"$out/consumer-pkgconfig" "$model" >/dev/null && echo "pkg-config build: runs"

step "aarch64: puppet-run, the live loop, against the host's on $(basename "$live_depth")"
# The same commands on both sides (the host's build/ and the aarch64 build under qemu), each
# side's files and logs in its own folder. The simulated sensor sends in real time (2 s of an
# empty room, then the file at 30 fps: 4.3 s) and a run of it takes a quarter of a core even
# under qemu, so both sides run at once and each side's take runs beside its other commands.
live=$out/live
live_runs() {  # DIR PUPPET-RUN...
  local dir=$1 ok=1 take; shift
  mkdir -p "$dir"
  "$@" kinect record "$dir/take.rec" --tracker "$tracker_file" --simulate "$live_depth" \
    --countdown 0 >"$dir/record.log" 2>&1 & take=$!
  {
    "$@" "$model" --kinect --simulate "$live_depth" --tracker "$tracker_file" \
      --out "$dir/kinect.csv" --classes "$dir/kinect-classes.csv" &&
    "$@" "$model" --depth "$live_depth" --tracker "$tracker_file" \
      --out "$dir/depth.csv" --classes "$dir/depth-classes.csv" &&
    "$@" track "$tracker_file" "$live_depth" --out "$dir/track.csv"
  } >"$dir/log.txt" 2>&1 || ok=0
  wait "$take" || ok=0
  if [ "$ok" = 0 ]; then
    echo "cross: a live run failed in $dir:"; tail -n 5 "$dir/log.txt" "$dir/record.log"; return 1
  fi
  # The simulated sensor's frames carry the host clock's time at their assembly: the time
  # columns go, every other byte stays (kinect.csv: frame,time_s,...; the take: time_s,...).
  cut -d, -f1,3- "$dir/kinect.csv" >"$dir/kinect-frames.csv"
  "$host/bin/puppet-train" convert "$dir/take.rec" "$dir/take.csv" >/dev/null
  cut -d, -f2- "$dir/take.csv" >"$dir/take-joints.csv"
  # A frame the sensor dropped (a loop that fell behind) would make the outputs differ.
  local clean
  clean=$(cat "$dir/log.txt" "$dir/record.log" |
          grep -c "sensor: 0 frames dropped incomplete, 0 for a slow loop, 0 packets lost" || true)
  [ "$clean" = 2 ] || { echo "cross: the simulated sensor dropped frames in $dir"; return 1; }
}
live_ok=1
live_runs "$live/host" "$host/bin/puppet-run" & host_live=$!
live_runs "$live/aarch64" "${qemu_aarch64[@]}" "$PWD/build-cross/aarch64-linux-gnu/bin/puppet-run" ||
  live_ok=0
wait "$host_live" || live_ok=0
grep -h "depth frames at" "$live/aarch64/log.txt" | sed 's/^/aarch64: /'
# FILE-A FILE-B: "same" when both hold the same bytes (and some), else "different".
same_bytes() { if [ -s "$1" ] && cmp -s "$1" "$2"; then echo same; else echo different; fi; }
live_files=(depth.csv depth-classes.csv track.csv kinect-frames.csv kinect-classes.csv
            take-joints.csv)
declare -A live_what=(
  [depth.csv]="--depth: the character's frames"
  [depth-classes.csv]="--depth: the class per frame"
  [track.csv]="track: the tracked skeleton"
  [kinect-frames.csv]="--kinect --simulate: the character's frames (less times)"
  [kinect-classes.csv]="--kinect --simulate: the class per frame"
  [take-joints.csv]="kinect record --simulate: the tracked skeleton (less times)")
declare -A live_result
if [ "$live_ok" = 1 ]; then
  for f in "${live_files[@]}"; do live_result[$f]=$(same_bytes "$live/host/$f" "$live/aarch64/$f"); done
  # The negative control: the aarch64 frames with one bit flipped, which must differ.
  cp "$live/aarch64/depth.csv" "$live/control.csv"
  perl -e 'open(F, "+<", $ARGV[0]) or die; seek(F, $ARGV[1], 0); read(F, $c, 1);
           seek(F, $ARGV[1], 0); print F chr(ord($c) ^ 1); close(F)' \
    "$live/control.csv" $(($(wc -c <"$live/control.csv") / 2))
  live_control=$(same_bytes "$live/host/depth.csv" "$live/control.csv")
fi

step "the kiosk's systemd unit (systemd-analyze verify)"
# verify checks that ExecStart's program is there: a copy of the unit runs the host's
# puppet-run in its place (the board's is /opt/puppet/bin). Any message is a failure; the
# negative control, the same unit with a misspelt key, must give one.
unit_check=skipped
if command -v systemd-analyze >/dev/null; then
  mkdir -p "$out/unit/bad"
  sed "s|^ExecStart=/opt/puppet/bin/puppet-run|ExecStart=$PWD/$host/bin/puppet-run|" \
    drivers/systemd/puppet-kiosk.service >"$out/unit/puppet-kiosk.service"
  sed 's/^Restart=/Restrat=/' "$out/unit/puppet-kiosk.service" >"$out/unit/bad/puppet-kiosk.service"
  said=$(systemd-analyze verify "$out/unit/puppet-kiosk.service" 2>&1) && [ -z "$said" ] &&
    unit_check=clean || unit_check="refused: $said"
  bad_said=$(systemd-analyze verify "$out/unit/bad/puppet-kiosk.service" 2>&1 || true)
  [ -n "$bad_said" ] || unit_check="the negative control gave no message"
  echo "systemd-analyze verify drivers/systemd/puppet-kiosk.service: $unit_check"
else
  echo "no systemd-analyze on this machine: the unit is not checked"
fi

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
printf "\n== the live loop on aarch64 gave the host's output files (%s)\n" "$(basename "$live_depth")"
if [ "$live_ok" = 1 ]; then
  for f in "${live_files[@]}"; do
    printf '  %-58s %s\n' "${live_what[$f]}" "${live_result[$f]}"
    [ "${live_result[$f]}" = same ] || { echo "cross: aarch64's $f differs from the host's"; missing=1; }
  done
  printf '  %-58s %s\n' "the control, one bit flipped" "$live_control (must differ)"
  [ "$live_control" = different ] || { echo "cross: the comparison missed a flipped bit"; missing=1; }
else
  echo "  MISSING: a live run failed (above; logs in $live)"; missing=1
fi
printf '\n== the kiosk unit: %s\n' "$unit_check"
case $unit_check in clean|skipped) ;; *) missing=1 ;; esac
exit "$missing"
