# DDS Security tests: real processes, each with its own CYCLONEDDS_URI from
# the test PKI that deploy/security/make-test-pki.sh creates in the build dir.
if(NOT FLEXVLM_WITH_DDS)
  return()
endif()

add_executable(fv_secprobe secprobe.c)
target_link_libraries(fv_secprobe PRIVATE flexvlm_idl)

fv_add_test(security_probe test_security_probe.c secproc.c LIBS TIMEOUT 120)
target_compile_definitions(security_probe PRIVATE FV_SECPROBE="$<TARGET_FILE:fv_secprobe>")
add_dependencies(security_probe fv_secprobe)
set_tests_properties(security_probe PROPERTIES SKIP_RETURN_CODE 77 LABELS "security")
