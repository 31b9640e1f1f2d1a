# flexvlm_flutter: what every program does with a flutter or gust analysis
# of the library (flexvlm/flutter_analysis.h, flexvlm/gust_analysis.h) once
# it has run (`flexvlm flutter` / `flexvlm gust` in process, flexvlm-beam /
# flexvlm-ccx --flutter / --gust as clients of flexvlm-server): the writers,
# the plots and the progress lines. The choice of structure is the caller's.
add_library(flexvlm_flutter STATIC flutter_write.c flutter_deliver.c gust_write.c flutter_say.c
  flutter_runs.c)
target_include_directories(flexvlm_flutter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexvlm_flutter PUBLIC flexvlm flexvlm_plot m)
