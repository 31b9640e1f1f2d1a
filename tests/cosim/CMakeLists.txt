# The shared structural-client run (clients/cosim) with a real server.
fv_add_test(test_cosim_resume test_cosim_resume.c LIBS fvs_test_driver PkgConfig::CJSON LABELS "cosim;server" TIMEOUT 300)
target_compile_definitions(test_cosim_resume PRIVATE FLEXVLM_BEAM_EXE="$<TARGET_FILE:flexvlm_beam_client>")
add_dependencies(test_cosim_resume flexvlm-server flexvlm_beam_client)
