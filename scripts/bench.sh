#!/usr/bin/env bash
# Every performance figure the project claims, measured in this run, as one table (README:
# "Performance"). Builds without sanitizers into build-bench/ (Release) and runs:
#   bench_runtime       the runtime against the trainer's double path + libsvm on the same
#                       model and frames (the Husky project), model and workspace bytes, and
#                       instructions per frame (callgrind, inside puppet_step)
#   bench_matching      100 x 100 joints, both matching methods
#   bench_fit           fit on the Husky project (the fit issue's real project)
#   puppet-train fit    on the sample project (Lop)
#   puppet-bench-depth  the driver's packet parsing, frame assembly and unpacking against a
#                       plain copy of the same packets' payloads (the same cold stream)
#   bench_tracker       the tracker's instructions per frame (callgrind, inside the counted
#                       frames' puppet_tracker_step): the worst-case forest on the drawn room,
#                       in millimetres and as the driver's 640 x 480 raw 11-bit, and a trained
#                       tracker on MSR Action3D depth; its file and workspace bytes
#   puppet-bench-live   the live loop (simulated Kinect at 30 fps -> driver -> tracker ->
#                       runtime -> OSC on loopback): latency from a frame complete to its bundle
#                       sent, median and 99th percentile, over PUPPET_BENCH_LIVE_SECONDS (60; the
#                       issue's 10-minute run is 600), frames dropped; then each stage's
#                       instructions per frame under callgrind, and a Cortex-A53 estimate
#   puppet-train tracker fit models/tracker/kinect-v1.toml   the default tracker, timed (about
#                       20 minutes: only with ../shared/data, and not with
#                       PUPPET_BENCH_TRACKER_FIT=0; its rows then say skipped, and the trained
#                       tracker on MSR depth is models/tracker/tiny.toml's, trained in seconds)
# The Husky and MSR figures need ../shared/data; without it those rows say so. Raw outputs
# are kept in out/bench/. Timings depend on the machine and what else it runs.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --bench
dir=build-bench
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DPUPPET_SANITIZE=OFF >/dev/null
cmake --build "$dir" -j"$(nproc)" --target bench_runtime bench_matching bench_fit \
  puppet-bench-depth puppet-bench-live puppet-make-sample puppet-train puppet-run bench_tracker \
  >/dev/null
out=out/bench
rm -rf "$out" && mkdir -p "$out"
have_data=0
[ -d ../shared/data ] && have_data=1

if [ "$have_data" = 1 ]; then
  "$dir/tests/bench_runtime" >"$out/runtime.txt" 2>&1
  "$dir/bin/bench_fit" >"$out/fit_husky.txt" 2>&1
fi
"$dir/bin/bench_matching" >"$out/matching.txt" 2>&1
"$dir/bin/puppet-bench-depth" >"$out/depth.txt" 2>&1
"$dir/bin/puppet-make-sample" "$out/sample" >/dev/null
"$dir/bin/puppet-train" fit "$out/sample/lop.toml" -o "$out/lop.puppet" >"$out/fit_sample.txt" 2>&1

# The tracker: bench_tracker NAME ARGS... under callgrind, its figures in $out/tracker_NAME.*
tracker_bench() {
  local name=$1
  shift
  valgrind --tool=callgrind --toggle-collect=counted_step \
    --callgrind-out-file="$out/callgrind.tracker_$name" "$dir/tests/bench_tracker" "$@" \
    >"$out/tracker_$name.txt" 2>"$out/tracker_$name.err" || true
}
# tracker_per_frame NAME: the counted instructions over the counted frames, or n/a
tracker_per_frame() {
  local ir frames
  ir=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$out/tracker_$1.err" | head -n 1)
  frames=$(sed -n 's/^counted frames: \([0-9]*\) .*/\1/p' "$out/tracker_$1.txt" | head -n 1)
  if [ -n "$ir" ] && [ -n "$frames" ] && [ "$frames" -gt 0 ]; then
    echo $((ir / frames))
  else
    echo "n/a"
  fi
}
tracker_bench worst
tracker_bench raw11 --raw11
msr=../shared/data/depth/msr-action3d-full/a01_s09_e01_sdepth.mat
fit_row="needs ../shared/data"
trained=""
if [ "$have_data" = 1 ]; then
  if [ "${PUPPET_BENCH_TRACKER_FIT:-1}" = 0 ]; then
    fit_row="skipped (PUPPET_BENCH_TRACKER_FIT=0)"
  else
    start=$(date +%s)
    if "$dir/bin/puppet-train" tracker fit models/tracker/kinect-v1.toml -o "$out/kinect-v1.ptk" \
      >"$out/fit_tracker.txt" 2>&1; then
      took=$(($(date +%s) - start))
      fit_row="$((took / 60)) min $((took % 60)) s"
      trained=kinect-v1
    else
      fit_row="failed ($out/fit_tracker.txt)"
    fi
  fi
  if [ -z "$trained" ]; then
    "$dir/bin/puppet-train" tracker fit models/tracker/tiny.toml -o "$out/tiny.ptk" \
      >"$out/fit_tracker_tiny.txt" 2>&1 && trained=tiny
  fi
  [ -n "$trained" ] && tracker_bench msr --file "$out/$trained.ptk" --msr "$msr"
fi

# The live loop on the sample model and the trained tracker, an unseen person's MSR depth.
live_seconds=${PUPPET_BENCH_LIVE_SECONDS:-60}
live_frames=150  # 60 of the empty room, then 90 with the person
if [ -n "$trained" ]; then
  live=("$out/lop.puppet" "$out/$trained.ptk" "$msr")
  "$dir/bin/puppet-bench-live" "${live[@]}" --seconds "$live_seconds" >"$out/live.txt" 2>&1 || true
  valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.live" \
    "$dir/bin/puppet-bench-live" "${live[@]}" --fast --frames "$live_frames" \
    >"$out/live_callgrind.txt" 2>&1 || true
  callgrind_annotate --inclusive=yes --threshold=100 "$out/callgrind.live" \
    >"$out/live_annotate.txt" 2>/dev/null || true
fi
# stage_ir PATTERN FRAMES: the inclusive instructions of the functions whose names match
# (summed) over FRAMES frames, or n/a
stage_ir() {
  awk -v pat="$1" -v frames="$2" '
    { gsub(",", "", $1) }
    $1 ~ /^[0-9]+$/ && $0 ~ pat { sum += $1 }
    END { if (sum > 0 && frames > 0) printf "%d", sum / frames; else print "n/a" }' \
    "$out/live_annotate.txt" 2>/dev/null || echo n/a
}

# first_match FILE SED-EXPRESSION: the first line's capture, or "n/a"
pick() { local v; v=$(sed -n "$2" "$1" 2>/dev/null | head -n 1); echo "${v:-n/a}"; }
husky() { if [ "$have_data" = 1 ]; then pick "$@"; else echo "needs ../shared/data"; fi; }

row() { printf '| %s | %s | %s |\n' "$1" "$2" "$3"; }
echo "| figure | measured now | goal |"
echo "|---|---|---|"
rt=$out/runtime.txt
row "runtime time per frame (Husky model, its training frames)" \
  "$(husky "$rt" 's/^time per frame: runtime \([0-9.]* us\).*/\1/p')" ""
row "trainer's double path + libsvm, same model and frames" \
  "$(husky "$rt" 's/.*double path + libsvm \([0-9.]* us\).*/\1/p')" ""
row "runtime speed-up over the double path" \
  "$(husky "$rt" 's/.* us: \([0-9.]*x\) .*/\1/p')" ">= 10x"
row "instructions per frame (callgrind, inside puppet_step)" \
  "$(husky "$rt" 's/^instructions per frame: \([0-9]*\) .*/\1/p')" "<= 150000"
row "model bytes (Husky)" "$(husky "$rt" 's/.*model <= 32768 bytes (\([0-9]*\)).*/\1/p')" "<= 32768"
row "workspace bytes (Husky)" "$(husky "$rt" 's/.*workspace <= 4096 bytes (\([0-9]*\)).*/\1/p')" "<= 4096"
row "class agreement, runtime vs trainer" "$(husky "$rt" 's/.*class agreement >= 0.995 (\([0-9.]*\)).*/\1/p')" ">= 0.995"
row "worst angle error, runtime vs trainer (deg)" "$(husky "$rt" 's/.*worst angle error <= 0.1 deg (\([0-9.]*\)).*/\1/p')" "<= 0.1"
row "model and workspace bytes (sample, Lop)" \
  "$(pick "$out/fit_sample.txt" 's/^model: \([0-9]*\) bytes, workspace \([0-9]*\) bytes.*/\1 and \2/p')" ""
row "joint matching, 100 x 100 joints (default method)" \
  "$(pick "$out/matching.txt" 's/^default method: 100 x 100 joints in \([0-9.]* ms\).*/\1/p')" "< 50 ms"
row "joint matching, 100 x 100 joints (the paper's method)" \
  "$(pick "$out/matching.txt" 's/^paper method: 100 x 100 joints in \([0-9.]* ms\).*/\1/p')" "< 50 ms"
row "fit, Husky project (best of 3, wall)" "$(husky "$out/fit_husky.txt" 's/^fit, best of 3: wall \([0-9.]* s\).*/\1/p')" "<= 10 s"
row "fit, sample project (wall)" "$(pick "$out/fit_sample.txt" 's/^fit took \([0-9.]* s\).*/\1/p')" ""
row "depth frame: parse + assemble, ratio to copying the packets' payloads" \
  "$(pick "$out/depth.txt" 's/^parse + assemble: .*(ratio \([0-9.]*\)).*/\1/p')" "< 3"
row "depth frame: + 11-bit unpacking, ratio to copying the payloads" \
  "$(pick "$out/depth.txt" 's/^parse + assemble + unpack 11-bit: .*(ratio \([0-9.]*\)).*/\1/p')" ""
row "replayed depth stream, frames assembled per second" \
  "$(pick "$out/depth.txt" 's/.* = \([0-9]*\) frames\/s.*/\1/p')" ""
row "tracker instructions per 320 x 240 frame, worst-case forest (callgrind)" \
  "$(tracker_per_frame worst)" "<= 8000000"
row "tracker instructions per frame, the same from 640 x 480 raw 11-bit (the driver's)" \
  "$(tracker_per_frame raw11)" "<= 8000000"
if [ -n "$trained" ]; then
  row "tracker instructions per frame, $trained tracker on MSR Action3D depth" \
    "$(tracker_per_frame msr)" "<= 8000000"
else
  row "tracker instructions per frame, a trained tracker on MSR Action3D depth" "$fit_row" "<= 8000000"
fi
kfile="skipped"
[ "$have_data" = 1 ] || kfile="needs ../shared/data"
[ "$trained" = kinect-v1 ] && kfile=$(pick "$out/tracker_msr.txt" 's/.*, file \([0-9]*\) bytes.*/\1/p')
row "tracker file bytes (kinect-v1.toml)" "$kfile" "<= 8000000"
if [ "$trained" = kinect-v1 ]; then
  row "tracker workspace bytes (kinect-v1.toml)" \
    "$(pick "$out/tracker_msr.txt" 's/.*, workspace \([0-9]*\) bytes.*/\1/p')" "<= 1048576"
else
  row "tracker workspace bytes (the default settings)" \
    "$(pick "$out/tracker_worst.txt" 's/.*, workspace \([0-9]*\) bytes.*/\1/p')" "<= 1048576"
fi
row "tracker training, kinect-v1.toml (wall)" "$fit_row" "<= 20 min"
if [ -n "$trained" ]; then
  lt=$out/live.txt
  live_assembled=$(pick "$out/live_callgrind.txt" 's/^frames assembled: \([0-9]*\);.*/\1/p')
  live_counted=$(pick "$out/live_callgrind.txt" 's/.*counted frames (after the empty room): \([0-9]*\).*/\1/p')
  row "live loop latency, frame complete -> OSC bundle sent, median / p99 ($live_seconds s at 30 fps, $trained tracker, Lop)" \
    "$(pick "$lt" 's/^latency.*median \([0-9.]* ms\), p99 \([0-9.]* ms\).*/\1 \/ \2/p')" "< 33 ms"
  row "live loop frames dropped (incomplete, loop too slow)" \
    "$(pick "$lt" 's/^frames through the loop: [0-9]*, dropped \([0-9]*\) .*/\1/p')" "0"
  assembly=$(stage_ir ':puppet::drivers::kinect::(FrameAssembler::feed|unpack_depth_11bit)\(' "$live_assembled")
  tracker_ir=$(stage_ir 'counted_tracker\(' "$live_counted")
  runtime_ir=$(stage_ir 'counted_runtime\(' "$live_counted")
  sink_ir=$(stage_ir 'counted_sink\(' "$live_counted")
  row "live loop instructions per frame: assembly / tracker / runtime / sink (callgrind, x86-64)" \
    "$assembly / $tracker_ir / $runtime_ir / $sink_ir" ""
  # In-order, dual-issue: about half an instruction a cycle on this branchy integer code is a
  # cautious figure; AArch64 runs some 20 % more instructions than x86-64 for the same C++.
  a53=$(awk -v a="$assembly" -v t="$tracker_ir" -v r="$runtime_ir" -v s="$sink_ir" 'BEGIN {
    if (a !~ /^[0-9]+$/ || t !~ /^[0-9]+$/ || r !~ /^[0-9]+$/ || s !~ /^[0-9]+$/) { print "n/a"; exit }
    printf "%.1f ms", (a + t + r + s) * 1.2 / (0.5 * 1.2e9) * 1000 }')
  row "live loop per frame on a Cortex-A53 at 1.2 GHz, estimated (x86-64 count x 1.2 for AArch64, 0.5 instructions a cycle)" \
    "$a53" "< 33 ms"
fi
echo
echo "raw outputs: $out/"
