# The installed tree and the .deb (tests/install/*.sh), run against this build directory.
add_test(NAME install.tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${PROJECT_BINARY_DIR})
add_test(NAME install.deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install.tree install.deb PROPERTIES LABELS install SKIP_RETURN_CODE 77)
