# The data-acquisition backend: rig channels and station roles mapped onto the channels of
# comedi-style devices (include/rig/hal/daq.hpp), with engineering scaling and safe outputs.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT sources)
  set(sources ${CMAKE_CURRENT_BINARY_DIR}/empty_daq.cpp)
  file(WRITE ${sources} "")
endif()
add_library(rig_hal_daq STATIC ${sources})
add_library(rig::hal_daq ALIAS rig_hal_daq)
target_include_directories(rig_hal_daq PUBLIC ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(rig_hal_daq PUBLIC rig::core PRIVATE rig_warnings)
