# docs/SDK.md compiles: test_sdk_docs (run_snippets.sh) extracts every ```c
# snippet of the guide, compiles it with this build's compiler, flags and
# headers, links the whole programs against this build's client and
# numerical libraries and runs them against a real flexvlm-server over the
# loopback DDS configuration. The conventions are at the top of
# run_snippets.sh.
if(NOT FLEXVLM_WITH_DDS)
  return()
endif()
if(CMAKE_VERSION VERSION_LESS 3.21)
  message(WARNING "test_sdk_docs needs CMake >= 3.21 (C_LINKER_LAUNCHER): not built")
  return()
endif()

# The headers as an installed SDK lays them out (<flexvlm/flexvlm.h> and
# <flexvlm/flexvlm_client.h> side by side): the guide's programs include
# them that way. Links, so the staged folder never goes stale.
set(_sdk_inc ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${_sdk_inc}/flexvlm)
foreach(_h flexvlm_client.h flexvlm_monitor.h flexvlm_flutter_status.h)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/clients/common/${_h} ${_sdk_inc}/flexvlm/${_h} SYMBOLIC)
endforeach()

# A structural client in miniature, built with the rest: the launchers
# record its compile and link commands (record_command.sh), which the test
# replays on each snippet. Everything a client links (flexvlm_client, its
# DDS and LAPACK dependencies, sanitizer options) comes with the target.
set(_rec ${CMAKE_CURRENT_SOURCE_DIR}/record_command.sh)
add_executable(sdk_doc_probe probe.c)
target_include_directories(sdk_doc_probe PRIVATE ${_sdk_inc})
target_link_libraries(sdk_doc_probe PRIVATE flexvlm_client)
set_target_properties(sdk_doc_probe PROPERTIES
  C_COMPILER_LAUNCHER "/bin/sh;${_rec};${CMAKE_CURRENT_BINARY_DIR}/compile.cmd"
  C_LINKER_LAUNCHER "/bin/sh;${_rec};${CMAKE_CURRENT_BINARY_DIR}/link.cmd")

add_test(NAME test_sdk_docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_snippets.sh
  ${PROJECT_SOURCE_DIR}/docs/SDK.md ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/probe.c
  $<TARGET_FILE:flexvlm-server>)
set_tests_properties(test_sdk_docs PROPERTIES ENVIRONMENT "${FLEXVLM_TEST_ENV}" LABELS "docs;server" TIMEOUT 300)
