# The Fortran binding (sdk/fortran): the layout of its bind(C) mirrors
# against the C structs, and the example structural client built out of
# tree against an installed prefix and run against a real flexvlm-server.
# The programs are built by sdk/fortran (the one folder with Fortran
# enabled); nothing here when the machine has no Fortran compiler.
get_property(_fvf GLOBAL PROPERTY FLEXVLM_FORTRAN_BUILT)
if(NOT _fvf)
  return()
endif()

add_test(NAME test_fortran_layout
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_layout.sh $<TARGET_FILE:fvf_layout_c> $<TARGET_FILE:fvf_layout_f>)
set_tests_properties(test_fortran_layout PROPERTIES ENVIRONMENT "${FLEXVLM_TEST_ENV}" TIMEOUT 60 LABELS fortran)
