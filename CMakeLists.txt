cmake_minimum_required(VERSION 3.20)
project(flexvlm VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(FLEXVLM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(FLEXVLM_WERROR "Treat warnings as errors" OFF)
option(FLEXVLM_WITH_DDS "Build the DDS server and clients" ON)
option(FLEXVLM_FUZZ "Build libFuzzer harnesses (clang)" OFF)

add_compile_options(-Wall -Wextra)
# Every object is position independent: the SDK's shared libraries (sdk/)
# are linked from the same archives as the programs.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# ... without giving up inlining: no symbol of ours is meant to be interposed.
add_compile_options(-fno-semantic-interposition)
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(FLEXVLM_WERROR)
  add_compile_options(-Werror)
endif()
if(FLEXVLM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
find_package(LAPACK REQUIRED)
find_library(LAPACKE_LIB lapacke REQUIRED)
find_package(Threads REQUIRED)

enable_testing()

# The numerical library (no DDS; its hot loops may use threads, see src/core/parallel.h).
add_subdirectory(src)

if(FLEXVLM_WITH_DDS)
  find_package(CycloneDDS REQUIRED)
  add_subdirectory(idl)
  add_subdirectory(server)
endif()
add_subdirectory(clients)
add_subdirectory(sdk)
add_subdirectory(tests)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# ---- Installation and packaging (docs/INSTALL.md) --------------------------
# The libraries, headers, pkg-config and CMake package files are installed
# by sdk/CMakeLists.txt, the programs by their own folders; the rest here.
include(GNUInstallDirs)
set(FLEXVLM_DATADIR ${CMAKE_INSTALL_DATADIR}/flexvlm)
install(FILES deploy/dds/loopback.xml deploy/dds/multihost-template.xml DESTINATION ${FLEXVLM_DATADIR}/dds)
install(FILES deploy/security/secure-host.xml.template DESTINATION ${FLEXVLM_DATADIR}/security)
install(PROGRAMS deploy/security/make-test-pki.sh DESTINATION ${FLEXVLM_DATADIR}/security)
# The systemd unit names its programs and documentation by path: written at
# install time for the prefix installed to. Not placed in the systemd unit
# folders: it needs /etc/flexvlm/server.json and a DDS configuration first
# (docs/INSTALL.md says how to enable it).
install(CODE "
  file(READ \"${PROJECT_SOURCE_DIR}/deploy/systemd/flexvlm-server.service\" _unit)
  string(REPLACE \"/usr/local/\" \"\${CMAKE_INSTALL_PREFIX}/\" _unit \"\${_unit}\")
  set(_f \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${FLEXVLM_DATADIR}/systemd/flexvlm-server.service\")
  message(STATUS \"Installing: \${_f}\")
  file(WRITE \"\${_f}\" \"\${_unit}\")
  list(APPEND CMAKE_INSTALL_MANIFEST_FILES \"\${_f}\")
")
file(GLOB _example_cases ${PROJECT_SOURCE_DIR}/examples/*.json)
install(FILES ${_example_cases} DESTINATION ${FLEXVLM_DATADIR}/examples)
if(EXISTS ${PROJECT_SOURCE_DIR}/examples/sdk)
  install(DIRECTORY examples/sdk DESTINATION ${FLEXVLM_DATADIR}/examples)
endif()
file(GLOB _docs ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES README.md ${_docs} DESTINATION ${CMAKE_INSTALL_DOCDIR})
if(EXISTS ${PROJECT_SOURCE_DIR}/docs/figures)
  install(DIRECTORY docs/figures DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()

# cpack -G DEB: flexvlm_<version>_<arch>.deb of everything above, prefix /usr.
set(CPACK_PACKAGE_NAME flexvlm)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "flexvlm")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Vortex-lattice aeroelastic solver service for flexible wings (VLM4FW)")
set(CPACK_PACKAGE_DESCRIPTION "flexvlm-server (vortex-lattice aerodynamics over Cyclone DDS), structural clients (nonlinear beam, CalculiX), the flexvlm command, and the SDK: libflexvlm, libflexvlm-client, headers, pkg-config and CMake package files.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "flexvlm developers <flexvlm@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Runtime Depends from the ELF files (libddsc, libcjson, liblapacke, ...);
# the package's own libraries are resolved in its staging tree.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_INSTALL_LIBDIR})
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
if(EXISTS ${PROJECT_SOURCE_DIR}/sdk/python/CMakeLists.txt)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-numpy")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS calculix-ccx)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS gnuplot-nox)
# Stripped, as Debian ships binaries (the debug info of a RelWithDebInfo
# build is most of the programs' size); the build tree keeps it.
set(CPACK_STRIP_FILES ON)
include(CPack)
