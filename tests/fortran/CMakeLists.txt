# The Fortran binding (sdk/fortran): the layout of its bind(C) mirrors
# against the C structs, and the example structural client built out of
# tree against an installed prefix and run against a real flexvlm-server.
# The programs are built by sdk/fortran (the one folder with Fortran
# enabled); nothing here when the machine has no Fortran compiler.
get_property(_fvf GLOBAL PROPERTY FLEXVLM_FORTRAN_BUILT)
if(NOT _fvf)
  return()
endif()

if(TARGET fv_abi_layout)
add_test(NAME test_fortran_layout
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_layout.py $<TARGET_FILE:fv_abi_layout> $<TARGET_FILE:fvf_layout_f>)
set_tests_properties(test_fortran_layout PROPERTIES ENVIRONMENT "${FLEXVLM_TEST_ENV}" TIMEOUT 60 LABELS fortran)
endif()

# Installs the whole build into a temporary prefix (so it runs after a full
# build, as ctest does), builds examples/sdk/fortran out of tree against it
# and runs it against a real server and monitor (DDS domain 186).
if(FLEXVLM_WITH_DDS)
  # Every wrapper of the module, refusals included, against a real server
  # (DDS domain 187).
  add_test(NAME test_fortran_api COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_with_server.sh
    $<TARGET_FILE:flexvlm-server> 187 $<TARGET_FILE:fvf_test_api> ${PROJECT_SOURCE_DIR}/examples/ae249_4x10.json)
  set_tests_properties(test_fortran_api PROPERTIES ENVIRONMENT "${FLEXVLM_TEST_ENV}" TIMEOUT 120
    LABELS "fortran;server")

  set(_sanitize 0)
  if(FLEXVLM_SANITIZE)
    set(_sanitize 1)
  endif()

  # docs/FORTRAN.md's programs compile and run (DDS domain 188).
  get_property(_moddir GLOBAL PROPERTY FLEXVLM_FORTRAN_MODDIR)
  add_test(NAME test_fortran_doc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_snippets.sh ${PROJECT_SOURCE_DIR}
    ${CMAKE_Fortran_COMPILER} ${_moddir} $<TARGET_FILE:flexvlm_fortran> $<TARGET_FILE_DIR:flexvlm_client_shared>
    ${_sanitize} $<TARGET_FILE:flexvlm-server>)
  set_tests_properties(test_fortran_doc PROPERTIES ENVIRONMENT "${FLEXVLM_TEST_ENV}" TIMEOUT 120
    LABELS "fortran;server;docs")
  add_test(NAME test_fortran_example
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_fortran_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
      $<TARGET_FILE:flexvlm-server> $<TARGET_FILE:flexvlm_monitor> ${_sanitize} ${CMAKE_Fortran_COMPILER}
      ${CMAKE_COMMAND})
  set_tests_properties(test_fortran_example PROPERTIES ENVIRONMENT "${FLEXVLM_TEST_ENV}" TIMEOUT 300
    LABELS "fortran;server")
endif()
