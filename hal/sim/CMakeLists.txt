# The simulated rig: plant models, the signal chain down to converter counts, and the sim
# backend that implements rig::hal::Backend.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT sources)
  set(sources ${CMAKE_CURRENT_BINARY_DIR}/empty_sim.cpp)
  file(WRITE ${sources} "")
endif()
add_library(rig_hal_sim STATIC ${sources})
add_library(rig::hal_sim ALIAS rig_hal_sim)
target_include_directories(rig_hal_sim PUBLIC ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(rig_hal_sim PUBLIC rig::core rig::hal_canopen Eigen3::Eigen PRIVATE rig_warnings)

# rigd-sim-drive: the simulated CiA 402 drive as a separate process on a SocketCAN interface
# (the VM test's drive on vcan0); see hal/sim/tools/rigd_sim_drive.cpp.
add_executable(rigd-sim-drive ${CMAKE_CURRENT_SOURCE_DIR}/tools/rigd_sim_drive.cpp)
target_link_libraries(rigd-sim-drive PRIVATE rig::hal_sim rig::hal_socketcan rig_warnings)
install(TARGETS rigd-sim-drive RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
