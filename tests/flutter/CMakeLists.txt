# Unsteady strip theory and the flutter / divergence solvers (src/dynamics).
add_library(fvtest_section STATIC section.c)
target_link_libraries(fvtest_section PUBLIC fvtest)
fv_add_test(test_flutter_strip test_flutter_strip.c LIBS fvtest_section LABELS flutter TIMEOUT 60)
fv_add_test(test_flutter_section test_flutter_section.c LIBS fvtest_section LABELS flutter TIMEOUT 60)
