# Guest side of vm.socketcan_drive: on a real vcan0, the simulated CiA 402 drive ($2, node 1) runs
# as its own process, candump records the bus, rigd ($1) runs tests/vm/socketcan_rig.yaml ($3) on
# the real clock, then check_can_trace.py ($4) judges the trace against rigd's records.
set -eu
rigd="$1" drive="$2" config="$3" checker="$4"
results="$RIGD_VM_RESULTS"
# The 1 kHz records go to the guest's tmpfs on /dev/shm (scripts/vm/init.sh): candump flushes every frame, and
# each write to the 9p results folder is an exit to qemu that stalls the vCPUs -- candump lost
# 14132 of 15296 frames that way. They are copied to the results folder after the run.
scratch=/dev/shm/socketcan_drive
mkdir -p "$scratch"
command -v python3 >/dev/null || { echo "SKIP: no python3 for $checker"; exit 77; }
command -v candump >/dev/null || { echo "SKIP: no candump (Debian package can-utils)"; exit 77; }
# iproute2's ip, not busybox's applet (tests/vm/README.md).
ip=""
for p in /usr/sbin/ip /sbin/ip; do
  if [ -x "$p" ]; then ip="$p" && break; fi
done
[ -n "$ip" ] || { echo "SKIP: no iproute2 ip"; exit 77; }

"$ip" link add dev vcan0 type vcan
"$ip" link set up vcan0

# Three processes share the guest's one vCPU: the drive (a separate node on a real bus, with its
# own processor on a rig) and candump, which only copies frames to a tmpfs, run above rigd's loop
# (SCHED_FIFO 80, loop.priority).
candump_pid="" drive_pid=""
stop_helpers() {
  # candump flushes its log when interrupted; the drive exits on SIGTERM.
  if [ -n "$drive_pid" ]; then kill -TERM "$drive_pid" 2>/dev/null || true; fi
  if [ -n "$candump_pid" ]; then kill -INT "$candump_pid" 2>/dev/null || true; fi
  if [ -n "$drive_pid" ]; then wait "$drive_pid" 2>/dev/null || true; fi
  if [ -n "$candump_pid" ]; then wait "$candump_pid" 2>/dev/null || true; fi
  drive_pid="" candump_pid=""
}
trap stop_helpers EXIT

# -d: candump reports frames its socket dropped (DROPCOUNT lines in the log); with the default
# 208 KiB buffer, below rigd's priority, it lost 11 frames to a catch-up burst on a loaded host.
chrt -f 85 candump -d -r 4194304 -L vcan0 >"$scratch/can.log" 2>"$results/candump.err" &
candump_pid=$!
# Under TCG a process wakes up to tens of ms late and SYNCs come in bursts: the drive's lost-SYNC
# limit is widened from a real drive's 3 periods to 200 (the test judges the mean cadence).
chrt -f 90 "$drive" --interface vcan0 --node 1 --sync-loss-periods 200 </dev/null >"$results/drive.log" 2>&1 &
drive_pid=$!
# The master resets the node and waits for its boot-up message: both must be listening first.
sleep 1
kill -0 "$drive_pid" 2>/dev/null || { cat "$results/drive.log"; echo "FAIL: the drive exited"; exit 1; }

out="$scratch/run"
rm -rf "$out"
rc=0
"$rigd" run --config "$config" --out "$out" </dev/null >"$results/rigd.log" 2>&1 || rc=$?
sleep 0.2
stop_helpers
cp -r "$scratch/can.log" "$scratch/run" "$results/" 2>/dev/null || true
tr '\r' '\n' <"$results/rigd.log" | grep -v '^  running ' || true
echo "--- candump"
grep DROPCOUNT "$scratch/can.log" | tail -n 1 || echo "no frames dropped by candump's socket"
cat "$results/candump.err"
echo "--- vcan0 and the CAN core's counters"
"$ip" -s link show vcan0 || true
cat /proc/net/can/stats 2>/dev/null || true
echo "--- drive log (tail)"
tail -n 20 "$results/drive.log" || true
# Before judging: a guest CPU that cannot carry the loop (a busy or nested host) is a skip.
python3 "$checker" --speed-gate "$out" || exit $?
[ "$rc" -eq 0 ] || { echo "FAIL: rigd run exited with status $rc"; exit 1; }
python3 "$checker" "$scratch/can.log" "$out"
