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
