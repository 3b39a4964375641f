# Driver of the consumer tests (tests/consumer.cmake), run with cmake -P.
#
#   -DMODE=install          install BUILD_DIR into PREFIX (fresh) and check the layout
#   -DMODE=pkgconfig-cc     compile consumer.c/.cpp with `cc $(pkg-config --cflags --libs hunting)`
#   -DMODE=pkgconfig-cmake  build the consumer project with pkg_check_modules
#   -DMODE=config-cmake     build the consumer project with find_package(hunting CONFIG),
#                           then probe the version compatibility rules
#   -DMODE=static-pkgconfig-cc
#                           check the symbols of the installed libhunting.a (nm: only
#                           hunting_* global), then compile consumer.c/.cpp with
#                           `cc $(pkg-config --static --cflags --libs hunting)`, each
#                           defining a function named like an internal one of the library
#   -DMODE=static-config-cmake
#                           the same with find_package(hunting CONFIG COMPONENTS static)
#   -DMODE=deb              make the Debian packages with cpack, check and unpack them
#                           (dpkg-deb -x), build and run consumers against the unpacked tree
#
# Other variables: PREFIX, WORK_DIR, SOURCE_DIR (tests/consumer), EXPECT_VERSION,
# LIBDIR / INCLUDEDIR / BINDIR / PCDIR / CMAKEPKGDIR (relative install dirs), C_COMPILER, CXX_COMPILER,
# PKG_CONFIG, GENERATOR, MAKE_PROGRAM, EXTRA_FLAGS (e.g. the sanitizer flags the
# library was built with; the consumers must use them too), LDD (optional),
# SHARED / STATIC (1 when libhunting.so / libhunting.a is installed), NM and
# READELF (static modes), SKIP_PROBE (1: config-cmake without its version probe,
# as the deb mode runs it), and for MODE=install: BUILD_DIR, CONFIG, HAVE_CLI.
# MODE=deb has its own list below.
cmake_minimum_required(VERSION 3.16)

foreach(var MODE PREFIX EXPECT_VERSION LIBDIR INCLUDEDIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run.cmake: ${var} is not set")
  endif()
endforeach()
separate_arguments(extra_flags UNIX_COMMAND "${EXTRA_FLAGS}")

set(prefix_libdir "${PREFIX}/${LIBDIR}")
if(NOT PCDIR)
  set(PCDIR "${LIBDIR}/pkgconfig")
endif()
if(NOT CMAKEPKGDIR)
  set(CMAKEPKGDIR "${LIBDIR}/cmake/hunting")
endif()
set(prefix_pcdir "${PREFIX}/${PCDIR}")

# run(<what> [QUIET] COMMAND ... [OUTPUT_VAR v]): run a command, echo its output
# (QUIET: only on failure), fail the test when it exits non-zero.
function(run what)
  cmake_parse_arguments(PARSE_ARGV 1 arg "QUIET" "OUTPUT_VAR" "COMMAND")
  string(REPLACE ";" " " shown "${arg_COMMAND}")
  message(STATUS "${what}: ${shown}")
  execute_process(COMMAND ${arg_COMMAND}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if((NOT arg_QUIET OR NOT rc EQUAL 0) AND NOT "${out}${err}" STREQUAL "")
    message("${out}${err}")
  endif()
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit status ${rc})")
  endif()
  if(arg_OUTPUT_VAR)
    string(STRIP "${out}" out)
    set(${arg_OUTPUT_VAR} "${out}" PARENT_SCOPE)
  endif()
endfunction()

function(must_exist path)
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "not installed: ${path}")
  endif()
endfunction()

function(must_be_symlink path target)
  if(NOT IS_SYMLINK "${path}")
    message(FATAL_ERROR "not a symlink: ${path}")
  endif()
  file(READ_SYMLINK "${path}" got)
  if(NOT got STREQUAL target)
    message(FATAL_ERROR "${path} -> ${got}, expected -> ${target}")
  endif()
endfunction()

# run_consumer(<exe> [STATIC <own>]): run a consumer program and check what it
# printed.  Linked with the shared library, it must have loaded the installed
# libhunting.so (ldd); with STATIC (the archive) it must not load any
# libhunting.so and must have called its own function <own> (the name of one
# of the library's internal functions).
function(run_consumer exe)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "STATIC" "")
  run("run ${exe}" COMMAND "${exe}" OUTPUT_VAR out)
  set(lines "run-time version ${EXPECT_VERSION} " "vehicle m = 1780" "consumer OK")
  if(arg_STATIC)
    list(APPEND lines "own symbol ${arg_STATIC} OK")
  endif()
  foreach(line IN LISTS lines)
    string(FIND "${out}" "${line}" at)
    if(at LESS 0)
      message(FATAL_ERROR "${exe}: output lacks '${line}'")
    endif()
  endforeach()
  if(NOT LDD)
    return()
  endif()
  run("ldd ${exe}" QUIET COMMAND "${LDD}" "${exe}" OUTPUT_VAR deps)
  if(arg_STATIC)
    if(deps MATCHES "libhunting\\.so")
      message(FATAL_ERROR "${exe} was linked with libhunting.so, not libhunting.a:\n${deps}")
    endif()
    return()
  endif()
  # The program must have loaded the installed library, not the build tree's.
  string(REGEX MATCH "libhunting\\.so\\.[0-9]+ => ([^ \n]+)" m "${deps}")
  get_filename_component(loaded "${CMAKE_MATCH_1}" REALPATH)
  get_filename_component(want "${prefix_libdir}" REALPATH)
  get_filename_component(loaded_dir "${loaded}" DIRECTORY)
  if(NOT loaded_dir STREQUAL want)
    message(FATAL_ERROR "${exe} loads libhunting from '${CMAKE_MATCH_1}', not from ${want}")
  endif()
  message(STATUS "${exe} loads ${loaded}")
endfunction()

# run_report_consumer(<exe>): run the report-layer consumer (consumer_report.c)
# and check that it printed V_H, V_N with a reason and its verdict.
function(run_report_consumer exe)
  run("run ${exe}" COMMAND "${exe}" OUTPUT_VAR out)
  foreach(re "V_H = [0-9.]+ m/s" "V_N = [0-9.]+ m/s \\([a-z-]+, branch" "report consumer OK")
    if(NOT out MATCHES "${re}")
      message(FATAL_ERROR "${exe}: output does not match '${re}'")
    endif()
  endforeach()
endfunction()

# The static archive: every defined global symbol (nm -g --defined-only) is a
# function hunting_*, there is at least one (hunting_version), and the
# library's internal cross-file functions are there but local: readelf shows
# them as FUNC LOCAL HIDDEN (hidden, i.e. global between the library's own
# files, before the partial link).  Sets <out_var> to the name of one of those
# (hx_fail when present), for the programs to define themselves.
function(check_archive archive out_var)
  must_exist("${archive}")
  run("nm of ${archive}" QUIET COMMAND "${NM}" -g --defined-only "${archive}" OUTPUT_VAR nm_out)
  string(REPLACE "\n" ";" nm_lines "${nm_out}")
  set(nglobal 0)
  set(bad "")
  foreach(line IN LISTS nm_lines)
    if(line STREQUAL "" OR line MATCHES ":$")   # blank lines and "member.o:" headers
      continue()
    endif()
    if(NOT line MATCHES "^[0-9a-fA-F]+ ([A-Za-z]) ([^ ]+)$")
      list(APPEND bad "unparsed nm line '${line}'")
      continue()
    endif()
    set(type "${CMAKE_MATCH_1}")
    set(name "${CMAKE_MATCH_2}")
    if(type STREQUAL "T" AND name MATCHES "^hunting_[a-z0-9_]+$")
      math(EXPR nglobal "${nglobal} + 1")
    else()
      list(APPEND bad "global symbol '${name}' (type ${type})")
    endif()
  endforeach()
  if(bad)
    string(REPLACE ";" "\n  " bad "${bad}")
    message(FATAL_ERROR "${archive} leaks symbols into the consumer's namespace:\n  ${bad}")
  endif()
  if(NOT nm_out MATCHES " T hunting_version(\n|$)" OR nglobal LESS 2)
    message(FATAL_ERROR "${archive}: no hunting_version among its ${nglobal} global symbols")
  endif()
  run("readelf of ${archive}" QUIET COMMAND "${READELF}" -sW "${archive}" OUTPUT_VAR re_out)
  string(REGEX MATCHALL "FUNC +LOCAL +HIDDEN +[0-9]+ hx_[a-z0-9_]+" hidden "${re_out}")
  list(TRANSFORM hidden REPLACE ".* " "")
  list(LENGTH hidden nhidden)
  if(nhidden EQUAL 0)
    message(FATAL_ERROR "${archive}: no localised internal function (FUNC LOCAL HIDDEN hx_*) "
                        "found: the archive was not made by the partial link of cmake/static.cmake")
  endif()
  if("hx_fail" IN_LIST hidden)
    set(pick hx_fail)
  else()
    list(GET hidden 0 pick)
  endif()
  message(STATUS "${archive}: ${nglobal} global functions, all hunting_*; "
                 "${nhidden} internal functions made local (e.g. ${pick})")
  set(${out_var} "${pick}" PARENT_SCOPE)
endfunction()

# ---------------------------------------------------------------------------
if(MODE STREQUAL "install")
  file(REMOVE_RECURSE "${PREFIX}")
  set(cfg)
  if(CONFIG)
    set(cfg --config "${CONFIG}")
  endif()
  run("install" COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" ${cfg})

  # Headers: every public header of the source tree.
  file(GLOB headers RELATIVE "${SOURCE_DIR}/../../include/hunting"
       "${SOURCE_DIR}/../../include/hunting/*.h")
  list(LENGTH headers nheaders)
  if(nheaders EQUAL 0)
    message(FATAL_ERROR "no public headers found next to ${SOURCE_DIR}")
  endif()
  foreach(h IN LISTS headers)
    must_exist("${PREFIX}/${INCLUDEDIR}/hunting/${h}")
  endforeach()
  must_exist("${PREFIX}/${INCLUDEDIR}/hunting/hunting.h")

  # Library and its symlink chain: .so -> .so.MAJOR -> .so.VERSION; the archive.
  string(REGEX MATCH "^[0-9]+" major "${EXPECT_VERSION}")
  if(SHARED)
    must_exist("${prefix_libdir}/libhunting.so.${EXPECT_VERSION}")
    must_be_symlink("${prefix_libdir}/libhunting.so.${major}" "libhunting.so.${EXPECT_VERSION}")
    must_be_symlink("${prefix_libdir}/libhunting.so" "libhunting.so.${major}")
  elseif(EXISTS "${prefix_libdir}/libhunting.so")
    message(FATAL_ERROR "a static-only build installed ${prefix_libdir}/libhunting.so")
  endif()
  if(STATIC)
    must_exist("${prefix_libdir}/libhunting.a")
  elseif(EXISTS "${prefix_libdir}/libhunting.a")
    message(FATAL_ERROR "libhunting.a was installed by a build without the static library")
  endif()

  # Packages.
  must_exist("${prefix_pcdir}/hunting.pc")
  foreach(f huntingConfig.cmake huntingConfigVersion.cmake huntingTargets.cmake)
    must_exist("${PREFIX}/${CMAKEPKGDIR}/${f}")
  endforeach()
  file(STRINGS "${prefix_pcdir}/hunting.pc" pc_prefix REGEX "^prefix=")
  if(NOT pc_prefix STREQUAL "prefix=${PREFIX}")
    message(FATAL_ERROR "hunting.pc has '${pc_prefix}', expected 'prefix=${PREFIX}'")
  endif()
  # The shared library's targets file needs no pkg-config targets; a static
  # library's (static-only build, or huntingStaticTargets.cmake) must name them.
  file(READ "${PREFIX}/${CMAKEPKGDIR}/huntingTargets.cmake" targets)
  if(SHARED AND targets MATCHES "PkgConfig::")
    message(FATAL_ERROR "huntingTargets.cmake references pkg-config imported targets")
  endif()
  if(SHARED AND STATIC)
    set(static_targets "${PREFIX}/${CMAKEPKGDIR}/huntingStaticTargets.cmake")
    must_exist("${static_targets}")
    file(READ "${static_targets}" targets)
  endif()
  if(STATIC AND NOT targets MATCHES "LINK_ONLY:PkgConfig::LAPACKE")
    message(FATAL_ERROR "the exported static target lacks its LAPACKE link dependency")
  endif()

  # The command-line tool, when the build has it; it must run from the prefix
  # (RUNPATH $ORIGIN/../<libdir>) and report the same version.
  if(HAVE_CLI)
    must_exist("${PREFIX}/${BINDIR}/hunting")
    # Without the RUNPATH (-DHUNTING_INSTALL_RPATH=OFF, as for a system
    # package) the tool finds the library of a custom prefix only this way.
    if(NOT CLI_RPATH)
      set(ENV{LD_LIBRARY_PATH} "${prefix_libdir}")
    endif()
    run("installed CLI" COMMAND "${PREFIX}/${BINDIR}/hunting" --version OUTPUT_VAR cli_out)
    unset(ENV{LD_LIBRARY_PATH})
    string(FIND "${cli_out}" "${EXPECT_VERSION}" at)
    if(at LESS 0)
      message(FATAL_ERROR "installed 'hunting --version' does not report ${EXPECT_VERSION}")
    endif()
  endif()
  message(STATUS "installed tree in ${PREFIX} is complete")

# ---------------------------------------------------------------------------
elseif(MODE STREQUAL "pkgconfig-cc")
  set(ENV{PKG_CONFIG_PATH} "${prefix_pcdir}")
  run("pkg-config version" COMMAND "${PKG_CONFIG}" --modversion hunting OUTPUT_VAR pcver)
  if(NOT pcver STREQUAL EXPECT_VERSION)
    message(FATAL_ERROR "pkg-config reports hunting ${pcver}, expected ${EXPECT_VERSION}")
  endif()
  run("pkg-config prefix" COMMAND "${PKG_CONFIG}" --variable=prefix hunting OUTPUT_VAR pcprefix)
  if(NOT pcprefix STREQUAL PREFIX)
    message(FATAL_ERROR "pkg-config found hunting.pc of prefix ${pcprefix}, not ${PREFIX}")
  endif()
  run("pkg-config cflags" COMMAND "${PKG_CONFIG}" --cflags hunting OUTPUT_VAR cflags)
  run("pkg-config libs" COMMAND "${PKG_CONFIG}" --libs hunting OUTPUT_VAR libs)
  run("pkg-config static libs" COMMAND "${PKG_CONFIG}" --static --libs hunting OUTPUT_VAR slibs)
  if(NOT slibs MATCHES "-lm( |$)" OR NOT slibs MATCHES "lapacke")
    message(FATAL_ERROR "pkg-config --static --libs hunting lacks -lm or lapacke: ${slibs}")
  endif()
  separate_arguments(cflags UNIX_COMMAND "${cflags}")
  separate_arguments(libs UNIX_COMMAND "${libs}")

  file(REMOVE_RECURSE "${WORK_DIR}")
  file(MAKE_DIRECTORY "${WORK_DIR}")
  set(warn -pedantic -Wall -Wextra -Werror)
  set(rpath "-Wl,-rpath,${prefix_libdir}")
  run("compile C" COMMAND "${C_COMPILER}" -std=c99 ${warn} ${extra_flags} ${cflags}
      "${SOURCE_DIR}/consumer.c" -o "${WORK_DIR}/consumer_c" ${libs} ${rpath})
  run("compile C++" COMMAND "${CXX_COMPILER}" -std=c++11 ${warn} ${extra_flags} ${cflags}
      "${SOURCE_DIR}/consumer.cpp" -o "${WORK_DIR}/consumer_cxx" ${libs} ${rpath})
  run_consumer("${WORK_DIR}/consumer_c")
  run_consumer("${WORK_DIR}/consumer_cxx")

# ---------------------------------------------------------------------------
elseif(MODE STREQUAL "pkgconfig-cmake" OR MODE STREQUAL "config-cmake")
  file(REMOVE_RECURSE "${WORK_DIR}")
  set(common -G "${GENERATOR}"
      "-DCMAKE_C_COMPILER=${C_COMPILER}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
      "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF" "-DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF")
  if(MAKE_PROGRAM)
    list(APPEND common "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
  endif()
  if(EXTRA_FLAGS)
    list(APPEND common "-DCMAKE_C_FLAGS=${EXTRA_FLAGS}" "-DCMAKE_CXX_FLAGS=${EXTRA_FLAGS}"
         "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS}")
  endif()
  if(MODE STREQUAL "config-cmake")
    set(how -DCONSUMER_FIND=config "-DCMAKE_PREFIX_PATH=${PREFIX}")
  else()
    set(ENV{PKG_CONFIG_PATH} "${prefix_pcdir}")
    set(how -DCONSUMER_FIND=pkgconfig "-DPKG_CONFIG_EXECUTABLE=${PKG_CONFIG}")
  endif()
  run("configure consumer" COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
      ${common} ${how} "-DCONSUMER_EXPECT_VERSION=${EXPECT_VERSION}"
      "-DCONSUMER_EXPECT_PREFIX=${PREFIX}")
  run("build consumer" COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
  run_consumer("${WORK_DIR}/build/consumer_c")
  run_consumer("${WORK_DIR}/build/consumer_cxx")
  run_report_consumer("${WORK_DIR}/build/consumer_report")

  if(MODE STREQUAL "config-cmake" AND NOT SKIP_PROBE)
    # SameMajorVersion: the next major and a newer minor are refused, the
    # installed version and an older minor of the same major are accepted.
    string(REGEX MATCH "^([0-9]+)\\.([0-9]+)" _ "${EXPECT_VERSION}")
    set(major "${CMAKE_MATCH_1}")
    set(minor "${CMAKE_MATCH_2}")
    math(EXPR next_major "${major} + 1")
    math(EXPR next_minor "${minor} + 1")
    set(refuse "${next_major}.0" "${major}.${next_minor}")
    set(mk)
    if(MAKE_PROGRAM)
      set(mk "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
    endif()
    run("version probe" COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/probe"
        -B "${WORK_DIR}/probe" -G "${GENERATOR}" ${mk} "-DCMAKE_PREFIX_PATH=${PREFIX}"
        "-DCMAKE_C_COMPILER=${C_COMPILER}"
        "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF" "-DPROBE_REFUSE=${refuse}"
        "-DPROBE_ACCEPT=${major}.0")
  endif()

# ---------------------------------------------------------------------------
elseif(MODE STREQUAL "static-pkgconfig-cc")
  check_archive("${prefix_libdir}/libhunting.a" own)
  set(ENV{PKG_CONFIG_PATH} "${prefix_pcdir}")
  run("pkg-config cflags" COMMAND "${PKG_CONFIG}" --static --cflags hunting OUTPUT_VAR cflags)
  run("pkg-config static libs" COMMAND "${PKG_CONFIG}" --static --libs hunting OUTPUT_VAR libs)
  foreach(want "-lhunting" "-llapacke" "-lopenblas" "-lm" "-pthread")
    if(NOT " ${libs} " MATCHES " ${want} ")
      message(FATAL_ERROR "pkg-config --static --libs hunting lacks ${want}: ${libs}")
    endif()
  endforeach()
  separate_arguments(cflags UNIX_COMMAND "${cflags}")
  separate_arguments(libs UNIX_COMMAND "${libs}")
  if(SHARED)
    # Next to libhunting.so the linker would take the shared library for
    # -lhunting; a program that wants the archive names it (GNU ld -l:FILE).
    list(TRANSFORM libs REPLACE "^-lhunting$" "-l:libhunting.a")
  endif()

  file(REMOVE_RECURSE "${WORK_DIR}")
  file(MAKE_DIRECTORY "${WORK_DIR}")
  set(warn -pedantic -Wall -Wextra -Werror)
  run("compile C" COMMAND "${C_COMPILER}" -std=c99 ${warn} ${extra_flags} ${cflags}
      "-DCONSUMER_OWN_SYMBOL=${own}"
      "${SOURCE_DIR}/consumer.c" -o "${WORK_DIR}/consumer_c" ${libs})
  run("compile C++" COMMAND "${CXX_COMPILER}" -std=c++11 ${warn} ${extra_flags} ${cflags}
      "-DCONSUMER_OWN_SYMBOL=${own}"
      "${SOURCE_DIR}/consumer.cpp" -o "${WORK_DIR}/consumer_cxx" ${libs})
  run_consumer("${WORK_DIR}/consumer_c" STATIC "${own}")
  run_consumer("${WORK_DIR}/consumer_cxx" STATIC "${own}")

# ---------------------------------------------------------------------------
elseif(MODE STREQUAL "static-config-cmake")
  check_archive("${prefix_libdir}/libhunting.a" own)
  file(REMOVE_RECURSE "${WORK_DIR}")
  set(common -G "${GENERATOR}"
      "-DCMAKE_C_COMPILER=${C_COMPILER}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
      "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF" "-DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF"
      "-DPKG_CONFIG_EXECUTABLE=${PKG_CONFIG}")
  if(MAKE_PROGRAM)
    list(APPEND common "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
  endif()
  if(EXTRA_FLAGS)
    list(APPEND common "-DCMAKE_C_FLAGS=${EXTRA_FLAGS}" "-DCMAKE_CXX_FLAGS=${EXTRA_FLAGS}"
         "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS}")
  endif()
  # A static-only build: hunting::hunting is the archive itself.
  if(SHARED)
    set(target hunting::hunting_static)
  else()
    set(target hunting::hunting)
  endif()
  run("configure consumer" COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
      ${common} -DCONSUMER_FIND=config-static "-DCMAKE_PREFIX_PATH=${PREFIX}"
      "-DCONSUMER_TARGET=${target}" "-DCONSUMER_OWN_SYMBOL=${own}"
      "-DCONSUMER_EXPECT_VERSION=${EXPECT_VERSION}" "-DCONSUMER_EXPECT_PREFIX=${PREFIX}")
  run("build consumer" COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
  run_consumer("${WORK_DIR}/build/consumer_c" STATIC "${own}")
  run_consumer("${WORK_DIR}/build/consumer_cxx" STATIC "${own}")
  run_report_consumer("${WORK_DIR}/build/consumer_report")

# ---------------------------------------------------------------------------
elseif(MODE STREQUAL "deb")
  # The Debian packages of this build (cmake/cpack.cmake): make them with cpack
  # in WORK_DIR, check their control fields and contents, unpack them with
  # dpkg-deb -x into WORK_DIR/root (nothing is installed on the system), run
  # the unpacked tool, and build and run the consumers against the unpacked
  # tree (MODE=config-cmake with PREFIX = root + the packaging prefix, and
  # pkg-config with PKG_CONFIG_SYSROOT_DIR = root).
  # Variables: BUILD_DIR, CONFIG, CPACK, DPKG_DEB, DEB_PREFIX (the packaging
  # prefix, CMAKE_INSTALL_PREFIX), HAVE_CLI, STATIC, SHARED.
  # The Debian revision the packages get (HUNTING_DEB_RELEASE, cmake/cpack.cmake).
  include("${BUILD_DIR}/CPackConfig.cmake")
  set(DEB_RELEASE "${CPACK_DEBIAN_PACKAGE_RELEASE}")
  foreach(var BUILD_DIR CPACK DPKG_DEB DEB_PREFIX DEB_RELEASE WORK_DIR)
    if(NOT ${var})
      message(FATAL_ERROR "run.cmake: ${var} is not set")
    endif()
  endforeach()
  file(REMOVE_RECURSE "${WORK_DIR}")
  file(MAKE_DIRECTORY "${WORK_DIR}/pkgs" "${WORK_DIR}/root")
  set(cfg)
  if(CONFIG)
    set(cfg -C "${CONFIG}")
  endif()
  # The build is complete when the test runs: cpack's "preinstall" step would
  # only walk every target of the tree again (several seconds with make), so
  # its build program is a no-op here.
  find_program(TRUE_PROGRAM true)
  set(noop)
  if(TRUE_PROGRAM)
    set(noop -D "CMAKE_MAKE_PROGRAM=${TRUE_PROGRAM}")
  endif()
  # gzip instead of the packages' xz: the same contents, half the CPU time
  # (several MB of a Debug/sanitizer build).
  run("cpack" QUIET COMMAND "${CPACK}" -G DEB --config "${BUILD_DIR}/CPackConfig.cmake"
      -B "${WORK_DIR}/pkgs" ${cfg} ${noop} -D CPACK_DEBIAN_COMPRESSION_TYPE=gzip)

  string(REGEX MATCH "^[0-9]+" major "${EXPECT_VERSION}")
  set(debver "${EXPECT_VERSION}-${DEB_RELEASE}")
  set(rt "libhunting${major}")
  set(packages libhunting-dev)
  if(SHARED)
    list(APPEND packages ${rt})
  endif()
  if(HAVE_CLI)
    list(APPEND packages hunting)
  endif()
  file(GLOB debs RELATIVE "${WORK_DIR}/pkgs" "${WORK_DIR}/pkgs/*.deb")
  list(LENGTH packages nwant)
  list(LENGTH debs ngot)
  if(NOT ngot EQUAL nwant)
    message(FATAL_ERROR "cpack made ${debs}, expected one .deb each of ${packages}")
  endif()

  string(REPLACE "." "\\." rx_ver "${debver}")
  string(REGEX REPLACE "^/" "" prefix_rel "${DEB_PREFIX}")
  foreach(pkg IN LISTS packages)
    file(GLOB deb "${WORK_DIR}/pkgs/${pkg}_${debver}_*.deb")
    if(NOT deb)
      message(FATAL_ERROR "no package ${pkg}_${debver}_<arch>.deb")
    endif()
    get_filename_component(debname "${deb}" NAME)
    run("fields of ${debname}" QUIET COMMAND "${DPKG_DEB}" -f "${deb}" Package Version Depends
        OUTPUT_VAR fields)
    message(STATUS "${debname}:\n${fields}")
    if(NOT fields MATCHES "Package: ${pkg}\n" OR NOT fields MATCHES "Version: ${rx_ver}\n")
      message(FATAL_ERROR "${debname}: wrong Package or Version field")
    endif()
    run("contents of ${debname}" QUIET COMMAND "${DPKG_DEB}" -c "${deb}" OUTPUT_VAR contents)
    if(pkg STREQUAL rt)
      # The runtime package tells dpkg-shlibdeps of its users what to depend
      # on, and has dpkg run ldconfig.
      run("control files of ${debname}" QUIET COMMAND "${DPKG_DEB}" -I "${deb}" OUTPUT_VAR info)
      if(NOT info MATCHES " shlibs " OR NOT info MATCHES " triggers ")
        message(FATAL_ERROR "${debname} lacks its shlibs or triggers control file:\n${info}")
      endif()
    endif()
    set(must "")
    set(mustnot "")
    set(deps "")
    if(pkg STREQUAL rt)
      set(must "/${LIBDIR}/libhunting.so.${major} " "/${LIBDIR}/libhunting.so.${EXPECT_VERSION}")
      set(mustnot "/${LIBDIR}/libhunting.so " "/${INCLUDEDIR}/" "bin/hunting")
      set(deps "liblapacke" "libopenblas")
    elseif(pkg STREQUAL "libhunting-dev")
      set(must "/${INCLUDEDIR}/hunting/hunting.h" "/${PCDIR}/hunting.pc"
               "/${CMAKEPKGDIR}/huntingConfig.cmake" "/${CMAKEPKGDIR}/huntingTargets.cmake")
      if(SHARED)
        list(APPEND must "/${LIBDIR}/libhunting.so -> libhunting.so.${major}")
        list(APPEND deps "${rt} (= ${debver})")
      endif()
      if(STATIC)
        list(APPEND must "/${LIBDIR}/libhunting.a")
      endif()
      list(APPEND mustnot "/${LIBDIR}/libhunting.so.${major} " "bin/hunting")
      list(APPEND deps "liblapacke-dev" "libopenblas-dev")
    else()
      set(must "/${BINDIR}/hunting" "/share/man/man1/hunting.1" "/share/doc/hunting/model.md")
      set(mustnot "/${LIBDIR}/libhunting" "/${INCLUDEDIR}/")
      set(deps "fonts-dejavu-core") # the pictures' font
      if(SHARED)
        list(APPEND deps "${rt} (= ${debver})" "libcairo2")
      endif()
    endif()
    foreach(m IN LISTS must)
      string(FIND "${contents}" "./${prefix_rel}${m}" at)
      if(at LESS 0)
        message(FATAL_ERROR "${debname} lacks ${DEB_PREFIX}${m}:\n${contents}")
      endif()
    endforeach()
    foreach(m IN LISTS mustnot)
      string(FIND "${contents}" "./${prefix_rel}${m}" at)
      if(at GREATER_EQUAL 0)
        message(FATAL_ERROR "${debname} must not contain ${DEB_PREFIX}${m}:\n${contents}")
      endif()
    endforeach()
    foreach(d IN LISTS deps)
      string(FIND "${fields}" "${d}" at)
      if(at LESS 0)
        message(FATAL_ERROR "${debname}: Depends lacks '${d}'")
      endif()
    endforeach()
    run("unpack ${debname}" COMMAND "${DPKG_DEB}" -x "${deb}" "${WORK_DIR}/root")
  endforeach()

  set(root_prefix "${WORK_DIR}/root${DEB_PREFIX}")
  if(HAVE_CLI)
    set(ENV{LD_LIBRARY_PATH} "${root_prefix}/${LIBDIR}")
    run("unpacked tool" COMMAND "${root_prefix}/${BINDIR}/hunting" --version OUTPUT_VAR cli_out)
    unset(ENV{LD_LIBRARY_PATH})
    if(NOT cli_out STREQUAL "hunting ${EXPECT_VERSION}")
      message(FATAL_ERROR "unpacked 'hunting --version' printed '${cli_out}'")
    endif()
  endif()

  # find_package(hunting) from the unpacked tree (relocatable package).
  set(sub "-DPREFIX=${root_prefix}" "-DSOURCE_DIR=${SOURCE_DIR}" "-DEXPECT_VERSION=${EXPECT_VERSION}"
      "-DLIBDIR=${LIBDIR}" "-DINCLUDEDIR=${INCLUDEDIR}" "-DPCDIR=${PCDIR}"
      "-DCMAKEPKGDIR=${CMAKEPKGDIR}" "-DC_COMPILER=${C_COMPILER}" "-DCXX_COMPILER=${CXX_COMPILER}"
      "-DPKG_CONFIG=${PKG_CONFIG}" "-DGENERATOR=${GENERATOR}" "-DMAKE_PROGRAM=${MAKE_PROGRAM}"
      "-DEXTRA_FLAGS=${EXTRA_FLAGS}" "-DLDD=${LDD}" "-DNM=${NM}" "-DREADELF=${READELF}"
      "-DSHARED=${SHARED}" "-DSTATIC=${STATIC}" -DSKIP_PROBE=1)
  if(SHARED)
    set(how config-cmake)
  else()
    set(how static-config-cmake)
  endif()
  run("consumer of the unpacked packages (${how})" COMMAND "${CMAKE_COMMAND}" ${sub}
      "-DMODE=${how}" "-DWORK_DIR=${WORK_DIR}/${how}" -P "${CMAKE_CURRENT_LIST_FILE}")

  # pkg-config: the .pc says prefix=${DEB_PREFIX}; the sysroot maps it into root.
  if(SHARED)
    set(ENV{PKG_CONFIG_PATH} "${root_prefix}/${PCDIR}")
    set(ENV{PKG_CONFIG_SYSROOT_DIR} "${WORK_DIR}/root")
    run("pkg-config cflags" COMMAND "${PKG_CONFIG}" --cflags hunting OUTPUT_VAR cflags)
    run("pkg-config libs" COMMAND "${PKG_CONFIG}" --libs hunting OUTPUT_VAR libs)
    unset(ENV{PKG_CONFIG_SYSROOT_DIR})
    string(FIND "${libs}" "-L${root_prefix}/${LIBDIR}" at)
    if(at LESS 0)
      message(FATAL_ERROR "pkg-config --libs hunting (sysroot ${WORK_DIR}/root) gave '${libs}'")
    endif()
    separate_arguments(cflags UNIX_COMMAND "${cflags}")
    separate_arguments(libs UNIX_COMMAND "${libs}")
    run("compile C" COMMAND "${C_COMPILER}" -std=c99 -pedantic -Wall -Wextra -Werror ${extra_flags}
        ${cflags} "${SOURCE_DIR}/consumer.c" -o "${WORK_DIR}/consumer_c" ${libs}
        "-Wl,-rpath,${root_prefix}/${LIBDIR}")
    set(prefix_libdir "${root_prefix}/${LIBDIR}")
    run_consumer("${WORK_DIR}/consumer_c")
  endif()
  message(STATUS "Debian packages ${packages} of ${debver}: built, unpacked and used")

else()
  message(FATAL_ERROR "run.cmake: unknown MODE '${MODE}'")
endif()
