# An out-of-tree structural client of flexvlm-server, built against an
# installed flexvlm SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/flexvlm/is/installed
#   cmake --build build
# (no CMAKE_PREFIX_PATH needed when it is installed under /usr or /usr/local).
cmake_minimum_required(VERSION 3.16)
project(linear_beam_client LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)

find_package(flexvlm CONFIG REQUIRED)
message(STATUS "flexvlm ${flexvlm_VERSION} from ${flexvlm_DIR}")

add_executable(linear_beam_client linear_beam_client.c)
# flexvlm::client brings flexvlm::flexvlm (fv_* functions and headers) along.
target_link_libraries(linear_beam_client PRIVATE flexvlm::client m)
target_compile_options(linear_beam_client PRIVATE -Wall -Wextra)
