# User models in the `hunting` tool (--system PATH.so[:ARGS]): the plugins
# examples/plugins/lorenz.c and bogie.c are built against the INSTALLED
# library (the consumer_install fixture's prefix); `hunting hopf --system`
# must find the closed-form Lorenz Hopf point r = 470/19, and the bogie's
# Hopf speeds with a = 0 those of the built-in wheelset
# (tests/cli/plugin_check.py).
if(NOT TARGET hunting_cli OR NOT HUNTING_CONSUMER_PREFIX)
  return()
endif()
get_target_property(_plugin_lib_type hunting TYPE)
find_program(HUNTING_PYTHON3 NAMES python3)
if(_plugin_lib_type STREQUAL "SHARED_LIBRARY" AND HUNTING_PYTHON3)
  add_test(NAME cli_plugin_lorenz
    COMMAND ${HUNTING_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/plugin_check.py
            ${CMAKE_C_COMPILER} ${HUNTING_CONSUMER_PREFIX} ${CMAKE_INSTALL_LIBDIR}
            ${PROJECT_SOURCE_DIR}/examples/plugins $<TARGET_FILE:hunting_cli>
            ${CMAKE_CURRENT_BINARY_DIR}/plugin)
  set_tests_properties(cli_plugin_lorenz PROPERTIES
    FIXTURES_REQUIRED hunting_installed LABELS "cli;consumer" TIMEOUT 60)
endif()
unset(_plugin_lib_type)
