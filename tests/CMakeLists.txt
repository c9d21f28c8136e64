find_package(GTest REQUIRED)
include(GoogleTest)

# rig_test(<name> <folder> DEPS ...) builds tests/<folder>/*.cpp into test_<name>, one ctest
# entry per TEST (gtest_discover_tests). Tests run from the source tree so that they can read
# config/ and tests/data/.
function(rig_test name folder)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}
                                                  ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${name} PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock
                                             rig_warnings)
  target_compile_definitions(test_${name} PRIVATE RIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  RIG_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(test_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

rig_test(config unit/config DEPS rig_config)
rig_test(scaling unit/scaling DEPS rig_scaling)
rig_test(reference unit/reference DEPS rig_reference)
rig_test(estimate unit/estimate DEPS rig_estimate)
rig_test(control unit/control DEPS rig_control)
rig_test(telemetry unit/telemetry DEPS rig_telemetry)
rig_test(safety unit/safety DEPS rig_safety)
rig_test(rt unit/rt DEPS rig::core)
if(RIG_HAL_SIM)
  rig_test(sim unit/sim DEPS rig::hal_sim rig::core)
  rig_test(integration integration DEPS rig_app rig::hal_sim rig::core)
endif()
if(RIG_HAL_DAQ)
  rig_test(daq unit/daq DEPS rig::hal_daq rig::core)
  if(RIG_HAL_COMEDI)
    rig_test(comedi unit/comedi DEPS rig::hal_comedi rig::hal_daq rig::core)
  endif()
  if(RIG_HAL_PCI1716)
    rig_test(pci1716 unit/pci1716 DEPS rig::hal_pci1716 rig::hal_daq rig::core)
  endif()
endif()
rig_test(canopen unit/canopen DEPS rig::hal_canopen rig::core)
if(RIG_HAL_SOCKETCAN)
  rig_test(socketcan unit/socketcan DEPS rig::hal_socketcan rig::hal_canopen rig::core)
endif()
if(RIG_HAL_COMPOSITE)
  rig_test(composite unit/composite DEPS rig_app rig::hal_composite rig::core)
endif()
# Tests against real kernel drivers in a qemu VM (tests/vm, label vm).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vm/CMakeLists.txt)
  add_subdirectory(vm)
endif()
# The installed tree and the .deb (tests/install, label install).
add_subdirectory(install)

# Every shipped rig configuration and scenario must validate (plant files under config/rigs are read
# through them).
if(TARGET rigd)
  file(GLOB shipped_configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/*.yaml
                                              ${PROJECT_SOURCE_DIR}/config/scenarios/*.yaml
                                              ${PROJECT_SOURCE_DIR}/config/hardware/*.yaml
                                              ${PROJECT_SOURCE_DIR}/tests/vm/*.yaml)
  add_test(NAME ShippedConfigs.AllValidate COMMAND rigd check-config ${shipped_configs})
endif()

# The fuzz harnesses replayed over their committed seeds and regressions, without libFuzzer. The
# fuzzing build itself (RIG_BUILD_FUZZERS, scripts/fuzz.sh) adds tests/fuzz from the top level.
if(NOT RIG_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
