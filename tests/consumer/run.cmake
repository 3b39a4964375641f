# Driver of the consumer tests (tests/consumer.cmake), run with cmake -P.
#
#   -DMODE=install          install BUILD_DIR into PREFIX (fresh) and check the layout
#   -DMODE=pkgconfig-cc     compile consumer.c/.cpp with `cc $(pkg-config --cflags --libs hunting)`
#   -DMODE=pkgconfig-cmake  build the consumer project with pkg_check_modules
#   -DMODE=config-cmake     build the consumer project with find_package(hunting CONFIG),
#                           then probe the version compatibility rules
#
# Other variables: PREFIX, WORK_DIR, SOURCE_DIR (tests/consumer), EXPECT_VERSION,
# LIBDIR / INCLUDEDIR / BINDIR / PCDIR / CMAKEPKGDIR (relative install dirs), C_COMPILER, CXX_COMPILER,
# PKG_CONFIG, GENERATOR, MAKE_PROGRAM, EXTRA_FLAGS (e.g. the sanitizer flags the
# library was built with; the consumers must use them too), LDD (optional),
# and for MODE=install: BUILD_DIR, CONFIG, HAVE_CLI.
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

# Run a consumer program and check what it printed.
function(run_consumer exe)
  run("run ${exe}" COMMAND "${exe}" OUTPUT_VAR out)
  foreach(line "run-time version ${EXPECT_VERSION} " "vehicle m = 1780" "consumer OK")
    string(FIND "${out}" "${line}" at)
    if(at LESS 0)
      message(FATAL_ERROR "${exe}: output lacks '${line}'")
    endif()
  endforeach()
  # The program must have loaded the installed library, not the build tree's.
  if(LDD)
    run("ldd ${exe}" QUIET COMMAND "${LDD}" "${exe}" OUTPUT_VAR deps)
    string(REGEX MATCH "libhunting\\.so\\.[0-9]+ => ([^ \n]+)" m "${deps}")
    get_filename_component(loaded "${CMAKE_MATCH_1}" REALPATH)
    get_filename_component(want "${prefix_libdir}" REALPATH)
    get_filename_component(loaded_dir "${loaded}" DIRECTORY)
    if(NOT loaded_dir STREQUAL want)
      message(FATAL_ERROR "${exe} loads libhunting from '${CMAKE_MATCH_1}', not from ${want}")
    endif()
    message(STATUS "${exe} loads ${loaded}")
  endif()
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

  # Library and its symlink chain: .so -> .so.MAJOR -> .so.VERSION
  string(REGEX MATCH "^[0-9]+" major "${EXPECT_VERSION}")
  must_exist("${prefix_libdir}/libhunting.so.${EXPECT_VERSION}")
  must_be_symlink("${prefix_libdir}/libhunting.so.${major}" "libhunting.so.${EXPECT_VERSION}")
  must_be_symlink("${prefix_libdir}/libhunting.so" "libhunting.so.${major}")

  # Packages.
  must_exist("${prefix_pcdir}/hunting.pc")
  foreach(f huntingConfig.cmake huntingConfigVersion.cmake huntingTargets.cmake)
    must_exist("${PREFIX}/${CMAKEPKGDIR}/${f}")
  endforeach()
  file(STRINGS "${prefix_pcdir}/hunting.pc" pc_prefix REGEX "^prefix=")
  if(NOT pc_prefix STREQUAL "prefix=${PREFIX}")
    message(FATAL_ERROR "hunting.pc has '${pc_prefix}', expected 'prefix=${PREFIX}'")
  endif()
  file(READ "${PREFIX}/${CMAKEPKGDIR}/huntingTargets.cmake" targets)
  if(targets MATCHES "PkgConfig::")
    message(FATAL_ERROR "huntingTargets.cmake references pkg-config imported targets")
  endif()

  # The command-line tool, when the build has it; it must run from the prefix
  # (RUNPATH $ORIGIN/../<libdir>) and report the same version.
  if(HAVE_CLI)
    must_exist("${PREFIX}/${BINDIR}/hunting")
    run("installed CLI" COMMAND "${PREFIX}/${BINDIR}/hunting" --version OUTPUT_VAR cli_out)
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

  if(MODE STREQUAL "config-cmake")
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

else()
  message(FATAL_ERROR "run.cmake: unknown MODE '${MODE}'")
endif()
