# flexvlm_cosim: the shared run of every structural client program: the
# service link (loads and Q(k) with failover), the coupled run and, with
# --flutter, the flutter analyses of the library (their sweeps published
# for the monitor).
add_library(flexvlm_cosim STATIC cosim_run.c cosim_link.c cosim_args.c cosim_signal.c
  cosim_flutter_monitor.c)
target_include_directories(flexvlm_cosim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexvlm_cosim PUBLIC flexvlm_client flexvlm_args flexvlm_plot flexvlm_flutter flexvlm)
