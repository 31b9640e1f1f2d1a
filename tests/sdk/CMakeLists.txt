# The installable SDK (docs/INSTALL.md): install into a temporary prefix,
# headers alone as C11 and C++, the ABI of the shared libraries, the
# out-of-tree example built both ways and coupled with the installed server.
# Needs the whole build (it installs it): run after `cmake --build`.
if(FLEXVLM_WITH_DDS)
  add_test(NAME test_sdk COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sdk.sh)
  set_tests_properties(test_sdk PROPERTIES
    ENVIRONMENT "${FLEXVLM_TEST_ENV};FLEXVLM_SANITIZE=${FLEXVLM_SANITIZE};FLEXVLM_DOMAIN_ID=197"
    TIMEOUT 300 LABELS sdk)
endif()

# The protocol and library versions against the idl, project(VERSION) and a
# real server's handshake (in-tree, static libraries, no install needed).
if(FLEXVLM_WITH_DDS)
  fv_add_test(test_protocol_version test_protocol_version.c LIBS fvs_test_driver flexvlm_idl LABELS "sdk;server" TIMEOUT 120)
  target_compile_definitions(test_protocol_version PRIVATE FV_PROJECT_VERSION="${PROJECT_VERSION}")
  add_dependencies(test_protocol_version flexvlm-server)
endif()
