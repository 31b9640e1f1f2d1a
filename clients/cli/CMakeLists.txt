# The `flexvlm` command: one executable from every clients/cli/*.c (main.c
# dispatches to the cmd_*.c sub-commands declared in commands.h). The
# flutter and gust analyses are the library's (src/dynamics); their writers
# live in clients/flutter (flexvlm_flutter) and the in-process choice of
# structure in clients/run (flexvlm_run, with CalculiX when flexvlm_ccx is
# part of the build).
file(GLOB FLEXVLM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_executable(flexvlm_cli ${FLEXVLM_CLI_SOURCES})
set_target_properties(flexvlm_cli PROPERTIES OUTPUT_NAME flexvlm)
target_link_libraries(flexvlm_cli PRIVATE flexvlm flexvlm_args flexvlm_plot flexvlm_flutter flexvlm_run)
install(TARGETS flexvlm_cli RUNTIME DESTINATION bin)
# The beam loads file is read with the library's one JSON reader
# (src/io/json_get.h, internal: not part of the public headers).
target_include_directories(flexvlm_cli PRIVATE ${PROJECT_SOURCE_DIR}/src/io)
