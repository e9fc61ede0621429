#!/usr/bin/env bash
# Builds only the programs named (default: puppet-make-sample puppet-train puppet-run) into
# build-release/: Release (-O3), no sanitizers, no tests. The quick start and the tracker's
# script use it: the test command's build/ (scripts/build.sh: sanitizers, every test) is for
# proving, this one for running, and several times faster to build and to run.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(puppet-make-sample puppet-train puppet-run)
cmake -S . -B build-release -DCMAKE_BUILD_TYPE=Release -DPUPPET_SANITIZE=OFF \
  -DPUPPET_BUILD_TESTS=OFF >/dev/null
cmake --build build-release -j"$(nproc)" --target "${targets[@]}"
