# The shared structural-client run (clients/cosim) with a real server.
fv_add_test(test_cosim_resume test_cosim_resume.c LIBS fvs_test_driver PkgConfig::CJSON LABELS "cosim;server" TIMEOUT 300)
target_compile_definitions(test_cosim_resume PRIVATE FLEXVLM_BEAM_EXE="$<TARGET_FILE:flexvlm_beam_client>")
add_dependencies(test_cosim_resume flexvlm-server flexvlm_beam_client)

fv_add_test(test_cosim_two_clients test_cosim_two_clients.c LIBS fvs_test_driver LABELS "cosim;server;ccx" TIMEOUT 300)
target_compile_definitions(test_cosim_two_clients PRIVATE FLEXVLM_BEAM_EXE="$<TARGET_FILE:flexvlm_beam_client>"
  FLEXVLM_CCX_EXE="$<TARGET_FILE:flexvlm_ccx_client>" FLEXVLM_MONITOR_EXE="$<TARGET_FILE:flexvlm_monitor>")
add_dependencies(test_cosim_two_clients flexvlm-server flexvlm_beam_client flexvlm_ccx_client flexvlm_monitor)

fv_add_test(test_cosim_interrupt test_cosim_interrupt.c LIBS fvs_test_driver PkgConfig::CJSON LABELS "cosim;server" TIMEOUT 300)
target_compile_definitions(test_cosim_interrupt PRIVATE FLEXVLM_BEAM_EXE="$<TARGET_FILE:flexvlm_beam_client>")
add_dependencies(test_cosim_interrupt flexvlm-server flexvlm_beam_client)

# --flutter of both structural clients against the in-process `flexvlm flutter`.
fv_add_test(test_cosim_flutter test_cosim_flutter.c ../flutter/goland_case.c LIBS fvs_test_driver PkgConfig::CJSON
  LABELS "cosim;server;flutter;ccx" TIMEOUT 300)
target_compile_definitions(test_cosim_flutter PRIVATE FLEXVLM_BEAM_EXE="$<TARGET_FILE:flexvlm_beam_client>"
  FLEXVLM_CCX_EXE="$<TARGET_FILE:flexvlm_ccx_client>" FLEXVLM_CLI_EXE="$<TARGET_FILE:flexvlm_cli>")
add_dependencies(test_cosim_flutter flexvlm-server flexvlm_beam_client flexvlm_ccx_client flexvlm_cli)

# The Q(k) path of the client link across server restarts.
fv_add_test(test_cosim_gaf_restart test_cosim_gaf_restart.c restart_common.c LIBS fvs_test_driver flexvlm_cosim LABELS "cosim;server;flutter" TIMEOUT 120)
add_dependencies(test_cosim_gaf_restart flexvlm-server)

# --gust of the beam client against the in-process `flexvlm gust`.
fv_add_test(test_cosim_gust test_cosim_gust.c LIBS fvs_test_driver PkgConfig::CJSON LABELS "cosim;server;gust" TIMEOUT 300)
target_compile_definitions(test_cosim_gust PRIVATE FLEXVLM_BEAM_EXE="$<TARGET_FILE:flexvlm_beam_client>"
  FLEXVLM_CLI_EXE="$<TARGET_FILE:flexvlm_cli>" FLEXVLM_MONITOR_EXE="$<TARGET_FILE:flexvlm_monitor>")
add_dependencies(test_cosim_gust flexvlm-server flexvlm_beam_client flexvlm_cli flexvlm_monitor)

# The gust table path of the client link across server restarts.
fv_add_test(test_cosim_gust_restart test_cosim_gust_restart.c restart_common.c LIBS fvs_test_driver flexvlm_cosim LABELS "cosim;server;gust" TIMEOUT 120)
add_dependencies(test_cosim_gust_restart flexvlm-server)
