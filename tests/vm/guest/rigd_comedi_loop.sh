# Guest side of vm.rigd_comedi_loop: rigd ($1) runs tests/vm/comedi_rig.yaml ($2) on the real
# clock against comedi_test, then check_comedi_loop.py ($3) judges its records.
set -eu
rigd="$1" config="$2" checker="$3"
command -v python3 >/dev/null || { echo "SKIP: no python3 for $checker"; exit 77; }
out="$RIGD_VM_RESULTS/run"
rm -rf "$out"
rc=0
"$rigd" run --config "$config" --out "$out" </dev/null >"$RIGD_VM_RESULTS/rigd.log" 2>&1 || rc=$?
tr '\r' '\n' <"$RIGD_VM_RESULTS/rigd.log" | grep -v '^  running ' || true
[ "$rc" -eq 0 ] || { echo "FAIL: rigd run exited with status $rc"; exit 1; }
python3 "$checker" "$out"
