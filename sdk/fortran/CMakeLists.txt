# The Fortran 2008 binding of the client library: module flexvlm
# (flexvlm.f90) compiled into libflexvlm-fortran.a, installed with its .mod
# and its source (a compiler other than the one that built the .mod needs
# the source: .mod files are compiler-specific), a pkg-config file and a
# CMake package (flexvlm-fortran) with the imported target flexvlm::fortran.
# Only here is Fortran enabled, so a machine without gfortran builds the rest.
include(CheckLanguage)
check_language(Fortran)
if(NOT CMAKE_Fortran_COMPILER)
  message(STATUS "flexvlm: no Fortran compiler found, the Fortran binding is not built")
  return()
endif()
if(NOT FLEXVLM_WITH_DDS)
  message(STATUS "flexvlm: FLEXVLM_WITH_DDS is OFF, the Fortran binding (of the client library) is not built")
  return()
endif()
enable_language(Fortran)
include(GNUInstallDirs)

if(NOT DEFINED FLEXVLM_INSTALL_FMODDIR)
  set(FLEXVLM_INSTALL_FMODDIR ${CMAKE_INSTALL_INCLUDEDIR}/flexvlm/fortran)
endif()

# As strict as gfortran goes: the standard, every warning an error (with
# FLEXVLM_WERROR), interfaces explicit everywhere.
set(FLEXVLM_FORTRAN_FLAGS -std=f2008 -pedantic -Wall -Wextra -Wimplicit-interface -Wimplicit-procedure)
if(FLEXVLM_WERROR)
  list(APPEND FLEXVLM_FORTRAN_FLAGS -Werror)
endif()

set(_moddir ${CMAKE_CURRENT_BINARY_DIR}/mod)
add_library(flexvlm_fortran STATIC flexvlm.f90)
set_target_properties(flexvlm_fortran PROPERTIES OUTPUT_NAME flexvlm-fortran Fortran_MODULE_DIRECTORY ${_moddir})
target_compile_options(flexvlm_fortran PRIVATE ${FLEXVLM_FORTRAN_FLAGS})
target_include_directories(flexvlm_fortran INTERFACE $<BUILD_INTERFACE:${_moddir}>)
# The module's interfaces call libflexvlm-client (fvc_*) and libflexvlm
# (fv_results_free, fv_code_name): both, since linkers do not follow the
# client library's DT_NEEDED for symbols of the program's own.
target_link_libraries(flexvlm_fortran INTERFACE flexvlm_client_shared flexvlm_shared)

install(TARGETS flexvlm_fortran ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT fortran)
install(FILES ${_moddir}/flexvlm.mod flexvlm.f90 DESTINATION ${FLEXVLM_INSTALL_FMODDIR} COMPONENT fortran)

# pkg-config file and CMake package: relocatable (paths relative to where
# they are installed) and self-contained (no Requires / find_dependency that
# fails when the client library's own .pc or CMake package is not there;
# the CMake package uses flexvlm::client when it is).
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  message(FATAL_ERROR "sdk/fortran: CMAKE_INSTALL_LIBDIR must be relative to the prefix")
endif()
if(IS_ABSOLUTE "${FLEXVLM_INSTALL_FMODDIR}")
  set(FVF_MODDIR "${FLEXVLM_INSTALL_FMODDIR}")
  set(FVF_MODDIR_PC "${FLEXVLM_INSTALL_FMODDIR}")
else()
  set(FVF_MODDIR "\${FVF_PREFIX}/${FLEXVLM_INSTALL_FMODDIR}")
  set(FVF_MODDIR_PC "\${prefix}/${FLEXVLM_INSTALL_FMODDIR}")
endif()
file(RELATIVE_PATH FVF_PC_UP /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
file(RELATIVE_PATH FVF_CMAKE_UP /p/${CMAKE_INSTALL_LIBDIR}/cmake/flexvlm-fortran /p)
configure_file(flexvlm-fortran.pc.in ${CMAKE_CURRENT_BINARY_DIR}/flexvlm-fortran.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flexvlm-fortran.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT fortran)
configure_file(flexvlm-fortran-config.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/flexvlm-fortran-config.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flexvlm-fortran-config.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexvlm-fortran COMPONENT fortran)

# Test programs (tests/fortran registers them). The layout check: the
# Fortran program prints the size and every member offset of each mirrored
# struct, compared with the C table of tests/common/abi_layout.c. Built
# here because only this folder has Fortran enabled.
set(_t ${PROJECT_SOURCE_DIR}/tests/fortran)
if(EXISTS ${_t}/layout_f.f90)
  add_executable(fvf_layout_f ${_t}/layout_f.f90)
  target_compile_options(fvf_layout_f PRIVATE ${FLEXVLM_FORTRAN_FLAGS})
  target_link_libraries(fvf_layout_f PRIVATE flexvlm_fortran)
  set_target_properties(fvf_layout_f PROPERTIES Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mod_layout)
endif()
# The wrappers against a real server (tests/fortran/test_api.f90).
if(EXISTS ${_t}/test_api.f90)
  add_executable(fvf_test_api ${_t}/test_api.f90)
  # Bit-for-bit checks are deliberate there.
  target_compile_options(fvf_test_api PRIVATE ${FLEXVLM_FORTRAN_FLAGS} -Wno-compare-reals)
  target_link_libraries(fvf_test_api PRIVATE flexvlm_fortran)
  set_target_properties(fvf_test_api PROPERTIES Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mod_test_api)
endif()
set_property(GLOBAL PROPERTY FLEXVLM_FORTRAN_BUILT ON)
set_property(GLOBAL PROPERTY FLEXVLM_FORTRAN_MODDIR ${_moddir})
