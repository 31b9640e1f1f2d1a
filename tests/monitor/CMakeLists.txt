# flexvlm-monitor with a real server and a real publishing client.
fv_add_test(test_monitor test_monitor.c LIBS fvs_test_driver LABELS "monitor;server" TIMEOUT 120)
target_compile_definitions(test_monitor PRIVATE FLEXVLM_MONITOR_EXE="$<TARGET_FILE:flexvlm_monitor>")
add_dependencies(test_monitor flexvlm-server flexvlm_monitor)
