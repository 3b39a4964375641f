# Tests of `hunting life` (tools/cli_life.c).
if(NOT TARGET hunting_cli)
  return()
endif()
include(${CMAKE_CURRENT_LIST_DIR}/cli/add_test.cmake)
set(_d ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli_life_same_as_cycles
  COMMAND ${CMAKE_COMMAND} -DHUNTING=$<TARGET_FILE:hunting_cli>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/life/same_as_cycles.cmake)
set_tests_properties(cli_life_same_as_cycles PROPERTIES TIMEOUT 120 LABELS cli)
hunting_cli_add_test(life_help 0 STDOUT "--series MILEAGE_KM:SOURCE.*--operating-speed" ARGS life --help)
# A constant conicity series: V_H of MODEL.md's closed form (0.1 -> 81.9576,
# 0.2 -> 53.7691 m/s); no operating speed: null mileages.
hunting_cli_add_test(life_constant 0
  STDOUT "\"mileage_km\": 0, \"source\": \"constant:0.1\", \"hopf_speed\": 81\\.957.*\"mileage_km\": 100000, \"source\": \"constant:0.2\", \"hopf_speed\": 53\\.769.*\"reprofile_at_km\": \\{\"by_hopf_speed\": null, \"by_nonlinear_critical_speed\": null\\}"
  ARGS life --series 0:constant:0.1 --series 100000:constant:0.2 --flange none --format json)
hunting_cli_add_test(life_csv 0 STDOUT "^mileage_km,hopf_speed,l1,type,nonlinear_critical_speed,hysteresis_from,hysteresis_to\n0,81\\.957"
  ARGS life --series 0:constant:0.1 --flange none --format csv)
hunting_cli_add_test(life_delta_r_direct 0 STDOUT "\"hopf_speed\": 140\\.908.*\"way\": \"direct\""
  ARGS life --series 0:delta-r:${_d}/delta_r_linear.csv --conicity-option way=direct --format json)
hunting_cli_add_test(life_no_series 2 STDERR "give at least one --series" ARGS life)
hunting_cli_add_test(life_bad_series 2 STDERR "is not MILEAGE_KM:SOURCE" ARGS life --series lma-50k)
hunting_cli_add_test(life_unsorted 2 STDERR "the mileages must increase"
  ARGS life --series 10:constant:0.1 --series 5:constant:0.2 --flange none)
hunting_cli_add_test(life_margin_alone 2 STDERR "--margin needs --operating-speed"
  ARGS life --series 0:lma-100k --margin 2)
hunting_cli_add_test(life_unknown_preset 2 STDERR "unknown preset \"lma-1k\""
  ARGS life --series 0:lma-1k)
# Pictures (hunting_cli_add_picture_test of tests/cli.cmake, globbed before
# this file): the service-life chart, the conicity charts.
if(COMMAND hunting_cli_add_picture_test)
  hunting_cli_add_picture_test(life_plot_png life.png LAYOUT life_layout.csv MIN_LABELS 1
    MIN_CURVES 2 ARGS life --series 0:constant:0.1 --series 100000:constant:0.2 --flange none
    --operating-speed 60)
  hunting_cli_add_picture_test(conicity_plot_svg conicity.svg
    ARGS conicity --wheel s1002 --rail 60e1 --amplitudes 1:6:1)
  hunting_cli_add_picture_test(conicity_lambda_plot_pdf conicity_lambda.pdf
    ARGS conicity --preset lma-200k)
endif()
# The lam(y) table of a model source: constant:0.2 is 0.2 with slope 0.
hunting_cli_add_test(conicity_lambda_constant 0
  STDOUT "^y_mm,lambda,dlambda_dy_per_mm\n-1,0\\.2000000000000000[0-9],0\n0,0\\.2[0-9]*,0\n1,0\\.2[0-9]*,0\n$"
  ARGS conicity --conicity constant:0.2 --amplitudes 1:1:1 --format csv)
# lma-100k: lam(0) = 0.2710 (MODEL.md)
hunting_cli_add_test(conicity_lambda_preset 0 STDOUT "\n +0\\.0000 +0\\.27095"
  ARGS conicity --preset lma-100k --amplitudes 1:1:1)
hunting_cli_add_test(conicity_lambda_and_profiles 2 STDERR "not both"
  ARGS conicity --preset lma-100k --wheel s1002)
