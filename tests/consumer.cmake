# Consumer tests: install the just-built tree into a prefix under the build
# directory, then build tiny C and C++ programs (tests/consumer/) against the
# INSTALLED library three ways and run them:
#   consumer_pkgconfig_cc     cc/c++ $(pkg-config --cflags --libs hunting)
#   consumer_pkgconfig_cmake  a CMake project with pkg_check_modules(IMPORTED_TARGET)
#   consumer_config_cmake     a CMake project with find_package(hunting CONFIG REQUIRED)
#                             (+ a probe of the SameMajorVersion rules)
# Each program checks hunting_version() against HUNTING_VERSION_STRING, calls
# hunting_strerror and reads the vehicle mass (1780); the driver checks the
# output, the exit status, and (with ldd) that the installed library was loaded.
# consumer_install is the FIXTURES_SETUP step the other three require.

if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}"
   OR IS_ABSOLUTE "${CMAKE_INSTALL_BINDIR}" OR IS_ABSOLUTE "${HUNTING_INSTALL_PKGCONFIGDIR}"
   OR IS_ABSOLUTE "${HUNTING_INSTALL_CMAKEDIR}" OR CMAKE_CROSSCOMPILING)
  message(STATUS "consumer tests: skipped (absolute install dirs or cross-compiling)")
  return()
endif()

set(HUNTING_CONSUMER_PREFIX "${CMAKE_CURRENT_BINARY_DIR}/consumer/prefix")
set(HUNTING_CONSUMER_WORK "${CMAKE_CURRENT_BINARY_DIR}/consumer")
find_program(HUNTING_LDD ldd)
mark_as_advanced(HUNTING_LDD)
if(TARGET hunting_cli)
  set(_hunting_have_cli 1)
else()
  set(_hunting_have_cli 0)
endif()
# A sanitized libhunting.so needs sanitized programs around it.
if(HUNTING_SANITIZE)
  set(_hunting_consumer_flags "-fsanitize=address,undefined")
else()
  set(_hunting_consumer_flags "")
endif()

set(_hunting_consumer_args
  "-DPREFIX=${HUNTING_CONSUMER_PREFIX}"
  "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
  "-DEXPECT_VERSION=${PROJECT_VERSION}"
  "-DLIBDIR=${CMAKE_INSTALL_LIBDIR}"
  "-DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}"
  "-DBINDIR=${CMAKE_INSTALL_BINDIR}"
  "-DPCDIR=${HUNTING_INSTALL_PKGCONFIGDIR}"
  "-DCMAKEPKGDIR=${HUNTING_INSTALL_CMAKEDIR}"
  "-DC_COMPILER=${CMAKE_C_COMPILER}"
  "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DPKG_CONFIG=${PKG_CONFIG_EXECUTABLE}"
  "-DGENERATOR=${CMAKE_GENERATOR}"
  "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
  "-DEXTRA_FLAGS=${_hunting_consumer_flags}"
  "-DLDD=${HUNTING_LDD}")
set(_hunting_consumer_script "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake")

add_test(NAME consumer_install
  COMMAND ${CMAKE_COMMAND} ${_hunting_consumer_args} -DMODE=install
          "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DCONFIG=$<CONFIG>"
          "-DHAVE_CLI=${_hunting_have_cli}" -P ${_hunting_consumer_script})
set_tests_properties(consumer_install PROPERTIES
  FIXTURES_SETUP hunting_installed
  RESOURCE_LOCK hunting_consumer_prefix
  LABELS "packaging;consumer"
  TIMEOUT 60)

foreach(_mode pkgconfig-cc pkgconfig-cmake config-cmake)
  string(REPLACE "-" "_" _name "consumer_${_mode}")
  add_test(NAME ${_name}
    COMMAND ${CMAKE_COMMAND} ${_hunting_consumer_args} -DMODE=${_mode}
            "-DWORK_DIR=${HUNTING_CONSUMER_WORK}/${_mode}" -P ${_hunting_consumer_script})
  set_tests_properties(${_name} PROPERTIES
    FIXTURES_REQUIRED hunting_installed
    LABELS "packaging;consumer"
    TIMEOUT 120)
endforeach()

unset(_mode)
unset(_name)
unset(_hunting_have_cli)
unset(_hunting_consumer_flags)
unset(_hunting_consumer_args)
unset(_hunting_consumer_script)
