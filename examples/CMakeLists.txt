# Tutorial programs: one executable per file, named after the file
# (./build/examples/table2 is the headline analysis of the README).
set(HUNTING_EXAMPLES
  eigenvalues
  table2
  lyapunov
  conicity_table
  brusselator
  cycles
  hysteresis
  planes
  readme
)

foreach(name ${HUNTING_EXAMPLES})
  add_executable(example_${name} ${name}.c)
  target_link_libraries(example_${name} PRIVATE hunting m)
  set_target_properties(example_${name} PROPERTIES OUTPUT_NAME ${name})
endforeach()

# conicity_table reads examples/data/lma-100k-table.csv from the source tree
# unless a path is given on its command line.
target_compile_definitions(example_conicity_table PRIVATE
  HUNTING_EXAMPLES_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# planes draws its pictures (docs/planes/) with the hunting tool's plot code
# (cairo).
if(NOT TARGET PkgConfig::CAIRO)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo fontconfig)
endif()
target_sources(example_planes PRIVATE
  ${PROJECT_SOURCE_DIR}/tools/cli_plot.c ${PROJECT_SOURCE_DIR}/tools/cli_output.c)
target_include_directories(example_planes PRIVATE ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(example_planes PRIVATE PkgConfig::CAIRO)
