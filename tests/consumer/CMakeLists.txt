# A consumer project of the INSTALLED libhunting, configured and built by
# tests/consumer/run.cmake.  It finds the library one of two ways:
#   -DCONSUMER_FIND=config     find_package(hunting CONFIG) via CMAKE_PREFIX_PATH
#   -DCONSUMER_FIND=pkgconfig  pkg_check_modules(hunting) via PKG_CONFIG_PATH
#   -DCONSUMER_FIND=config-static
#                              find_package(hunting CONFIG COMPONENTS static), linking
#                              CONSUMER_TARGET (default hunting::hunting_static)
# CONSUMER_EXPECT_VERSION / CONSUMER_EXPECT_PREFIX say what must be found;
# CONSUMER_OWN_SYMBOL (optional) is the name of an internal function of
# libhunting that the programs define themselves (static-archive tests).
cmake_minimum_required(VERSION 3.16)
project(hunting_consumer LANGUAGES C CXX)

set(CONSUMER_FIND "config" CACHE STRING "How to find libhunting: config or pkgconfig")
set(CONSUMER_EXPECT_VERSION "" CACHE STRING "Version that must be found")
set(CONSUMER_EXPECT_PREFIX "" CACHE PATH "Install prefix the package must come from")
set(CONSUMER_TARGET "hunting::hunting_static" CACHE STRING "Target linked with config-static")
set(CONSUMER_OWN_SYMBOL "" CACHE STRING "Internal libhunting name the programs define")

if(CONSUMER_FIND STREQUAL "config")
  find_package(hunting ${CONSUMER_EXPECT_VERSION} EXACT CONFIG REQUIRED)
  if(NOT TARGET hunting::hunting)
    message(FATAL_ERROR "find_package(hunting) did not define hunting::hunting")
  endif()
  # The shared library needs nothing else: without COMPONENTS static the
  # package must not have looked for lapacke or loaded the static target.
  if(TARGET PkgConfig::LAPACKE OR TARGET hunting::hunting_static)
    message(FATAL_ERROR "find_package(hunting) without COMPONENTS static set up the static library")
  endif()
  set(consumer_found_in "${hunting_DIR}")
  set(consumer_found_version "${hunting_VERSION}")
  set(consumer_lib hunting::hunting)
elseif(CONSUMER_FIND STREQUAL "config-static")
  find_package(hunting ${CONSUMER_EXPECT_VERSION} EXACT CONFIG REQUIRED COMPONENTS static)
  if(NOT TARGET hunting::hunting_static OR NOT hunting_static_FOUND)
    message(FATAL_ERROR "find_package(hunting COMPONENTS static) did not define hunting::hunting_static")
  endif()
  set(consumer_found_in "${hunting_DIR}")
  set(consumer_found_version "${hunting_VERSION}")
  set(consumer_lib ${CONSUMER_TARGET})
elseif(CONSUMER_FIND STREQUAL "pkgconfig")
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HUNTING REQUIRED IMPORTED_TARGET hunting)
  set(consumer_found_in "${HUNTING_PREFIX}")
  set(consumer_found_version "${HUNTING_VERSION}")
  set(consumer_lib PkgConfig::HUNTING)
else()
  message(FATAL_ERROR "CONSUMER_FIND must be config, config-static or pkgconfig, not '${CONSUMER_FIND}'")
endif()

message(STATUS "consumer: libhunting ${consumer_found_version} from ${consumer_found_in}")
if(CONSUMER_EXPECT_VERSION AND NOT consumer_found_version STREQUAL CONSUMER_EXPECT_VERSION)
  message(FATAL_ERROR "found libhunting ${consumer_found_version}, expected ${CONSUMER_EXPECT_VERSION}")
endif()
if(CONSUMER_EXPECT_PREFIX)
  get_filename_component(_want "${CONSUMER_EXPECT_PREFIX}" REALPATH)
  get_filename_component(_got "${consumer_found_in}" REALPATH)
  string(FIND "${_got}/" "${_want}/" _at)
  if(NOT _at EQUAL 0)
    message(FATAL_ERROR "libhunting was found in ${_got}, not under the test prefix ${_want}")
  endif()
endif()

add_executable(consumer_c consumer.c)
set_target_properties(consumer_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
add_executable(consumer_cxx consumer.cpp)
set_target_properties(consumer_cxx PROPERTIES
  CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
# The report layer from the installed headers (report.h).
add_executable(consumer_report consumer_report.c)
set_target_properties(consumer_report PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(UNIX)
  target_link_libraries(consumer_report PRIVATE m)
endif()
foreach(t consumer_c consumer_cxx consumer_report)
  target_compile_options(${t} PRIVATE -pedantic -Wall -Wextra -Werror)
  target_link_libraries(${t} PRIVATE ${consumer_lib})
  if(CONSUMER_OWN_SYMBOL)
    target_compile_definitions(${t} PRIVATE "CONSUMER_OWN_SYMBOL=${CONSUMER_OWN_SYMBOL}")
  endif()
endforeach()
