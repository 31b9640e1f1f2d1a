# The documentation stands alone: no reference to a document that is not in
# the repository.
add_test(NAME test_doc_refs COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_refs.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(test_doc_refs PROPERTIES LABELS docs TIMEOUT 30)
