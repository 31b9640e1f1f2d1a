# The `flexvlm` command: one executable from every clients/cli/*.c (main.c
# dispatches to the cmd_*.c sub-commands declared in commands.h). CalculiX
# support in `flexvlm coupled` comes with the flexvlm_ccx library when it is
# part of the build.
file(GLOB FLEXVLM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_executable(flexvlm_cli ${FLEXVLM_CLI_SOURCES})
set_target_properties(flexvlm_cli PROPERTIES OUTPUT_NAME flexvlm)
target_link_libraries(flexvlm_cli PRIVATE flexvlm flexvlm_args flexvlm_plot)
if(TARGET flexvlm_ccx)
  target_link_libraries(flexvlm_cli PRIVATE flexvlm_ccx)
  target_compile_definitions(flexvlm_cli PRIVATE FLEXVLM_HAVE_CCX=1)
endif()
install(TARGETS flexvlm_cli RUNTIME DESTINATION bin)
