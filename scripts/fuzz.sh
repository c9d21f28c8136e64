#!/usr/bin/env bash
# Fuzzes the YAML loaders (issue 5) with libFuzzer for SECONDS per harness (default 60): builds
# tests/fuzz with clang, ASan and UBSan in build-fuzz/ (RIG_FUZZ_BUILD_DIR to change), replays the
# committed seeds and regressions, then fuzzes each harness from the shipped configs and the seeds.
# Fails on any crash, contract violation, sanitizer report, timeout (-timeout) or leak, and names
# the input that did it. Installs nothing: scripts/deps.sh brings clang and libFuzzer.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
budget="${1:-60}"
build="${RIG_FUZZ_BUILD_DIR:-build-fuzz}"
targets=(rig_config scenario)

if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz.sh: clang++ not found (run scripts/deps.sh)" >&2
  exit 1
fi
# Warnings are reported, not errors, here: the gcc build (scripts/build.sh) is the -Werror gate.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DRIG_BUILD_FUZZERS=ON -DRIG_BUILD_TESTS=OFF -DRIG_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}"

bin="$(cd "$build" && pwd)/tests/fuzz"

# Scratch space, fresh each run except the corpora (inputs found by earlier runs are kept).
work="$(cd "$build" && pwd)/fuzz-run"
rm -rf "$work/seeds" "$work/artifacts" "$work/tmp"
mkdir -p "$work/seeds" "$work/artifacts" "$work/tmp"
export TMPDIR="$work/tmp"  # the scenario harness's private copy of config/

# Seeds: every shipped YAML (flattened, the folder kept in the name) and the hand-written ones.
for f in config/*.yaml config/*/*.yaml tests/fuzz/seeds/*.yaml; do
  cp "$f" "$work/seeds/$(echo "$f" | tr / _)"
done

# Dictionary: YAML syntax, plus rigd's vocabulary taken from the code and the shipped configs so
# that it follows new keys: identifier-like string literals (keys, choice values, type names),
# the keys of the shipped files and the include paths they name.
dict="$work/yaml.dict"
{
  cat tests/fuzz/yaml.dict
  {
    grep -rhoE '"[a-z][A-Za-z0-9_]{1,39}"' src hal --include='*.cpp' --include='*.hpp' |
      tr -d '"'
    grep -rhoE '^[ -]*[a-z][A-Za-z0-9_]*:' config | sed -E 's/^[ -]*//; s/:$//'
    grep -rhoE '\b(rigs|[.][.])/[A-Za-z0-9_./-]+[.]yaml' config
  } | sort -u | sed -E 's/.*/"&"/'
} >"$dict"

# The committed seeds and regressions must pass before any fuzzing (known findings excepted,
# tests/fuzz/known_findings.txt).
replay=(tests/fuzz/seeds/*.yaml)
shopt -s nullglob
replay+=(tests/fuzz/regressions/*.yaml)
shopt -u nullglob
for t in "${targets[@]}"; do
  if ! "$bin/fuzz_$t" -runs=1 -artifact_prefix="$work/artifacts/replay-$t-" "${replay[@]}" \
    >"$work/replay_$t.log" 2>&1; then
    tail -n 60 "$work/replay_$t.log" >&2
    echo "fuzz.sh: fuzz_$t fails on a committed input: $(grep -a '^Running: ' \
      "$work/replay_$t.log" | tail -n 1 | cut -d' ' -f2)" >&2
    exit 1
  fi
done

# fuzz_one TARGET: fuzzes one harness for $budget s; fails when it found anything.
fuzz_one() {
  local t=$1 log="$work/$1/fuzz-0.log" found=0
  mkdir -p "$work/corpus/$t" "$work/$t"
  rm -f "$log"
  echo "fuzz.sh: fuzz_$t for ${budget} s" >&2
  # -jobs=1: the fuzzing runs in a child (log in its folder), the parent reports its outcome.
  # The outer timeout is a backstop for a hang that -timeout cannot see (stdin is /dev/null).
  (cd "$work/$t" && timeout -k 10 $((budget + 300)) "$bin/fuzz_$t" -jobs=1 \
    -max_total_time="$budget" -timeout=10 -rss_limit_mb=2048 -dict="$dict" \
    -artifact_prefix="$work/artifacts/$t-" -print_final_stats=1 \
    "$work/corpus/$t" "$work/seeds" </dev/null >/dev/null 2>&1) || found=1
  grep -aE '^#[0-9]+\s+(INITED|DONE)|^stat::(number_of_executed_units|average_exec_per_sec)' \
    "$log" >&2 || true
  for a in "$work/artifacts/$t-"*; do
    [ -e "$a" ] || continue
    grep -aE 'ERROR|violated|runtime error|terminate|SUMMARY' "$log" | head -n 5 >&2 || true
    echo "fuzz.sh: fuzz_$t failed on $a (reproduce: $bin/fuzz_$t $a)" >&2
    return 1
  done
  if [ $found -ne 0 ]; then
    tail -n 40 "$log" >&2
    echo "fuzz.sh: fuzz_$t stopped without an artifact (see $log)" >&2
    return 1
  fi
}

failed=0
for t in "${targets[@]}"; do
  fuzz_one "$t" || failed=$((failed + 1))
done
# The closing line CI reads: one entry per harness.
echo "fuzz: $((${#targets[@]} - failed)) passed, $failed failed"
[ $failed -eq 0 ]
