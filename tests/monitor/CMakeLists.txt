# flexvlm-monitor with a real server and a real publishing client.
fv_add_test(test_monitor test_monitor.c LIBS fvs_test_driver LABELS "monitor;server" TIMEOUT 120)
target_compile_definitions(test_monitor PRIVATE FLEXVLM_MONITOR_EXE="$<TARGET_FILE:flexvlm_monitor>")
add_dependencies(test_monitor flexvlm-server flexvlm_monitor)

# The plots alone, from runs built in the test (no server).
fv_add_test(test_monitor_plot test_monitor_plot.c ${PROJECT_SOURCE_DIR}/clients/monitor/monitor_runs.c
  ${PROJECT_SOURCE_DIR}/clients/monitor/monitor_plot.c LIBS flexvlm_client flexvlm_plot LABELS monitor TIMEOUT 60)
target_include_directories(test_monitor_plot PRIVATE ${PROJECT_SOURCE_DIR}/clients/monitor)
