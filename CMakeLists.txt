cmake_minimum_required(VERSION 3.25)
project(rigd VERSION 0.1.0 LANGUAGES CXX)

option(RIG_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(RIG_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RIG_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RIG_HAL_SIM "Build the simulated-rig backend (hal/sim)" ON)
option(RIG_HAL_DAQ "Build the data-acquisition backend (hal/daq) and its device drivers" ON)
option(RIG_HAL_COMEDI "Build the comedilib device driver (hal/comedi; needs libcomedi-dev)" ON)
option(RIG_HAL_PCI1716 "Build the PCI-1716 register-level device driver (hal/pci1716)" ON)
option(RIG_HAL_SOCKETCAN "Build the CANopen CiA 402 master over SocketCAN (hal/socketcan)" ON)
option(RIG_HAL_COMPOSITE "Build the backend of several backends in one rig (hal/composite)" ON)
option(RIG_BUILD_FUZZERS "Build the libFuzzer harnesses (clang; ASan and UBSan everywhere)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)

# Warnings travel through an INTERFACE target so every rigd target gets the same set.
add_library(rig_warnings INTERFACE)
target_compile_options(rig_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                              -Wno-sign-conversion)
if(RIG_WERROR)
  target_compile_options(rig_warnings INTERFACE -Werror)
endif()

# The fuzz configuration (scripts/fuzz.sh): every rigd library is instrumented for libFuzzer's
# coverage and checked by ASan and UBSan; only the harnesses in tests/fuzz link libFuzzer's main.
if(RIG_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RIG_BUILD_FUZZERS needs clang: configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
# CANopen protocol code: the master (hal/socketcan) and the simulated drive (hal/sim) share it.
add_subdirectory(hal/canopen)
if(RIG_HAL_SOCKETCAN)
  add_subdirectory(hal/socketcan)
endif()
if(RIG_HAL_SIM)
  add_subdirectory(hal/sim)
endif()
if(RIG_HAL_DAQ)
  add_subdirectory(hal/daq)
  if(RIG_HAL_COMEDI)
    add_subdirectory(hal/comedi)
  endif()
  if(RIG_HAL_PCI1716)
    add_subdirectory(hal/pci1716)
  endif()
endif()
if(RIG_HAL_COMPOSITE)
  add_subdirectory(hal/composite)
endif()
add_subdirectory(src/app)

if(RIG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# rigd-schema and its CI checks (after enable_testing, so that its tests register).
add_subdirectory(tools)
if(RIG_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
if(RIG_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# /etc/rigd (GNUInstallDirs' FULL_SYSCONFDIR: /etc for the /usr prefix): the service's rig file
# with the plant files it names, and every shipped configuration as an example.
set(RIG_CONFDIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/rigd)
install(FILES config/rigd.yaml DESTINATION ${RIG_CONFDIR})
install(DIRECTORY config/rigs DESTINATION ${RIG_CONFDIR})
install(DIRECTORY config/ DESTINATION ${RIG_CONFDIR}/examples
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.csv" PATTERN "*.json")
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
add_subdirectory(systemd)
include(cmake/packaging.cmake)
