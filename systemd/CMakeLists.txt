# The service's files (systemd/README.md): the unit, with the installed paths filled in, its user
# and groups (sysusers.d), the comedi devices' group (udev) and the PCI-1716 drop-in example.
set(RIG_SYSTEMD_UNIT_DIR "lib/systemd/system" CACHE STRING
    "Where the unit goes, relative to CMAKE_INSTALL_PREFIX")

set(RIGD_BINDIR ${CMAKE_INSTALL_FULL_BINDIR})
set(RIGD_CONFDIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/rigd)
set(RIGD_DOCDIR ${CMAKE_INSTALL_FULL_DOCDIR})
configure_file(rigd.service.in ${CMAKE_CURRENT_BINARY_DIR}/rigd.service @ONLY)

install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rigd.service DESTINATION ${RIG_SYSTEMD_UNIT_DIR})
install(FILES rigd.sysusers DESTINATION lib/sysusers.d RENAME rigd.conf)
install(FILES 60-rigd.rules DESTINATION lib/udev/rules.d)
install(FILES pci1716-sysfs.conf README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/systemd)
