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
