# Fuzz harnesses (libFuzzer, clang) of the hostile-input paths: the case JSON
# reader, the .nod reader and a loads request through the server's own
# admission function (server/loads_admit.c) into the solver.
# In every build each harness is linked with fuzz_replay.c and replays the
# seed corpus plus every input that once crashed (regressions/) as a test.
# With -DFLEXVLM_FUZZ=ON (clang) the real fuzzers are built too: see run.sh.
set(_fz ${CMAKE_CURRENT_SOURCE_DIR})
# The loads harness links the server's admission function (needs DDS types).
set(_harnesses case_json nodes)
if(TARGET flexvlm_server_admit)
  list(APPEND _harnesses loads)
endif()
foreach(h ${_harnesses})
  add_executable(test_fuzz_replay_${h} fuzz_replay.c fuzz_${h}.c)
  target_include_directories(test_fuzz_replay_${h} PRIVATE ${_fz})
  target_link_libraries(test_fuzz_replay_${h} PRIVATE flexvlm)
  if(h STREQUAL "loads")
    target_link_libraries(test_fuzz_replay_${h} PRIVATE flexvlm_server_admit)
  endif()
  add_test(NAME test_fuzz_replay_${h} COMMAND test_fuzz_replay_${h} ${_fz}/corpus/${h} ${_fz}/regressions/${h})
  set_tests_properties(test_fuzz_replay_${h} PROPERTIES ENVIRONMENT "${FLEXVLM_TEST_ENV}" TIMEOUT 120 LABELS fuzz)
endforeach()

if(FLEXVLM_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FLEXVLM_FUZZ needs clang (CC=clang)")
  endif()
  foreach(h ${_harnesses})
    add_executable(fuzz_${h} fuzz_${h}.c)
    target_include_directories(fuzz_${h} PRIVATE ${_fz})
    target_link_libraries(fuzz_${h} PRIVATE flexvlm)
    if(h STREQUAL "loads")
      target_link_libraries(fuzz_${h} PRIVATE flexvlm_server_admit)
    endif()
    target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()

