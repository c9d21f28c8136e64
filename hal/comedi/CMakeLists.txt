# comedilib device driver for hal/daq: any comedi board (PCI-1723, comedi_test, ...).
find_package(PkgConfig REQUIRED)
pkg_check_modules(COMEDILIB REQUIRED IMPORTED_TARGET comedilib)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT sources)
  set(sources ${CMAKE_CURRENT_BINARY_DIR}/empty_comedi.cpp)
  file(WRITE ${sources} "")
endif()
add_library(rig_hal_comedi STATIC ${sources})
add_library(rig::hal_comedi ALIAS rig_hal_comedi)
target_include_directories(rig_hal_comedi PUBLIC ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(rig_hal_comedi PUBLIC rig::core rig::hal_daq PkgConfig::COMEDILIB
                      PRIVATE rig_warnings)
