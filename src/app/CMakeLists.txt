# rig_app: the command-line front end as a library (so integration tests and benchmarks drive
# the same code as the binary); rigd: main() only.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER app_sources EXCLUDE REGEX ".*/rigd_main\\.cpp$")
if(NOT app_sources)
  set(app_sources ${CMAKE_CURRENT_BINARY_DIR}/empty_app.cpp)
  file(WRITE ${app_sources} "")
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/embed_config.cmake)
add_library(rig_app STATIC ${app_sources} ${rig_embedded_out})
target_include_directories(rig_app PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(rig_app PUBLIC rig::core spdlog::spdlog PRIVATE rig_warnings)
target_compile_definitions(
  rig_app PRIVATE RIG_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_compare.py"
                  RIG_INSTALLED_PLOT_SCRIPT="${CMAKE_INSTALL_FULL_DATADIR}/rigd/plot_compare.py")
install(PROGRAMS plot_compare.py DESTINATION ${CMAKE_INSTALL_DATADIR}/rigd)
if(RIG_HAL_SIM)
  target_link_libraries(rig_app PUBLIC rig::hal_sim)
  target_compile_definitions(rig_app PUBLIC RIG_HAVE_HAL_SIM=1)
endif()
if(TARGET rig_hal_daq)
  target_link_libraries(rig_app PUBLIC rig::hal_daq)
  target_compile_definitions(rig_app PUBLIC RIG_HAVE_HAL_DAQ=1)
endif()
if(TARGET rig_hal_comedi)
  target_link_libraries(rig_app PUBLIC rig::hal_comedi)
  target_compile_definitions(rig_app PUBLIC RIG_HAVE_HAL_COMEDI=1)
endif()
if(TARGET rig_hal_socketcan)
  target_link_libraries(rig_app PUBLIC rig::hal_socketcan)
  target_compile_definitions(rig_app PUBLIC RIG_HAVE_HAL_SOCKETCAN=1)
endif()
if(TARGET rig_hal_pci1716)
  target_link_libraries(rig_app PUBLIC rig::hal_pci1716)
  target_compile_definitions(rig_app PUBLIC RIG_HAVE_HAL_PCI1716=1)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rigd_main.cpp)
  add_executable(rigd rigd_main.cpp)
  target_link_libraries(rigd PRIVATE rig_app rig_warnings)
  install(TARGETS rigd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# rigctl: the operator's CLI over rigd serve's control socket. It needs only JSON out (the
# telemetry module's emitter) and in (yaml-cpp), not the rig.
add_executable(rigctl ${PROJECT_SOURCE_DIR}/src/rigctl/main.cpp
                      ${PROJECT_SOURCE_DIR}/src/rigctl/rigctl.cpp
                      ${PROJECT_SOURCE_DIR}/src/rigctl/connection.cpp)
target_include_directories(rigctl PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rigctl PRIVATE rig_telemetry yaml-cpp rig_warnings)
install(TARGETS rigctl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
