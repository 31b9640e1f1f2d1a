# CalculiX shell solver tests: they run the real ccx (calculix-ccx) except
# test_ccx_deck, which checks the deck writer and the .dat reader offline.
if(TARGET flexvlm_ccx)
  add_library(fvccx_plate STATIC plate.c)
  target_link_libraries(fvccx_plate PUBLIC flexvlm)
  fv_add_test(test_ccx_deck test_ccx_deck.c LIBS flexvlm_ccx fvccx_plate LABELS ccx TIMEOUT 60)
  fv_add_test(test_ccx_plate test_ccx_plate.c LIBS flexvlm_ccx fvccx_plate LABELS ccx TIMEOUT 120)
  fv_add_test(test_ccx_fail test_ccx_fail.c LIBS flexvlm_ccx fvccx_plate LABELS ccx TIMEOUT 120)
  fv_add_test(test_ccx_vs_beam test_ccx_vs_beam.c LIBS flexvlm_ccx fvccx_plate LABELS ccx TIMEOUT 120)
endif()
