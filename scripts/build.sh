#!/usr/bin/env bash
# Configures and builds rigd in build/ (RIG_WERROR on: warnings are errors, as in CI).
set -euo pipefail
cd "$(dirname "$0")/.."
"${BASH_SOURCE%/*}/deps.sh"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIG_WERROR=ON "$@" >/dev/null
cmake --build build -j "$(nproc)"
