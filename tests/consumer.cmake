# Consumer tests: install the just-built tree into a prefix under the build
# directory, then build tiny C and C++ programs (tests/consumer/) against the
# INSTALLED library three ways and run them:
#   consumer_pkgconfig_cc     cc/c++ $(pkg-config --cflags --libs hunting)
#   consumer_pkgconfig_cmake  a CMake project with pkg_check_modules(IMPORTED_TARGET)
#   consumer_config_cmake     a CMake project with find_package(hunting CONFIG REQUIRED)
#                             (+ a probe of the SameMajorVersion rules)
# and, when the static libhunting.a is built (tests/consumer/run.cmake checks
# its symbols with nm and readelf first):
#   consumer_static_pkgconfig_cc     cc/c++ $(pkg-config --static --cflags --libs hunting)
#   consumer_static_config_cmake     find_package(hunting CONFIG COMPONENTS static)
# where each program also defines a function named like one of the library's
# internal functions (it must link and run: nothing but hunting_* is global).
# A static-only build (-DBUILD_SHARED_LIBS=OFF) has only the static tests.
# Each program checks hunting_version() against HUNTING_VERSION_STRING, calls
# hunting_strerror and reads the vehicle mass (1780); the driver checks the
# output, the exit status, and (with ldd) that the installed library was loaded.
# The CMake-built modes also build consumer_report.c, a consumer of the report
# layer (report.h: V_H, l1, V_N with its reason, the hysteresis window of the
# 100k wheelset from the installed headers and library), and check its verdict.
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
if(NOT CMAKE_NM OR NOT CMAKE_READELF)
  find_program(CMAKE_NM nm)
  find_program(CMAKE_READELF readelf)
endif()
get_target_property(_hunting_type hunting TYPE)
set(_hunting_shared 0)
set(_hunting_static 0)
if(_hunting_type STREQUAL "SHARED_LIBRARY")
  set(_hunting_shared 1)
endif()
if(_hunting_type STREQUAL "STATIC_LIBRARY" OR TARGET hunting_static)
  set(_hunting_static 1)
endif()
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
  "-DLDD=${HUNTING_LDD}"
  "-DNM=${CMAKE_NM}"
  "-DREADELF=${CMAKE_READELF}"
  "-DSHARED=${_hunting_shared}"
  "-DSTATIC=${_hunting_static}")
set(_hunting_consumer_script "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake")

add_test(NAME consumer_install
  COMMAND ${CMAKE_COMMAND} ${_hunting_consumer_args} -DMODE=install
          "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DCONFIG=$<CONFIG>"
          "-DHAVE_CLI=${_hunting_have_cli}" "-DCLI_RPATH=${HUNTING_INSTALL_RPATH}"
          -P ${_hunting_consumer_script})
set_tests_properties(consumer_install PROPERTIES
  FIXTURES_SETUP hunting_installed
  RESOURCE_LOCK hunting_consumer_prefix
  LABELS "packaging;consumer"
  TIMEOUT 60)

set(_hunting_modes "")
if(_hunting_shared)
  list(APPEND _hunting_modes pkgconfig-cc pkgconfig-cmake config-cmake)
endif()
if(_hunting_static AND CMAKE_NM AND CMAKE_READELF)
  list(APPEND _hunting_modes static-pkgconfig-cc static-config-cmake)
elseif(_hunting_static)
  message(STATUS "static consumer tests: skipped (nm or readelf not found)")
endif()
foreach(_mode IN LISTS _hunting_modes)
  string(REPLACE "-" "_" _name "consumer_${_mode}")
  add_test(NAME ${_name}
    COMMAND ${CMAKE_COMMAND} ${_hunting_consumer_args} -DMODE=${_mode}
            "-DWORK_DIR=${HUNTING_CONSUMER_WORK}/${_mode}" -P ${_hunting_consumer_script})
  set_tests_properties(${_name} PROPERTIES
    FIXTURES_REQUIRED hunting_installed
    LABELS "packaging;consumer"
    TIMEOUT 120)
endforeach()

# The Debian packages (cmake/cpack.cmake): made with cpack, unpacked with
# dpkg-deb -x into a directory under the build tree (nothing is installed on
# the system) and used by a consumer build.  Registered where dpkg-deb exists
# (Debian and derivatives, CI); label "deb" to select or skip it.
find_program(HUNTING_DPKG_DEB dpkg-deb)
mark_as_advanced(HUNTING_DPKG_DEB)
if(HUNTING_DPKG_DEB AND CMAKE_CPACK_COMMAND AND IS_ABSOLUTE "${CMAKE_INSTALL_PREFIX}")
  add_test(NAME consumer_deb
    COMMAND ${CMAKE_COMMAND} ${_hunting_consumer_args} -DMODE=deb
            "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DCONFIG=$<CONFIG>"
            "-DHAVE_CLI=${_hunting_have_cli}" "-DCPACK=${CMAKE_CPACK_COMMAND}"
            "-DDPKG_DEB=${HUNTING_DPKG_DEB}" "-DDEB_PREFIX=${CMAKE_INSTALL_PREFIX}"
            "-DWORK_DIR=${HUNTING_CONSUMER_WORK}/deb"
            -P ${_hunting_consumer_script})
  set_tests_properties(consumer_deb PROPERTIES LABELS "packaging;consumer;deb" TIMEOUT 300)
else()
  message(STATUS "consumer_deb test: skipped (dpkg-deb or cpack not found)")
endif()

unset(_mode)
unset(_hunting_modes)
unset(_hunting_type)
unset(_hunting_shared)
unset(_hunting_static)
unset(_name)
unset(_hunting_have_cli)
unset(_hunting_consumer_flags)
unset(_hunting_consumer_args)
unset(_hunting_consumer_script)
