#!/usr/bin/env bash
# README command 2: set up, build and run every test (with the real clients: setup.sh --clients).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --clients  # the real clients (Blender, oscdump, the glTF validator) the tests check with
scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)"
