# null_coverage: every public function is exercised by tests/test_null.c
# (tests/null/coverage.cmake), the test that passes NULL for each handle and
# required pointer and expects HUNTING_ENULL.
add_test(NAME null_coverage
  COMMAND ${CMAKE_COMMAND}
          "-DHEADERS_DIR=${PROJECT_SOURCE_DIR}/include/hunting"
          "-DTEST_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/test_null.c"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/null/coverage.cmake")
set_tests_properties(null_coverage PROPERTIES LABELS "abi" TIMEOUT 30)
