#!/usr/bin/env bash
# Prints the per-target table of docs/deploy.md, every figure measured now: the runtime's
# code size and static RAM, the workspace the sample model needs, and the exact
# instructions per frame on a one-second walking clip (30 frames):
#   - x86-64 host: valgrind's callgrind, collecting inside puppet_step only;
#   - Cortex-M4F and Cortex-M0 (the firmware under qemu-system-arm): QEMU's
#     one-instruction-per-block execution trace, counting the instructions from each entry
#     into puppet_step until control is back in its caller, clip_run (qemu-user's trace of
#     the Linux targets names no functions, so they are not counted).
# Needs scripts/cross.sh to have run (the cross builds and out/cross/lop.puppet).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --cross >/dev/null
model=$(realpath out/cross/lop.puppet)
[ -f "$model" ] || { echo "target-table: run scripts/cross.sh first" >&2; exit 1; }
work=out/cross/table
rm -rf "$work" && mkdir -p "$work"
build/bin/puppet-run frames out/cross/sample/performers/p4.rec "$work/walk.bin" --first 900 --count 30 >/dev/null
clip=$(realpath "$work/walk.bin")
frames=30

# Counts trace lines (one per instruction under -singlestep) inside puppet_step; reads
# QEMU's log from a FIFO so the gigabyte of trace never touches the disk.
count_trace() {  # count_trace QEMU-COMMAND...
  local fifo="$work/trace.fifo"
  rm -f "$fifo" && mkfifo "$fifo"
  awk '{s=$NF} s=="puppet_step" && !inside {inside=1} inside && s=="clip_run" {inside=0}
       inside {n++} END {print n+0}' "$fifo" >"$work/count" &
  local reader=$!
  "$@" -singlestep -d exec,nochain -D "$fifo" >/dev/null 2>&1 || true
  wait "$reader"
  rm -f "$fifo"
  cat "$work/count"
}

code_and_ram() {  # code_and_ram SIZE-TOOL LIBRARY -> "text data+bss"
  "$1" "$2" | awk 'NR > 1 {t += $1; r += $2 + $3} END {print t, r}'
}

workspace_of() {  # the "workspace N bytes" a clip run printed
  sed -n 's/.*workspace \([0-9]*\) bytes.*/\1/p' | head -n 1
}

printf '| target | runtime code (bytes) | runtime data + bss (bytes) | workspace, sample model (bytes) | instructions per frame | counted by |\n'
printf '|---|---|---|---|---|---|\n'

# Host.
read -r code ram < <(code_and_ram size build/lib/libpuppet_runtime.a)
ws=$(build/bin/puppet-clip-hash "$model" "$clip" | workspace_of)
valgrind --tool=callgrind --toggle-collect=puppet_step --callgrind-out-file="$work/callgrind.out" \
  build/bin/puppet-clip-hash "$model" "$clip" >/dev/null 2>&1
ir=$(callgrind_annotate "$work/callgrind.out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
printf '| x86-64 (host, gcc %s) | %s | %s | %s | %s | callgrind |\n' "$(gcc -dumpversion)" "$code" "$ram" "$ws" $((ir / frames))

for target in aarch64-linux-gnu arm-linux-gnueabihf; do
  dir=build-cross/$target
  read -r code ram < <(code_and_ram "$target-size" "$dir/lib/libpuppet_runtime.a")
  qemu=qemu-aarch64
  [ "$target" = arm-linux-gnueabihf ] && qemu=qemu-arm
  run=("$qemu" -L "/usr/$target")
  ws=$("${run[@]}" "$dir/bin/puppet-clip-hash" "$model" "$clip" | workspace_of)
  # qemu-user's trace names no functions, so there is no count inside puppet_step here.
  printf '| %s | %s | %s | %s | not counted | |\n' "$target" "$code" "$ram" "$ws"
done

for target in cortex-m4f cortex-m0; do
  # The firmware again, with the short clip in flash.
  dir=$work/$target
  cmake -S . -B "$dir" -DCMAKE_TOOLCHAIN_FILE="toolchains/$target.cmake" -DCMAKE_BUILD_TYPE=Release \
    -DPUPPET_FIRMWARE_MODEL="$model" -DPUPPET_FIRMWARE_CLIP="$clip" >/dev/null
  cmake --build "$dir" -j"$(nproc)" --target firmware >/dev/null
  read -r code ram < <(code_and_ram arm-none-eabi-size "$dir/lib/libpuppet_runtime.a")
  board=mps2-an386
  [ "$target" = cortex-m0 ] && board=mps2-an385
  run=(qemu-system-arm -M "$board" -nographic -monitor none -serial none
       -semihosting-config enable=on,target=native -kernel "$dir/bin/firmware.elf")
  ws=$("${run[@]}" 2>&1 | workspace_of)
  n=$(count_trace "${run[@]}")
  printf '| %s (firmware on %s) | %s | %s | %s | %s | qemu-system trace |\n' "$target" "$board" "$code" "$ram" "$ws" $((n / frames))
done
read -r fw_text fw_data fw_bss < <(arm-none-eabi-size "$work/cortex-m4f/bin/firmware.elf" | awk 'NR == 2 {print $1, $2, $3}')
printf '\nThe Cortex-M4F firmware with this clip: %s bytes of flash (code, model, clip), %s bytes of RAM (workspace array, pose, stack not counted).\n' \
  "$((fw_text + fw_data))" "$((fw_data + fw_bss))"
