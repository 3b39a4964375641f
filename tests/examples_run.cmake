# The tutorials (examples/) run and say what they show: hysteresis for every
# preset (a start on the stable cycle kept, a small disturbance decaying or
# shrinking, the large cycle dying out below V_N), planes and lyapunov usage
# messages, lyapunov's pointer to the cycle tutorials.  Uses
# tests/cli/expect_exit.cmake (exit status and regular expressions).
if(NOT TARGET example_hysteresis OR NOT TARGET example_planes OR NOT TARGET example_lyapunov)
  return()
endif()

function(hunting_example_test name target expect)
  cmake_parse_arguments(T "" "STDOUT;STDERR" "ARGS" ${ARGN})
  add_test(NAME example_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT=${expect}
            "-DSTDOUT_REGEX=${T_STDOUT}" "-DSTDERR_REGEX=${T_STDERR}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake
            -- $<TARGET_FILE:${target}> ${T_ARGS})
  set_tests_properties(example_${name} PROPERTIES TIMEOUT 60 LABELS examples)
endfunction()

# lma-100k: V_N = 43.08 < 44.23 < V_H = 45.38.
hunting_example_test(hysteresis_100k example_hysteresis 0
  STDOUT "V_H = 45\\.376[0-9] m/s, V_N = 43\\.082[0-9] m/s.*\n   44\\.229  on the stable cycle +11\\.92[0-9]* +11\\.92[0-9]* +20  kept.*\n   44\\.229  straight running \\+ 0\\.5 mm +0\\.5000 +0\\.0[0-9]* +[0-9]+  decays\n   41\\.790  below V_N, from the cycle above +11\\.92[0-9]* +0\\.0[0-9]* +[0-9]+  decays"
  ARGS lma-100k)
hunting_example_test(hysteresis_200k example_hysteresis 0
  STDOUT "V_N = 40\\.011[0-9] m/s.*\n   40\\.060  on the stable cycle +11\\.71[0-9]* +11\\.71[0-9]* +20  kept.*\n   40\\.060  straight running \\+ 0\\.5 mm +0\\.5000 +0\\.[0-4][0-9]* +[0-9]+  (decays|still shrinking).*below V_N.*  decays"
  ARGS lma-200k)
# lma-50k: two stable windows below V_H, the period-doubling gap between them.
hunting_example_test(hysteresis_50k example_hysteresis 0
  STDOUT "windows of the cycle branch below V_H .m/s.: .33\\.881[0-9], 33\\.897[0-9]. .52\\.440[0-9], 86\\.899[0-9].\n.*\n   33\\.889  on the stable cycle[^\n]*kept.*on the UNSTABLE cycle .a gap.[^\n]*decays\n   69\\.670  on the stable cycle[^\n]*kept.*below V_N[^\n]*decays"
  ARGS lma-50k)
hunting_example_test(hysteresis_usage example_hysteresis 2 STDERR "^Usage: .*hysteresis .PRESET." ARGS -x)
hunting_example_test(planes_help example_planes 0 STDOUT "^Usage: .*planes .DIR." ARGS --help)
hunting_example_test(planes_bad_option example_planes 2 STDERR "^Usage: .*planes .DIR." ARGS -q)
hunting_example_test(lyapunov_help example_lyapunov 0 STDOUT "^Usage: .*lyapunov .PRESET." ARGS --help)
hunting_example_test(lyapunov_text example_lyapunov 0 STDOUT "continued: tutorial 6 .\\./cycles. does it"
  ARGS lma-100k)
# The README's snippet (examples/readme.c) prints what the README says it
# prints; the numbers are the golden ones (tests/golden: V_H 45.37626627...,
# l1 -3.8157e-05, V_N 43.08201158).
if(TARGET example_readme)
  hunting_example_test(readme example_readme 0
    STDOUT "^V_H = 45\\.3763 m/s, l1 = -3\\.816e-05 \\(supercritical\\)\nV_N = 43\\.0820 m/s \\(fold, cycle amplitude 11\\.73 mm\\)\n$")
endif()
