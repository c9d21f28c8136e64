# CPack: `cpack -G DEB` in a build directory makes rigd_<version>_<arch>.deb from the install
# rules. Configure with -DCMAKE_INSTALL_PREFIX=/usr for a package laid out as Debian's are (the
# unit, sysusers.d and udev files follow the prefix; /etc/rigd stays /etc/rigd). Its Depends are
# computed by dpkg-shlibdeps from the binaries (libyaml-cpp, libspdlog, libcomedi, libmatio,
# libsystemd, ...), so they are Debian's runtime packages of whatever this build linked.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rigd)
set(CPACK_PACKAGE_VENDOR rigd)
set(CPACK_PACKAGE_CONTACT "rigd maintainers <maintainers@rigd.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "hard-real-time controller daemon for electro-hydraulic test rigs")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "A SCHED_FIFO 1 kHz loop reads force, position and pressures through a HAL (comedi boards,\n\
 a PCI-1716 without a driver, CANopen CiA 402 drives over SocketCAN, a simulated plant),\n\
 runs the controller chosen in YAML and writes the valve or drive command behind watchdog\n\
 and limit interlocks. Runs as a systemd service driven by rigctl.")
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Debug info stays in the build tree: the package ships stripped binaries.
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-matplotlib, can-utils")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "linux-image-rt-amd64")
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})

# Maintainer scripts and the conffiles list (every file under /etc/rigd, so an edited rig file
# survives an upgrade).
set(rig_control ${CMAKE_CURRENT_BINARY_DIR}/debian)
file(GLOB_RECURSE rig_etc RELATIVE ${PROJECT_SOURCE_DIR}/config ${PROJECT_SOURCE_DIR}/config/*)
set(rig_conffiles "${CMAKE_INSTALL_FULL_SYSCONFDIR}/rigd/rigd.yaml\n")
foreach(f IN LISTS rig_etc)
  if(f MATCHES "\\.(yaml|csv|json)$")
    if(f MATCHES "^rigs/")
      string(APPEND rig_conffiles "${CMAKE_INSTALL_FULL_SYSCONFDIR}/rigd/${f}\n")
    endif()
    string(APPEND rig_conffiles "${CMAKE_INSTALL_FULL_SYSCONFDIR}/rigd/examples/${f}\n")
  endif()
endforeach()
file(WRITE ${rig_control}/conffiles "${rig_conffiles}")
foreach(script postinst prerm postrm)
  configure_file(${PROJECT_SOURCE_DIR}/systemd/debian/${script} ${rig_control}/${script} COPYONLY)
endforeach()
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${rig_control}/conffiles ${rig_control}/postinst ${rig_control}/prerm ${rig_control}/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
include(CPack)
