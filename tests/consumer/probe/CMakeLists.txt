# Version compatibility of the installed CMake package (SameMajorVersion):
# requests that must be refused and one that must be accepted.  Configured by
# tests/consumer/run.cmake with CMAKE_PREFIX_PATH set to the test prefix.
cmake_minimum_required(VERSION 3.16)
# C is enabled so that find_package also searches lib/<multiarch>/cmake.
project(hunting_version_probe LANGUAGES C)

# PROBE_REFUSE: list of versions that must not be accepted;
# PROBE_ACCEPT: a version that must be.
foreach(v IN LISTS PROBE_REFUSE)
  unset(hunting_DIR CACHE)
  find_package(hunting ${v} CONFIG QUIET)
  if(hunting_FOUND)
    message(FATAL_ERROR "find_package(hunting ${v}) accepted version ${hunting_VERSION}")
  endif()
  if(NOT hunting_CONSIDERED_CONFIGS)
    message(FATAL_ERROR "find_package(hunting ${v}) found no package file at all")
  endif()
  message(STATUS "probe: hunting ${v} refused (considered ${hunting_CONSIDERED_VERSIONS})")
endforeach()

unset(hunting_DIR CACHE)
find_package(hunting ${PROBE_ACCEPT} CONFIG QUIET)
if(NOT hunting_FOUND)
  message(FATAL_ERROR "find_package(hunting ${PROBE_ACCEPT}) refused the installed package")
endif()
message(STATUS "probe: hunting ${PROBE_ACCEPT} accepted (${hunting_VERSION})")
