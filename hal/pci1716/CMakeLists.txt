# Advantech PCI-1716 device driver for hal/daq, without a kernel driver: the card's I/O BAR
# through sysfs (or ioperm), programmed register by register.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT sources)
  set(sources ${CMAKE_CURRENT_BINARY_DIR}/empty_pci1716.cpp)
  file(WRITE ${sources} "")
endif()
add_library(rig_hal_pci1716 STATIC ${sources})
add_library(rig::hal_pci1716 ALIAS rig_hal_pci1716)
target_include_directories(rig_hal_pci1716 PUBLIC ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(rig_hal_pci1716 PUBLIC rig::core rig::hal_daq PRIVATE rig_warnings)
