# The SDK: the shared libraries an outside structural solver links, their
# installed headers, pkg-config and CMake package files, and the Python and
# Fortran bindings. The in-tree programs and tests keep linking the static
# libraries (they may use internal functions); the shared ones are built
# from the same archives (every object is PIC, top-level CMakeLists.txt) and
# export only the functions of the installed headers.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/exports.cmake)

set(FLEXVLM_SOVERSION ${PROJECT_VERSION_MAJOR})

# Public headers of libflexvlm: src/include/flexvlm/*.h, and those of the
# in-process runs behind the commands (clients/run, when present).
file(GLOB FLEXVLM_PUBLIC_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/include/flexvlm/*.h
  ${PROJECT_SOURCE_DIR}/clients/run/flexvlm_*.h)
set(_vs_core ${CMAKE_CURRENT_BINARY_DIR}/libflexvlm.map)
fv_write_version_script(${_vs_core} ${FLEXVLM_PUBLIC_HEADERS})

add_library(flexvlm_shared SHARED ${CMAKE_CURRENT_SOURCE_DIR}/empty.c)
set_target_properties(flexvlm_shared PROPERTIES OUTPUT_NAME flexvlm VERSION ${PROJECT_VERSION}
  SOVERSION ${FLEXVLM_SOVERSION} LINK_DEPENDS ${_vs_core})
target_link_libraries(flexvlm_shared PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,flexvlm>")
# The in-process runs (clients/run, flexvlm_run.h) and what they need, by file
# (as targets their usage requirements would name flexvlm a second time).
if(TARGET flexvlm_run)
  add_dependencies(flexvlm_shared flexvlm_run flexvlm_flutter flexvlm_ccx flexvlm_plot)
  target_link_libraries(flexvlm_shared PRIVATE -Wl,--whole-archive $<TARGET_FILE:flexvlm_run>
    $<TARGET_FILE:flexvlm_flutter> $<TARGET_FILE:flexvlm_ccx> $<TARGET_FILE:flexvlm_plot> -Wl,--no-whole-archive m)
endif()
target_link_options(flexvlm_shared PRIVATE "LINKER:--version-script=${_vs_core}" "LINKER:--no-undefined")
target_include_directories(flexvlm_shared INTERFACE ${PROJECT_SOURCE_DIR}/src/include)

if(FLEXVLM_WITH_DDS)
  set(FLEXVLM_CLIENT_PUBLIC_HEADERS
    ${PROJECT_SOURCE_DIR}/clients/common/flexvlm_client.h
    ${PROJECT_SOURCE_DIR}/clients/common/flexvlm_monitor.h
    ${PROJECT_SOURCE_DIR}/clients/common/flexvlm_flutter_status.h)
  set(_vs_client ${CMAKE_CURRENT_BINARY_DIR}/libflexvlm-client.map)
  fv_write_version_script(${_vs_client} ${FLEXVLM_CLIENT_PUBLIC_HEADERS})
  add_library(flexvlm_client_shared SHARED ${CMAKE_CURRENT_SOURCE_DIR}/empty.c)
  set_target_properties(flexvlm_client_shared PROPERTIES OUTPUT_NAME flexvlm-client VERSION ${PROJECT_VERSION}
    SOVERSION ${FLEXVLM_SOVERSION} LINK_DEPENDS ${_vs_client})
  # The client archive's calls into the numerical library resolve against
  # libflexvlm.so (its public API), never a second copy of it.
  # The archives are named by file, not by target: as targets they would
  # bring the static numerical library along (their usage requirements).
  add_dependencies(flexvlm_client_shared flexvlm_client flexvlm_idl)
  target_link_libraries(flexvlm_client_shared PRIVATE
    -Wl,--whole-archive $<TARGET_FILE:flexvlm_client> $<TARGET_FILE:flexvlm_idl> -Wl,--no-whole-archive
    flexvlm_shared CycloneDDS::ddsc Threads::Threads m)
  target_link_options(flexvlm_client_shared PRIVATE "LINKER:--version-script=${_vs_client}" "LINKER:--no-undefined")
  target_include_directories(flexvlm_client_shared INTERFACE ${PROJECT_SOURCE_DIR}/src/include
    ${PROJECT_SOURCE_DIR}/clients/common)
endif()

# Bindings, each in its own folder (installed with the rest).
foreach(_b python fortran)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_b}/CMakeLists.txt)
    add_subdirectory(${_b})
  endif()
endforeach()
