# flexvlm-monitor with a real server and a real publishing client.
fv_add_test(test_monitor test_monitor.c LIBS fvs_test_driver LABELS "monitor;server" TIMEOUT 120)
target_compile_definitions(test_monitor PRIVATE FLEXVLM_MONITOR_EXE="$<TARGET_FILE:flexvlm_monitor>")
add_dependencies(test_monitor flexvlm-server flexvlm_monitor)

# The plots alone, from runs built in the test (no server).
fv_add_test(test_monitor_plot test_monitor_plot.c ${PROJECT_SOURCE_DIR}/clients/monitor/monitor_runs.c
  ${PROJECT_SOURCE_DIR}/clients/monitor/monitor_plot.c LIBS flexvlm_client flexvlm_plot LABELS monitor TIMEOUT 60)
target_include_directories(test_monitor_plot PRIVATE ${PROJECT_SOURCE_DIR}/clients/monitor)

# The flutter sweep view: a real server, monitor and two publisher processes
# (the typical section's p-k sweep through fvc_flutter_progress), bad samples
# from a raw DDS writer.
add_executable(fvmon_flutter_publisher flutter_publisher.c)
target_link_libraries(fvmon_flutter_publisher PRIVATE fvs_test_driver fvtest_section)
target_include_directories(fvmon_flutter_publisher PRIVATE ${PROJECT_SOURCE_DIR}/tests/flutter)
fv_add_test(test_monitor_flutter test_monitor_flutter.c sweep_expect.c LIBS fvs_test_driver LABELS "monitor;server" TIMEOUT 60)
target_compile_definitions(test_monitor_flutter PRIVATE FLEXVLM_MONITOR_EXE="$<TARGET_FILE:flexvlm_monitor>"
  FLUTTER_PUBLISHER_EXE="$<TARGET_FILE:fvmon_flutter_publisher>")
add_dependencies(test_monitor_flutter flexvlm-server flexvlm_monitor fvmon_flutter_publisher)

# The real structural clients' sweeps: flexvlm-beam --flutter on the Goland
# wing (deformed + undeformed) and flexvlm-ccx --flutter on the CalculiX
# shell wing, seen by the monitor, against the clients' JSON.
fv_add_test(test_monitor_cosim_flutter test_monitor_cosim_flutter.c sweep_expect.c
  ${PROJECT_SOURCE_DIR}/tests/flutter/goland_case.c
  LIBS fvs_test_driver PkgConfig::CJSON LABELS "monitor;server;cosim;flutter;ccx" TIMEOUT 300)
target_compile_definitions(test_monitor_cosim_flutter PRIVATE FLEXVLM_MONITOR_EXE="$<TARGET_FILE:flexvlm_monitor>"
  FLEXVLM_BEAM_EXE="$<TARGET_FILE:flexvlm_beam_client>" FLEXVLM_CCX_EXE="$<TARGET_FILE:flexvlm_ccx_client>")
add_dependencies(test_monitor_cosim_flutter flexvlm-server flexvlm_monitor flexvlm_beam_client flexvlm_ccx_client)
