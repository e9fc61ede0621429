#!/usr/bin/env bash
# Configures and builds into build/ (sanitizers on: this is the configuration tests and CI use).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPUPPET_SANITIZE=ON "$@" >/dev/null
cmake --build build -j"$(nproc)"
