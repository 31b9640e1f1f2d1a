# flexvlm_run: the in-process runs of `flexvlm solve / coupled / flutter` as
# library calls (flexvlm_run.h), for the language bindings. Its archive is
# part of libflexvlm.so (sdk/CMakeLists.txt), exporting the fv_run_*
# functions of flexvlm_run.h. cli_structure.c is the in-process choice of
# structure: CalculiX when the flexvlm_ccx library is part of the build
# (clients/ccx is configured before this folder).
add_library(flexvlm_run STATIC run_case.c run_coupled.c run_flutter.c cli_structure.c)
target_include_directories(flexvlm_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexvlm_run PUBLIC flexvlm flexvlm_flutter)
if(TARGET flexvlm_ccx)
  target_link_libraries(flexvlm_run PUBLIC flexvlm_ccx)
  target_compile_definitions(flexvlm_run PRIVATE FLEXVLM_HAVE_CCX=1)
endif()
