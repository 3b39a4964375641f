# libFuzzer harnesses (HUNTING_FUZZ=ON, clang only): one executable per
# fuzz_*.c, linked against the library objects, which the top level builds
# with -fsanitize=fuzzer-no-link,address,undefined in this configuration.
# tools/fuzz-smoke.sh builds and runs them on the corpus in corpus/<name>/.
file(GLOB HUNTING_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.c)
foreach(src ${HUNTING_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib ${PROJECT_SOURCE_DIR}/tools)
  target_link_libraries(${name} PRIVATE hunting_objects)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE _GNU_SOURCE)
endforeach()
# the option parsers of the command-line tool: every tools/*.c but hunting.c,
# whose main() libFuzzer replaces (the cli_*.c commands and what they use: the
# JSON and CSV writers, model files, plugins, input checks, progress)
file(GLOB HUNTING_FUZZ_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/*.c)
list(REMOVE_ITEM HUNTING_FUZZ_CLI_SOURCES ${PROJECT_SOURCE_DIR}/tools/hunting.c)
target_sources(fuzz_cli_options PRIVATE ${HUNTING_FUZZ_CLI_SOURCES})
# cli_plot.c draws with cairo (as tools/CMakeLists.txt, which the fuzz build
# may leave out: HUNTING_BUILD_TOOLS=OFF in tools/fuzz-smoke.sh)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HUNTING_FUZZ_CAIRO REQUIRED IMPORTED_TARGET cairo fontconfig)
pkg_check_modules(HUNTING_FUZZ_JANSSON REQUIRED IMPORTED_TARGET jansson)
target_link_libraries(fuzz_cli_options PRIVATE PkgConfig::HUNTING_FUZZ_CAIRO
                      PkgConfig::HUNTING_FUZZ_JANSSON ${CMAKE_DL_LIBS} m)
add_custom_target(fuzz_all)
foreach(src ${HUNTING_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_dependencies(fuzz_all ${name})
endforeach()
