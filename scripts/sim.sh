#!/usr/bin/env bash
# README command 1: install dependencies, build, and run rigd's main job on the simulated rig:
# a 3000 N, 1 Hz sine force test on the rig of paper 000, 10 s of virtual time.
# Extra arguments go to `rigd run` (e.g. --duration 2 --set channels.0.controller.kp=0.001).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
exec build/src/app/rigd run --config config/sim.yaml "$@"
