# Tests of the built-in nonlinear beam (src/beam).
fv_add_test(test_beam_elastica test_beam_elastica.c elastica.c LABELS beam TIMEOUT 120)
fv_add_test(test_beam_linear test_beam_linear.c LABELS beam TIMEOUT 120)
fv_add_test(test_beam_link test_beam_link.c LABELS beam TIMEOUT 120)
fv_add_test(test_beam_predictor test_beam_predictor.c LABELS beam TIMEOUT 120)
fv_add_test(test_beam_cli test_beam_cli.c LIBS PkgConfig::CJSON LABELS beam TIMEOUT 120)
if(TARGET flexvlm_cli)
  add_dependencies(test_beam_cli flexvlm_cli)
endif()
