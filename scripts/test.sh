#!/usr/bin/env bash
# README command 2: install dependencies, build (warnings as errors), check the format and every
# shipped YAML file (a ctest entry), run the whole test suite with ctest, then fuzz the YAML
# loaders for a bounded time (RIG_FUZZ_SECONDS per harness, default 60).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
scripts/format.sh --check
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
scripts/fuzz.sh "${RIG_FUZZ_SECONDS:-60}"
