#!/usr/bin/env bash
# Wake-up latency of rigd's loop on the real clock beside cyclictest (rt-tests), in the same
# session, at the same SCHED_FIFO priority and period, back to back (not concurrently: on a
# 2-core machine they would disturb each other). Needs root or CAP_SYS_NICE + CAP_IPC_LOCK.
#   tests/bench/latency_vs_cyclictest.sh [seconds] [priority]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-20}
prio=${2:-80}
loops=$((seconds * 1000))
rigd=build/src/app/rigd
out=$(mktemp -d)

# cyclictest: one thread, 1000 us interval, clock_nanosleep absolute (its default), mlockall,
# histogram in 1 us buckets up to 10 ms.
cyclictest -m -t1 -p "$prio" -i 1000 -l "$loops" -h 10000 -q >"$out/cyclictest.txt"
awk -v n="$loops" '
  /^[0-9]+/ { us = $1 + 0; c = $2 + 0; if (c > 0) { cum += c; if (!p50 && cum >= 0.50 * n) p50 = us;
              if (!p99 && cum >= 0.99 * n) p99 = us; if (!p999 && cum >= 0.999 * n) p999 = us } }
  /# Max Latencies/ { max = $4 }
  END { printf "cyclictest  p50 %6d us  p99 %6d us  p99.9 %6d us  max %6d us\n", p50, p99, p999, max }
' "$out/cyclictest.txt"

"$rigd" run --config config/sim.yaml --quiet --clock real --duration "$seconds" \
  --set loop.realtime=enforce --set loop.priority="$prio" --out "$out/rigd" >/dev/null
python3 - "$out/rigd/metrics.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
l, c = m["latency_us"], m["compute_us"]
print("rigd loop   p50 %6.0f us  p99 %6.0f us  p99.9 %6.0f us  max %6.0f us   (overruns %d, cycles %d)"
      % (l["p50"], l["p99"], l["p99_9"], l["max"], m["overruns"], m["cycles"]))
print("rigd compute p50 %5.1f us  p99 %6.1f us  p99.9 %6.1f us  max %6.1f us" % (c["p50"], c["p99"], c["p99_9"], c["max"]))
PY
rm -rf "$out"
