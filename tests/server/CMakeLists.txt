# Server integration tests: real flexvlm-server and client processes over DDS
# on the loopback configuration (CYCLONEDDS_URI set by fv_add_test). Each
# driver uses its own DDS domain id so that tests running in parallel (and
# other suites' servers) never see each other.
add_executable(fvs_test_client test_client.c)
target_link_libraries(fvs_test_client PRIVATE flexvlm_client fvtest)

add_library(fvs_test_driver STATIC proc.c driver.c netns.c pool_check.c)
target_link_libraries(fvs_test_driver PUBLIC flexvlm_client fvtest)
target_compile_definitions(fvs_test_driver PRIVATE
  FVS_SERVER_EXE="$<TARGET_FILE:flexvlm-server>" FVS_CLIENT_EXE="$<TARGET_FILE:fvs_test_client>")
target_include_directories(fvs_test_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

foreach(t interleaved errors liveliness cache config coupled rate pool hello_flood gaf mach pipeline strict slots)
  fv_add_test(test_server_${t} test_server_${t}.c LIBS fvs_test_driver LABELS server TIMEOUT 300)
  add_dependencies(test_server_${t} flexvlm-server fvs_test_client)
endforeach()
# Replies to requests queued behind a close; the budget refusal at open.
fv_add_test(test_server_replies test_server_replies.c LIBS fvs_test_driver fvrel_common LABELS server TIMEOUT 120)
add_dependencies(test_server_replies flexvlm-server)
fv_add_test(test_results_map test_results_map.c LIBS flexvlm_idl LABELS server TIMEOUT 30)
# The one flow check, the one flow mapping and the _validated entries.
fv_add_test(test_flow_map test_flow_map.c LIBS flexvlm_idl LABELS server TIMEOUT 30)
fv_add_test(test_server_large test_server_large.c LIBS fvs_test_driver LABELS "server;slow" TIMEOUT 900)
add_dependencies(test_server_large flexvlm-server fvs_test_client)

# Multi-host: network namespaces (root); exits 77 = skipped where not permitted.
fv_add_test(test_server_multihost test_server_multihost.c LIBS fvs_test_driver LABELS server TIMEOUT 300)
add_dependencies(test_server_multihost flexvlm-server fvs_test_client)
set_tests_properties(test_server_multihost PROPERTIES SKIP_RETURN_CODE 77)
fv_add_test(test_server_pool_netns test_server_pool_netns.c LIBS fvs_test_driver LABELS server TIMEOUT 120)
add_dependencies(test_server_pool_netns flexvlm-server)
set_tests_properties(test_server_pool_netns PROPERTIES SKIP_RETURN_CODE 77)

# A participant claiming another client's id (the probe lives with the
# security tests; no DDS Security is needed for this check).
fv_add_test(test_server_spoof test_server_spoof.c LIBS fvs_test_driver LABELS server TIMEOUT 120)
target_compile_definitions(test_server_spoof PRIVATE FV_SECPROBE="$<TARGET_FILE:fv_secprobe>")
add_dependencies(test_server_spoof flexvlm-server fv_secprobe)

# Issue 11 through the service: a real beam client's coupled run takes the
# Krylov path on late iterations (the replies say so) and equals the
# in-process `flexvlm coupled` bit for bit, with "auto" and "refactor".
fv_add_test(test_server_krylov test_server_krylov.c LIBS fvs_test_driver PkgConfig::CJSON LABELS server TIMEOUT 120)
target_compile_definitions(test_server_krylov PRIVATE FLEXVLM_CLI_EXE="$<TARGET_FILE:flexvlm_cli>"
  FLEXVLM_BEAM_EXE="$<TARGET_FILE:flexvlm_beam_client>" FLEXVLM_MONITOR_EXE="$<TARGET_FILE:flexvlm_monitor>")
add_dependencies(test_server_krylov flexvlm-server flexvlm_cli flexvlm_beam_client flexvlm_monitor)

# Issue 23 item 11: a client moved to another server with resolve "auto"
# agrees with the uninterrupted in-process run to the bound SERVER.md states.
fv_add_test(test_server_moved test_server_moved.c LIBS fvs_test_driver PkgConfig::CJSON LABELS server TIMEOUT 180)
target_compile_definitions(test_server_moved PRIVATE FLEXVLM_CLI_EXE="$<TARGET_FILE:flexvlm_cli>"
  FLEXVLM_BEAM_EXE="$<TARGET_FILE:flexvlm_beam_client>")
add_dependencies(test_server_moved flexvlm-server flexvlm_cli flexvlm_beam_client)
