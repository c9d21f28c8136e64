#!/usr/bin/env bash
# README command 2: install dependencies, build (warnings as errors), check the format and every
# shipped YAML file (a ctest entry), run the whole test suite with ctest (2000 seeded randomised
# fault runs unless RIG_RANDOM_FAULT_RUNS says otherwise), then fuzz the YAML
# loaders for a bounded time (RIG_FUZZ_SECONDS per harness, default 60).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
scripts/format.sh --check
# The seeded randomised fault runs (tests/integration/randomised_faults_test.cpp): thousands here.
export RIG_RANDOM_FAULT_RUNS="${RIG_RANDOM_FAULT_RUNS:-2000}"
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
# The VM tests (label vm) skip only where qemu or the kernel package cannot be had: say why.
grep -h "^SKIP: " build/Testing/Temporary/LastTest.log 2>/dev/null | sort -u | sed 's/^/test.sh: /' || true
scripts/fuzz.sh "${RIG_FUZZ_SECONDS:-60}"
