# DDS Security tests: real processes, each with its own CYCLONEDDS_URI from
# the test PKI that deploy/security/make-test-pki.sh creates in the build dir
# (docs/SECURITY.md). Exit code 77 = skipped (plugins missing).
if(NOT FLEXVLM_WITH_DDS)
  return()
endif()

add_executable(fv_secprobe secprobe.c)
target_link_libraries(fv_secprobe PRIVATE flexvlm_idl)

fv_add_test(security_probe test_security_probe.c secproc.c TIMEOUT 120)
target_compile_definitions(security_probe PRIVATE FV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(security_probe PRIVATE FV_SECPROBE="$<TARGET_FILE:fv_secprobe>")
add_dependencies(security_probe fv_secprobe)
set_tests_properties(security_probe PROPERTIES SKIP_RETURN_CODE 77 LABELS "security")

# What an eavesdropper sees on lo (needs CAP_NET_RAW, else skipped).
fv_add_test(security_wire test_security_wire.c secproc.c TIMEOUT 120)
target_compile_definitions(security_wire PRIVATE FV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FV_SECPROBE="$<TARGET_FILE:fv_secprobe>")
add_dependencies(security_wire fv_secprobe)
set_tests_properties(security_wire PROPERTIES SKIP_RETURN_CODE 77 LABELS "security")

if(TARGET flexvlm_client AND TARGET flexvlm-server AND TARGET flexvlm_monitor)
  add_executable(fv_secclient secclient.c)
  target_link_libraries(fv_secclient PRIVATE flexvlm_client flexvlm)
  fv_add_test(security_server test_security_server.c secproc.c TIMEOUT 180)
  target_compile_definitions(security_server PRIVATE FV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_definitions(security_server PRIVATE FV_SECPROBE="$<TARGET_FILE:fv_secprobe>"
    FV_SECCLIENT="$<TARGET_FILE:fv_secclient>" FV_SERVER="$<TARGET_FILE:flexvlm-server>"
    FV_MONITOR="$<TARGET_FILE:flexvlm_monitor>")
  add_dependencies(security_server fv_secprobe fv_secclient flexvlm-server flexvlm_monitor)
  set_tests_properties(security_server PROPERTIES SKIP_RETURN_CODE 77 LABELS "security")
endif()
