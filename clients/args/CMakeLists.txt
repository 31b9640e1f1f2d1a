# flexvlm_args: the command-line parser every flexvlm program shares
# (fvargs.h) and the coupling overrides table (coupling_opts.h). No DDS, so
# the `flexvlm` command links it in builds without DDS too.
add_library(flexvlm_args STATIC fvargs.c coupling_opts.c report.c load_case_report.c
  load_case_expand.c case_start.c analysis_args.c)
target_include_directories(flexvlm_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexvlm_args PUBLIC flexvlm flexvlm_plot m)
