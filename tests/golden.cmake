# Golden answer files (tests/golden/*.json, see tests/golden/README.md): the
# expected numbers of `hunting hopf`, `cycles`, `hopf-curve`, `critical-line`
# and of the table2 figures for the presets, each from an independent oracle
# (tests/golden/oracle/, run offline; never libhunting's own output).  One
# ctest per case, golden_<case>, compares the tool's JSON field by field.
if(NOT TARGET hunting_cli)
  return()
endif()
file(GLOB HUNTING_GOLDEN_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.json)
foreach(gfile IN LISTS HUNTING_GOLDEN_FILES)
  file(READ ${gfile} gjson)
  string(JSON ncases LENGTH "${gjson}" cases)
  math(EXPR glast "${ncases} - 1")
  foreach(i RANGE ${glast})
    string(JSON gname GET "${gjson}" cases ${i} name)
    add_test(NAME golden_${gname}
      COMMAND ${CMAKE_COMMAND} -DGOLDEN=${gfile} -DCASE=${gname}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_check.cmake
              -- $<TARGET_FILE:hunting_cli>)
    set_tests_properties(golden_${gname} PROPERTIES TIMEOUT 60 LABELS golden)
  endforeach()
endforeach()

# The checker can fail: every case of selftest/wrong.json is wrong on purpose
# (a V_H 1e-9 off, the wrong type, a missing point, a number that is not null).
foreach(gname speed_off_by_1e-9 wrong_type missing_field not_null)
  add_test(NAME golden_selftest_${gname}
    COMMAND ${CMAKE_COMMAND} -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/selftest/wrong.json
            -DCASE=${gname} -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_check.cmake
            -- $<TARGET_FILE:hunting_cli>)
  set_tests_properties(golden_selftest_${gname} PROPERTIES WILL_FAIL TRUE TIMEOUT 60 LABELS golden)
endforeach()

# examples/table2: its rows must show the oracle values of hopf.json and
# cycles_P.json, formatted with table2's own printf formats
# (tests/golden/oracle/make_table2_golden.py writes the expected rows).
if(TARGET example_table2 AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/golden/table2/expected.json)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/golden/table2/expected.json t2json)
  string(JSON t2n LENGTH "${t2json}" stdout_regex_in_order)
  math(EXPR t2last "${t2n} - 1")
  set(t2regex "")
  foreach(i RANGE ${t2last})
    string(JSON r GET "${t2json}" stdout_regex_in_order ${i})
    if(i EQUAL 0)
      set(t2regex "${r}")
    else()
      string(APPEND t2regex ".*${r}")
    endif()
  endforeach()
  add_test(NAME golden_table2
    COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DSTDOUT_REGEX=${t2regex}" "-DSTDERR_REGEX="
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake
            -- $<TARGET_FILE:example_table2>)
  set_tests_properties(golden_table2 PROPERTIES TIMEOUT 60 LABELS golden)
endif()
