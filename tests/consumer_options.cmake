# consumer_options: a program using the options pattern and a progress
# callback that cancels (tests/consumer/options.c), built against the
# INSTALLED library of consumer_install (tests/consumer.cmake) with
# pkg-config and run.  Shared-library builds only.
if(NOT HUNTING_CONSUMER_PREFIX OR NOT TARGET hunting)
  return()
endif()
get_target_property(_hunting_type hunting TYPE)
if(_hunting_type STREQUAL "SHARED_LIBRARY" AND PKG_CONFIG_EXECUTABLE)
  if(HUNTING_SANITIZE)
    set(_hunting_flags "-fsanitize=address,undefined")
  else()
    set(_hunting_flags "")
  endif()
  add_test(NAME consumer_options
    COMMAND ${CMAKE_COMMAND} "-DPREFIX=${HUNTING_CONSUMER_PREFIX}"
            "-DPCDIR=${HUNTING_INSTALL_PKGCONFIGDIR}" "-DLIBDIR=${CMAKE_INSTALL_LIBDIR}"
            "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
            "-DWORK_DIR=${HUNTING_CONSUMER_WORK}/options"
            "-DC_COMPILER=${CMAKE_C_COMPILER}" "-DPKG_CONFIG=${PKG_CONFIG_EXECUTABLE}"
            "-DEXTRA_FLAGS=${_hunting_flags}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/options.cmake)
  set_tests_properties(consumer_options PROPERTIES
    FIXTURES_REQUIRED hunting_installed
    LABELS "packaging;consumer"
    TIMEOUT 120)
  unset(_hunting_flags)
endif()
unset(_hunting_type)
