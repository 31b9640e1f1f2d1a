# Validation against published numbers (dissertation chapter 5).
add_library(fv_wing_cases STATIC wing_cases.c)
target_link_libraries(fv_wing_cases PUBLIC flexvlm)
target_include_directories(fv_wing_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
fv_add_test(validation_garner test_garner.c LIBS fv_wing_cases)
fv_add_test(validation_published test_published.c LIBS fv_wing_cases)
fv_add_test(validation_convergence test_convergence.c LIBS fv_wing_cases LABELS slow TIMEOUT 600)
fv_add_test(validation_examples test_examples.c LIBS fv_wing_cases)
fv_add_test(validation_compressibility test_compressibility.c LIBS fv_wing_cases)
