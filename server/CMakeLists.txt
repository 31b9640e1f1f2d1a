# flexvlm-server: the DDS aero solver daemon (see docs/SERVER.md).
file(GLOB FVS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_executable(flexvlm-server ${FVS_SOURCES})
target_link_libraries(flexvlm-server PRIVATE flexvlm flexvlm_idl Threads::Threads)
install(TARGETS flexvlm-server RUNTIME DESTINATION bin)
