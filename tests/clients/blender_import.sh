#!/usr/bin/env bash
# The sample's motion, as puppet-run wrote it (p4.glb, p4.bvh in the sample pipeline's
# folder), imported by Blender in background mode (tests/clients/blender_check.py) and checked
# against the CSV of the same run, made here: bones, frames, and the world position of an ear
# tip, the other ear, a paw, the tail's tip and the root at five frames.
#   blender_import.sh BIN_DIR SAMPLE_RUN_DIR WORK_DIR
# Exit 77 (ctest: skipped) when Blender is not installed.
set -euo pipefail
bin=$1 run=$2 work=$3
tolerance_mm=0.01
if ! command -v blender >/dev/null 2>&1; then
  echo "skipped: Blender is not installed (Debian blender; scripts/setup.sh --clients)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
"$bin/puppet-run" "$run/lop.puppet" "$run/sample/performers/p4.rec" --out "$work/p4.csv" >/dev/null
# No user preferences, no add-ons but the bundled importers, no audio device. Blender's own
# chatter goes to a log; its verdict is its exit status, and the script's lines are shown.
status=0
HOME=$work blender -b --factory-startup -noaudio --python-exit-code 1 \
  --python "$(dirname "$0")/blender_check.py" -- \
  "$run/p4.glb" "$run/p4.bvh" "$work/p4.csv" "$tolerance_mm" \
  EarTip.L Ear3.R FrontPaw.L Tail3 Hips >"$work/blender.log" 2>&1 || status=$?
grep -E '^(ok|FAIL|     |blender_check|Error|Traceback|  File)' "$work/blender.log" || true
if ! grep -q '^blender_check: 0 checks failed' "$work/blender.log"; then
  echo "blender_import: the check did not finish clean (exit $status); $work/blender.log has all"
  [ "$status" -ne 0 ] || status=1
fi
exit "$status"
