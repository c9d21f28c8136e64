# CANopen (CiA 301) and CiA 402 protocol code shared by the master (hal/socketcan) and the
# simulated drive (hal/sim): frames, the transport seam, SDO/NMT/PDO/EMCY/heartbeat codecs.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT sources)
  set(sources ${CMAKE_CURRENT_BINARY_DIR}/empty_canopen.cpp)
  file(WRITE ${sources} "")
endif()
add_library(rig_hal_canopen STATIC ${sources})
add_library(rig::hal_canopen ALIAS rig_hal_canopen)
target_include_directories(rig_hal_canopen PUBLIC ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(rig_hal_canopen PUBLIC rig::core PRIVATE rig_warnings)
