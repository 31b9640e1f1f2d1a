# Each client lives in its own folder with its own CMakeLists.txt.
file(GLOB _client_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_d ${_client_dirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    get_filename_component(_n ${_d} NAME)
    if(NOT FLEXVLM_WITH_DDS AND NOT _n STREQUAL "cli" AND NOT _n STREQUAL "args" AND NOT _n STREQUAL "plot"
       AND NOT _n STREQUAL "flutter" AND NOT _n STREQUAL "run")
      continue()
    endif()
    add_subdirectory(${_d})
  endif()
endforeach()
