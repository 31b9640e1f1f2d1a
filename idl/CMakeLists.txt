# idlc-generated wire types (see idl/flexvlm_types.idl) plus the topic QoS
# (flexvlm_wire.c) and the mappings between library structures and replies
# (flexvlm_results_map.c: LoadsReply, flexvlm_open_reply_map.c: OpenCaseReply),
# compiled once into a static library so that the server, the client library
# and the tests share one copy of the topic descriptors and of each mapping.
# Generated code's warnings are not ours to fix, hence -w on that file only.
idlc_generate(TARGET flexvlm_idl_gen FILES ${CMAKE_CURRENT_SOURCE_DIR}/flexvlm_types.idl
              DEFAULT_EXTENSIBILITY final)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/flexvlm_types.c)
set_source_files_properties(${_gen} PROPERTIES GENERATED TRUE COMPILE_OPTIONS -w)
add_library(flexvlm_idl STATIC ${_gen} flexvlm_wire.c flexvlm_results_map.c flexvlm_flow_map.c flexvlm_open_reply_map.c)
add_dependencies(flexvlm_idl flexvlm_idl_gen_generate)
target_include_directories(flexvlm_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexvlm_idl PUBLIC flexvlm CycloneDDS::ddsc)
