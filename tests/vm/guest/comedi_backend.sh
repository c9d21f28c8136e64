# Guest side of vm.comedi_backend: the ComediDevice tests ($1, test_comedi_vm) against comedi_test
# on /dev/comedi4; the gtest report lands in the results folder.
set -eu
"$1" --gtest_color=no --gtest_output=xml:"$RIGD_VM_RESULTS/comedi_backend.xml"
