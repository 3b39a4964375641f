# Tests of `hunting conicity` (tools/cli_conicity.c).  hunting_cli_add_test
# comes from tests/cli/add_test.cmake, included here so these tests do not
# depend on the order tests/*.cmake are globbed in.
if(NOT TARGET hunting_cli)
  return()
endif()
include(${CMAKE_CURRENT_LIST_DIR}/cli/add_test.cmake)
set(_d ${CMAKE_CURRENT_SOURCE_DIR}/data)
hunting_cli_add_test(conicity_help 0 STDOUT "--wheel.*--delta-r.*--amplitudes" ARGS conicity --help)
# A linear Delta r = 2 gamma y gives tan gamma_e = gamma = 0.05 by every method.
hunting_cli_add_test(conicity_delta_r_klingel 0 STDOUT "^amplitude_mm,tan_gamma_e\n1,0\\.(04999999999|0500000000)"
  ARGS conicity --delta-r ${_d}/delta_r_linear.csv --amplitudes 1:3:1 --format csv)
hunting_cli_add_test(conicity_delta_r_harmonic 0 STDOUT "\"at_3mm\": 0\\.0500000000000.*\"nonlinearity_parameter\": "
  ARGS conicity --delta-r ${_d}/delta_r_linear.csv --method harmonic --format json)
hunting_cli_add_test(conicity_delta_r_regression 0 STDOUT "tan gamma_e at 3 mm: 0\\.05000"
  ARGS conicity --delta-r ${_d}/delta_r_linear.csv --method regression)
# The built-in pair: a JSON document with the Delta r table and flags.
hunting_cli_add_test(conicity_profiles_json 0
  STDOUT "\"source\": \"profiles\".*\"equivalent_conicity\": .*\"at_3mm\": 0\\.[0-9]+.*\"delta_r\": .*\"flags\": \"[a-z]"
  ARGS conicity --wheel s1002 --rail 60e1 --inclination 1:40 --gauge 1435 --flange-back 1360
       --amplitudes 1:5:1 --format json)
hunting_cli_add_test(conicity_profiles_text 0 STDOUT "flange contact from"
  ARGS conicity --wheel s1002 --rail 60e1 --roll-free --amplitudes 2:4:1)
hunting_cli_add_test(conicity_rail_part 0 STDOUT "tan gamma_e at 3 mm"
  ARGS conicity --wheel s1002 --rail 60e1 --rail-part 60e1:5:-0.5 --amplitudes 2:4:1)
# Errors: usage (2) with a message naming the cause.
hunting_cli_add_test(conicity_no_source 2 STDERR "give --wheel and --rail, or --delta-r"
  ARGS conicity)
hunting_cli_add_test(conicity_unsorted 2 STDERR "profile_unsorted.csv:4:.*not greater"
  ARGS conicity --wheel s1002 --rail ${_d}/profile_unsorted.csv)
hunting_cli_add_test(conicity_wrong_kind 2 STDERR "--wheel: \"60e1\" is a rail profile"
  ARGS conicity --wheel 60e1 --rail 60e1)
hunting_cli_add_test(conicity_amplitude_range 2 STDERR "does not fit in the Delta r range"
  ARGS conicity --delta-r ${_d}/delta_r_linear.csv --amplitudes 1:25:1)
hunting_cli_add_test(conicity_bad_method 2 STDERR "unknown method"
  ARGS conicity --delta-r ${_d}/delta_r_linear.csv --method foo)
hunting_cli_add_test(conicity_never_touches 2 STDERR "never touches"
  ARGS conicity --wheel s1002 --rail 60e1 --flange-back 1900)
hunting_cli_add_test(conicity_not_an_option 2 STDERR "--wheel is not an option of 'hopf'"
  ARGS hopf --wheel s1002)
# Conicity sources of the model commands.  Delta r = 2 (0.05) y is the
# constant conicity 0.05: MODEL.md's closed form V_H = 140.9088 m/s.
hunting_cli_add_test(hopf_delta_r 0 STDOUT "\n140\\.908"
  ARGS hopf --conicity delta-r:${_d}/delta_r_linear.csv --format csv)
hunting_cli_add_test(hopf_profiles 0 STDOUT "\"hopf\": .\n +.\"speed\": [0-9].*\"conicity\": \"profiles:s1002,60e1\""
  ARGS hopf --conicity profiles:s1002,60e1 --format json)
hunting_cli_add_test(hopf_profiles_bad 2 STDERR "is not profiles:WHEEL,RAIL"
  ARGS hopf --conicity profiles:s1002)
hunting_cli_add_test(hopf_delta_r_harmonic 0 STDOUT "\n140\\.908"
  ARGS hopf --conicity delta-r:${_d}/delta_r_linear.csv --conicity-option method=harmonic
       --conicity-option smoothing=0 --format csv)
hunting_cli_add_test(hopf_conicity_option_unknown 2 STDERR "unknown key \"foo\""
  ARGS hopf --conicity profiles:s1002,60e1 --conicity-option foo=1)
hunting_cli_add_test(hopf_conicity_option_misplaced 2 STDERR "applies to the delta-r: and profiles:"
  ARGS hopf --preset lma-50k --conicity-option roll=0)
# The two ways into the model (geometry.h).  A Delta r table has no contact
# angles: the direct way is then the paper's for a linear Delta r (V_H of
# MODEL.md's closed form, 140.9088 m/s for 0.05).
hunting_cli_add_test(hopf_delta_r_direct 0 STDOUT "\n140\\.908"
  ARGS hopf --conicity delta-r:${_d}/delta_r_linear.csv --conicity-option way=direct --format csv)
# Profiles: the way and the smoothing length are reported, and the flange law
# is none because the geometry covers flange contact (unless --flange says).
hunting_cli_add_test(hopf_profiles_direct 0
  STDOUT "\"way\": \"direct\",\n +\"smoothing_mm\": 0\\.25,\n +\"flange\": \"none\",\n +\"flange_note\": \"the profile geometry covers flange contact\""
  ARGS hopf --conicity profiles:s1002,60e1 --conicity-option way=direct
       --conicity-option smoothing=0.25 --format json)
hunting_cli_add_test(hopf_profiles_flange_given 0 STDOUT "paper way, smoothing length 0\\.5 mm\\), flange exponential"
  ARGS hopf --conicity profiles:s1002,60e1 --flange exponential)
hunting_cli_add_test(hopf_profiles_bad_way 2 STDERR "way: \"sideways\" is not paper or direct"
  ARGS hopf --conicity profiles:s1002,60e1 --conicity-option way=sideways)
hunting_cli_add_test(hopf_profiles_bad_smoothing 2 STDERR "smoothing_mm = 3 must be in \\[0, 2\\]"
  ARGS hopf --conicity profiles:s1002,60e1 --conicity-option smoothing=3)
