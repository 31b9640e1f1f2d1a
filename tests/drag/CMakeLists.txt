# Kalman-Giesing-Rodden induced drag: analytic elliptic loading, CL^2 scaling,
# the internal fit/integral/pchip pieces, and argument checking.
fv_add_test(test_induced_drag test_induced_drag.c TIMEOUT 60)
target_include_directories(test_induced_drag PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
