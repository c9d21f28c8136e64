# Guest side of vm.comedi_test_smoke (runs under scripts/vm/run.sh): comedi_test has configured
# itself on /dev/comedi4, comedilib's own tool describes it, and comedi_probe ($1) finds the
# AI/AO loopback and batching the other VM tests rely on.
set -eu
probe="$1"
test -c /dev/comedi4 || { echo "FAIL: /dev/comedi4 missing: comedi_test did not configure itself"; exit 1; }
grep -q comedi_test /proc/comedi || { echo "FAIL: /proc/comedi does not list comedi_test"; cat /proc/comedi; exit 1; }
comedi_board_info /dev/comedi4
"$probe" /dev/comedi4
