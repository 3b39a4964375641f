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
