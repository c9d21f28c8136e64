# rig::core is the sum of the core modules, each its own static library so that a module's
# dependencies stay visible (controllers need only the vocabulary and Eigen, say).
#   rig_module(<name> [DEPS ...]) builds src/<name>/*.cpp into rig_<name>.
function(rig_module name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)  # a module still being written: keep the build configurable
    set(sources ${CMAKE_CURRENT_BINARY_DIR}/empty_${name}.cpp)
    file(WRITE ${sources} "")
  endif()
  add_library(rig_${name} STATIC ${sources})
  target_include_directories(rig_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include
                                         PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(rig_${name} PUBLIC ${ARG_DEPS} PRIVATE rig_warnings)
  set_target_properties(rig_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

rig_module(config DEPS yaml-cpp)
rig_module(scaling DEPS rig_config)
rig_module(reference DEPS rig_config)
rig_module(estimate DEPS rig_config)
rig_module(control DEPS rig_config rig_reference Eigen3::Eigen)
rig_module(telemetry DEPS rig_config Threads::Threads)
# The RT-heartbeat monitor pets the systemd watchdog through libsystemd (sd_notify).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
target_compile_definitions(rig_telemetry PRIVATE RIG_VERSION="${PROJECT_VERSION}")
# MAT files (telemetry.format: [csv, mat]) through libmatio when it is there (Debian
# libmatio-dev); without it the build works and `mat` is a configuration error.
option(RIG_MATIO "Write MAT files through libmatio when pkg-config finds it" ON)
if(RIG_MATIO)
  pkg_check_modules(MATIO IMPORTED_TARGET matio)
endif()
if(MATIO_FOUND)
  # PUBLIC: tests read the files back through matio's own API.
  target_link_libraries(rig_telemetry PUBLIC PkgConfig::MATIO)
  target_compile_definitions(rig_telemetry PUBLIC RIG_HAVE_MATIO=1)
  message(STATUS "MAT files: libmatio ${MATIO_VERSION}")
else()
  message(STATUS "MAT files: off (no libmatio; install libmatio-dev)")
endif()
rig_module(safety DEPS rig_config rig_telemetry Threads::Threads PkgConfig::SYSTEMD)
rig_module(rt DEPS rig_config rig_reference rig_estimate rig_control rig_telemetry rig_safety
           Threads::Threads)

add_library(rig_core INTERFACE)
target_link_libraries(rig_core INTERFACE rig_config rig_reference rig_estimate rig_control
                                         rig_telemetry rig_safety rig_rt rig_scaling)
add_library(rig::core ALIAS rig_core)
