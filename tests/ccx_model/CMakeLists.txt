# CalculiX on the user's own model (structure.input): real ccx, the real
# vortex-lattice solver and the mapping; the bad-input cases also through
# `flexvlm coupled` (exit status 2); test_ccx_model_input: the case keys,
# the .inp and .dat readers offline.
if(TARGET flexvlm_ccx)
  fv_add_test(test_ccx_model_input test_ccx_model_input.c LIBS flexvlm_ccx LABELS ccx TIMEOUT 60)
endif()
if(TARGET flexvlm_ccx AND TARGET flexvlm_cli)
  fv_add_test(test_ccx_model test_ccx_model.c LIBS flexvlm_ccx LABELS ccx TIMEOUT 300)
  target_compile_definitions(test_ccx_model PRIVATE FLEXVLM_CLI_EXE="$<TARGET_FILE:flexvlm_cli>")
  add_dependencies(test_ccx_model flexvlm_cli)
endif()

# The user's model through a real flexvlm-server: flexvlm-ccx --flutter
# against the in-process flexvlm flutter (helpers of tests/server).
if(TARGET flexvlm_ccx AND FLEXVLM_WITH_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../server/driver.c)
  fv_add_test(test_ccx_model_client test_ccx_model_client.c LIBS fvs_test_driver PkgConfig::CJSON
    LABELS "ccx;server;flutter" TIMEOUT 300)
  target_compile_definitions(test_ccx_model_client PRIVATE
    FVCCX_CLIENT_EXE="$<TARGET_FILE:flexvlm_ccx_client>" FLEXVLM_CLI_EXE="$<TARGET_FILE:flexvlm_cli>")
  add_dependencies(test_ccx_model_client flexvlm-server flexvlm_ccx_client flexvlm_cli)
endif()
