# The CalculiX wing box of examples/wingbox (real ccx runs of the model the
# generator writes at test time) against the flexvlm beam of the same
# section properties and the closed forms.
if(TARGET flexvlm_ccx)
  fv_add_test(test_wingbox test_wingbox.c LIBS flexvlm_ccx PkgConfig::CJSON LABELS "ccx;wingbox" TIMEOUT 300)
endif()

# The box coupled to the lattice through the mapping (structure.input, the
# CalculiX client's user model) against `flexvlm coupled` on the beam case;
# registered once the client's header documents structure.input.
file(STRINGS ${PROJECT_SOURCE_DIR}/clients/ccx/fvccx.h _fvccx_user_model REGEX "structure\\.input")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/clients/ccx/fvccx.h)
if(TARGET flexvlm_ccx AND TARGET flexvlm_cli AND _fvccx_user_model)
  fv_add_test(test_wingbox_coupled test_wingbox_coupled.c ../cli/clirun.c LIBS flexvlm_ccx PkgConfig::CJSON
              LABELS "ccx;wingbox" TIMEOUT 600)
  target_include_directories(test_wingbox_coupled PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
  add_dependencies(test_wingbox_coupled flexvlm_cli)
endif()
