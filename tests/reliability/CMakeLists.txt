# Reliability tests (issue 5): faults, load, limits and hostile geometry with
# a real flexvlm-server and real client processes over DDS on loopback. Each
# test has its own DDS domain id (101..) so parallel ctest runs never meet.
# The long versions run from scripts/reliability.sh (label `reliability`
# tests are registered only with -DFLEXVLM_RELIABILITY_FULL=ON).
if(NOT FLEXVLM_WITH_DDS OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../server/driver.c)
  return()
endif()
option(FLEXVLM_RELIABILITY_FULL "Register the full-size reliability tests (scripts/reliability.sh)" OFF)

add_library(fvrel_common STATIC relcommon.c)
target_link_libraries(fvrel_common PUBLIC flexvlm)
target_include_directories(fvrel_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(fvrel_client relclient.c)
target_link_libraries(fvrel_client PRIVATE fvrel_common flexvlm_client fvtest)

add_library(fvrel_driver STATIC reldriver.c)
target_link_libraries(fvrel_driver PUBLIC fvs_test_driver fvrel_common PkgConfig::CJSON)
target_compile_definitions(fvrel_driver PRIVATE FVREL_CLIENT_EXE="$<TARGET_FILE:fvrel_client>")

function(fv_rel_test name)
  cmake_parse_arguments(R "" "TIMEOUT" "LABELS;DEPENDS;LIBS" ${ARGN})
  fv_add_test(${name} ${name}.c LIBS fvrel_driver ${R_LIBS} LABELS "reliability-fast;${R_LABELS}"
              TIMEOUT ${R_TIMEOUT})
  add_dependencies(${name} flexvlm-server fvrel_client fvs_test_client ${R_DEPENDS})
endfunction()

fv_rel_test(test_rel_kill_client TIMEOUT 180)
fv_rel_test(test_rel_duplicates TIMEOUT 120)
fv_rel_test(test_rel_server_restart TIMEOUT 240 LIBS PkgConfig::CJSON DEPENDS flexvlm_beam_client)
target_compile_definitions(test_rel_server_restart PRIVATE FVREL_BEAM_EXE="$<TARGET_FILE:flexvlm_beam_client>")
# The same with the new server up 1 s after the kill: the client's retry of
# the lost request reaches the NEW server (which answers "unknown case").
add_test(NAME test_rel_quick_restart COMMAND test_rel_server_restart 1.0)
set_tests_properties(test_rel_quick_restart PROPERTIES ENVIRONMENT "${FLEXVLM_TEST_ENV}" TIMEOUT 240
                     LABELS "reliability-fast;cosim")
# A pool of three servers, one killed under its client: the client moves
# and finishes with the uninterrupted run's numbers; then all killed.
fv_rel_test(test_rel_failover TIMEOUT 240 LIBS PkgConfig::CJSON DEPENDS flexvlm_beam_client)
target_compile_definitions(test_rel_failover PRIVATE FVREL_BEAM_EXE="$<TARGET_FILE:flexvlm_beam_client>")
fv_rel_test(test_rel_stalled_reader TIMEOUT 240)
fv_rel_test(test_rel_load TIMEOUT 300)
if(FLEXVLM_RELIABILITY_FULL)
  # 8 clients x 300 requests x 1000 panels, then an 8192-panel case beside them.
  add_test(NAME test_rel_load_full COMMAND test_rel_load 8 300 10 100 16 512 4 2)
  set_tests_properties(test_rel_load_full PROPERTIES ENVIRONMENT "${FLEXVLM_TEST_ENV}" TIMEOUT 3600
                       LABELS "reliability")
endif()
fv_rel_test(test_rel_hostile TIMEOUT 180)
# Flows the server accepted and the solver turned into inf/NaN (found by the
# fuzzer; fixed in the solver's flow checks and its finiteness guard).
add_test(NAME test_rel_hostile_known COMMAND test_rel_hostile known)
set_tests_properties(test_rel_hostile_known PROPERTIES ENVIRONMENT "${FLEXVLM_TEST_ENV}" TIMEOUT 180
                     LABELS "reliability-fast")
fv_rel_test(test_rel_request_mutations TIMEOUT 180)
