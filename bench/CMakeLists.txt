# Benchmarks: print figures, assert nothing on time (see bench_server.c).
add_executable(bench_mapping bench_mapping.c)
target_link_libraries(bench_mapping PRIVATE flexvlm)
if(FLEXVLM_WITH_DDS)
  add_executable(bench_server bench_server.c)
  target_link_libraries(bench_server PRIVATE flexvlm_client)
  target_compile_definitions(bench_server PRIVATE FVS_SERVER_EXE="$<TARGET_FILE:flexvlm-server>")
  add_dependencies(bench_server flexvlm-server)
endif()
