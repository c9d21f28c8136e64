# Guest side of vm.rigd_hwcheck: `rigd hwcheck` ($1) on tests/vm/comedi_rig.yaml ($2) against
# comedi_test, whose synchronous AI read of channel n returns the counts last written to AO
# channel n (tests/vm/README.md): the board listing, every configured channel, and the AO 3 ->
# AI 3 loopback, which must then show a gain error and offset within one LSB; then
# `rigd safe-outputs` must put the valve's AO 0 back to its null (read back through AI 0).
set -eu
rigd="$1" config="$2"
log="$RIGD_VM_RESULTS/hwcheck.log"
rc=0
"$rigd" hwcheck --config "$config" --loopback board:3=board:3 --tolerance-mV 1 >"$log" 2>&1 || rc=$?
cat "$log"
[ "$rc" -eq 0 ] || { echo "FAIL: rigd hwcheck exited with status $rc"; exit 1; }
for expected in "driver comedi_test" "subdevice 0: analog input, 8 channels, maxdata 65535" \
                "ch0.force" "ch0.valve" "loopback PASS"; do
  grep -q "$expected" "$log" || { echo "FAIL: hwcheck output lacks '$expected'"; exit 1; }
done
# The fitted gain error must be within 0.01 % and the offset within one LSB (0.305 mV).
awk '/gain error/ { g = $3; o = $6; gsub("[+%]", "", g); gsub("[+]", "", o);
       if (g < 0) g = -g; if (o < 0) o = -o;
       if (g > 0.01 || o > 0.31) { print "FAIL: gain error " g " %, offset " o " mV"; exit 1 }
       found = 1 }
     END { if (!found) { print "FAIL: no gain error line"; exit 1 } }' "$log"

# Leave the valve's D/A off null, then the stop hook must bring it back.
"$rigd" hwcheck --config "$config" --loopback board:0=board:0 --points 2 >/dev/null 2>&1 || true
"$rigd" safe-outputs --config "$config" || { echo "FAIL: safe-outputs"; exit 1; }
"$rigd" hwcheck --config "$config" >"$log.after" 2>&1
grep "ch0.force" "$log.after"
# The loop's force input (AI 0) reads AO 0 back: 0 V = the valve null.
grep "ch0.force" "$log.after" | grep -Eq 'counts +3276[78] ' ||
  { echo "FAIL: AO 0 not at null after safe-outputs"; exit 1; }
echo "PASS: hwcheck listing, loopback within one LSB, safe-outputs nulls the valve"
