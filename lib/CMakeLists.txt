# The library is built once as an OBJECT library; the shared library and the
# white-box tests both use those objects.
set(HUNTING_SOURCES
  core/error.c
  core/options.c
  core/version.c
  core/linalg.c
  core/table.c
  core/alloc.c
  core/textread.c
  cont/newton.c
  cont/cont.c
  systems/system.c
  systems/fd.c
  models/vehicle.c
  models/conicity.c
  models/flange.c
  models/wheelset.c
  profiles/profile.c
  profiles/contact.c
  profiles/eqconicity.c
  profiles/geometry.c
  profiles/life.c
  analyses/equilibrium.c
  analyses/eigen.c
  analyses/hopf.c
  analyses/hopfext.c
  analyses/lyapunov.c
  analyses/integrate.c
  cycles/colloc.c
  cycles/cycles.c
  cycles/cyclestate.c
  cycles/lpc.c
  report/report.c
  analyses/lyapunov2.c
  analyses/curve.c
  analyses/hcpoint.c
  analyses/hopfcurve.c
  analyses/critline.c
  analyses/map.c
  analyses/foldcurve.c
)

add_library(hunting_objects OBJECT ${HUNTING_SOURCES})
target_include_directories(hunting_objects
  PUBLIC  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(hunting_objects PRIVATE HUNTING_BUILDING_LIBRARY)
find_package(Threads REQUIRED)
target_link_libraries(hunting_objects PUBLIC PkgConfig::LAPACKE PkgConfig::OPENBLAS Threads::Threads m)

# --- shared and/or static library (options in cmake/static.cmake) ----------
include(${PROJECT_SOURCE_DIR}/cmake/static.cmake)
if(HUNTING_LIBRARY_SHARED)
  add_library(hunting SHARED $<TARGET_OBJECTS:hunting_objects>)
  if(HUNTING_BUILD_STATIC)
    hunting_add_static_library(hunting_static)
    add_library(hunting::hunting_static ALIAS hunting_static)
    target_include_directories(hunting_static PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(hunting_static PRIVATE
      PkgConfig::LAPACKE PkgConfig::OPENBLAS Threads::Threads m)
  endif()
else()
  hunting_add_static_library(hunting)
endif()
# ---------------------------------------------------------------------------
add_library(hunting::hunting ALIAS hunting)
target_include_directories(hunting PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hunting PRIVATE PkgConfig::LAPACKE PkgConfig::OPENBLAS Threads::Threads m)
set_target_properties(hunting PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libhunting.map)
target_link_options(hunting PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libhunting.map"
  "LINKER:--no-undefined")
