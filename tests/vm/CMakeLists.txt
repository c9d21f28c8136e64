# Tests against the real comedi (and, for issue 7, vcan) kernel drivers: each ctest entry boots
# Debian's kernel under qemu (scripts/vm/run.sh) and runs a guest script chrooted into the host's
# read-only /. They skip (77) with the reason where qemu, busybox-static or the kernel package
# cannot be had. tests/vm/README.md describes the harness and what comedi_test does.
set(RIG_VM_RUN ${PROJECT_SOURCE_DIR}/scripts/vm/run.sh)
set(RIG_VM_GUEST_TIMEOUT_S 240)

# rig_vm_test(<name> <guest script> [ARGS ...]) adds ctest entry vm.<name>; its console log and
# files land in <build>/tests/vm/results/<name>.
function(rig_vm_test name guest)
  cmake_parse_arguments(ARG "" "" "ARGS" ${ARGN})
  add_test(NAME vm.${name}
           COMMAND ${RIG_VM_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/guest/${guest}
                   ${CMAKE_CURRENT_BINARY_DIR}/results/${name} ${RIG_VM_GUEST_TIMEOUT_S} ${ARG_ARGS}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(vm.${name} PROPERTIES LABELS vm SKIP_RETURN_CODE 77 TIMEOUT 300)
endfunction()

# rigd's socketcan backend against the simulated CiA 402 drive (hal/sim/tools) as a separate
# process on a real vcan0, the bus recorded by candump and judged by check_can_trace.py. Before the
# comedilib check below: it needs no comedi.
if(TARGET rigd AND TARGET rigd-sim-drive)
  rig_vm_test(socketcan_drive socketcan_drive.sh
              ARGS $<TARGET_FILE:rigd> $<TARGET_FILE:rigd-sim-drive>
                   ${CMAKE_CURRENT_SOURCE_DIR}/socketcan_rig.yaml
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_can_trace.py)
  # Judged on its average SYNC rate against the wall clock, like vm.rigd_comedi_loop: alone on
  # the host.
  set_tests_properties(vm.socketcan_drive PROPERTIES RUN_SERIAL TRUE)
endif()

find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(RIG_VM_COMEDILIB IMPORTED_TARGET comedilib)
endif()
if(NOT RIG_VM_COMEDILIB_FOUND)
  message(STATUS "tests/vm: comedilib not found (libcomedi-dev); no comedi VM tests")
  return()
endif()

add_executable(comedi_probe comedi_probe.cpp)
target_link_libraries(comedi_probe PRIVATE PkgConfig::RIG_VM_COMEDILIB rig_warnings)
rig_vm_test(comedi_test_smoke comedi_smoke.sh ARGS $<TARGET_FILE:comedi_probe>)

# ComediDevice against comedi_test (hal/comedi). The binary runs in the guest; on the host it
# skips every test.
if(TARGET rig::hal_comedi AND EXISTS ${PROJECT_SOURCE_DIR}/hal/comedi/comedi_device.hpp)
  find_package(GTest REQUIRED)
  add_executable(test_comedi_vm comedi_device_vm_test.cpp)
  target_link_libraries(test_comedi_vm PRIVATE rig::hal_comedi GTest::gtest_main rig_warnings)
  rig_vm_test(comedi_backend comedi_backend.sh ARGS $<TARGET_FILE:test_comedi_vm>)
endif()

# rigd's real-clock loop on the daq backend against comedi_test (tests/vm/comedi_rig.yaml), judged
# by check_comedi_loop.py in the guest.
if(TARGET rigd AND TARGET test_comedi_vm)
  rig_vm_test(rigd_comedi_loop rigd_comedi_loop.sh
              ARGS $<TARGET_FILE:rigd> ${CMAKE_CURRENT_SOURCE_DIR}/comedi_rig.yaml
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_comedi_loop.py)
  # Its 1 kHz average is judged against the wall clock: a host CPU shared with other tests would
  # starve the emulated one.
  set_tests_properties(vm.rigd_comedi_loop PROPERTIES RUN_SERIAL TRUE)
  # Commissioning on comedi_test: hwcheck's listing and AO -> AI loopback, safe-outputs.
  rig_vm_test(rigd_hwcheck rigd_hwcheck.sh ARGS $<TARGET_FILE:rigd>
                                                ${CMAKE_CURRENT_SOURCE_DIR}/comedi_rig.yaml)
endif()
