#!/usr/bin/env bash
# README command 2: install dependencies, build (warnings as errors), check the format and every
# shipped YAML file (a ctest entry), and run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
scripts/format.sh --check
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
