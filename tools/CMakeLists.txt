# The `hunting` command-line tool (target hunting_cli, installed elsewhere
# when the target exists).  Its pictures are drawn with cairo (SVG, PNG and
# PDF from one drawing code; Debian libcairo2-dev); the library itself does
# not depend on cairo.
# Its JSON (output, and model files read with --model) goes through jansson
# (Debian libjansson-dev), user models (--system) are loaded with dlopen.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo fontconfig)
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET GLOBAL jansson)
add_executable(hunting_cli hunting.c cli_model.c cli_hopf.c cli_cycles.c cli_simulate.c cli_twopar.c cli_foldcurve.c
  cli_output.c cli_plot.c cli_conicity.c json.c plugin.c cli_user.c model_file.c
  input_check.c csv.c cli_lambda.c progress.c cli_life.c)
target_link_libraries(hunting_cli PRIVATE hunting PkgConfig::CAIRO PkgConfig::JANSSON
  ${CMAKE_DL_LIBS} m)
set_target_properties(hunting_cli PROPERTIES OUTPUT_NAME hunting)
