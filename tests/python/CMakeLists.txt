# The Python package (sdk/python) and the run layer under it (clients/run).
# test_run_layer: the fv_run_* calls from C (also under ASan/UBSan with leak
# detection). The python_* tests run /usr/bin/python3 -m unittest on the
# build tree's staged package against the build's shared libraries
# (FLEXVLM_LIBRARY_PATH), commands and server; a failing unittest exits
# non-zero and fails ctest.
if(NOT TARGET flexvlm_run)
  return()
endif()
fv_add_test(test_run_layer test_run_layer.c LIBS flexvlm_run LABELS python TIMEOUT 300)

if(NOT FLEXVLM_WITH_DDS OR NOT TARGET flexvlm_client_shared)
  return()
endif()


set(_py /usr/bin/python3)
set(_py_env ${FLEXVLM_TEST_ENV}
  "FLEXVLM_LIBRARY_PATH=${PROJECT_BINARY_DIR}/sdk"
  "PYTHONPATH=${PROJECT_BINARY_DIR}/sdk/python/stage"
  "PYTHONDONTWRITEBYTECODE=1"
  "OPENBLAS_NUM_THREADS=1"
  "FLEXVLM_PY_LAYOUT=$<TARGET_FILE:fv_abi_layout>"
  "FLEXVLM_CLI=$<TARGET_FILE:flexvlm_cli>"
  "FLEXVLM_SERVER_EXE=$<TARGET_FILE:flexvlm-server>"
  "FLEXVLM_MONITOR_EXE=$<TARGET_FILE:flexvlm_monitor>")
if(FLEXVLM_SANITIZE)
  # The interpreter is not instrumented: the sanitizer runtimes go first,
  # and leaks are not reported (Python keeps its objects to the end; the
  # library's own leaks are test_run_layer's and the C tests').
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _asan
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE _ubsan
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _py_env "LD_PRELOAD=${_asan}:${_ubsan}" "ASAN_OPTIONS=detect_leaks=0")
endif()

foreach(t layout inprocess mapping client example install)
  add_test(NAME python_${t} COMMAND ${_py} -m unittest -v test_${t} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${t} PROPERTIES ENVIRONMENT "${_py_env}" TIMEOUT 600 LABELS python)
endforeach()

# The C side of bench_python.py (not a test: a benchmark prints figures).
add_executable(fvpy_bench_client bench_client.c)
target_link_libraries(fvpy_bench_client PRIVATE flexvlm_client)
