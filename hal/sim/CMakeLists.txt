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
