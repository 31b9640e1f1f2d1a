# fv_cantilever against an installed flexvlm, out of tree:
#   cmake -S examples/sdk/fortran -B build-example -DCMAKE_PREFIX_PATH=/opt/flexvlm
#   cmake --build build-example
# flexvlm: the libraries' package (targets flexvlm::flexvlm, flexvlm::client);
# flexvlm-fortran: the module and libflexvlm-fortran (flexvlm::fortran).
cmake_minimum_required(VERSION 3.20)
project(fv_cantilever LANGUAGES Fortran)

find_package(flexvlm CONFIG REQUIRED)
find_package(flexvlm-fortran CONFIG REQUIRED)

add_executable(fv_cantilever cantilever.f90)
target_compile_options(fv_cantilever PRIVATE -std=f2008 -pedantic -Wall -Wextra -Wimplicit-interface)
target_link_libraries(fv_cantilever PRIVATE flexvlm::fortran)
# Run from the build folder without LD_LIBRARY_PATH.
set_target_properties(fv_cantilever PROPERTIES BUILD_RPATH_USE_LINK_PATH ON)
