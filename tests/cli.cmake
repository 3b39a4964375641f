# Tests of the `hunting` command-line tool (tools/), run by ctest against the
# built binary.  Each test runs tests/cli/expect_exit.cmake, which checks the
# exact exit status (0 success, 1 numerical failure, 2 usage/input error) and
# matches stdout / stderr against CMake regular expressions.
#
# Keep '[' and ']' balanced inside each regex: CMake does not split a list at
# ';' inside unbalanced square brackets, so a lone "\\[" would swallow the
# arguments after it.  Use '.' for a lone bracket.
if(NOT TARGET hunting_cli)
  return()
endif()

set(HUNTING_CLI_TEST_DIR ${CMAKE_CURRENT_LIST_DIR}/cli)

# hunting_cli_add_test(NAME EXPECTED_STATUS [STDOUT re] [STDERR re] ARGS arg...)
function(hunting_cli_add_test name expect)
  cmake_parse_arguments(T "" "STDOUT;STDERR" "ARGS" ${ARGN})
  add_test(NAME cli_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT=${expect}
            "-DSTDOUT_REGEX=${T_STDOUT}" "-DSTDERR_REGEX=${T_STDERR}"
            -P ${HUNTING_CLI_TEST_DIR}/expect_exit.cmake
            -- $<TARGET_FILE:hunting_cli> ${T_ARGS})
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 60 LABELS cli)
endfunction()

# --- success -------------------------------------------------------------
hunting_cli_add_test(version 0 STDOUT "^hunting ${PROJECT_VERSION}" ARGS --version)
hunting_cli_add_test(help 0 STDOUT "Usage: hunting COMMAND.*hopf.*eig" ARGS --help)
hunting_cli_add_test(hopf_help 0 STDOUT "--vmin.*--vmax.*lma-100k" ARGS hopf --help)
hunting_cli_add_test(eig_help 0 STDOUT "--speed" ARGS eig --help)

# The headline: the 100,000 km wheel loses straight-running stability at
# V_H = 45.38 m/s (paper: 45.37), omega near 39.87 rad/s.
hunting_cli_add_test(hopf_json 0
  STDOUT "\"hopf\": .\n +.\"speed\": 45\\.3[78].*\"omega\": 39\\.8.*\"type\": \"(sub|super)critical\""
  ARGS hopf --preset lma-100k --format json)
hunting_cli_add_test(hopf_default_text 0
  STDOUT "V_H \\[m/s\\].* 45\\.3[78]"
  ARGS hopf)
hunting_cli_add_test(hopf_csv 0
  STDOUT "^speed,omega,frequency_hz,l1,c1_real,type,unstable_count,amplitude_y_mm_per_sqrt_mps,amplitude_side\n45\\.3[78]"
  ARGS hopf --format csv)
hunting_cli_add_test(hopf_50k 0 STDOUT "\n86\\.(89|90)" ARGS hopf --preset lma-50k --format csv)
hunting_cli_add_test(hopf_200k 0 STDOUT "\n40\\.1" ARGS hopf --preset=lma-200k --format=csv)
# Constant conicity 0.2: Routh-Hurwitz closed form 53.7691 m/s (MODEL.md).
hunting_cli_add_test(hopf_constant 0 STDOUT "\n53\\.769"
  ARGS hopf --conicity constant:0.2 --format csv)
hunting_cli_add_test(hopf_flange_none 0 STDOUT "\n45\\.3[78]"
  ARGS hopf --flange none --format csv)
hunting_cli_add_test(hopf_set 0 STDOUT "\"m\": 1780,.*\"lam_scale\": 1\n"
  ARGS hopf --set m=1780 --set lam_scale=1 --format json)
# No Hopf point in range is a success.
hunting_cli_add_test(hopf_none_json 0 STDOUT "\"hopf\": \\[\\]"
  ARGS hopf --vmin 5 --vmax 20 --format json)
hunting_cli_add_test(hopf_none_text 0 STDOUT "No Hopf point in range"
  ARGS hopf --vmin 5 --vmax 20)
hunting_cli_add_test(eig_json 0 STDOUT "\"speed\": 40,.*\"eigenvalues\": .\n +.\"re\":.*\"re\":.*\"im\":"
  ARGS eig --speed 40 --format json)
hunting_cli_add_test(eig_stable 0 STDOUT "\nstable" ARGS eig --speed 40)
hunting_cli_add_test(eig_unstable 0 STDOUT "\nunstable" ARGS eig --speed 50)
hunting_cli_add_test(eig_csv 0 STDOUT "^re,im\n" ARGS eig --speed 40 --format csv)

# --- usage and input errors: status 2, stderr names the culprit -----------
hunting_cli_add_test(no_arguments 2 STDERR "Usage")
hunting_cli_add_test(unknown_command 2 STDERR "frobnicate" ARGS frobnicate)
hunting_cli_add_test(unknown_option 2 STDERR "--bogus" ARGS hopf --bogus)
hunting_cli_add_test(vmin_abc 2 STDERR "--vmin: \"abc\" is not a number" ARGS hopf --vmin abc)
hunting_cli_add_test(vmin_trailing 2 STDERR "--vmin: \"12abc\"" ARGS hopf --vmin 12abc)
hunting_cli_add_test(vmin_empty 2 STDERR "--vmin" ARGS hopf --vmin=)
hunting_cli_add_test(vmin_nan 2 STDERR "--vmin: \"nan\"" ARGS hopf --vmin nan)
hunting_cli_add_test(vmax_inf 2 STDERR "--vmax: \"inf\"" ARGS hopf --vmax inf)
hunting_cli_add_test(vmin_missing 2 STDERR "--vmin: missing value" ARGS hopf --vmin)
hunting_cli_add_test(vmin_negative 2 STDERR "--vmin" ARGS hopf --vmin -5)
hunting_cli_add_test(vmax_below_vmin 2 STDERR "--vmax" ARGS hopf --vmin 50 --vmax 10)
hunting_cli_add_test(unknown_preset 2 STDERR "--preset: unknown preset \"lma-999k\""
  ARGS hopf --preset lma-999k)
hunting_cli_add_test(missing_table 2 STDERR "--conicity.*/nonexistent/table\\.csv"
  ARGS hopf --conicity table:/nonexistent/table.csv)
hunting_cli_add_test(missing_gaussian 2 STDERR "--conicity"
  ARGS hopf --conicity gaussian:/nonexistent/fit.txt)
hunting_cli_add_test(conicity_malformed 2 STDERR "--conicity" ARGS hopf --conicity wobbly)
hunting_cli_add_test(conicity_empty 2 STDERR "--conicity" ARGS hopf --conicity table:)
hunting_cli_add_test(conicity_constant_bad 2 STDERR "--conicity: \"x\" is not a number"
  ARGS hopf --conicity constant:x)
hunting_cli_add_test(conicity_constant_negative 2 STDERR "--conicity"
  ARGS hopf --conicity constant:-0.1)
hunting_cli_add_test(conicity_twice 2 STDERR "--conicity"
  ARGS hopf --preset lma-50k --conicity constant:0.1)
hunting_cli_add_test(set_negative_mass 2 STDERR "--set m=-5" ARGS hopf --set m=-5)
hunting_cli_add_test(set_unknown 2 STDERR "--set.*unknown parameter" ARGS hopf --set mass=1)
hunting_cli_add_test(set_no_equals 2 STDERR "--set" ARGS hopf --set m)
hunting_cli_add_test(set_bad_number 2 STDERR "--set: \"1e\" is not a number" ARGS hopf --set m=1e)
hunting_cli_add_test(set_lam_scale_negative 2 STDERR "--set lam_scale=-1"
  ARGS hopf --set lam_scale=-1)
hunting_cli_add_test(unknown_flange 2 STDERR "--flange: unknown flange law \"bumper\""
  ARGS hopf --flange bumper)
hunting_cli_add_test(unknown_format 2 STDERR "--format" ARGS hopf --format xml)
hunting_cli_add_test(eig_no_speed 2 STDERR "--speed" ARGS eig)
hunting_cli_add_test(eig_speed_abc 2 STDERR "--speed: \"abc\"" ARGS eig --speed abc)
hunting_cli_add_test(eig_speed_zero 2 STDERR "--speed" ARGS eig --speed 0)
hunting_cli_add_test(eig_rejects_vmin 2 STDERR "--vmin" ARGS eig --speed 40 --vmin 5)
hunting_cli_add_test(hopf_rejects_speed 2 STDERR "--speed" ARGS hopf --speed 40)

# --- JSON validity (optional: only when python3 is around) ----------------
find_program(HUNTING_PYTHON3 NAMES python3)
if(HUNTING_PYTHON3)
  function(hunting_cli_add_json_test name)
    add_test(NAME cli_json_valid_${name}
      COMMAND ${CMAKE_COMMAND} -DPYTHON=${HUNTING_PYTHON3}
              -P ${HUNTING_CLI_TEST_DIR}/json_check.cmake
              -- $<TARGET_FILE:hunting_cli> ${ARGN})
    set_tests_properties(cli_json_valid_${name} PROPERTIES TIMEOUT 60 LABELS cli)
  endfunction()
  hunting_cli_add_json_test(hopf hopf --format json)
  hunting_cli_add_json_test(hopf_50k hopf --preset lma-50k --format json)
  hunting_cli_add_json_test(hopf_empty hopf --vmin 5 --vmax 20 --format json)
  hunting_cli_add_json_test(eig eig --speed 40 --format json)
endif()
