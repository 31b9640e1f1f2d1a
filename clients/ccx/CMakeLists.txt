# flexvlm_ccx: CalculiX shell solver behind fv_structure_solver (deck writer,
# runner, .dat reader). Kept out of libflexvlm because it runs an external
# program; the DDS executable flexvlm-ccx is added here once the client
# library and the coupling loop exist.
add_library(flexvlm_ccx STATIC
  ccx_deck.c
  ccx_job.c
  ccx_run.c
  ccx_dat.c
  ccx_structure.c)
target_include_directories(flexvlm_ccx PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexvlm_ccx PUBLIC flexvlm m)
