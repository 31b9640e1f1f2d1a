# flexvlm_ccx: CalculiX shell solver behind fv_structure_solver (deck writer,
# runner, .dat reader). Kept out of libflexvlm because it runs an external
# program. flexvlm-ccx (the DDS client program) links it with flexvlm_client.
add_library(flexvlm_ccx STATIC
  ccx_deck.c
  ccx_job.c
  ccx_run.c
  ccx_dat.c
  ccx_sta.c
  ccx_structure.c
  ccx_inp.c
  ccx_model.c)
target_include_directories(flexvlm_ccx PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexvlm_ccx PUBLIC flexvlm m)

# flexvlm-ccx: the CalculiX structural client of flexvlm-server (DDS).
# clients/common is added after this folder (alphabetical), so test for its
# folder rather than its target; the target is resolved at generate time.
if(FLEXVLM_WITH_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../common/CMakeLists.txt)
  add_executable(flexvlm_ccx_client ccx_main.c)
  set_target_properties(flexvlm_ccx_client PROPERTIES OUTPUT_NAME flexvlm-ccx)
  target_link_libraries(flexvlm_ccx_client PRIVATE flexvlm_ccx flexvlm_cosim)
  install(TARGETS flexvlm_ccx_client RUNTIME DESTINATION bin)
endif()
