find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# One cmocka executable per test_*.c, linked white-box against the library
# objects so internal headers are reachable too.
file(GLOB HUNTING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${HUNTING_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE hunting_objects PkgConfig::CMOCKA)
  target_compile_definitions(${name} PRIVATE
    HUNTING_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HUNTING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 120)
endforeach()

# Further test groups (consumers of the installed tree, the CLI, headers).
file(GLOB HUNTING_TEST_MODULES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(mod ${HUNTING_TEST_MODULES})
  include(${mod})
endforeach()
