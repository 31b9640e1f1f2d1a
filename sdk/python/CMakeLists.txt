# The Python package `flexvlm` (ctypes over libflexvlm.so.0 and
# libflexvlm-client.so.0; docs/PYTHON.md). Nothing to compile: the sources
# are staged into the build tree (with a _config.py naming the build tree's
# libraries, for the tests) and installed into FLEXVLM_INSTALL_PYTHONDIR with
# a _config.py written at install time naming the installed libdir, so a
# `cmake --install --prefix P` (or the .deb, prefix /usr) finds its own
# libraries whatever the loader's search path.
if(NOT DEFINED FLEXVLM_INSTALL_PYTHONDIR)
  set(FLEXVLM_INSTALL_PYTHONDIR lib/python3/dist-packages)
endif()
if(DEFINED FLEXVLM_INSTALL_LIBDIR)
  set(_py_libdir ${FLEXVLM_INSTALL_LIBDIR})
elseif(DEFINED CMAKE_INSTALL_LIBDIR)
  set(_py_libdir ${CMAKE_INSTALL_LIBDIR})
else()
  set(_py_libdir lib)
endif()

file(GLOB FLEXVLM_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flexvlm/*.py)
# Build-tree copy: PYTHONPATH=${FLEXVLM_PY_STAGE} imports it against the
# libraries of this build (tests/python also set FLEXVLM_LIBRARY_PATH).
set(FLEXVLM_PY_STAGE ${CMAKE_CURRENT_BINARY_DIR}/stage CACHE INTERNAL "staged Python package")
foreach(_f ${FLEXVLM_PY_SOURCES})
  get_filename_component(_n ${_f} NAME)
  configure_file(${_f} ${FLEXVLM_PY_STAGE}/flexvlm/${_n} COPYONLY)
endforeach()
set(FLEXVLM_PY_LIBDIR ${PROJECT_BINARY_DIR}/sdk)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/flexvlm/_config.py.in ${FLEXVLM_PY_STAGE}/flexvlm/_config.py @ONLY)

install(FILES ${FLEXVLM_PY_SOURCES} DESTINATION ${FLEXVLM_INSTALL_PYTHONDIR}/flexvlm)
# _config.py at install time: CMAKE_INSTALL_PREFIX is then the prefix of
# `cmake --install --prefix P` (or the package's); DESTDIR only moves the
# file, the path written is the one the installed system will see.
if(IS_ABSOLUTE ${_py_libdir})
  set(_py_libdir_expr "${_py_libdir}")
else()
  set(_py_libdir_expr "\${CMAKE_INSTALL_PREFIX}/${_py_libdir}")
endif()
if(IS_ABSOLUTE ${FLEXVLM_INSTALL_PYTHONDIR})
  set(_py_dir_expr "${FLEXVLM_INSTALL_PYTHONDIR}/flexvlm")
else()
  set(_py_dir_expr "\${CMAKE_INSTALL_PREFIX}/${FLEXVLM_INSTALL_PYTHONDIR}/flexvlm")
endif()
install(CODE "
  set(FLEXVLM_PY_LIBDIR \"${_py_libdir_expr}\")
  set(PROJECT_VERSION \"${PROJECT_VERSION}\")
  set(_out \"\$ENV{DESTDIR}${_py_dir_expr}/_config.py\")
  message(STATUS \"Installing: \${_out}\")
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/flexvlm/_config.py.in\" \"\${_out}\" @ONLY)
  list(APPEND CMAKE_INSTALL_MANIFEST_FILES \"\${_out}\")
")
