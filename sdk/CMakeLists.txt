# The SDK: the shared libraries an outside structural solver links, their
# installed headers, pkg-config and CMake package files, and the Python and
# Fortran bindings. The in-tree programs and tests keep linking the static
# libraries (they may use internal functions); the shared ones are built
# from the same archives (every object is PIC, top-level CMakeLists.txt) and
# export only the functions of the installed headers.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/exports.cmake)
include(GNUInstallDirs)

# SONAME = the major version: a release that breaks the ABI bumps it.
set(FLEXVLM_SOVERSION ${PROJECT_VERSION_MAJOR})

# flexvlm/version.h: the version macros, from project(VERSION) (the one place
# the version is written). Generated into the build tree, found there by
# everything that uses the numerical library, and installed with the headers.
set(FLEXVLM_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/version.h.in ${FLEXVLM_GENERATED_INCLUDE}/flexvlm/version.h @ONLY)
target_include_directories(flexvlm PUBLIC ${FLEXVLM_GENERATED_INCLUDE})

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
  set(_run_archives flexvlm_run flexvlm_flutter flexvlm_plot)
  if(TARGET flexvlm_ccx) # CalculiX structures (not in builds without DDS)
    list(APPEND _run_archives flexvlm_ccx)
  endif()
  add_dependencies(flexvlm_shared ${_run_archives})
  set(_run_files "")
  foreach(_a ${_run_archives})
    list(APPEND _run_files $<TARGET_FILE:${_a}>)
  endforeach()
  target_link_libraries(flexvlm_shared PRIVATE -Wl,--whole-archive ${_run_files} -Wl,--no-whole-archive m)
endif()
target_link_options(flexvlm_shared PRIVATE "LINKER:--version-script=${_vs_core}" "LINKER:--no-undefined")
fv_version_script_rule(flexvlm_shared ${_vs_core} ${FLEXVLM_PUBLIC_HEADERS})
target_include_directories(flexvlm_shared INTERFACE ${PROJECT_SOURCE_DIR}/src/include ${FLEXVLM_GENERATED_INCLUDE})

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
  fv_version_script_rule(flexvlm_client_shared ${_vs_client} ${FLEXVLM_CLIENT_PUBLIC_HEADERS})
  target_include_directories(flexvlm_client_shared INTERFACE ${PROJECT_SOURCE_DIR}/src/include
    ${PROJECT_SOURCE_DIR}/clients/common)
endif()

# Install locations (docs/INSTALL.md), also used by the bindings below.
# The libdir of GNUInstallDirs ("lib", or lib/<multiarch> when configured
# for prefix /usr on Debian).
set(FLEXVLM_INSTALL_LIBDIR ${CMAKE_INSTALL_LIBDIR})
# The Python package: Debian's layout whatever the libdir, so that prefix
# /usr gives /usr/lib/python3/dist-packages (on sys.path of /usr/bin/python3);
# for another prefix P: PYTHONPATH=P/lib/python3/dist-packages.
set(FLEXVLM_INSTALL_PYTHONDIR lib/python3/dist-packages)
# gfortran .mod files: compiler-specific, hence not in include/; under the
# libdir as Debian's gfortran packages do (-I P/<libdir>/fortran/modules,
# given by pkg-config's fflags variable; docs/INSTALL.md).
set(FLEXVLM_INSTALL_FMODDIR ${CMAKE_INSTALL_LIBDIR}/fortran/modules)

# Bindings, each in its own folder (installed with the rest).
foreach(_b python fortran)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_b}/CMakeLists.txt)
    add_subdirectory(${_b})
  endif()
endforeach()

# ---- Installation (docs/INSTALL.md) ---------------------------------------
# Only the shared libraries: the static archives hold every internal function
# (no version script hides them) and would carry the private dependencies
# (cJSON, LAPACKE, Cyclone DDS) into every consumer's link.
install(TARGETS flexvlm_shared LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${FLEXVLM_PUBLIC_HEADERS} ${FLEXVLM_GENERATED_INCLUDE}/flexvlm/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flexvlm)
set(_pc_files flexvlm)
set(FLEXVLM_CMAKE_HAVE_CLIENT 0)
if(FLEXVLM_WITH_DDS)
  install(TARGETS flexvlm_client_shared LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # Next to the library headers: flexvlm_client.h includes "flexvlm/flexvlm.h"
  # and its neighbour "flexvlm_flutter_status.h".
  install(FILES ${FLEXVLM_CLIENT_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flexvlm)
  list(APPEND _pc_files flexvlm-client)
  set(FLEXVLM_CMAKE_HAVE_CLIENT 1)
endif()

# pkg-config files name the prefix the files are installed under: written at
# install time, when CMAKE_INSTALL_PREFIX is the one of `cmake --install
# --prefix P` or the package's (/usr for the .deb).
foreach(_pc ${_pc_files})
  install(CODE "
    set(_dir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig\")
    set(FLEXVLM_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
    set(FLEXVLM_PC_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
    set(FLEXVLM_PC_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
    set(FLEXVLM_PC_FMODDIR \"${FLEXVLM_INSTALL_FMODDIR}\")
    set(PROJECT_VERSION \"${PROJECT_VERSION}\")
    message(STATUS \"Installing: \$ENV{DESTDIR}\${_dir}/${_pc}.pc\")
    configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/pkgconfig/${_pc}.pc.in\" \"\$ENV{DESTDIR}\${_dir}/${_pc}.pc\" @ONLY)
    list(APPEND CMAKE_INSTALL_MANIFEST_FILES \"\$ENV{DESTDIR}\${_dir}/${_pc}.pc\")
  ")
endforeach()

# CMake package: a hand-written config that creates IMPORTED SHARED targets
# relative to its own location (relocatable: any prefix, DESTDIR).
set(FLEXVLM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/flexvlm)
file(RELATIVE_PATH FLEXVLM_CMAKE_TO_PREFIX /prefix/${FLEXVLM_CMAKE_DIR} /prefix)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/flexvlmConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/flexvlmConfig.cmake @ONLY)
include(CMakePackageConfigHelpers)
# Same major = compatible (the SONAME policy).
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/flexvlmConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flexvlmConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/flexvlmConfigVersion.cmake
  DESTINATION ${FLEXVLM_CMAKE_DIR})
