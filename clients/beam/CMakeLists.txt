# flexvlm-beam: the built-in beam as a structural client of flexvlm-server.
add_executable(flexvlm_beam_client beam_main.c)
set_target_properties(flexvlm_beam_client PROPERTIES OUTPUT_NAME flexvlm-beam)
target_link_libraries(flexvlm_beam_client PRIVATE flexvlm_cosim)
install(TARGETS flexvlm_beam_client RUNTIME DESTINATION bin)
