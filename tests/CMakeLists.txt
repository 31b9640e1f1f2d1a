# Test suites, one folder per subsystem. Every DDS test runs with
# CYCLONEDDS_URI pointing at deploy/dds/loopback.xml (set below for ctest).
set(FLEXVLM_DDS_URI "file://${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml")
set(FLEXVLM_TEST_ENV "CYCLONEDDS_URI=${FLEXVLM_DDS_URI};FLEXVLM_SOURCE_DIR=${PROJECT_SOURCE_DIR};FLEXVLM_BINARY_DIR=${PROJECT_BINARY_DIR}")
add_library(fvtest STATIC ${CMAKE_CURRENT_SOURCE_DIR}/common/fvtest.c)
target_include_directories(fvtest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(fvtest PUBLIC flexvlm)

# The C layouts the Python and Fortran bindings mirror (common/abi_layout.c),
# printed once for both bindings' layout tests.
if(FLEXVLM_WITH_DDS)
  add_executable(fv_abi_layout ${CMAKE_CURRENT_SOURCE_DIR}/common/abi_layout.c)
  target_link_libraries(fv_abi_layout PRIVATE flexvlm_run flexvlm_client)
endif()

# fv_add_test(name source... [LIBS libs...]) builds and registers one test.
function(fv_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE fvtest ${T_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${FLEXVLM_TEST_ENV}" TIMEOUT ${T_TIMEOUT})
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

file(GLOB _test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_d ${_test_dirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    get_filename_component(_n ${_d} NAME)
    if(NOT FLEXVLM_WITH_DDS AND (_n STREQUAL "server" OR _n STREQUAL "cosim" OR _n STREQUAL "monitor"))
      continue()
    endif()
    add_subdirectory(${_d})
  endif()
endforeach()
