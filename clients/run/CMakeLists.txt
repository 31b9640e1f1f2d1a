# flexvlm_run: the in-process runs of `flexvlm solve / coupled / flutter` as
# library calls (flexvlm_run.h), for the language bindings. Its archive is
# part of libflexvlm.so (sdk/CMakeLists.txt), exporting the fv_run_*
# functions of flexvlm_run.h.
add_library(flexvlm_run STATIC run_case.c run_coupled.c run_flutter.c)
target_include_directories(flexvlm_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexvlm_run PUBLIC flexvlm flexvlm_flutter)
