# The CalculiX wing box of examples/wingbox (real ccx runs of the model the
# generator writes at test time) against the flexvlm beam of the same
# section properties and the closed forms.
if(TARGET flexvlm_ccx)
  fv_add_test(test_wingbox test_wingbox.c LIBS flexvlm_ccx PkgConfig::CJSON LABELS "ccx;wingbox" TIMEOUT 300)
endif()
