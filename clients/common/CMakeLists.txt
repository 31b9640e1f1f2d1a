# flexvlm_client: the client library every flexvlm client links (see
# flexvlm_client.h); it is the only code outside server/ that touches DDS.
file(GLOB FVC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(flexvlm_client STATIC ${FVC_SOURCES})
target_include_directories(flexvlm_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexvlm_client PUBLIC flexvlm flexvlm_idl Threads::Threads)
