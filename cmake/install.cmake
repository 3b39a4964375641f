# Installation rules and the packages consumers use to find libhunting.
#
#   cmake --install <build> --prefix <P>
#
# installs
#   P/include/hunting/*.h                      public headers (umbrella hunting/hunting.h)
#   P/<libdir>/libhunting.so.1.0.0             with SONAME libhunting.so.1, plus the
#   P/<libdir>/libhunting.so.1 -> ...          runtime symlink (component Runtime) and the
#   P/<libdir>/libhunting.so   -> ...          development symlink (component Development)
#   P/<libdir>/libhunting.a                    the static library (Development), when built:
#                                              next to the shared one by default
#                                              (HUNTING_BUILD_STATIC), or instead of it
#                                              with -DBUILD_SHARED_LIBS=OFF
#   P/bin/hunting                              the CLI, when the hunting_cli target exists
#   P/share/man/man1/hunting.1                 its manual page and
#   P/share/doc/hunting/model.md               the model note (all three: component Tools)
#   P/<libdir>/pkgconfig/hunting.pc            pkg-config file
#   P/<libdir>/cmake/hunting/                  CMake package: find_package(hunting) gives
#       huntingConfig.cmake                    the imported target hunting::hunting
#       huntingConfigVersion.cmake             (SameMajorVersion)
#       huntingTargets.cmake (+ -<config>.cmake)
#       huntingStaticTargets.cmake (+ ...)     hunting::hunting_static (COMPONENTS static)
#
# <libdir> is CMAKE_INSTALL_LIBDIR from GNUInstallDirs ("lib" for a /usr/local or
# custom prefix; lib/<multiarch> when configured with CMAKE_INSTALL_PREFIX=/usr).
#
# Everything is relocatable: the CMake package computes its prefix from its own
# location (@PACKAGE_INIT@), and hunting.pc is written at install time with the
# prefix actually used (so `--prefix` and DESTDIR both give a correct file).

include(CMakePackageConfigHelpers)

set(HUNTING_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/hunting" CACHE STRING
    "Where the CMake package files of libhunting are installed (relative to the prefix)")
set(HUNTING_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_LIBDIR}/pkgconfig" CACHE STRING
    "Where hunting.pc is installed (relative to the prefix)")
mark_as_advanced(HUNTING_INSTALL_CMAKEDIR HUNTING_INSTALL_PKGCONFIGDIR)
option(HUNTING_INSTALL_RPATH
       "Give installed executables a RUNPATH of $ORIGIN/../<libdir> (relocatable prefix)" ON)

# --- public headers ---------------------------------------------------------
# Every header of include/hunting/ is public.  The glob is re-checked at build
# time, so a header added later is installed without re-running cmake by hand.
file(GLOB HUNTING_PUBLIC_HEADERS CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/hunting/*.h")
install(FILES ${HUNTING_PUBLIC_HEADERS}
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/hunting"
        COMPONENT Development)

# --- the shared library -----------------------------------------------------
# The library links LAPACKE/OpenBLAS PRIVATE and is a SHARED library, so those
# dependencies do not appear in its link interface (its DT_NEEDED entries carry
# them): huntingTargets.cmake does not reference PkgConfig::LAPACKE/OPENBLAS.
# The objects come from hunting_objects via $<TARGET_OBJECTS:...>, so that
# object library is not part of the link interface either.
install(TARGETS hunting
        EXPORT huntingTargets
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
                COMPONENT Runtime
                NAMELINK_COMPONENT Development
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT Development
        RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT Runtime)
# (The include directory of the exported target comes from the library's own
# $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> in lib/CMakeLists.txt.)
# With -DBUILD_SHARED_LIBS=OFF `hunting` is the static libhunting.a (ARCHIVE);
# its exported link interface then names LAPACKE, OpenBLAS, Threads and m.

# --- the static library next to the shared one (cmake/static.cmake) --------
# Its own export file, huntingStaticTargets.cmake, so that huntingTargets.cmake
# (hunting::hunting, the shared library) stays free of the pkg-config targets;
# huntingConfig.cmake loads it when lapacke and openblas are found.
if(TARGET hunting_static)
  install(TARGETS hunting_static
          EXPORT huntingStaticTargets
          ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT Development)
  install(EXPORT huntingStaticTargets
          NAMESPACE hunting::
          FILE huntingStaticTargets.cmake
          DESTINATION "${HUNTING_INSTALL_CMAKEDIR}"
          COMPONENT Development)
endif()

# --- the command-line tool --------------------------------------------------
if(TARGET hunting_cli)
  if(HUNTING_INSTALL_RPATH AND NOT IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    # bin/ -> ../<libdir>: the installed tool finds the installed library under
    # any prefix.  A system install into a default search path does not need it,
    # so distribution packagers can turn it off with -DHUNTING_INSTALL_RPATH=OFF.
    file(RELATIVE_PATH _hunting_bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}"
         "/prefix/${CMAKE_INSTALL_LIBDIR}")
    set_property(TARGET hunting_cli PROPERTY INSTALL_RPATH "$ORIGIN/${_hunting_bin_to_lib}")
    unset(_hunting_bin_to_lib)
  endif()
  install(TARGETS hunting_cli
          RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT Tools)
  # Its manual page (docs/hunting.1.in, configured by docs/CMakeLists.txt).
  install(FILES "${PROJECT_BINARY_DIR}/docs/hunting.1"
          DESTINATION "${CMAKE_INSTALL_MANDIR}/man1"
          COMPONENT Tools)
  # The model note (equations, units, conventions) that the page refers to.
  install(FILES "${PROJECT_SOURCE_DIR}/docs/model.md"
          DESTINATION "${CMAKE_INSTALL_DOCDIR}"
          COMPONENT Tools)
endif()

# --- CMake package ----------------------------------------------------------
install(EXPORT huntingTargets
        NAMESPACE hunting::
        FILE huntingTargets.cmake
        DESTINATION "${HUNTING_INSTALL_CMAKEDIR}"
        COMPONENT Development)

# The config file re-creates the LAPACKE/OpenBLAS imported targets only if the
# library is ever built static (then its exported link interface names them).
get_target_property(_hunting_type hunting TYPE)
if(_hunting_type STREQUAL "STATIC_LIBRARY")
  set(HUNTING_CONFIG_STATIC TRUE)
else()
  set(HUNTING_CONFIG_STATIC FALSE)
endif()
unset(_hunting_type)

configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/huntingConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/cmake/huntingConfig.cmake"
  INSTALL_DESTINATION "${HUNTING_INSTALL_CMAKEDIR}"
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/cmake/huntingConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/cmake/huntingConfig.cmake"
              "${PROJECT_BINARY_DIR}/cmake/huntingConfigVersion.cmake"
        DESTINATION "${HUNTING_INSTALL_CMAKEDIR}"
        COMPONENT Development)

# --- pkg-config file --------------------------------------------------------
# Written at install time from pkgconfig/hunting.pc.in, with the prefix the
# install actually uses (CMAKE_INSTALL_PREFIX inside the install script is the
# --prefix value, without DESTDIR).  Absolute CMAKE_INSTALL_LIBDIR/INCLUDEDIR
# values are kept as they are.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(_hunting_pc_libdir "${CMAKE_INSTALL_LIBDIR}")
else()
  set(_hunting_pc_libdir "\${exec_prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(_hunting_pc_includedir "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(_hunting_pc_includedir "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
# The file is configured straight into its destination (with DESTDIR), not
# into the build tree first: two installs of one build tree at the same time
# (the consumer test's prefix and cpack's /usr) then cannot mix their prefixes.
if(IS_ABSOLUTE "${HUNTING_INSTALL_PKGCONFIGDIR}")
  set(_hunting_pc_dest "${HUNTING_INSTALL_PKGCONFIGDIR}")
else()
  set(_hunting_pc_dest "\${CMAKE_INSTALL_PREFIX}/${HUNTING_INSTALL_PKGCONFIGDIR}")
endif()
install(CODE "
  set(HUNTING_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  set(HUNTING_PC_LIBDIR [==[${_hunting_pc_libdir}]==])
  set(HUNTING_PC_INCLUDEDIR [==[${_hunting_pc_includedir}]==])
  set(HUNTING_PC_VERSION [==[${PROJECT_VERSION}]==])
  set(HUNTING_PC_DESCRIPTION [==[${PROJECT_DESCRIPTION}]==])
  set(_hunting_pc \"\$ENV{DESTDIR}${_hunting_pc_dest}/hunting.pc\")
  message(STATUS \"Installing: \${_hunting_pc}\")
  configure_file([==[${PROJECT_SOURCE_DIR}/pkgconfig/hunting.pc.in]==] \"\${_hunting_pc}\" @ONLY)
  list(APPEND CMAKE_INSTALL_MANIFEST_FILES \"\${_hunting_pc}\")
" COMPONENT Development)
unset(_hunting_pc_dest)
unset(_hunting_pc_libdir)
unset(_hunting_pc_includedir)

# --- Debian packages (cpack -G DEB) -----------------------------------------
include("${CMAKE_CURRENT_LIST_DIR}/cpack.cmake")
